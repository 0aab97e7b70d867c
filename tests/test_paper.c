/* The tools of make paper (sim/paper/, sim/ref/envbox.c): the curve of
 * Figures 1-2 and its events, the distance transform and error-mass
 * fractions near parabolic curves, highlight components, panels, the
 * environment's box and its unfolded cube map. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "paper/curve.h"
#include "paper/envcross.h"
#include "paper/highlight.h"
#include "paper/nearcurve.h"
#include "paper/panels.h"
#include "ref/envbox.h"
#include "geom/scene.h"
#include "util/rng.h"
#include "tu.h"

/* a is the inflection and the exact n_y's only maximum; linear's n_y is
 * monotone on every segment, so its maximum b is a vertex, not a. */
static void test_curve(void **st)
{
    (void)st;
    double a = curve_event_a(), b = curve_event_b(), n[2], m[2], best = -1, at = 0;
    double h = 1e-4, f2 = (curve_f(a + h) - 2 * curve_f(a) + curve_f(a - h)) / (h * h);
    assert_true(fabs(f2) < 1e-6); /* f''(a) = 0 */
    for (int i = 0; i <= 4800; i++) {
        double x = CURVE_X0 + (CURVE_X1 - CURVE_X0) * i / 4800;
        curve_normal(x, n);
        assert_float_equal(n[0] * n[0] + n[1] * n[1], 1, 1e-12);
        if (n[1] > best) { best = n[1]; at = x; }
    }
    assert_float_equal(at, a, 1e-3);
    int is_vertex = 0;
    for (int i = 0; i < CURVE_NVERT; i++) is_vertex |= curve_vertex(i) == b;
    assert_true(is_vertex && fabs(b - a) > 0.2);
    for (int s = 0; s + 1 < CURVE_NVERT; s++) {
        double x0 = curve_vertex(s), x1 = curve_vertex(s + 1), prev = NAN;
        int dir = 0;
        for (int i = 0; i <= 100; i++) {
            curve_linear_normal(x0 + (x1 - x0) * i / 100, m);
            if (i) {
                int d = m[1] > prev ? 1 : m[1] < prev ? -1 : 0;
                TU_CHECK(!dir || !d || d == dir, "segment %d: linear n_y not monotone", s);
                if (d) dir = d;
            }
            prev = m[1];
        }
    }
    curve_linear_normal(b, m);
    curve_normal(b, n);
    assert_float_equal(m[1], n[1], 1e-12); /* at a vertex both agree */
}

/* The exact distance transform against brute force on random masks. */
static void test_dist(void **st)
{
    (void)st;
    rng r;
    rng_seed(&r, 3);
    int w = 37, h = 23;
    unsigned char on[37 * 23];
    double d2[37 * 23];
    for (int trial = 0; trial < 20; trial++) {
        int dens = 1 + (int)rng_below(&r, 60);
        for (int i = 0; i < w * h; i++) on[i] = rng_below(&r, 1000) < (uint64_t)dens;
        assert_int_equal(nearcurve_dist2(w, h, on, d2), 0);
        for (int p = 0; p < w * h; p++) {
            double best = INFINITY;
            for (int q = 0; q < w * h; q++)
                if (on[q]) {
                    double dx = p % w - q % w, dy = p / w - q / w;
                    best = fmin(best, dx * dx + dy * dy);
                }
            TU_CHECK(d2[p] == best, "trial %d pixel %d: %g, want %g", trial, p, d2[p], best);
        }
    }
}

/* K = +1 left, -1 right of column 20 in one patch: the curve is columns
 * 19 and 20; uniform error gives mass = area, error only near the curve
 * gives mass 1 at k = 2; a seam between patches is no curve. */
