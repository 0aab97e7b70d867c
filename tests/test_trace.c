/* Unit waveforms: each trace is valid VCD (tests/vcdparse.h, strict), its
 * protocol signals follow docs/vectors.md (start at edge 0, done after
 * edge N), its registers equal a clocked model run beside it at every
 * edge, every register fits its declared width, and GTKWave's
 * vcd2fst/fst2vcd round trip gives back every value. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "idiv.h"
#include "imul.h"
#include "isqrt.h"
#include "light.h"
#include "pee.h"
#include "renorm.h"
#include "vcdparse.h"
#include "vectors/vec.h"
#include "tu.h"

/* ---- helpers ---- */

static char *trace_text(const vec_params *p, const pn_u128 *in, pn_u128 *out)
{
    char *buf = NULL, msg[300];
    size_t len;
    FILE *fp = open_memstream(&buf, &len);
    assert_non_null(fp);
    if (vec_trace(fp, p, in, out, msg, sizeof msg)) fail_msg("vec_trace: %s", msg);
    assert_int_equal(fclose(fp), 0);
    return buf;
}

static void parse(const char *text, vcdp_file *f)
{
    char err[300];
    if (vcdp_parse(text, f, err, sizeof err)) fail_msg("VCD rejected: %s", err);
    assert_string_equal(f->timescale, "1ns");
}

static int sig(const vcdp_file *f, const char *path)
{
    int k = vcdp_find(f, path);
    if (k < 0) fail_msg("no signal %s", path);
    return k;
}

/* Edge k (k = -1: the reset edge) is at 15 + 10k; values are sampled there. */
static uint64_t edge_t(int k) { return (uint64_t)(15 + 10 * k); }

static void expect(const vcdp_file *f, const char *path, int k, pn_u128 want)
{
    pn_u128 got = vcdp_at(f, sig(f, path), edge_t(k));
    if (got != want)
        fail_msg("%s after edge %d: 0x%llx, the model 0x%llx", path, k, (unsigned long long)got,
                 (unsigned long long)want);
}

/* clk rises at every edge and falls between; rst until the reset edge's
 * half period; start high across edge 0 only; done 0 after edges
 * 0..N-1, 1 after edge N and the two idle edges after it. */
static void expect_protocol(const vcdp_file *f, int n)
{
    int clk = sig(f, "tb.clk"), rst = sig(f, "tb.rst"), start = sig(f, "tb.start"), done = sig(f, "tb.done");
    for (int k = -1; k <= n + 2; k++) {
        assert_true(vcdp_at(f, clk, edge_t(k)) == 1);
        assert_true(vcdp_at(f, clk, edge_t(k) + 5) == 0);
        assert_true(vcdp_at(f, rst, edge_t(k)) == (k < 0));
        assert_true(vcdp_at(f, start, edge_t(k)) == (k == 0));
        if (k >= 0) assert_true(vcdp_at(f, done, edge_t(k)) == (k >= n));
    }
    assert_true(f->last_t == edge_t(n + 2) + 5); /* nothing after the last idle clock */
}

