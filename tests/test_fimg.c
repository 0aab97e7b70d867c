/* test_fimg.c — setup's fast path against GMP, the oracle: multiword
 * integers (wint.h) against mpz, balls (ball.h) containing the exact
 * result, degree-1 and exact-normal register images (fimg.h) equal to
 * fdiff_make on the GMP polynomials for random triangles, and whole
 * command streams of teapot frames equal with and without the fast path. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>
#include <gmp.h>

#include "setup/ball.h"
#include "setup/fdiff.h"
#include "setup/fimg.h"
#include "setup/nrmpoly.h"
#include "setup/setup.h"
#include "setup/wint.h"
#include "config/config.h"
#include "geom/scene.h"
#include "util/rng.h"
#include "tu.h"

enum { L = 6 };

static void to_mpz(mpz_t out, const uint64_t *a, int n)
{
    uint64_t m[WINT_MAXN];
    wint_abs(m, a, n);
    mpz_import(out, (size_t)n, -1, sizeof m[0], 0, 0, m);
    if (wint_isneg(a, n)) mpz_neg(out, out);
}

/* A random value of about b bits (either sign) in n limbs. */
static void rand_wint(rng *g, uint64_t *a, int n, int b)
{
    for (int i = 0; i < n; i++) a[i] = 64 * i < b ? rng_next(g) : 0;
    if (b % 64 && b / 64 < n) a[b / 64] &= ((uint64_t)1 << (b % 64)) - 1;
    if (rng_below(g, 2)) wint_neg(a, a, n);
}

static void test_wint_vs_gmp(void **st)
{
    (void)st;
    rng g;
    rng_seed(&g, 11);
    mpz_t x, y, z, w;
    mpz_inits(x, y, z, w, NULL);
    for (int it = 0; it < tu_iters(3000, 300); it++) {
        uint64_t a[L], b[L], r[L], q[L];
        int ba = 1 + (int)rng_below(&g, 64 * L - 70), bb = 1 + (int)rng_below(&g, 64 * L - 70);
        rand_wint(&g, a, L, ba);
        rand_wint(&g, b, L, bb);
        to_mpz(x, a, L);
        to_mpz(y, b, L);
        wint_add(r, a, b, L); to_mpz(z, r, L); mpz_add(w, x, y); assert_true(mpz_cmp(z, w) == 0);
        wint_sub(r, a, b, L); to_mpz(z, r, L); mpz_sub(w, x, y); assert_true(mpz_cmp(z, w) == 0);
        assert_int_equal(wint_cmp(a, b, L), mpz_cmp(x, y) < 0 ? -1 : mpz_cmp(x, y) > 0);
        int64_t k = (int64_t)(rng_next(&g) >> (1 + rng_below(&g, 60)));
        if (rng_below(&g, 2)) k = -k;
        if (ba < 64 * L - 70) {
            wint_mul_i64(r, a, L, k); to_mpz(z, r, L); mpz_mul_si(w, x, k); assert_true(mpz_cmp(z, w) == 0);
            wint_mul_u64(r, a, L, (uint64_t)(k < 0 ? -k : k)); to_mpz(z, r, L);
            mpz_mul_ui(w, x, (unsigned long)(k < 0 ? -k : k)); assert_true(mpz_cmp(z, w) == 0);
        }
        int s = (int)rng_below(&g, 64 * L - ba - 1);
        wint_shl(r, a, L, s); to_mpz(z, r, L); mpz_mul_2exp(w, x, (mp_bitcnt_t)s); assert_true(mpz_cmp(z, w) == 0);
        s = (int)rng_below(&g, 64 * L);
        wint_sar(r, a, L, s); to_mpz(z, r, L); mpz_fdiv_q_2exp(w, x, (mp_bitcnt_t)s); assert_true(mpz_cmp(z, w) == 0);
        uint64_t d = 1 + (rng_next(&g) >> rng_below(&g, 64));
        uint64_t rem = wint_divmod(q, a, L, d);
        to_mpz(z, q, L);
        uint64_t qa[L];                           /* in place, as setup uses it */
        memcpy(qa, a, sizeof qa);
        assert_true(wint_divmod(qa, qa, L, d) == rem && !memcmp(qa, q, sizeof q));
        mpz_fdiv_qr_ui(w, y, x, (unsigned long)d);
        assert_true(mpz_cmp(z, w) == 0);
        assert_true(mpz_cmp_ui(y, (unsigned long)rem) == 0);
        to_mpz(x, a, L);
        mpz_abs(w, x);
        assert_true(wint_absmod(a, L, d) == mpz_fdiv_ui(w, (unsigned long)d));
        assert_int_equal(wint_bitlen(a, L), mpz_sgn(x) ? (int)mpz_sizeinbase(x, 2) : 0);
        if (mpz_sgn(x)) assert_int_equal(wint_tz(a, L), (int)mpz_scan1(x, 0));
        long e1, e2;
        double d1 = wint_get_d_2exp(&e1, a, L), d2 = mpz_get_d_2exp(&e2, x);
        assert_true(d1 == d2 && e1 == e2);
        pee_i256 v;
        int fits = !wint_to_i256(&v, a, L);
        assert_int_equal(fits, wint_width(a, L) <= 256);
        if (fits) { fdiff_i256_to_mpz(w, v); assert_true(mpz_cmp(w, x) == 0); }
        /* two's-complement width: the least w with -2^(w-1) <= a < 2^(w-1) */
        int wd = wint_width(a, L);
        mpz_set_ui(w, 1);
        mpz_mul_2exp(w, w, (mp_bitcnt_t)(wd - 1));
        assert_true(mpz_cmp(x, w) < 0);
        mpz_neg(w, w);
        assert_true(mpz_cmp(x, w) >= 0);
        if (wd > 1) {
            mpz_set_ui(w, 1);
            mpz_mul_2exp(w, w, (mp_bitcnt_t)(wd - 2));
            mpz_neg(y, w);
            assert_true(mpz_cmp(x, w) >= 0 || mpz_cmp(x, y) < 0);
        }
    }
    mpz_clears(x, y, z, w, NULL);
}