static void test_nearcurve(void **st)
{
    (void)st;
    int w = 40, h = 10, patch[400];
    double e[400], k[3] = {0, 2, 50};
    signed char ks[400];
    for (int p = 0; p < w * h; p++) {
        ks[p] = p % w < 20 ? 1 : -1;
        patch[p] = 0;
        e[p] = 1;
    }
    nearcurve_result r;
    assert_int_equal(nearcurve_measure(w, h, e, ks, patch, 3, k, &r), 0);
    assert_int_equal(r.compared, 400);
    assert_int_equal(r.curve, 20);
    assert_float_equal(r.area[0], 0.05, 1e-12);
    for (int i = 0; i < 3; i++) assert_float_equal(r.mass[i], r.area[i], 1e-12);
    assert_float_equal(r.area[1], 6 * 10 / 400.0, 1e-12); /* columns 17..22 */
    assert_float_equal(r.area[2], 1, 0);
    for (int p = 0; p < w * h; p++) e[p] = fabs(p % w - 19.5) < 2 ? 3 : 0;
    assert_int_equal(nearcurve_measure(w, h, e, ks, patch, 3, k, &r), 0);
    assert_float_equal(r.mass[1], 1, 1e-12);
    for (int p = 0; p < w * h; p++) patch[p] = p % w < 20 ? 1 : 2;
    assert_int_equal(nearcurve_measure(w, h, e, ks, patch, 3, k, &r), 0);
    assert_int_equal(r.curve, 0);
    e[5] = -1; /* not compared */
    ks[7] = 0; /* a zero of K is on a curve */
    assert_int_equal(nearcurve_measure(w, h, e, ks, patch, 3, k, &r), 0);
    assert_int_equal(r.compared, 399);
    assert_int_equal(r.curve, 1);
}

/* Two discs facing H, a speck, the rest facing away. */
static void test_highlight(void **st)
{
    (void)st;
    int w = 60, h = 30;
    float *n = calloc((size_t)w * h * 3, sizeof *n);
    unsigned char *cov = malloc((size_t)w * h);
    const double H[3] = {0, 0, 1};
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t p = (size_t)y * w + x;
            cov[p] = 1;
            double d1 = hypot(x - 12, y - 15), d2 = hypot(x - 45, y - 15);
            float *v = n + 3 * p;
            v[0] = 1;
            if (d1 < 6 || d2 < 4 || (x == 30 && y == 3)) { v[0] = 0; v[2] = 1; }
        }
    highlight_result r;
    assert_int_equal(highlight_components(w, h, n, 3, cov, H, 10, 0.5, 2, &r), 0);
    assert_int_equal(r.components, 2);
    assert_int_equal(r.specks, 1);
    assert_true(r.size[0] > r.size[1] && r.size[1] > 20);
    assert_int_equal(r.pixels, r.size[0] + r.size[1] + 1);
    /* a diagonal touch joins (8-connected) */
    n[3 * (0 * w + 0) + 0] = 0; n[3 * (0 * w + 0) + 2] = 1;
    n[3 * (1 * w + 1) + 0] = 0; n[3 * (1 * w + 1) + 2] = 1;
    assert_int_equal(highlight_components(w, h, n, 3, cov, H, 10, 0.5, 2, &r), 0);
    assert_int_equal(r.components, 3);
    /* uncovered pixels never count */
    memset(cov, 0, (size_t)w * h);
    assert_int_equal(highlight_components(w, h, n, 3, cov, H, 10, 0.5, 1, &r), 0);
    assert_int_equal(r.pixels, 0);
    free(n);
    free(cov);
}

/* Mirror directions: a +Z-facing field reflects the viewer's +Z face;
 * two discs tilted 30 degrees about y reflect +X (R = (sin 60, 0, cos 60)),
 * one tilted the other way reflects -X. */
static void test_reflect_components(void **st)
{
    (void)st;
    int w = 60, h = 30;
    float *n = calloc((size_t)w * h * 3, sizeof *n);
    unsigned char *cov = malloc((size_t)w * h);
    const double V[3] = {0, 0, 1}, s30 = 0.5, c30 = sqrt(3) / 2;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t p = (size_t)y * w + x;
            float *v = n + 3 * p;
            cov[p] = 1;
            v[2] = 1;
            if (hypot(x - 12, y - 15) < 6 || hypot(x - 45, y - 15) < 4) { v[0] = (float)s30; v[2] = (float)c30; }
            if (x == 30 && y == 3) { v[0] = (float)-s30; v[2] = (float)c30; }
        }
    highlight_result r;
    assert_int_equal(highlight_reflect_components(w, h, n, 3, cov, V, 0, 2, &r), 0);   /* +X */
    assert_int_equal(r.components, 2);
    assert_int_equal(r.specks, 0);
    assert_true(r.size[0] > r.size[1] && r.size[1] > 20);
    long discs = r.pixels;
    assert_int_equal(discs, r.size[0] + r.size[1]);
    assert_int_equal(highlight_reflect_components(w, h, n, 3, cov, V, 1, 2, &r), 0);   /* -X: one pixel */
    assert_int_equal(r.components, 0);
    assert_int_equal(r.specks, 1);
    assert_int_equal(highlight_reflect_components(w, h, n, 3, cov, V, 4, 2, &r), 0);   /* +Z around them */
    assert_int_equal(r.components, 1);
    assert_int_equal(r.pixels, (long)w * h - discs - 1);
    assert_int_equal(highlight_reflect_components(w, h, n, 3, cov, V, 5, 2, &r), 0);   /* -Z: none */
    assert_int_equal(r.pixels, 0);
    free(n);
    free(cov);
}