/* vcd2fst then fst2vcd: every signal has the same value at every time. */
static void expect_roundtrip(const char *text, const vcdp_file *f)
{
    char cmd[1600];
    FILE *fp = fopen(tu_path("a.vcd"), "w");
    assert_non_null(fp);
    fputs(text, fp);
    assert_int_equal(fclose(fp), 0);
    snprintf(cmd, sizeof cmd, "vcd2fst %s %s >/dev/null 2>&1 && fst2vcd %s > %s 2>/dev/null", tu_path("a.vcd"),
             tu_path("a.fst"), tu_path("a.fst"), tu_path("b.vcd"));
    if (system(cmd)) fail_msg("vcd2fst/fst2vcd failed (Debian package gtkwave, make deps)");
    fp = fopen(tu_path("b.vcd"), "r");
    assert_non_null(fp);
    char *back = NULL;
    size_t cap = 0, len = 0;
    for (int c; (c = fgetc(fp)) != EOF;) {
        if (len + 2 > cap) back = realloc(back, cap = 2 * cap + 4096);
        back[len++] = (char)c;
    }
    back[len] = 0;
    fclose(fp);
    vcdp_file *g = malloc(sizeof *g);
    parse(back, g);
    assert_int_equal(g->nsig, f->nsig);
    for (int k = 0; k < f->nsig; k++) {
        int j = sig(g, f->sig[k].path);
        assert_int_equal(g->sig[j].width, f->sig[k].width);
        for (uint64_t t = 0; t <= f->last_t; t += 5) /* every event is at a multiple of 5 */
            if (vcdp_at(f, k, t) != vcdp_at(g, j, t)) fail_msg("%s differs at %llu after fst2vcd", f->sig[k].path,
                                                               (unsigned long long)t);
    }
    free(g->chg);
    free(g);
    free(back);
}

/* ---- the arithmetic units, register by register ---- */

static void check_isqrt(const vcdp_file *f, const isqrt_cfg *c, pn_u128 x)
{
    isqrt_state s;
    int steps = (int)isqrt_latency(c), bits = steps * (c->radix == 4 ? 4 : 2);
    isqrt_reset(&s, c);
    for (int k = -1; k <= steps + 2; k++) {
        if (k == 0) isqrt_start(&s, x);
        else if (k > 0) isqrt_clock(&s);
        expect(f, "tb.isqrt.x", k, s.x >> (128 - bits));
        expect(f, "tb.isqrt.q", k, s.q);
        expect(f, "tb.isqrt.r", k, s.r);
        if (c->radix == 4) expect(f, "tb.isqrt.q3", k, s.q3);
        expect(f, "tb.isqrt.step", k, (pn_u128)s.step);
        expect(f, "tb.isqrt.busy", k, (pn_u128)s.busy);
        expect(f, "tb.isqrt.done", k, (pn_u128)s.done);
    }
}

static void test_isqrt_trace(void **st)
{
    (void)st;
    /* by hand: sqrt(200) in 4 clocks, q 1, 3, 7, 14 and r 2, 3, 1, 4 */
    vec_params p = {VEC_SQRT, {8, 0, 2, 0}};
    pn_u128 in[VEC_MAXF] = {200}, out[VEC_MAXF];
    char *t = trace_text(&p, in, out);
    vcdp_file *f = malloc(sizeof *f);
    parse(t, f);
    expect_protocol(f, 4);
    static const unsigned q[] = {1, 3, 7, 14}, r[] = {2, 3, 1, 4};
    for (int k = 1; k <= 4; k++) {
        expect(f, "tb.isqrt.q", k, q[k - 1]);
        expect(f, "tb.isqrt.r", k, r[k - 1]);
    }
    expect(f, "tb.x", 0, 200);
    assert_true(out[1] == 14 && out[2] == 4 && out[3] == 4);
    isqrt_cfg c = {8, 2};
    check_isqrt(f, &c, 200);
    expect_roundtrip(t, f);
    free(f->chg);
    free(t);
    /* radix 4, an odd width */
    vec_params p4 = {VEC_SQRT, {13, 0, 4, 0}};
    in[0] = 0x1abc;
    t = trace_text(&p4, in, out);
    parse(t, f);
    isqrt_cfg c4 = {13, 4};
    expect_protocol(f, (int)isqrt_latency(&c4));
    check_isqrt(f, &c4, 0x1abc);
    expect_roundtrip(t, f);
    free(f->chg);
    free(f);
    free(t);
}

