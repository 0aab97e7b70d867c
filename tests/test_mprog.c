/* The region's program (rtl_model/mprog.h): the TRI schedule delivers
 * every pixel's values in decision order on the real evaluators, the
 * booking adds up by construction, and docs/machine.md's memory-map and
 * statistics tables are what the declarations generate. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "mprog.h"
#include "render/render.h"

typedef struct arrivals { int R; uint64_t t; uint64_t *at; } arrivals; /* at[tag][pixel] */

static void record(void *ctx, int tag, int x, int y, pn_u128 v)
{
    (void)v;
    arrivals *a = ctx;
    a->at[(size_t)tag * (size_t)a->R * (size_t)a->R + (size_t)(y * a->R + x)] = a->t;
}

/* Three clocked evaluators started as mprog_tri_start says: for every
 * pixel the three edges arrive before the depth, the depth before the
 * three normal components, and the last value in the TRI's last clock. */
static void test_schedule_order(void **st)
{
    (void)st;
    static const int sizes[] = {4, 8, 16};
    for (int k = 0; k < 3; k++) {
        int R = sizes[k];
        size_t np = (size_t)R * R;
        arrivals a = {R, 0, calloc(CMD_TRI_NEXPR * np, sizeof(uint64_t))};
        pee_state u[MPROG_NUNIT];
        static const int deg[MPROG_NUNIT] = {1, 1, 3};
        pee_i256 img[PEE_MAX_NREG] = {{0, 0}};
        pee_expr ex[CMD_TRI_NEXPR];
        for (int e = 0; e < CMD_TRI_NEXPR; e++) ex[e] = (pee_expr){img, PEE_NREG(e < CMD_TRI_NX ? 1 : 3), NULL, e};
        for (int i = 0; i < MPROG_NUNIT; i++) {
            pee_cfg c = {deg[i], 32, R};
            assert_int_equal(pee_init(&u[i], &c, record, &a), 0);
        }
        int next[MPROG_NUNIT] = {0, 0, 0};
        for (;; a.t++) {
            int busy = 0;
            for (int i = 0; i < MPROG_NUNIT; i++) {
                while (a.t >= mprog_tri_start(R, i) && next[i] < mprog_unit_nexpr(i) &&
                       pee_load(&u[i], &ex[mprog_unit_first(i) + next[i]]) == 0)
                    next[i]++;
                busy |= next[i] < mprog_unit_nexpr(i) || pee_busy(&u[i]);
            }
            if (!busy) break;
            for (int i = 0; i < MPROG_NUNIT; i++) pee_clock(&u[i]);
        }
        assert_true(a.t == mprog_tri_cycles(R) && a.t == 8u * (uint64_t)R - 1);
        uint64_t last = 0;
        for (size_t p = 0; p < np; p++) {
            uint64_t *t = a.at;
            for (int e = CMD_TRI_E0; e < CMD_TRI_E2; e++) assert_true(t[e * np + p] < t[CMD_TRI_E2 * np + p]);
            assert_true(t[CMD_TRI_E2 * np + p] < t[CMD_TRI_Z * np + p]);
            for (int e = CMD_TRI_NX; e < CMD_TRI_NZ; e++) assert_true(t[CMD_TRI_Z * np + p] < t[e * np + p]);
            for (int e = CMD_TRI_NX; e < CMD_TRI_NZ; e++) assert_true(t[e * np + p] < t[CMD_TRI_NZ * np + p]);
            last = t[CMD_TRI_NZ * np + p] > last ? t[CMD_TRI_NZ * np + p] : last;
        }
        assert_true(last + 1 == a.t); /* values arrive in the clock after t */
        for (int i = 0; i < MPROG_NUNIT; i++) pee_free(&u[i]);
        free(a.at);
    }
}

/* Booking: phases, regions and the frame agree by construction, and the
 * steps partition the phases. */
static void test_booking(void **st)
{
    (void)st;
    uint64_t rc[3] = {0, 0, 0};
    mach_stats s = {.region_cycles = rc, .nregion = 3};
    mprog_book_tri(&s, 0, 128);
    mprog_book_tri(&s, 2, 128);
    mprog_book_tri(&s, 2, 128);
    mprog_book_shade(&s, 0, 197, 456);
    mprog_book_shade(&s, 2, 197, 456);
    assert_true(s.tris == 3);
    assert_true(s.cycles[MACH_PH_COVERAGE] == 3 * 384 && s.cycles[MACH_PH_DEPTH] == 3 * 128 &&
                s.cycles[MACH_PH_NORMALS] == 3 * 511);
    assert_true(s.cycles[MACH_PH_RENORM] == 2 * 197 && s.cycles[MACH_PH_LIGHTING] == 2 * 456 &&
                s.cycles[MACH_PH_FBWRITE] == 2);
    assert_true(rc[0] == 1023 + 654 && rc[1] == 0 && rc[2] == 2 * 1023 + 654);
    uint64_t ph = 0, steps = 0;
    for (int p = 0; p < MACH_NPHASE; p++) ph += s.cycles[p];
    for (int k = 0; k < MPROG_NSTEP; k++) steps += mprog_step_cycles(&s, k);
    assert_true(ph == s.total_cycles && steps == s.total_cycles && rc[0] + rc[2] == s.total_cycles);
    assert_true(mprog_step_cycles(&s, MPROG_S_TRIANGLES) == 3 * 1023);
    /* merging workers adds every counter */
    mach_stats t = s, sum = {0};
    mach_stats_add(&sum, &s);
    mach_stats_add(&sum, &t);
    assert_true(sum.total_cycles == 2 * s.total_cycles && sum.tris == 6 && sum.cycles[MACH_PH_DEPTH] == 6 * 128);
}

