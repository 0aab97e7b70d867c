/* The machine end to end: clocked == twin, the accuracy the defaults must
 * reach against the reference, overflow reporting, refusals. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cmd.h"
#include "render/render.h"

typedef struct fixture { scene s; mesh m; } fixture;

static int setup_teapot(void **st)
{
    fixture *f = calloc(1, sizeof *f);
    if (scene_load(&f->s, "teapot", NULL, NULL) || mesh_tessellate(&f->s, 3, &f->m)) return -1;
    *st = f;
    return 0;
}

static int teardown(void **st)
{
    fixture *f = *st;
    mesh_free(&f->m);
    scene_free(&f->s);
    free(f);
    return 0;
}

static void run(fixture *f, const pn_config *c, const char *mode, int w, int clocked, render_result *r)
{
    setup_opts o = {0};
    assert_int_equal(setup_parse_mode(mode, &o), 0);
    o.w = w; o.h = w;
    assert_int_equal(render_run(&f->s, &f->m, c, &o, clocked, 2, r), 0);
}

/* The clocked units and the functional twins: identical bits, identical
 * cycle counts, identical event counters. */
static void test_clocked_equals_twin(void **st)
{
    fixture *f = *st;
    static const char *modes[] = {"exact", "linear", "poly:3"};
    for (int k = 0; k < 3; k++) {
        pn_config c;
        config_defaults(&c);
        assert_int_equal(config_set(&c, "machine.region=16"), 0);
        if (k == 1) assert_int_equal(config_set(&c, "renorm.mode=reciprocal"), 0);
        if (k == 2) assert_int_equal(config_set(&c, "renorm.sqrt_radix=4"), 0);
        if (k == 2) assert_int_equal(config_set(&c, "edge.width=80"), 0); /* the twin's >64-bit edge path */
        render_result a, b;
        run(f, &c, modes[k], 40, 0, &a);
        run(f, &c, modes[k], 40, 1, &b);
        size_t np = 40 * 40;
        assert_memory_equal(a.f.rgb, b.f.rgb, np * 3);
        assert_memory_equal(a.f.n, b.f.n, np * 3 * sizeof(float));
        assert_memory_equal(a.f.surf, b.f.surf, np * sizeof(int));
        assert_memory_equal(a.ms.cycles, b.ms.cycles, sizeof a.ms.cycles);
        assert_true(a.ms.total_cycles == b.ms.total_cycles);
        assert_memory_equal(a.ms.region_cycles, b.ms.region_cycles, (size_t)a.ms.nregion * sizeof(uint64_t));
        assert_true(a.ms.overflow_normal == b.ms.overflow_normal && a.ms.shade_ctr.saturate == b.ms.shade_ctr.saturate);
        assert_true(a.ms.busy_mul == b.ms.busy_mul && a.ms.busy_div == b.ms.busy_div);
        /* something was drawn, and the phases add up */
        assert_true(a.ms.pe_shaded > 100);
        uint64_t sum = 0;
        for (int p = 0; p < MACH_NPHASE; p++) sum += a.ms.cycles[p];
        assert_true(sum == a.ms.total_cycles);
        render_result_free(&a);
        render_result_free(&b);
    }
}

/* The accuracy the defaults deliver, teapot --tess 3, 512x512, per view
 * and normal mode: the angle bar is about 1.5x what was measured
 * (docs/machine.md, section 7), so losing a bit of precision anywhere on
 * the path (setup's block exponent, the stored normal, the renormalizer)
 * fails; colour and coverage as issue 4 set them. */