static void test_idiv_imul_trace(void **st)
{
    (void)st;
    vcdp_file *f = malloc(sizeof *f);
    static const idiv_cfg dc[] = {{9, 3, 4}, {16, 8, 2}};
    static const pn_u128 ab[][2] = {{5, 0}, {100, 7}};
    for (int i = 0; i < 2; i++) {
        vec_params p = {VEC_DIV, {dc[i].width, dc[i].frac, dc[i].radix, 0}};
        pn_u128 in[VEC_MAXF] = {ab[i][0], ab[i][1]};
        char *t = trace_text(&p, in, NULL);
        parse(t, f);
        int n = (int)idiv_latency(&dc[i]);
        expect_protocol(f, n);
        idiv_state s;
        idiv_reset(&s, &dc[i]);
        for (int k = -1; k <= n + 2; k++) {
            if (k == 0) idiv_start(&s, ab[i][0], ab[i][1]);
            else if (k > 0) idiv_clock(&s);
            expect(f, "tb.idiv.q", k, s.q);
            expect(f, "tb.idiv.r", k, s.r);
            expect(f, "tb.idiv.dz", k, (pn_u128)s.dz);
            expect(f, "tb.idiv.step", k, (pn_u128)s.step);
        }
        expect_roundtrip(t, f);
        free(f->chg);
        free(t);
    }
    static const imul_cfg mc[] = {{7, 1, 4}, {8, 0, 4}, {16, 1, 2}};
    static const pn_u128 xy[][2] = {{0x7f, 0x40}, {0xff, 0xff}, {0xfffd, 5}};
    for (int i = 0; i < 3; i++) {
        vec_params p = {VEC_MUL, {mc[i].width, 0, mc[i].radix, mc[i].sgn}};
        pn_u128 in[VEC_MAXF] = {xy[i][0], xy[i][1]};
        char *t = trace_text(&p, in, NULL);
        parse(t, f);
        int n = (int)imul_latency(&mc[i]), w = mc[i].width + 3;
        expect_protocol(f, n);
        imul_state s;
        imul_reset(&s, &mc[i]);
        for (int k = -1; k <= n + 2; k++) {
            if (k == 0) imul_start(&s, xy[i][0], xy[i][1]);
            else if (k > 0) imul_clock(&s);
            expect(f, "tb.imul.acc", k, pn_trunc(s.acc, w)); /* two's complement in W+3 bits */
            expect(f, "tb.imul.b", k, s.b);
            if (mc[i].radix == 4) expect(f, "tb.imul.e", k, (pn_u128)s.e);
        }
        expect_roundtrip(t, f);
        free(f->chg);
        free(t);
    }
    free(f);
}

/* ---- the programs and the evaluator ---- */

static void test_renorm_trace(void **st)
{
    (void)st;
    vcdp_file *f = malloc(sizeof *f);
    for (int mode = 0; mode < 2; mode++) {
        renorm_cfg c = {12, 8, mode, 4, 2, 4};
        vec_params p = {VEC_RENORM, {12, 8, mode, 4, 2, 4}};
        pn_u128 in[VEC_MAXF] = {100, pn_trunc((pn_u128)-200, 12), 300};
        char *t = trace_text(&p, in, NULL);
        parse(t, f);
        int n = (int)renorm_latency(&c);
        expect_protocol(f, n);
        renorm_state s;
        pn_i128 nv[3] = {100, -200, 300};
        renorm_reset(&s, &c);
        for (int k = -1; k <= n + 2; k++) {
            if (k == 0) renorm_start(&s, nv);
            else if (k > 0) renorm_clock(&s);
            expect(f, "tb.renorm.pc", k, (pn_u128)s.pc);
            expect(f, "tb.renorm.ss", k, s.ss);
            expect(f, "tb.renorm.root", k, s.root);
            expect(f, "tb.renorm.m", k, s.m);
            expect(f, "tb.renorm.u1", k, pn_trunc((pn_u128)s.u[1], 10));
            expect(f, "tb.renorm.sqrt.q", k, s.sqrt.q);
            expect(f, "tb.renorm.div.q", k, s.div.q);
        }
        expect_roundtrip(t, f);
        free(f->chg);
        free(t);
    }
    free(f);
}

