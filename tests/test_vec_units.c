/* The units' vectors against independent oracles: every field of every
 * line of generated files (fx, renorm, envmap, pee) recomputed here with
 * plain integer arithmetic from the contracts in rtl_model's headers;
 * light on hand-computed lines; and generate-then-verify round trips of
 * every unit (twin = clocked model). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "idiv.h"
#include "imul.h"
#include "isqrt.h"
#include "vectors/vec.h"
#include "tu.h"

/* ---- helpers ---- */

typedef struct vfile {
    vec_layout l;
    uint64_t n;
    pn_u128 *v; /* n rows of l.nf fields */
} vfile;

/* A set generated (twin) and read back through the reader. */
static void gen_read(vec_params p, vec_set set, uint64_t count, vfile *f)
{
    static vec_gen g;
    char msg[256], *buf = NULL;
    size_t len;
    FILE *fp = open_memstream(&buf, &len);
    if (vec_gen_init(&g, &p, set, count, 5, msg, sizeof msg)) fail_msg("%s", msg);
    assert_int_equal(vec_gen_write(&g, VEC_FMT_V2, fp), 0);
    vec_gen_free(&g);
    fclose(fp);
    fp = fmemopen(buf, len, "r");
    vec_reader *r = vec_reader_open(fp, "t.vec", msg, sizeof msg);
    if (!r) fail_msg("%s", msg);
    f->l = *vec_reader_layout(r);
    f->n = 0;
    f->v = NULL;
    pn_u128 v[VEC_MAXF];
    int k;
    while ((k = vec_reader_next(r, v, NULL)) == 1) {
        f->v = realloc(f->v, (size_t)(f->n + 1) * (size_t)f->l.nf * sizeof *v);
        memcpy(f->v + (size_t)f->n++ * (size_t)f->l.nf, v, sizeof *v * (size_t)f->l.nf);
    }
    assert_int_equal(k, 0);
    vec_reader_close(r);
    fclose(fp);
    free(buf);
}

static pn_u128 *row(const vfile *f, uint64_t i) { return f->v + (size_t)i * (size_t)f->l.nf; }

static void eq(uint64_t line, const char *what, pn_u128 got, pn_u128 want)
{
    if (got != want)
        fail_msg("vector %llu: %s is 0x%llx, the oracle says 0x%llx", (unsigned long long)line, what,
                 (unsigned long long)got, (unsigned long long)want);
}

static long long sx(pn_u128 v, int w) { return (long long)pn_sext(v, w); }

static long long floordiv(long long a, long long b) { long long q = a / b; return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q; }

/* ---- fx: every input, every mode, against exact rational rounding ---- */

static long long round_mode(long long x, int k, int q)
{
    if (k <= 0) return x * (1ll << -k);
    long long d = 1ll << k, fl = floordiv(x, d), r2 = 2 * (x - fl * d); /* twice the dropped part */
    switch (q) {
    case 0: return fl;                                            /* TRN */
    case 1: return x < 0 && r2 ? fl + 1 : fl;                     /* TRN_ZERO */
    case 2: return r2 >= d ? fl + 1 : fl;                         /* RND */
    case 3: return r2 > d || (r2 == d && x < 0) ? fl + 1 : fl;    /* RND_ZERO */
    default: return r2 > d || (r2 == d && (fl & 1)) ? fl + 1 : fl; /* RND_CONV */
    }
}

static void test_fx_oracle(void **st)
{
    (void)st;
    static const int cfg[][6] = { /* in_width in_frac in_signed width frac signed */
        {8, 3, 1, 4, 0, 1}, {8, 3, 1, 4, 0, 0}, {8, 2, 0, 5, 1, 1}, {7, 0, 1, 5, 2, 1}, {9, 5, 1, 3, -1, 0},
    };
    for (size_t c = 0; c < sizeof cfg / sizeof cfg[0]; c++)
        for (int q = 0; q < 5; q++)
            for (int o = 0; o < 2; o++) {
                vec_params p = {VEC_FX, {cfg[c][0], cfg[c][1], cfg[c][2], cfg[c][3], cfg[c][4], cfg[c][5], q, o}};
                vfile f;
                gen_read(p, VEC_EXHAUSTIVE, 0, &f);
                assert_int_equal(f.n, 1u << cfg[c][0]);
                int w = cfg[c][3], sg = cfg[c][5], k = cfg[c][1] - cfg[c][4];
                long long lo = sg ? -(1ll << (w - 1)) : 0, hi = sg ? (1ll << (w - 1)) - 1 : (1ll << w) - 1;
                for (uint64_t i = 0; i < f.n; i++) {
                    pn_u128 *v = row(&f, i);
                    eq(i, "x", v[0], i);
                    long long x = cfg[c][2] ? sx(v[0], cfg[c][0]) : (long long)v[0];
                    long long y = round_mode(x, k, q), ovf = y < lo || y > hi;
                    if (ovf) y = o ? (y < lo ? lo : hi) : y;
                    eq(i, "y", v[1], pn_trunc((pn_u128)(pn_i128)y, w));
                    eq(i, "ovf", v[2], (pn_u128)ovf);
                }
                free(f.v);
            }
}