static void check_accuracy(fixture *f, const char *view, const char *mode, double bar)
{
    scene vs;
    mesh vm;
    const scene *sc = &f->s;
    const mesh *me = &f->m;
    if (view) {
        assert_int_equal(scene_load(&vs, "teapot", view, NULL), 0);
        assert_int_equal(mesh_tessellate(&vs, 3, &vm), 0);
        sc = &vs;
        me = &vm;
    }
    pn_config c;
    config_defaults(&c);
    setup_opts o = {0};
    assert_int_equal(setup_parse_mode(mode, &o), 0);
    o.w = o.h = 512;
    render_result r;
    assert_int_equal(render_run(sc, me, &c, &o, 0, 2, &r), 0);
    render_cmp cmp;
    assert_int_equal(render_compare(sc, me, &o, &r, &cmp, NULL, NULL), 0);
    const compare_stats *s = &cmp.cs;
    print_message("%s %s: compared %lld, max angle %.6f deg (bar %.4f), colour max %d, over 1 step %lld, "
                  "excluded %ld degenerate + %ld depth\n", view ? view : "default", mode, s->compared, s->angle_max,
                  bar, s->color_max, s->color_over1, cmp.excl_degenerate, cmp.excl_depth);
    assert_true(s->compared > 50000);
    assert_true(s->mismatch == 0);
    assert_true(s->angle_max <= bar);
    assert_true(s->color_max <= 4);
    assert_true((double)s->color_over1 <= 0.001 * (double)s->compared);
    assert_true((double)cmp.excl_depth <= 1e-4 * (double)(s->compared + s->excluded));
    assert_true(r.ms.overflow_normal == 0 && r.ms.store_normal.overflow == 0);
    render_result_free(&r);
    if (view) {
        mesh_free(&vm);
        scene_free(&vs);
    }
}

/* measured: 0.00265, 0.00147 (default view); 0.00210, 0.00149 (spout) */
static void test_accuracy_exact(void **st) { check_accuracy(*st, NULL, "exact", 0.0040); }
static void test_accuracy_linear(void **st) { check_accuracy(*st, NULL, "linear", 0.0022); }
static void test_accuracy_exact_spout(void **st) { check_accuracy(*st, "spout", "exact", 0.0032); }
static void test_accuracy_linear_spout(void **st) { check_accuracy(*st, "spout", "linear", 0.0022); }
/* flat against ref flat, exact-persp against ref exact --persp-uv;
 * measured: 0.00090, 0.00301 (default view) */
static void test_accuracy_flat(void **st) { check_accuracy(*st, NULL, "flat", 0.0014); }
static void test_accuracy_persp(void **st) { check_accuracy(*st, NULL, "exact-persp", 0.0045); }

/* Narrow registers.  Normal registers: setup's block exponent keeps the
 * values in range, so too few guard bits show as drift — the error grows
 * and the stats' drift figures say so.  Edge registers: the values leave
 * the range, the overflow monitor counts it and coverage breaks. */
static void test_narrow_registers(void **st)
{
    fixture *f = *st;
    setup_opts o = {0};
    setup_parse_mode("exact", &o);
    o.w = o.h = 128;
    double prev_err = -1, prev_drift = -1;
    static const char *sets[] = {"normal.width=96", "normal.width=64", "normal.width=48", "edge.width=24"};
    for (int k = 0; k < 4; k++) {
        pn_config c;
        config_defaults(&c);
        assert_int_equal(config_set(&c, sets[k]), 0);
        render_result r;
        assert_int_equal(render_run(&f->s, &f->m, &c, &o, 0, 2, &r), 0);
        render_cmp cmp;
        assert_int_equal(render_compare(&f->s, &f->m, &o, &r, &cmp, NULL, NULL), 0);
        print_message("%s: max angle %.4f deg, drift %.3g LSB, edge overflow %llu, mismatch %lld\n", sets[k],
                      cmp.cs.angle_max, r.ss.drift_max_lsb, (unsigned long long)r.ms.overflow_edge, cmp.cs.mismatch);
        stats s = {0};
        render_stats(&r, &c, &o, &s);
        double drift_stat = -1, edge_stat = -1;
        for (int i = 0; i < s.n; i++) {
            if (!strcmp(s.l[i].name, "normal.drift_max_lsb")) drift_stat = strtod(s.l[i].value, NULL);
            if (!strcmp(s.l[i].name, "overflow.pee.edge")) edge_stat = strtod(s.l[i].value, NULL);
        }
        assert_true(drift_stat >= 0 && edge_stat >= 0);
        if (k < 3) {
            assert_true(r.ms.overflow_edge == 0 && cmp.cs.mismatch == 0);
            if (k == 0) assert_true(r.ss.drift_max_lsb < 1 && r.ss.drift_over_lsb == 0);
            else assert_true(cmp.cs.angle_max > prev_err && r.ss.drift_max_lsb > prev_drift && r.ss.drift_over_lsb > 0);
            assert_true(fabs(drift_stat - r.ss.drift_max_lsb) <= 1e-5 * r.ss.drift_max_lsb + 1e-12);
            prev_err = cmp.cs.angle_max;
            prev_drift = r.ss.drift_max_lsb;
        } else {
            assert_true(r.ms.overflow_edge > 0 && cmp.cs.mismatch > 0);
            assert_true(edge_stat == (double)r.ms.overflow_edge);
        }
        stats_free(&s);
        render_result_free(&r);
    }
}