/* The first vector of a set, computed. */
static void first_vector(vec_params p, vec_set set, pn_u128 *v)
{
    static vec_gen g;
    char msg[200];
    assert_int_equal(vec_gen_init(&g, &p, set, 5, 3, msg, sizeof msg), 0);
    assert_int_equal(vec_gen_next(&g, v), 1);
    vec_gen_free(&g);
}

static void test_light_envmap_trace(void **st)
{
    (void)st;
    vcdp_file *f = malloc(sizeof *f);
    /* lighting without the environment: a model beside it from the
     * line's constants */
    vec_params p = {VEC_LIGHT, {12, 10, 4, 4, 2, 0}};
    pn_u128 in[VEC_MAXF], out[VEC_MAXF];
    first_vector(p, VEC_RANDOM, in);
    char *t = trace_text(&p, in, out);
    parse(t, f);
    light_cfg c = {12, 10, 4, 4, 2};
    int64_t w[CMD_LIGHT_WORDS] = {0};
    for (int k = 0; k < 8; k++)
        for (int i = 0; i < 3 && k != 6; i++) w[3 * k + i] = (int64_t)pn_sext(in[4 + 3 * (k < 6 ? k : k - 1) + i], 14);
    w[CMD_LIGHT_EXPONENT] = (int64_t)in[4 + 21];
    light_frame fr;
    char msg[200];
    assert_int_equal(light_frame_load(&fr, &c, w, NULL, msg, sizeof msg), 0);
    int n = (int)light_latency(&c, &fr);
    expect_protocol(f, n);
    static light_state s;
    pn_i128 u[3];
    for (int i = 0; i < 3; i++) u[i] = pn_sext(in[i], 14);
    light_reset(&s, &c, &fr);
    for (int k = -1; k <= n + 2; k++) {
        if (k == 0) light_start(&s, u, (int)in[3]);
        else if (k > 0) light_clock(&s);
        expect(f, "tb.light.pc", k, (pn_u128)s.pc);
        expect(f, "tb.light.acc", k, pn_trunc((pn_u128)s.acc, 2 * 10 + 18));
        expect(f, "tb.light.rgb0", k, s.rgb[0]);
        expect(f, "tb.light.mul.acc", k, pn_trunc((pn_u128)s.mul.acc, 2 * 10 + 1 + 3));
    }
    assert_true(out[26] == s.rgb[0] && out[28] == s.rgb[2]); /* r g b follow the 26 inputs */
    expect_roundtrip(t, f);
    free(f->chg);
    free(t);
    /* the env step alone, S not a power of two (the multiplier used) */
    vec_params e = {VEC_ENVMAP, {10, 5, 2, 4}};
    light_cfg ec = {4, 10, 5, 2, 4};
    pn_u128 r[VEC_MAXF] = {pn_trunc((pn_u128)-700, 14), 300, 1024};
    t = trace_text(&e, r, out);
    parse(t, f);
    n = (int)light_env_latency(&ec);
    expect_protocol(f, n);
    pn_i128 R[3] = {-700, 300, 1024};
    light_env_reset(&s, &ec);
    for (int k = -1; k <= n + 2; k++) {
        if (k == 0) light_env_start(&s, R);
        else if (k > 0) light_clock(&s);
        expect(f, "tb.light.face", k, pn_trunc((pn_u128)s.face, 4));
        expect(f, "tb.light.row", k, (pn_u128)s.row);
        expect(f, "tb.light.col", k, (pn_u128)s.col);
        expect(f, "tb.light.p", k, pn_trunc((pn_u128)s.p, 30));
    }
    /* +Z is the major axis: face 4, (sc, tc) = (Rx, -Ry) */
    int row, col;
    assert_int_equal(light_cube(&ec, R, &row, &col), 4);
    assert_true(out[3] == 4 && out[4] == (pn_u128)col && out[5] == (pn_u128)row && out[7] == (pn_u128)n);
    expect_roundtrip(t, f);
    free(f->chg);
    free(f);
    free(t);
}