/* ---- renorm: both modes, by renorm.h's formulas ---- */

static unsigned long long isqrt_ull(unsigned long long x)
{
    unsigned long long q = 0;
    while ((q + 1) * (q + 1) <= x) q++;
    return q;
}

static void test_renorm_oracle(void **st)
{
    (void)st;
    for (int mode = 0; mode < 2; mode++)
        for (int set = VEC_CORNER; set <= VEC_RANDOM; set++) {
            const int nb = 10, fr = 7;
            vec_params p = {VEC_RENORM, {nb, fr, mode, 4, 2, 2}};
            vfile f;
            gen_read(p, (vec_set)set, 400, &f);
            /* latency: 3 Lm(nb) + 3 + Ls(2nb) + divide 3 (Ld(nb,F) + 2) | recip Ld(nb,F+1) + 3 (Lm(nb+F+1) + 2) */
            imul_cfg sq = {nb, 1, 4}, mr = {nb + fr + 1, 0, 4};
            isqrt_cfg sc = {2 * nb, 2};
            idiv_cfg dv = {nb, fr, 2}, rc = {nb, fr + 1, 2};
            unsigned lat = 3 * imul_latency(&sq) + 3 + isqrt_latency(&sc) +
                           (mode ? idiv_latency(&rc) + 3 * (imul_latency(&mr) + 2) : 3 * (idiv_latency(&dv) + 2));
            for (uint64_t i = 0; i < f.n; i++) {
                pn_u128 *v = row(&f, i);
                long long n[3], ss = 0;
                for (int k = 0; k < 3; k++) { n[k] = sx(v[k], nb); ss += n[k] * n[k]; }
                unsigned long long root = isqrt_ull((unsigned long long)ss);
                unsigned long long rcp = root ? (1ull << (nb + fr)) / root : 0;
                for (int k = 0; k < 3; k++) {
                    long long m = n[k] < 0 ? -n[k] : n[k], q = 0;
                    if (root) q = mode ? (long long)(((unsigned long long)m * rcp) >> nb) : (m << fr) / (long long)root;
                    eq(i, "u", v[3 + k], pn_trunc((pn_u128)(pn_i128)(n[k] < 0 ? -q : q), fr + 2));
                }
                eq(i, "zero", v[6], root == 0);
                eq(i, "cycles", v[7], lat);
            }
            free(f.v);
        }
}

/* ---- envmap: face by the major axis, s and t by the divide ---- */

static void test_envmap_oracle(void **st)
{
    (void)st;
    static const int sizes[] = {8, 5};
    for (int si = 0; si < 2; si++)
        for (int set = VEC_CORNER; set <= VEC_RANDOM; set++) {
            const int fs = 8, ws = fs + 4, S = sizes[si];
            vec_params p = {VEC_ENVMAP, {fs, S, 2, 4}};
            vfile f;
            gen_read(p, (vec_set)set, 500, &f);
            /* light.h: 12 + X less the texel read */
            idiv_cfg d2 = {ws + 1, 3, 4}, dn = {ws + 11, 0, 4};
            imul_cfg mz = {ws + 1, 0, 2};
            unsigned lat = 11 + (S == 8 ? 2 * idiv_latency(&d2) : 2 * (imul_latency(&mz) + idiv_latency(&dn)));
            for (uint64_t i = 0; i < f.n; i++) {
                pn_u128 *v = row(&f, i);
                long long R[3], a[3];
                for (int k = 0; k < 3; k++) { R[k] = sx(v[k], ws); a[k] = R[k] < 0 ? -R[k] : R[k]; }
                int ax = (a[0] >= a[1] && a[0] >= a[2]) ? 0 : a[1] >= a[2] ? 1 : 2, face = 2 * ax + (R[ax] < 0);
                long long ma = a[ax], sc, tc;
                switch (face) { /* sim/ref/shade.h's table */
                case 0: sc = -R[2]; tc = -R[1]; break;
                case 1: sc = R[2]; tc = -R[1]; break;
                case 2: sc = R[0]; tc = R[2]; break;
                case 3: sc = R[0]; tc = -R[2]; break;
                case 4: sc = R[0]; tc = -R[1]; break;
                default: sc = -R[0]; tc = -R[1]; break;
                }
                long long col = ma ? (sc + ma) * S / (2 * ma) : S - 1, rw = ma ? (tc + ma) * S / (2 * ma) : S - 1;
                if (col > S - 1) col = S - 1;
                if (rw > S - 1) rw = S - 1;
                eq(i, "face", v[3], (pn_u128)face);
                eq(i, "s", v[4], (pn_u128)col);
                eq(i, "t", v[5], (pn_u128)rw);
                eq(i, "addr", v[6], (pn_u128)(((long long)face * S + rw) * S + col));
                eq(i, "cycles", v[7], lat);
            }
            free(f.v);
        }
}

