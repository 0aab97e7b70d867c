/* exact-persp's normal polynomials (sim/setup/nrmpersp.c): at pixels of
 * a random screen triangle over a teapot patch, P(X,Y) evaluated exactly
 * is W^9 times the patch's normal at the perspective-correct (u,v); with
 * equal depths it is exactly the exact mode's polynomial; the block
 * exponent's bound is the lattice maximum. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>
#include "geom/bezier.h"
#include "geom/scene.h"
#include "setup/nrmpersp.h"
#include "setup/nrmpoly.h"
#include "setup/raster.h"
#include "util/rng.h"
#include "tu.h"

/* A random screen triangle (pixels) with random (u,v) in [0,1]^2. */
static void random_tri(rng *r, raster_tri *rt, double uv[3][2], double z[3])
{
    for (;;) {
        double xy[3][2];
        for (int k = 0; k < 3; k++) {
            xy[k][0] = 5 + 100 * rng_unit(r);
            xy[k][1] = 5 + 100 * rng_unit(r);
            uv[k][0] = rng_unit(r);
            uv[k][1] = rng_unit(r);
            z[k] = 2 + 6 * rng_unit(r);
        }
        if (raster_setup(xy, 128, 128, rt) == RASTER_OK && rt->area2 > 40000) return;
    }
}

static void test_compose(void **st)
{
    (void)st;
    scene sc;
    assert_int_equal(scene_load(&sc, "teapot", NULL, NULL), 0);
    rng r;
    rng_seed(&r, 12);
    poly N[3], P[3], lam[3], E[3], u, v;
    for (int c = 0; c < 3; c++) { poly_init(&N[c]); poly_init(&P[c]); poly_init(&lam[c]); poly_init(&E[c]); }
    poly_init(&u); poly_init(&v);
    mpq_t X, Y, q;
    mpq_inits(X, Y, q, NULL);
    double worst = 0;
    for (int trial = 0; trial < tu_iters(12, 3); trial++) {
        const surface *sf = &sc.surf[rng_below(&r, (uint64_t)sc.nsurf)];
        assert_int_equal(nrmpoly_patch(&sf->bez, N), 0);
        assert_int_equal(nrmpersp_degree(N), 9);
        raster_tri rt;
        double uv[3][2], z[3], w[3];
        random_tri(&r, &rt, uv, z);
        nrmpoly_bary(&rt, lam);
        nrmpersp_weights(z, w);
        for (int k = 0; k < 3; k++) assert_true(w[k] > 0 && w[k] <= 1);
        nrmpersp_compose(N, lam, uv, w, P);
        for (int c = 0; c < 3; c++) assert_true(poly_degree(&P[c]) <= 9);
        /* at pixels inside the triangle */
        for (int s = 0; s < 40; s++) {
            int Xi = rt.x0 + (int)rng_below(&r, (uint64_t)(rt.x1 - rt.x0 + 1));
            int Yi = rt.y0 + (int)rng_below(&r, (uint64_t)(rt.y1 - rt.y0 + 1));
            if (!raster_covers(&rt, Xi, Yi)) continue;
            mpq_set_si(X, Xi, 1);
            mpq_set_si(Y, Yi, 1);
            double l[3], W = 0, U = 0, V = 0;
            for (int k = 0; k < 3; k++) {
                poly_eval_q(q, &lam[k], X, Y);
                l[k] = mpq_get_d(q);
                W += l[k] * w[k]; U += l[k] * w[k] * uv[k][0]; V += l[k] * w[k] * uv[k][1];
            }
            surface_pt sp;
            bezier_eval(&sf->bez, U / W, V / W, &sp);
            double want[3], got[3], s9 = pow(W, 9);
            for (int c = 0; c < 3; c++) {
                want[c] = sp.n[c] * s9;
                poly_eval_q(q, &P[c], X, Y);
                got[c] = mpq_get_d(q);
            }
            if (sp.degenerate) continue;
            double e = tu_dist3(got, want) / tu_len3(want);
            worst = fmax(worst, e);
            TU_CHECK(e < 1e-9, "trial %d pixel (%d,%d): |P - W^9 N| / |W^9 N| = %.3g", trial, Xi, Yi, e);
        }
        /* the lattice bound covers the corners (lattice points) */
        double mx = nrmpersp_maxabs(N, uv, w);
        assert_true(mx > 0 && isfinite(mx));
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 3; c++)
                assert_true(fabs(poly_eval_d(&N[c], uv[k][0], uv[k][1])) * pow(w[k], 9) <= mx * (1 + 1e-12));
        /* equal depths: exactly the exact mode's polynomial */
        double one[3] = {1, 1, 1}, a[3] = {uv[0][0], uv[1][0], uv[2][0]}, b[3] = {uv[0][1], uv[1][1], uv[2][1]};
        nrmpersp_compose(N, lam, uv, one, P);
        nrmpoly_affine(lam, a, &u);
        nrmpoly_affine(lam, b, &v);
        nrmpoly_compose(N, &u, &v, E);
        for (int c = 0; c < 3; c++) TU_CHECK(poly_equal(&P[c], &E[c]), "trial %d: w = 1 differs from exact", trial);
    }
    print_message("exact-persp: |P - W^9 N(U/W, V/W)| / |.| <= %.3g\n", worst);
    mpq_clears(X, Y, q, NULL);
    for (int c = 0; c < 3; c++) { poly_clear(&N[c]); poly_clear(&P[c]); poly_clear(&lam[c]); poly_clear(&E[c]); }
    poly_clear(&u); poly_clear(&v);
    scene_free(&sc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_compose)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