/* The text between the marker lines "<!-- NAME -->" and "<!-- end NAME -->"
 * of docs/machine.md (tests run from the top of the tree). */
static char *doc_section(const char *name)
{
    FILE *f = fopen("docs/machine.md", "r");
    if (!f) fail_msg("docs/machine.md not found (run from the top of the tree)");
    static char buf[1 << 17];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = 0;
    char open[96], close[96];
    snprintf(open, sizeof open, "<!-- %s -->\n", name);
    snprintf(close, sizeof close, "<!-- end %s -->", name);
    char *a = strstr(buf, open), *b = a ? strstr(a, close) : NULL;
    if (!a || !b) fail_msg("docs/machine.md has no %s section", name);
    a += strlen(open);
    *b = 0;
    return a;
}

static void expect_section(const char *name, const char *want)
{
    const char *have = doc_section(name);
    if (strcmp(have, want)) {
        fprintf(stderr, "docs/machine.md, section %s, should read:\n%s<!-- end %s -->\n", name, want, name);
        fail_msg("docs/machine.md's %s differs from its declaration", name);
    }
}

/* The memory-map table at the defaults, from MPROG_FIELDS and the layout. */
static void test_doc_memory_map(void **st)
{
    (void)st;
    pn_config pc;
    config_defaults(&pc);
    mach_cfg cfg;
    render_mach_cfg(&pc, 0, 1, &cfg);
    const mach_cfg *c = &cfg;
    pemem_map m;
    char msg[512];
    assert_int_equal(mprog_map(c, &m, msg, sizeof msg), 0);
    char want[4096];
    size_t k = (size_t)snprintf(want, sizeof want,
                                "| field | bits | at the defaults | bits used | live | holds |\n|---|---|---|---|---|---|\n");
#define ROW(id, name_, width_, width_doc_, first, last, desc_)                                                      \
    {                                                                                                         \
        const pemem_field *f = &m.f[MPROG_F_##id];                                                            \
        char life[40];                                                                                        \
        if (MPROG_S_##first == MPROG_S_##last) snprintf(life, sizeof life, "%s", mprog_step_names[MPROG_S_##first]); \
        else snprintf(life, sizeof life, "%s..%s", mprog_step_names[MPROG_S_##first], mprog_step_names[MPROG_S_##last]); \
        k += (size_t)snprintf(want + k, sizeof want - k, "| `%s` | %s | %d | %d..%d | %s | %s |\n", name_, width_doc_, \
                              width_, f->off, f->off + f->bits - 1, life, desc_);                                \
    }
    MPROG_FIELDS(ROW)
#undef ROW
    snprintf(want + k, sizeof want - k, "\nTotal at the defaults: %d of %d bits.\n", m.used_bits, m.memory_bits);
    expect_section("memory map", want);
}

/* The statistics table from render.c's declaration; and a frame's
 * stats.txt lines are those rows, in that order. */
static void test_doc_stats(void **st)
{
    (void)st;
    char *want = NULL;
    size_t wl = 0;
    FILE *f = open_memstream(&want, &wl);
    render_stats_doc(f);
    fclose(f);
    expect_section("stats table", want);
    scene s;
    mesh me;
    assert_int_equal(scene_load(&s, "teapot", NULL, NULL), 0);
    assert_int_equal(mesh_tessellate(&s, 2, &me), 0);
    pn_config c;
    config_defaults(&c);
    assert_int_equal(config_set(&c, "machine.region=16"), 0);
    setup_opts o = {0};
    assert_int_equal(setup_parse_mode("exact", &o), 0);
    o.w = o.h = 32;
    render_result r;
    assert_int_equal(render_run(&s, &me, &c, &o, 0, 1, &r), 0);
    stats sl = {0};
    render_stats(&r, &c, &o, &sl);
    render_stats_regions(&r, &sl); /* stats.txt: the cycles per region follow */
    const char *row = strstr(want, "|---|---|---|\n") + 14;
    int i = 0;
    while (*row == '|') {
        char name[64];
        assert_int_equal(sscanf(row, "| `%63[^`]`", name), 1);
        if (!strcmp(name, "region.I.cycles")) {
            for (int g = 0; g < r.ms.nregion; g++, i++) {
                char rn[64];
                snprintf(rn, sizeof rn, "region.%d.cycles", g);
                assert_string_equal(sl.l[i].name, rn);
            }
        } else {
            assert_true(i < sl.n);
            assert_string_equal(sl.l[i++].name, name);
        }
        row = strchr(row, '\n') + 1;
    }
    assert_int_equal(i, sl.n);
    stats_free(&sl);
    render_result_free(&r);
    mesh_free(&me);
    scene_free(&s);
    free(want);
}

int main(void)
{
    const struct CMUnitTest t[] = {
        cmocka_unit_test(test_schedule_order), cmocka_unit_test(test_booking),
        cmocka_unit_test(test_doc_memory_map), cmocka_unit_test(test_doc_stats),
    };
    return cmocka_run_group_tests_name("mprog", t, NULL, NULL);
}
