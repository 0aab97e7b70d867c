/* One region's processors driven by a hand-written stream: coverage,
 * depth and normal stores of chosen processors after each TRI, clocked ==
 * twin, the cycle booking, SHADE into the frame buffer; and the memory
 * map: fields live together are never laid out on shared bits, and a map
 * forced to overlap them changes the frame (the programs really keep
 * their values in those fields). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "mprog.h"
#include "mregion.h"
#include "mshade.h"
#include "render/render.h"

enum { R = 8, W = 6, H = 8 }; /* columns 6 and 7 lie outside the image */

/* A linear expression's register image (pee.h): P(0,0), dP/dX, dP/dY,
 * scaled by 2^sh. */
static void lin(pn_u128 *reg, long c, long a, long b, int sh)
{
    pn_i128 k = (pn_i128)1 << sh;
    reg[0] = (pn_u128)(c * k);
    reg[1] = (pn_u128)(a * k);
    reg[2] = (pn_u128)(b * k);
}

/* TRI k: covered where X >= x_min, Y >= 2, X + Y <= 9; depth z0 + 10 X;
 * normal (100 + X + k, Y - 50, 3000), degree 1.  The third is one depth
 * step behind the first. */
typedef struct tri_def { unsigned id; long x_min, z0; } tri_def;
static const tri_def tris[] = {{200, 1, 1000}, {2, 4, 900}, {3, 0, 1001}};

static size_t pack_tri(uint64_t *w, const mach_cfg *c, const tri_def *t, int k)
{
    cmd_tri_fmt f = mach_tri_fmt(c);
    pn_u128 reg[CMD_TRI_MAX_NREGS];
    int gd = c->depth_width - c->depth_bits - 1, gn = c->normal_width - c->normal_bits;
    lin(reg + cmd_tri_reg_index(1, CMD_TRI_E0, 0), -t->x_min, 1, 0, 0);
    lin(reg + cmd_tri_reg_index(1, CMD_TRI_E1, 0), -2, 0, 1, 0);
    lin(reg + cmd_tri_reg_index(1, CMD_TRI_E2, 0), 9, -1, -1, 0);
    lin(reg + cmd_tri_reg_index(1, CMD_TRI_Z, 0), t->z0, 10, 0, gd);
    lin(reg + cmd_tri_reg_index(1, CMD_TRI_NX, 0), 100 + k, 1, 0, gn);
    lin(reg + cmd_tri_reg_index(1, CMD_TRI_NY, 0), -50, 0, 1, gn);
    lin(reg + cmd_tri_reg_index(1, CMD_TRI_NZ, 0), 3000, 0, 0, gn);
    cmd_tri_pack(w, &f, 1, t->id, reg);
    return 1 + cmd_tri_nwords(&f, 1);
}

static int64_t q14(double v) { return (int64_t)llround(v * 16384); }

/* FRAME constants: light from (1,1,2)/|.|, viewer +Z, environment on. */
static cmd_frame frame_consts(void)
{
    cmd_frame f = {W, H, 1, 1, {0}};
    double L[3] = {0.408248, 0.408248, 0.816497}, Hv[3] = {0.214186, 0.214186, 0.953020};
    for (int k = 0; k < 3; k++) {
        f.light[CMD_LIGHT_L + k] = q14(L[k]);
        f.light[CMD_LIGHT_H + k] = q14(Hv[k]);
        f.light[CMD_LIGHT_V + k] = q14(k == 2);
        f.light[CMD_LIGHT_AMBIENT + k] = q14(0.1);
        f.light[CMD_LIGHT_DIFFUSE + k] = q14(0.5 + 0.1 * k);
        f.light[CMD_LIGHT_SPECULAR + k] = q14(0.3);
        f.light[CMD_LIGHT_REFLECT + k] = q14(0.2);
        f.light[CMD_LIGHT_BACKGROUND + k] = q14(0.25);
    }
    f.light[CMD_LIGHT_EXPONENT] = 20;
    f.light[CMD_LIGHT_ENV] = 1;
    return f;
}