static void test_pee_trace(void **st)
{
    (void)st;
    vcdp_file *f = malloc(sizeof *f);
    /* the cell: e = (1, 1, 1, 1) gives 1, 2, 4, 8, 15, 26, 42, 64 */
    vec_params p = {VEC_PEE, {0, 3, 12, 8}};
    pn_u128 in[VEC_MAXF] = {1, 1, 1, 1};
    char *t = trace_text(&p, in, NULL);
    parse(t, f);
    expect_protocol(f, 7);
    static const unsigned v[] = {1, 2, 4, 8, 15, 26, 42, 64};
    for (int k = 0; k < 8; k++) {
        expect(f, "tb.pee_cell.e0", k, v[k]);
        expect(f, "tb.pee_cell.x", k, (pn_u128)k);
    }
    expect_roundtrip(t, f);
    free(f->chg);
    free(t);
    /* the array on one expression until every row is delivered */
    pee_cfg c = {2, 10, 4};
    vec_params a = {VEC_PEE, {1, 2, 10, 4}};
    pn_u128 img[VEC_MAXF] = {5, 3, 0x3ff, 2, 1, 0x3fe, 0};
    t = trace_text(&a, img, NULL);
    parse(t, f);
    int n = (int)pee_cycles(&c, 1);
    expect_protocol(f, n);
    pee_state s;
    assert_int_equal(pee_init(&s, &c, NULL, NULL), 0);
    pee_i256 im[6];
    for (int i = 0; i < 6; i++) im[i] = pee_i256_from_i128(pn_sext(img[i], 10));
    pee_expr e = {im, 6, NULL, 0};
    for (int k = -1; k <= n + 2; k++) {
        if (k == 0) assert_int_equal(pee_load(&s, &e), 0);
        else if (k > 0) pee_clock(&s);
        expect(f, "tb.pee.in_full", k, (pn_u128)s.in_full);
        expect(f, "tb.pee.y_next", k, (pn_u128)s.y_next);
        for (int y = 0; y < 4; y++) {
            char path[40];
            snprintf(path, sizeof path, "tb.pee.ch%d.e0", y);
            expect(f, path, k, s.ch[y].e[0]);
            snprintf(path, sizeof path, "tb.pee.ch%d.x", y);
            expect(f, path, k, pn_trunc((pn_u128)s.ch[y].x, 4));
        }
    }
    pee_free(&s);
    expect_roundtrip(t, f);
    free(f->chg);
    free(f);
    free(t);
}

/* Every register fits its declared width (vec_trace refuses a value that
 * does not) over corner and random inputs of every unit; exhaustive at
 * small widths for the arithmetic units. */