static void test_panels(void **st)
{
    (void)st;
    unsigned char a[4 * 2 * 3], b[2 * 2 * 3];
    for (int i = 0; i < 24; i++) a[i] = (unsigned char)(10 * i);
    for (int i = 0; i < 12; i++) b[i] = 200;
    panels_img in[2] = {{4, 2, a, "A"}, {2, 2, b, NULL}};
    unsigned char *o;
    int w, h;
    assert_int_equal(panels_compose(in, 2, 2, 1, NULL, &o, &w, &h), 0);
    assert_int_equal(w, 2 * 4 + 3 * PANELS_GAP);
    /* image A's pixels copied at the first cell, below its label line */
    int found = 0;
    for (int y = 0; y + 1 < h && !found; y++)
        if (!memcmp(o + ((size_t)y * w + PANELS_GAP) * 3, a, 12) && !memcmp(o + ((size_t)(y + 1) * w + PANELS_GAP) * 3, a + 12, 12))
            found = 1;
    assert_true(found);
    free(o);
    /* shrink by 2: the mean of each block, rounded half up */
    assert_int_equal(panels_compose(in, 1, 1, 2, "T", &o, &w, &h), 0);
    int hit = 0;
    unsigned char want[3] = {(0 + 30 + 120 + 150 + 2) / 4, (10 + 40 + 130 + 160 + 2) / 4, (20 + 50 + 140 + 170 + 2) / 4};
    for (size_t p = 0; p < (size_t)w * h; p++) hit |= !memcmp(o + 3 * p, want, 3);
    assert_true(hit);
    free(o);
}

/* The box: from outside, a ray through the open face meets the far wall
 * with the cube map's colour there; the cross holds every face's colour. */
static void test_envbox_cross(void **st)
{
    (void)st;
    scene s;
    assert_int_equal(scene_load(&s, "blob", NULL, NULL), 0);
    shade_ctx c;
    double V[3] = {0, -1, 0};
    assert_int_equal(shade_init(&c, &s, V), 0);
    const double eye[3] = {0.3, -6, 1};
    int open = envbox_open_face(eye);
    assert_int_equal(open, 3); /* -Y */
    double d[3] = {0, 1, 0}, t, rgb[3];
    assert_int_equal(envbox_hit(&c, 2, open, eye, d, &t, rgb), 0);
    assert_float_equal(t, 8, 1e-12);
    for (int k = 0; k < 3; k++) assert_float_equal(rgb[k], s.env.face[2][k], 1e-12);
    /* the same ray with every wall: it stops at the facing wall */
    assert_int_equal(envbox_hit(&c, 2, -1, eye, d, &t, rgb), 0);
    assert_float_equal(t, 4, 1e-12);
    double away[3] = {0, -1, 0};
    assert_int_equal(envbox_hit(&c, 2, open, eye, away, &t, rgb), -1);
    unsigned char *img;
    int w, h;
    assert_int_equal(envcross_draw(&c, 16, NULL, &img, &w, &h), 0);
    assert_int_equal(w, 64);
    assert_int_equal(h, 48);
    static const int cell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
    for (int f = 0; f < 6; f++) {
        const unsigned char *p = img + ((size_t)(cell[f][1] * 16 + 12) * w + cell[f][0] * 16 + 12) * 3;
        for (int k = 0; k < 3; k++) assert_int_equal(p[k], shade_to8(s.env.face[f][k]));
    }
    free(img);
    shade_free(&c);
    scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_curve),     cmocka_unit_test(test_dist),   cmocka_unit_test(test_nearcurve),
        cmocka_unit_test(test_highlight), cmocka_unit_test(test_reflect_components), cmocka_unit_test(test_panels), cmocka_unit_test(test_envbox_cross),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