typedef struct rig {
    pn_config pc;
    mach_cfg c;
    pemem_map map;
    mregion_ctx x;
    uint64_t region_cycles[1];
    mregion m;
    mshade sh;
    mach_frame f;
    uint8_t rgb[W * H * 3];
    float n[W * H * 3];
    int surf[W * H];
} rig;

static void rig_cfg(rig *g, int clocked)
{
    memset(g, 0, sizeof *g);
    config_defaults(&g->pc);
    assert_int_equal(config_set(&g->pc, "machine.region=8"), 0);
    render_mach_cfg(&g->pc, clocked, 1, &g->c);
    char msg[512];
    assert_int_equal(mprog_map(&g->c, &g->map, msg, sizeof msg), 0);
}

/* REGION and the first ntri TRIs; map: the layout to run on. */
static void rig_tris(rig *g, const pemem_map *map, int ntri)
{
    g->x = (mregion_ctx){&g->c, map, mach_tri_fmt(&g->c), W, H, 1, 1, NULL, NULL};
    assert_int_equal(mregion_init(&g->m, &g->x, g->region_cycles), 0);
    cmd_region r = {0, 0, 0};
    assert_int_equal(mregion_begin(&g->m, &r), 0);
    for (int k = 0; k < ntri; k++) {
        uint64_t w[64];
        size_t n = pack_tri(w, &g->c, &tris[k], k), i = 0;
        cmd_view v;
        char msg[128];
        assert_int_equal(cmd_next(w, n, &i, &g->x.fmt, &v, msg, sizeof msg), 0);
        assert_int_equal(mregion_tri(&g->m, &v), 0);
    }
}

/* FRAME, ENVMAP (2 x 2 texels a face, a different colour per texel) and
 * SHADE into the rig's frame buffer. */
static void rig_shade(rig *g)
{
    char msg[256];
    cmd_frame fr = frame_consts();
    assert_int_equal(mshade_frame(&g->sh, &g->c, &fr, msg, sizeof msg), 0);
    uint64_t env[12];
    for (int i = 0; i < 12; i++) env[i] = cmd_envmap_word(cmd_texel(20 * i, 200 - 10 * i, 7 * i), cmd_texel(255, 10 * i, 0));
    assert_int_equal(mshade_envmap(&g->sh, 2, env, 12, msg, sizeof msg), 0);
    g->f = (mach_frame){W, H, g->rgb, g->n, g->surf};
    assert_int_equal(mshade_region(&g->sh, &g->m, &g->f), 0);
}

static void rig_free(rig *g)
{
    mregion_free(&g->m);
    mshade_free(&g->sh);
}

static int covers(const tri_def *t, int x, int y) { return x < W && x >= t->x_min && y >= 2 && x + y <= 9; }

/* After each TRI, every processor holds what the depth test decided:
 * the nearest covering triangle's depth, normal and id; all ones where
 * nothing covered it; nothing outside the image. */
static void test_one_region(void **st)
{
    (void)st;
    for (int clocked = 0; clocked <= 1; clocked++)
        for (int ntri = 1; ntri <= 3; ntri++) {
            rig g;
            rig_cfg(&g, clocked);
            rig_tris(&g, &g.map, ntri);
            uint64_t covered = 0, pass = 0, inside = 0;
            for (int y = 0; y < R; y++)
                for (int x = 0; x < R; x++) {
                    int best = -1;
                    long zb = 0;
                    for (int k = 0; k < ntri; k++) {
                        long z = tris[k].z0 + 10 * x;
                        if (!covers(&tris[k], x, y)) continue;
                        covered++;
                        if (best < 0 || z < zb) { best = k; zb = z; pass++; }
                    }
                    inside += x < W;
                    int pe = y * R + x;
                    pn_u128 z = pemem_get(&g.m.mem, pe, MPROG_F_DEPTH), s = pemem_get(&g.m.mem, pe, MPROG_F_SURFACE);
                    if (best < 0) {
                        assert_true(z == pn_mask(g.c.depth_bits) && s == pn_mask(g.c.patch_bits));
                        continue;
                    }
                    assert_true(z == (pn_u128)zb);
                    assert_true(s == tris[best].id);
                    assert_true(pn_sext(pemem_get(&g.m.mem, pe, MPROG_F_NX), g.c.normal_bits) == 100 + best + x);
                    assert_true(pn_sext(pemem_get(&g.m.mem, pe, MPROG_F_NY), g.c.normal_bits) == y - 50);
                    assert_true(pn_sext(pemem_get(&g.m.mem, pe, MPROG_F_NZ), g.c.normal_bits) == 3000);
                }
            const mach_stats *ms = &g.m.st;
            assert_true(ms->tris == (uint64_t)ntri && ms->regions == 1);
            assert_true(ms->pe_slots_tri == inside * (uint64_t)ntri);
            assert_true(ms->pe_covered == covered && ms->pe_pass == pass);
            /* the schedule, booked: 8R - 1 a TRI, coverage 3R, depth R, normals 4R - 1 */
            assert_true(ms->cycles[MACH_PH_COVERAGE] == 3u * R * (uint64_t)ntri);
            assert_true(ms->cycles[MACH_PH_DEPTH] == (uint64_t)R * (uint64_t)ntri);
            assert_true(ms->cycles[MACH_PH_NORMALS] == (4u * R - 1) * (uint64_t)ntri);
            assert_true(ms->total_cycles == (8u * R - 1) * (uint64_t)ntri && g.region_cycles[0] == ms->total_cycles);
            rig_free(&g);
        }
}