static void test_refusals(void **st)
{
    fixture *f = *st;
    setup_opts o = {0};
    setup_parse_mode("exact", &o);
    o.w = o.h = 64;
    pn_config c;
    render_result r;
    config_defaults(&c);
    assert_int_equal(config_set(&c, "shade.frac=16"), 0);
    assert_int_equal(render_run(&f->s, &f->m, &c, &o, 0, 2, &r), 2); /* map does not fit 208 bits */
    assert_int_equal(config_set(&c, "machine.pe_memory_bits=223"), 0);
    assert_int_equal(render_run(&f->s, &f->m, &c, &o, 0, 2, &r), 2); /* it needs 224 */
    assert_int_equal(config_set(&c, "machine.pe_memory_bits=224"), 0);
    assert_int_equal(render_run(&f->s, &f->m, &c, &o, 0, 2, &r), 0);
    render_result_free(&r);
    config_defaults(&c);
    assert_int_equal(config_set(&c, "normal.max_degree=6"), 0);
    assert_int_equal(render_run(&f->s, &f->m, &c, &o, 0, 2, &r), 2); /* exact needs degree 9 */
    config_defaults(&c);
    setup_parse_mode("poly:10", &o);
    assert_int_equal(render_run(&f->s, &f->m, &c, &o, 0, 2, &r), 2); /* above max_degree 9 */
    assert_int_equal(setup_parse_mode("poly:13", &o), 2);
    assert_int_equal(setup_parse_mode("cubic", &o), 2);
    scene b;
    mesh bm;
    assert_int_equal(scene_load(&b, "blob", NULL, NULL), 0);
    assert_int_equal(mesh_tessellate(&b, 6, &bm), 0);
    setup_parse_mode("exact", &o);
    assert_int_equal(render_run(&b, &bm, &c, &o, 0, 2, &r), 2); /* blob is not Bezier */
    setup_parse_mode("poly:4", &o);
    assert_int_equal(render_run(&b, &bm, &c, &o, 0, 2, &r), 0);
    assert_true(r.ms.pe_shaded > 0);
    render_result_free(&r);
    mesh_free(&bm);
    scene_free(&b);
}

/* The machine refuses malformed streams with the word at fault. */
static void test_bad_streams(void **st)
{
    (void)st;
    pn_config c;
    config_defaults(&c);
    mach_cfg mc;
    render_mach_cfg(&c, 0, 1, &mc);
    mach_frame fr;
    mach_stats ms;
    char msg[256];
    uint64_t s1[] = {cmd_header(CMD_STREAM, 0, 2, 0)};
    assert_int_equal(mach_run(&mc, s1, 1, NULL, &fr, &ms, msg, sizeof msg), -1);
    assert_non_null(strstr(msg, "STREAM"));
    uint64_t s2[] = {cmd_stream(), cmd_header(0x7f, 0, 0, 0)};
    assert_int_equal(mach_run(&mc, s2, 2, NULL, &fr, &ms, msg, sizeof msg), -1);
    uint64_t s3[] = {cmd_stream(), cmd_header(CMD_FRAME, 0, 0, 40)};
    assert_int_equal(mach_run(&mc, s3, 2, NULL, &fr, &ms, msg, sizeof msg), -1);
    assert_non_null(strstr(msg, "past the end"));
    uint64_t s4[] = {cmd_stream()};
    assert_int_equal(mach_run(&mc, s4, 1, NULL, &fr, &ms, msg, sizeof msg), -1);
    assert_non_null(strstr(msg, "END"));
}

int main(void)
{
    const struct CMUnitTest t[] = {
        cmocka_unit_test(test_clocked_equals_twin), cmocka_unit_test(test_accuracy_exact),
        cmocka_unit_test(test_accuracy_linear), cmocka_unit_test(test_accuracy_exact_spout),
        cmocka_unit_test(test_accuracy_linear_spout), cmocka_unit_test(test_accuracy_flat),
        cmocka_unit_test(test_accuracy_persp),
        cmocka_unit_test(test_narrow_registers),
        cmocka_unit_test(test_refusals), cmocka_unit_test(test_bad_streams),
    };
    return cmocka_run_group_tests_name("machine", t, setup_teapot, teardown);
}