/* The exact value of a ball's midpoint, and whether v lies in the ball. */
static void ball_mid(mpq_t out, const ball *b)
{
    to_mpz(mpq_numref(out), b->m, BALL_N);
    mpz_set_ui(mpq_denref(out), 1);
    mpz_mul_2exp(mpq_denref(out), mpq_denref(out), BALL_F);
    mpq_canonicalize(out);
}

static int ball_holds(const ball *b, const mpq_t v)
{
    mpq_t m, d, r;
    mpq_inits(m, d, r, NULL);
    ball_mid(m, b);
    mpq_sub(d, v, m);
    mpq_abs(d, d);
    mpq_set_d(r, b->rad);
    int ok = mpq_cmp(d, r) <= 0;
    mpq_abs(m, m);
    mpq_set_d(r, b->mag);
    ok &= mpq_cmp(m, r) <= 0;
    mpq_clears(m, d, r, NULL);
    return ok;
}

/* Chains of ball operations hold their exact results; ball_round agrees
 * with exact rounding whenever it decides, and decides almost always. */
static void test_ball_holds(void **st)
{
    (void)st;
    rng g;
    rng_seed(&g, 12);
    mpq_t ex[4], t, old;
    for (int i = 0; i < 4; i++) mpq_init(ex[i]);
    mpq_inits(t, old, NULL);
    int decided = 0, total = 0;
    mpz_t q;
    mpz_init(q);
    for (int it = 0; it < tu_iters(2000, 200); it++) {
        ball b[4];
        for (int i = 0; i < 4; i++) {
            /* num 2^e / den: a random ratio of modest size */
            uint64_t num[L];
            rand_wint(&g, num, L, 1 + (int)rng_below(&g, 60));
            int e = -(int)rng_below(&g, 140);
            uint64_t den = 1 + (rng_next(&g) >> (4 + rng_below(&g, 60)));
            ball_from_ratio(&b[i], num, L, e, den);
            to_mpz(mpq_numref(ex[i]), num, L);
            mpz_set_ui(mpq_denref(ex[i]), (unsigned long)den);
            mpz_mul_2exp(mpq_denref(ex[i]), mpq_denref(ex[i]), (mp_bitcnt_t)-e);
            mpq_canonicalize(ex[i]);
            if (isinf(b[i].rad)) { i--; continue; } /* out of range: draw again */
            assert_true(ball_holds(&b[i], ex[i]));
        }
        for (int step = 0; step < 12; step++) {
            int i = (int)rng_below(&g, 4), j = (int)rng_below(&g, 4), k = (int)rng_below(&g, 4);
            if (i == j || i == k) continue;
            int op = (int)rng_below(&g, 3);
            ball save = b[i];
            mpq_set(old, ex[i]);
            if (op == 0) { ball_mul(&b[i], &b[j], &b[k]); mpq_mul(ex[i], ex[j], ex[k]); }
            if (op == 1) { ball_addmul(&b[i], &b[j], &b[k]); mpq_mul(t, ex[j], ex[k]); mpq_add(ex[i], ex[i], t); }
            if (op == 2) {
                uint64_t u = rng_next(&g) >> (11 + rng_below(&g, 50));
                ball_addmul_u(&b[i], &b[j], u);
                mpq_set_ui(t, (unsigned long)u, 1);
                mpq_mul(t, t, ex[j]);
                mpq_add(ex[i], ex[i], t);
            }
            if (isinf(b[i].rad) || isnan(b[i].rad)) { b[i] = save; mpq_set(ex[i], old); continue; }
            assert_true(ball_holds(&b[i], ex[i]));
        }
        for (int i = 0; i < 4; i++) {
            /* a shift that makes 2^s x a number of 10 to 50 bits */
            if (b[i].mag < 0x1p-60) continue;
            int s = 10 + (int)rng_below(&g, 40) - ilogb(b[i].mag);
            if (s > 120) continue;
            uint64_t qq[BALL_QN];
            total++;
            if (ball_round(&b[i], s, qq)) continue;
            decided++;
            /* floor(2^s v + 1/2), and 2^s v not an integer */
            if (s >= 0) mpq_mul_2exp(t, ex[i], (mp_bitcnt_t)s);
            else mpq_div_2exp(t, ex[i], (mp_bitcnt_t)-s);
            assert_true(mpz_cmp_ui(mpq_denref(t), 1) != 0);
            mpz_mul_2exp(q, mpq_numref(t), 1);
            mpz_add(q, q, mpq_denref(t));
            mpz_mul_2exp(mpq_denref(t), mpq_denref(t), 1);
            mpz_fdiv_q(q, q, mpq_denref(t));
            mpz_t z;
            mpz_init(z);
            to_mpz(z, qq, BALL_QN);
            assert_true(mpz_cmp(z, q) == 0);
            mpz_clear(z);
        }
    }
    assert_true(decided > total * 9 / 10);
    for (int i = 0; i < 4; i++) mpq_clear(ex[i]);
    mpq_clears(t, old, NULL);
    mpz_clear(q);
}