/* ---- pee: the Newton form, exactly, and the monitor's count ---- */

static long long binom(int n, int k)
{
    if (k < 0 || k > n) return 0;
    long long c = 1;
    for (int i = 0; i < k; i++) c = c * (n - i) / (i + 1);
    return c;
}

static void test_pee_oracle(void **st)
{
    (void)st;
    for (int part = 0; part < 2; part++)
        for (int set = VEC_CORNER; set <= VEC_RANDOM; set++) {
            const int d = 3, w = 12, r = 7, n = part ? (d + 1) * (d + 2) / 2 : d + 1;
            vec_params p = {VEC_PEE, {part, d, w, r}};
            vfile f;
            gen_read(p, (vec_set)set, 140, &f);
            for (uint64_t i = 0; i < f.n; i++) {
                pn_u128 *v = row(&f, i), *out = v + n + part;
                int y = part ? (int)v[n] : 0, ovf = 0;
                for (int x = 0; x < r; x++) {
                    long long val = 0;
                    for (int nn = 0; nn <= d; nn++)
                        for (int j = 0; j <= nn; j++) {
                            int k = nn - j;
                            if (!part && j) continue; /* the cell holds column 0 only */
                            long long a = sx(v[part ? nn * (nn + 1) / 2 + j : k], w);
                            val += a * binom(x, k) * binom(y, j);
                        }
                    ovf += val < -(1ll << (w - 1)) || val >= (1ll << (w - 1));
                    eq(i, "v", out[x], pn_trunc((pn_u128)(pn_i128)val, w));
                }
                eq(i, "ovf", out[r], (pn_u128)ovf);
                eq(i, "cycles", out[r + 1], part ? (pn_u128)(y + r) : (pn_u128)(r - 1));
            }
            free(f.v);
        }
}

/* ---- light: hand-computed lines ---- */

/* Inputs of light (env off, F = Fs = 10): u, cov, L H V ambient diffuse
 * specular background (3 each), exponent; all constants equal per group. */
static void light_line(pn_u128 *v, long long uz, int cov, double amb, double kd, double ks, double bg, unsigned e)
{
    const int ws = 14;
    memset(v, 0, sizeof *v * VEC_MAXF);
    v[2] = pn_trunc((pn_u128)(pn_i128)uz, 12);
    v[3] = (pn_u128)cov;
    double c[8] = {0, 0, 0, amb, kd, ks, bg};
    for (int g = 0; g < 7; g++)
        for (int i = 0; i < 3; i++) {
            long long x = g < 3 ? (i == 2 ? 1024 : 0) : (long long)(c[g] * 1024);
            v[4 + 3 * g + i] = pn_trunc((pn_u128)(pn_i128)x, ws);
        }
    v[25] = e;
}