/* Clocked and twin leave the same memory and the same frame. */
static void test_clocked_equals_twin(void **st)
{
    (void)st;
    rig a, b;
    rig_cfg(&a, 0);
    rig_cfg(&b, 1);
    rig_tris(&a, &a.map, 3);
    rig_tris(&b, &b.map, 3);
    assert_memory_equal(a.m.mem.w, b.m.mem.w, (size_t)R * R * (size_t)a.m.mem.nw * sizeof(uint64_t));
    rig_shade(&a);
    rig_shade(&b);
    assert_memory_equal(a.rgb, b.rgb, sizeof a.rgb);
    assert_memory_equal(a.n, b.n, sizeof a.n);
    assert_memory_equal(a.surf, b.surf, sizeof a.surf);
    assert_memory_equal(a.m.st.cycles, b.m.st.cycles, sizeof a.m.st.cycles);
    assert_true(a.m.st.busy_mul == b.m.st.busy_mul && a.m.st.shade_ctr.saturate == b.m.st.shade_ctr.saturate);
    rig_free(&a);
    rig_free(&b);
}

/* SHADE: a processor with a surface shows renormalization and lighting of
 * its stored normal (the units run standalone on the same values); one
 * without, the background; outside the image, nothing is written. */
static void test_shade(void **st)
{
    (void)st;
    rig g;
    rig_cfg(&g, 0);
    rig_tris(&g, &g.map, 2);
    pn_i128 n[3] = {100 + 1 + 5, 3 - 50, 3000}; /* processor (5,3): TRI 1 won */
    rig_shade(&g);
    renorm_out r = renorm_eval(&g.sh.rc, n);
    light_out l = light_eval(&g.sh.lc, &g.sh.fr, r.u, 1, NULL);
    int p = 3 * W + 5;
    assert_memory_equal(g.rgb + 3 * p, l.rgb, 3);
    assert_true(g.surf[p] == 2);
    assert_true(fabs(g.n[3 * p + 2] - (double)r.u[2] / 65536) < 1e-7);
    int q = 0 * W + 0; /* (0,0): no triangle */
    assert_memory_equal(g.rgb + 3 * q, g.sh.fr.bg8, 3);
    assert_true(g.surf[q] == -1 && g.n[3 * q] == 0);
    /* after SHADE the n fields hold lighting's N (in place of u) */
    pn_i128 N = pn_sext(pemem_get(&g.m.mem, 3 * R + 5, MPROG_F_NZ), g.c.normal_bits);
    assert_true(N == l.N[2]);
    assert_true(g.m.st.cycles[MACH_PH_RENORM] == g.sh.renorm_latency &&
                g.m.st.cycles[MACH_PH_LIGHTING] == g.sh.light_latency && g.m.st.cycles[MACH_PH_FBWRITE] == 1);
    assert_true(g.m.st.pe_slots_shade == W * H && g.m.st.pe_shaded > 0);
    rig_free(&g);
}