/* A random set-up triangle: vertices within a 512 x 512 screen, most of
 * them small (a few pixels), some long and thin. */
static void rand_tri(rng *g, raster_tri *rt)
{
    for (;;) {
        double xy[3][2], cx = rng_unit(g) * 512, cy = rng_unit(g) * 512;
        double sc = rng_below(g, 3) ? 2 + rng_unit(g) * 30 : 1 + rng_unit(g) * 300;
        for (int k = 0; k < 3; k++) {
            xy[k][0] = cx + (rng_unit(g) - 0.5) * sc;
            xy[k][1] = cy + (rng_unit(g) - 0.5) * sc;
        }
        if (raster_setup(xy, 512, 512, rt) == RASTER_OK) return;
    }
}

/* Doubles as they come: unit-vector components, zeros, exact simple
 * values, tiny and huge ones. */
static double rand_val(rng *g)
{
    switch (rng_below(g, 6)) {
    case 0: return 0;
    case 1: return (double)((int)rng_below(g, 9) - 4) / 8;
    case 2: return ldexp(rng_unit(g) - 0.5, -(int)rng_below(g, 80));
    case 3: return ldexp(rng_unit(g), (int)rng_below(g, 40));
    default: return 2 * rng_unit(g) - 1;
    }
}

/* fdiff_make's image on the GMP polynomial p moved to (x0, y0). */
static int gmp_img(fdiff_img *im, const poly *p, int x0, int y0, int s, int w)
{
    poly t;
    poly_init(&t);
    poly_translate_si(&t, p, x0, y0);
    int rc = fdiff_make(im, &t, s, w);
    poly_clear(&t);
    return rc;
}