static void test_light_known(void **st)
{
    (void)st;
    vec_params p = {VEC_LIGHT, {10, 10, 4, 2, 2, 0}};
    vec_layout l;
    vec_layout_of(&p, &l);
    assert_int_equal(l.nin, 26);
    assert_string_equal(l.f[26].name, "r");
    assert_string_equal(l.f[32].name, "cycles");
    imul_cfg ms = {14, 1, 2}, mp = {21, 0, 2};
    unsigned M = imul_latency(&ms), Mp = imul_latency(&mp);
    static const struct { long long uz; int cov; double amb, kd, ks, bg; unsigned e; int rgb, csat, nhc; } k[] = {
        /* N = L = H: diffuse and specular 1, colour amb + kd + ks */
        {1024, 1, 0.125, 0.5, 0.25, 0, 0, 223, 0, 0},   /* 0.875 x 255 = 223.1 */
        {1024, 1, 0.125, 0.5, 0.25, 0, 50, 223, 0, 0},  /* 1^50 = 1 */
        {1024, 1, 0.5, 0.5, 0.25, 0, 3, 255, 1, 0},     /* 1.25: clamped */
        {-1024, 1, 0.25, 0.5, 0.25, 0, 3, 64, 0, 0},    /* facing away: ambient 63.75 */
        {1024, 0, 0.25, 0.5, 0.25, 0.5, 3, 128, 0, 0},  /* background 127.5 rounds up */
        {1100, 1, 0, 0, 0.5, 0, 1, 128, 0, 1},          /* N.H > 1: clamped to 1 */
    };
    for (size_t i = 0; i < sizeof k / sizeof k[0]; i++) {
        pn_u128 v[VEC_MAXF], c[VEC_MAXF];
        light_line(v, k[i].uz, k[i].cov, k[i].amb, k[i].kd, k[i].ks, k[i].bg, k[i].e);
        memcpy(c, v, sizeof v);
        vec_compute(&p, v, 0);
        vec_compute(&p, c, 1);
        assert_memory_equal(v, c, sizeof v);
        unsigned chain = k[i].e ? (unsigned)(pn_bitlen(k[i].e) - 1 + __builtin_popcount(k[i].e) - 1) : 0;
        unsigned lat = 3 + 3 * M + 5 + 3 * M + 6 + chain * (Mp + 1) + 3 * (2 * M + 5) + 1;
        for (int ch = 0; ch < 3; ch++) eq(i, "rgb", v[26 + ch], (pn_u128)k[i].rgb);
        eq(i, "csat", v[29], (pn_u128)k[i].csat);
        eq(i, "dsat", v[30], 0);
        eq(i, "nhc", v[31], (pn_u128)k[i].nhc);
        eq(i, "cycles", v[32], lat);
    }
}

/* The corner sets reach every flag. */
static void test_light_flags_reached(void **st)
{
    (void)st;
    vec_params p = {VEC_LIGHT, {12, 10, 4, 2, 2, 1}};
    vfile f;
    gen_read(p, VEC_CORNER, 0, &f);
    int nin = f.l.nin, any[3] = {0, 0, 0};
    for (uint64_t i = 0; i < f.n; i++)
        for (int k = 0; k < 3; k++) any[k] |= row(&f, i)[nin + 3 + k] != 0;
    assert_true(any[0] && any[1] && any[2]); /* csat, dsat, nhc */
    free(f.v);
}

/* ---- every unit: the twin's file verifies with the clocked models ---- */

static void test_roundtrip_units(void **st)
{
    (void)st;
    static const vec_params ps[] = {
        {VEC_FX, {40, 20, 1, 12, 2, 1, 4, 1}}, {VEC_FX, {128, -5, 1, 128, 0, 0, 2, 0}},
        {VEC_PEE, {0, 9, 96, 16}}, {VEC_PEE, {1, 4, 64, 8}}, {VEC_PEE, {1, 0, 1, 1}},
        {VEC_RENORM, {24, 16, 0, 2, 2, 2}}, {VEC_RENORM, {32, 30, 1, 4, 4, 4}},
        {VEC_LIGHT, {16, 14, 64, 2, 2, 1}}, {VEC_LIGHT, {16, 14, 7, 4, 4, 1}}, {VEC_LIGHT, {8, 30, 1, 2, 4, 0}},
        {VEC_ENVMAP, {14, 64, 2, 2}}, {VEC_ENVMAP, {30, 1000, 4, 4}},
    };
    int san = tu_san();
    for (size_t k = 0; k < sizeof ps / sizeof ps[0]; k++)
        for (int set = VEC_CORNER; set <= VEC_RANDOM; set++) {
            static vec_gen g;
            char msg[256], *buf = NULL;
            size_t len;
            FILE *fp = open_memstream(&buf, &len);
            if (vec_gen_init(&g, &ps[k], (vec_set)set, san ? 100 : 600, 2, msg, sizeof msg)) fail_msg("%s", msg);
            if (set == VEC_CORNER && g.count > (san ? 300u : 3000u)) g.count = san ? 300 : 3000;
            assert_int_equal(vec_gen_write(&g, VEC_FMT_V2, fp), 0);
            vec_gen_free(&g);
            fclose(fp);
            vec_verify_result r;
            vec_verify_opts o = {5, NULL, NULL};
            fp = fmemopen(buf, len, "r");
            int rc = vec_verify(fp, "t.vec", &o, &r);
            fclose(fp);
            if (rc) fail_msg("unit %s set %d: rc %d %s%s", vec_unit_name(ps[k].unit), set, rc, r.err,
                             r.report ? r.report : "");
            assert_true(r.checked > 0);
            vec_result_free(&r);
            free(buf);
        }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fx_oracle),
        cmocka_unit_test(test_renorm_oracle),
        cmocka_unit_test(test_envmap_oracle),
        cmocka_unit_test(test_pee_oracle),
        cmocka_unit_test(test_light_known),
        cmocka_unit_test(test_light_flags_reached),
        cmocka_unit_test(test_roundtrip_units),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