/* Overlapping live fields.  The layout never does it, pemem_check
 * refuses a map that does (naming both fields), and a region run on such
 * a map anyway gives a different frame: each pair below holds two values
 * the programs need at the same time. */
static void test_overlap_breaks_frame(void **st)
{
    (void)st;
    static const int pairs[][2] = {
        {MPROG_F_NX, MPROG_F_DEPTH},  /* a stored normal corrupts the next depth test */
        {MPROG_F_DEPTH, MPROG_F_SURFACE}, /* the id in depth's low bits: the third TRI wins */
        {MPROG_F_NY, MPROG_F_SS},     /* renorm's sum of squares over an input */
        {MPROG_F_NZ, MPROG_F_ROOT},
        {MPROG_F_DIFF, MPROG_F_ACC},  /* the specular dot over the diffuse term */
        {MPROG_F_SPEC, MPROG_F_NV},
        {MPROG_F_NV, MPROG_F_RX},     /* R.x over N.V, read again for R.y */
        {MPROG_F_NZ, MPROG_F_RY},     /* R.y over N.z, read for R.z */
        {MPROG_F_RY, MPROG_F_ACC},
    };
    for (int clocked = 0; clocked <= 1; clocked++) {
        rig good;
        rig_cfg(&good, clocked);
        rig_tris(&good, &good.map, 3);
        rig_shade(&good);
        char msg[512];
        assert_int_equal(pemem_check(&good.map, msg, sizeof msg), 0);
        for (size_t k = 0; k < sizeof pairs / sizeof *pairs; k++) {
            rig bad;
            rig_cfg(&bad, clocked);
            const pemem_field *a = &bad.map.f[pairs[k][0]];
            bad.map.f[pairs[k][1]].off = a->off;
            assert_int_equal(pemem_check(&bad.map, msg, sizeof msg), -1);
            assert_non_null(strstr(msg, a->name));
            assert_non_null(strstr(msg, bad.map.f[pairs[k][1]].name));
            rig_tris(&bad, &bad.map, 3);
            rig_shade(&bad);
            int differs = memcmp(good.rgb, bad.rgb, sizeof good.rgb) || memcmp(good.n, bad.n, sizeof good.n) ||
                          memcmp(good.surf, bad.surf, sizeof good.surf);
            if (!differs) print_message("%s over %s left the frame unchanged\n", bad.map.f[pairs[k][1]].name, a->name);
            assert_true(differs);
            rig_free(&bad);
        }
        rig_free(&good);
    }
}

/* The machine's own map: no two fields live together share a bit, at the
 * defaults and across the configurations' corners. */
static void test_map_has_no_live_overlap(void **st)
{
    (void)st;
    static const char *const sets[] = {"machine.region=8", "normal.bits=32", "depth.bits=64", "shade.frac=8",
                                       "normal.patch_bits=16", "renorm.frac=4"};
    for (size_t k = 0; k < sizeof sets / sizeof *sets; k++) {
        pn_config pc;
        config_defaults(&pc);
        assert_int_equal(config_set(&pc, sets[k]), 0);
        assert_int_equal(config_set(&pc, "machine.pe_memory_bits=4096"), 0);
        mach_cfg c;
        render_mach_cfg(&pc, 0, 1, &c);
        pemem_map m;
        char msg[512];
        assert_int_equal(mprog_map(&c, &m, msg, sizeof msg), 0);
        assert_int_equal(m.n, MPROG_NFIELD);
        for (int i = 0; i < m.n; i++)
            for (int j = 0; j < i; j++) {
                const pemem_field *a = &m.f[i], *b = &m.f[j];
                int live = a->first <= b->last && b->first <= a->last;
                int share = a->off < b->off + b->bits && b->off < a->off + a->bits;
                assert_false(live && share);
            }
    }
}

int main(void)
{
    const struct CMUnitTest t[] = {
        cmocka_unit_test(test_one_region), cmocka_unit_test(test_clocked_equals_twin), cmocka_unit_test(test_shade),
        cmocka_unit_test(test_overlap_breaks_frame), cmocka_unit_test(test_map_has_no_live_overlap),
    };
    return cmocka_run_group_tests_name("region", t, NULL, NULL);
}