static void same_image(const fdiff_img *a, const fdiff_img *b)
{
    assert_int_equal(a->deg, b->deg);
    assert_int_equal(a->nreg, b->nreg);
    assert_int_equal(a->s, b->s);
    assert_int_equal(a->w, b->w);
    assert_int_equal(a->bits, b->bits);
    for (int r = 0; r < a->nreg; r++) {
        assert_true(a->reg[r] == b->reg[r]);
        assert_true(a->val[r].lo == b->val[r].lo && a->val[r].hi == b->val[r].hi);
        assert_int_equal(a->inexact[r], b->inexact[r]);
        /* fast images carry the coarse bound: never below GMP's */
        assert_true(a->eps[r] >= b->eps[r]);
    }
}

static void test_affine_vs_gmp(void **st)
{
    (void)st;
    rng g;
    rng_seed(&g, 13);
    poly lam[3], p, loc;
    for (int k = 0; k < 3; k++) poly_init(&lam[k]);
    poly_init(&p);
    poly_init(&loc);
    int declined = 0, n = (int)tu_iters(3000, 300);
    for (int it = 0; it < n; it++) {
        raster_tri rt;
        rand_tri(&g, &rt);
        double a[3] = {rand_val(&g), rand_val(&g), rand_val(&g)};
        fimg_affine f;
        nrmpoly_bary(&rt, lam);
        nrmpoly_affine(lam, a, &p);
        if (fimg_affine_init(&f, &rt, a)) { declined++; continue; }
        /* the block exponent's doubles */
        long xc = (long)rng_below(&g, 600) - 40, yc = (long)rng_below(&g, 600) - 40;
        double cf[3], cg[POLY_NCOEF];
        int d = fimg_affine_local_d(&f, xc, yc, cf);
        if (d >= 0) {
            poly_translate_si(&loc, &p, xc, yc);
            poly_get_d(&loc, cg);
            assert_int_equal(d, loc.deg);
            for (int i = 0; i < poly_ncoef(d); i++) assert_memory_equal(&cf[i], &cg[i], sizeof cf[i]);
        }
        for (int reg = 0; reg < 3; reg++) {
            int R = 128, x0 = (rt.x0 / R - (int)rng_below(&g, 2)) * R, y0 = (rt.y0 / R) * R;
            int s = (int)rng_below(&g, 140) - 20, w = 1 + (int)rng_below(&g, 128);
            fdiff_img fa, fb;
            int rb = gmp_img(&fb, &p, x0, y0, s, w);
            if (fimg_affine_image(&f, x0, y0, s, w, &fa)) { assert_true(rb != 0); continue; }
            assert_int_equal(rb, 0);
            same_image(&fa, &fb);
        }
    }
    assert_true(declined < n / 20);
    for (int k = 0; k < 3; k++) poly_clear(&lam[k]);
    poly_clear(&p);
    poly_clear(&loc);
}