static void test_widths_hold(void **st)
{
    (void)st;
    static const vec_params ps[] = {
        {VEC_SQRT, {6, 0, 2, 0}}, {VEC_SQRT, {7, 0, 4, 0}}, {VEC_DIV, {4, 2, 2, 0}}, {VEC_DIV, {3, 4, 4, 0}},
        {VEC_MUL, {4, 0, 2, 1}}, {VEC_MUL, {4, 0, 4, 0}}, {VEC_MUL, {5, 0, 4, 1}}, {VEC_MUL, {4, 0, 4, 1}},
    };
    static const vec_params rs[] = {
        {VEC_SQRT, {128, 0, 4, 0}}, {VEC_DIV, {64, 64, 4, 0}}, {VEC_MUL, {64, 0, 4, 1}}, {VEC_MUL, {64, 0, 2, 0}},
        {VEC_RENORM, {32, 30, 1, 4, 4, 4}}, {VEC_RENORM, {4, 4, 0, 2, 2, 2}}, {VEC_LIGHT, {30, 30, 7, 4, 4, 1}},
        {VEC_LIGHT, {4, 8, 16, 2, 2, 1}}, {VEC_ENVMAP, {30, 1024, 4, 4}}, {VEC_ENVMAP, {8, 3, 2, 2}},
        {VEC_PEE, {0, 4, 16, 6}}, {VEC_PEE, {1, 2, 128, 3}},
    };
    int san = tu_san();
    FILE *null = fopen("/dev/null", "w");
    assert_non_null(null);
    char msg[300];
    for (size_t k = 0; k < sizeof ps / sizeof ps[0] + sizeof rs / sizeof rs[0]; k++) {
        int exh = k < sizeof ps / sizeof ps[0];
        vec_params p = exh ? ps[k] : rs[k - sizeof ps / sizeof ps[0]];
        for (int set = exh ? VEC_EXHAUSTIVE : VEC_CORNER; set <= VEC_EXHAUSTIVE; set += exh ? 1 : 1) {
            if (!exh && set == VEC_EXHAUSTIVE) break;
            static vec_gen g;
            if (vec_gen_init(&g, &p, (vec_set)set, san ? 20 : 150, 7, msg, sizeof msg)) continue; /* no corner set */
            pn_u128 v[VEC_MAXF];
            for (uint64_t i = 0; vec_gen_next(&g, v) && i < (san ? 40u : 400u); i++)
                if (vec_trace(null, &p, v, NULL, msg, sizeof msg))
                    fail_msg("unit %s vector %llu: %s", vec_unit_name(p.unit), (unsigned long long)i, msg);
            vec_gen_free(&g);
        }
    }
    fclose(null);
}

/* The parser is strict: it refuses what vcd2fst would quietly accept. */
static void test_parser_refuses(void **st)
{
    (void)st;
    vec_params p = {VEC_SQRT, {8, 0, 2, 0}};
    pn_u128 in[VEC_MAXF] = {200};
    char *t = trace_text(&p, in, NULL);
    static const struct { const char *from, *to, *why; } cases[] = {
        {"b11001000 &", "b111111111 &", "wider than its variable"},
        {"$enddefinitions $end", "", "unexpected token in the declarations"}, /* then "#0" */
        {"$timescale 1ns $end", "", "no $timescale"},
        {"#25\n", "#2\n", "decreasing time"},
        {"b100 )", "b100 ~", "undeclared identifier"},
        {"$upscope $end\n$upscope $end", "$upscope $end", "bad $enddefinitions"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char *at = strstr(t, cases[k].from);
        assert_non_null(at);
        size_t a = (size_t)(at - t), fl = strlen(cases[k].from), tl = strlen(cases[k].to);
        char *m = malloc(strlen(t) + tl + 1);
        memcpy(m, t, a);
        memcpy(m + a, cases[k].to, tl);
        strcpy(m + a + tl, t + a + fl);
        vcdp_file *f = malloc(sizeof *f);
        char err[300];
        int rc = vcdp_parse(m, f, err, sizeof err);
        if (rc == 0 || !strstr(err, cases[k].why)) fail_msg("case %zu: rc %d '%s'", k, rc, rc ? err : "");
        free(f->chg);
        free(f);
        free(m);
    }
    free(t);
}

static void test_no_clocked_fx(void **st)
{
    (void)st;
    vec_params p;
    vec_params_default(&p, VEC_FX);
    pn_u128 in[VEC_MAXF] = {3};
    char msg[200];
    FILE *null = fopen("/dev/null", "w");
    assert_int_equal(vec_trace(null, &p, in, NULL, msg, sizeof msg), -1);
    assert_non_null(strstr(msg, "combinational"));
    fclose(null);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_isqrt_trace),
        cmocka_unit_test(test_idiv_imul_trace),
        cmocka_unit_test(test_renorm_trace),
        cmocka_unit_test(test_light_envmap_trace),
        cmocka_unit_test(test_pee_trace),
        cmocka_unit_test(test_widths_hold),
        cmocka_unit_test(test_parser_refuses),
        cmocka_unit_test(test_no_clocked_fx),
    };
    return cmocka_run_group_tests(tests, tu_scratch_setup, tu_scratch_teardown);
}