/* A random bicubic patch near the unit square, bulging in z. */
static void rand_patch(rng *g, bezier_patch *b)
{
    b->du = b->dv = 3;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double *c = b->cp[i * 4 + j];
            c[0] = i + (rng_unit(g) - 0.5) * 0.8;
            c[1] = j + (rng_unit(g) - 0.5) * 0.8;
            c[2] = (rng_unit(g) - 0.5) * 3;
        }
}

static void test_exact_vs_gmp(void **st)
{
    (void)st;
    rng g;
    rng_seed(&g, 14);
    poly Nuv[3], lam[3], u, v, n[3];
    for (int c = 0; c < 3; c++) { poly_init(&Nuv[c]); poly_init(&lam[c]); poly_init(&n[c]); }
    poly_init(&u);
    poly_init(&v);
    int decided = 0, total = 0;
    for (int pt = 0; pt < tu_iters(8, 2); pt++) {
        bezier_patch b;
        rand_patch(&g, &b);
        assert_int_equal(nrmpoly_patch(&b, Nuv), 0);
        fimg_patch fp;
        fimg_patch_init(&fp, Nuv);
        assert_true(fp.ok);
        for (int it = 0; it < tu_iters(20, 3); it++) {
            raster_tri rt;
            rand_tri(&g, &rt);
            /* (u, v) of a cell of a G x G tessellation, G = 2..8 */
            int G = 2 + (int)rng_below(&g, 7), i = (int)rng_below(&g, (uint64_t)G), j = (int)rng_below(&g, (uint64_t)G);
            double ua[3] = {(double)i / G, (double)(i + 1) / G, (double)(i + 1) / G};
            double va[3] = {(double)j / G, (double)j / G, (double)(j + 1) / G};
            fimg_affine fu, fv;
            assert_int_equal(fimg_affine_init(&fu, &rt, ua), 0);
            assert_int_equal(fimg_affine_init(&fv, &rt, va), 0);
            assert_true(fimg_uv_invertible(&fu, &fv));
            nrmpoly_bary(&rt, lam);
            nrmpoly_affine(lam, ua, &u);
            nrmpoly_affine(lam, va, &v);
            nrmpoly_compose(Nuv, &u, &v, n);
            for (int c = 0; c < 3; c++) assert_int_equal(poly_degree(&n[c]), fp.deg[c]);
            int R = 128, x0 = (rt.x0 / R) * R, y0 = (rt.y0 / R) * R;
            int s = 60 + (int)rng_below(&g, 60), w = 64 + (int)rng_below(&g, 65);
            fdiff_img fa[3], fb[3];
            for (int c = 0; c < 3; c++) assert_int_equal(gmp_img(&fb[c], &n[c], x0, y0, s, w), 0);
            total++;
            if (fimg_exact_images(&fp, &fu, &fv, x0, y0, s, w, fa)) continue;
            decided++;
            for (int c = 0; c < 3; c++) same_image(&fa[c], &fb[c]);
        }
        fimg_patch_free(&fp);
    }
    assert_true(decided >= total * 9 / 10);
    for (int c = 0; c < 3; c++) { poly_clear(&Nuv[c]); poly_clear(&lam[c]); poly_clear(&n[c]); }
    poly_clear(&u);
    poly_clear(&v);
}

/* A degenerate parameterisation: u, v collinear, so the composed degree is
 * not N's; fimg_uv_invertible must say so (setup then uses GMP). */
static void test_uv_singular(void **st)
{
    (void)st;
    rng g;
    rng_seed(&g, 15);
    raster_tri rt;
    rand_tri(&g, &rt);
    double ua[3] = {0.25, 0.5, 0.75}, va[3] = {0.5, 1, 1.5}, wa[3] = {0.5, 1, 1.25};
    fimg_affine fu, fv, fw;
    assert_int_equal(fimg_affine_init(&fu, &rt, ua), 0);
    assert_int_equal(fimg_affine_init(&fv, &rt, va), 0);
    assert_int_equal(fimg_affine_init(&fw, &rt, wa), 0);
    assert_false(fimg_uv_invertible(&fu, &fv)); /* v = 2u */
    assert_true(fimg_uv_invertible(&fu, &fw));
}

/* Whole frames: the same stream words, side band and statistics with the
 * fast path as with GMP alone. */
static void test_streams_equal(void **st)
{
    (void)st;
    static const struct { const char *scene, *mode; int tess, size; const char *set[3]; } cases[] = {
        {"teapot", "exact", 3, 128, {NULL}},
        {"teapot", "exact", 2, 96, {"normal.width=128", "machine.region=32", NULL}},
        {"teapot", "exact", 3, 64, {"normal.width=64", "normal.bits=16", NULL}},
        {"teapot", "linear", 3, 128, {NULL}},
        {"teapot", "linear", 4, 80, {"normal.width=40", "depth.width=30", "machine.region=16"}},
        {"teapot", "poly:2", 2, 64, {NULL}},
        {"teapot32", "exact", 2, 64, {"machine.region=32", NULL}},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        if (tu_san() && k > 1) break;
        scene s;
        mesh m;
        assert_int_equal(scene_load(&s, cases[k].scene, NULL, NULL), 0);
        assert_int_equal(mesh_tessellate(&s, cases[k].tess, &m), 0);
        pn_config cfg;
        config_defaults(&cfg);
        for (int i = 0; i < 3 && cases[k].set[i]; i++) assert_int_equal(config_set(&cfg, cases[k].set[i]), 0);
        setup_opts o = {0};
        assert_int_equal(setup_parse_mode(cases[k].mode, &o), 0);
        o.w = o.h = cases[k].size;
        o.threads = 2;
        cmdbuf a, b;
        setup_stats sa, sb;
        assert_int_equal(setup_frame(&s, &m, &cfg, &o, &a, &sa), 0);
        o.gmp = 1;
        assert_int_equal(setup_frame(&s, &m, &cfg, &o, &b, &sb), 0);
        assert_int_equal(a.n, b.n);
        assert_memory_equal(a.w, b.w, a.n * sizeof *a.w);
        assert_int_equal(a.nexact, b.nexact);
        assert_memory_equal(a.exact, b.exact, a.nexact * sizeof *a.exact);
        assert_memory_equal(&sa, &sb, sizeof sa);
        assert_true(sa.drift_meas_max_lsb == 0 && sa.drift_meas_over_lsb == 0); /* not measured */
        cmdbuf_free(&b);
        /* measured (render --stats, sweeps): GMP's differences, the same
         * stream, and the drift within its bound */
        o.gmp = 0;
        o.measure = 1;
        assert_int_equal(setup_frame(&s, &m, &cfg, &o, &b, &sb), 0);
        assert_int_equal(a.n, b.n);
        assert_memory_equal(a.w, b.w, a.n * sizeof *a.w);
        assert_memory_equal(a.exact, b.exact, a.nexact * sizeof *a.exact);
        assert_true(sb.drift_meas_max_lsb > 0 && sb.drift_meas_max_lsb <= sb.drift_max_lsb);
        sb.drift_meas_max_lsb = 0;
        sb.drift_meas_over_lsb = 0;
        assert_memory_equal(&sa, &sb, sizeof sa);
        cmdbuf_free(&a);
        cmdbuf_free(&b);
        mesh_free(&m);
        scene_free(&s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_wint_vs_gmp),
        cmocka_unit_test(test_ball_holds),
        cmocka_unit_test(test_affine_vs_gmp),
        cmocka_unit_test(test_exact_vs_gmp),
        cmocka_unit_test(test_uv_singular),
        cmocka_unit_test(test_streams_equal),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
