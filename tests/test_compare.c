/* The comparison core (sim/report/compare.c), the colour maps (sim/report/heatmap.c)
 * and the compare command, on synthetic images with known answers. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <dirent.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "cli/cli.h"
#include "report/compare.h"
#include "report/heatmap.h"
#include "report/image.h"
#include "util/rng.h"
#include "tu.h"

/* ---- synthetic images: interleaved rgb and normals, optional alpha ---- */

typedef struct timg {
    int w, h;
    float *rgb, *n, *a;
} timg;

static timg t_new(int w, int h, int alpha)
{
    timg t = {w, h, calloc((size_t)w * h * 3, sizeof(float)), calloc((size_t)w * h * 3, sizeof(float)),
              alpha ? calloc((size_t)w * h, sizeof(float)) : NULL};
    for (int i = 0; i < w * h; i++) {
        t.n[i * 3 + 2] = 1;
        if (t.a) t.a[i] = 1;
    }
    return t;
}

static void t_free(timg *t)
{
    free(t->rgb);
    free(t->n);
    free(t->a);
}

static compare_img view(const timg *t)
{
    compare_img c;
    memset(&c, 0, sizeof c);
    c.w = t->w;
    c.h = t->h;
    for (int k = 0; k < 3; k++) {
        c.ch[COMPARE_R + k] = (compare_chan){t->rgb + k, 3};
        c.ch[COMPARE_NX + k] = (compare_chan){t->n + k, 3};
    }
    if (t->a) c.ch[COMPARE_A] = (compare_chan){t->a, 1};
    return c;
}

static void rand_unit(rng *r, double v[3])
{
    double l;
    do {
        for (int k = 0; k < 3; k++) v[k] = rng_unit(r) * 2 - 1;
        l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    } while (l < 0.1 || l > 1);
    for (int k = 0; k < 3; k++) v[k] /= l;
}

/* Pixel i of a gets a random normal times sa, of b that normal turned by
 * deg degrees (about a random perpendicular axis) times sb. */
static void set_pair(rng *r, timg *a, timg *b, int i, double deg, double sa, double sb)
{
    double n[3], q[3], t[3];
    rand_unit(r, n);
    rand_unit(r, q);
    t[0] = n[1] * q[2] - n[2] * q[1];
    t[1] = n[2] * q[0] - n[0] * q[2];
    t[2] = n[0] * q[1] - n[1] * q[0];
    double l = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    double th = deg * M_PI / 180;
    for (int k = 0; k < 3; k++) {
        a->n[i * 3 + k] = (float)(n[k] * sa);
        b->n[i * 3 + k] = (float)((cos(th) * n[k] + sin(th) * t[k] / l) * sb);
    }
}

static int compare_dbl(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}

#define ANG_TOL 2e-5 /* degrees: float storage of the normals */

/* ---- angles -------------------------------------------------------------- */

static void test_identical(void **st)
{
    (void)st;
    rng r;
    rng_seed(&r, 1);
    timg a = t_new(13, 7, 1);
    for (int i = 0; i < 13 * 7 * 3; i++) a.rgb[i] = (float)rng_unit(&r);
    for (int i = 0; i < 13 * 7; i++) set_pair(&r, &a, &a, i, 0, 1, 1);
    compare_img va = view(&a);
    compare_stats s;
    assert_int_equal(compare_images(&va, &va, NULL, &s), 0);
    assert_int_equal(s.compared, 91);
    assert_int_equal(s.covered_a, 91);
    assert_int_equal(s.mismatch, 0);
    assert_true(s.angle_max == 0 && s.angle_mean == 0 && s.angle_p99 == 0);
    assert_int_equal(s.color_max, 0);
    assert_true(isinf(s.color_psnr) && s.color_psnr > 0);
    assert_int_equal(s.color_hist[0], 91);
    assert_int_equal(s.angle_max_x, 0); /* first pixel attaining the maximum 0 */
    t_free(&a);
}

static void test_known_angles(void **st)
{
    (void)st;
    enum { W = 20, H = 10, N = W * H };
    rng r;
    rng_seed(&r, 2);
    timg a = t_new(W, H, 1), b = t_new(W, H, 1);
    double th[N], sorted[N];
    for (int i = 0; i < N; i++) {
        th[i] = 0.003 * ((i * 37) % N + 1); /* 0.003 .. 0.6, distinct */
        /* arbitrary positive scales: direction is all that counts */
        set_pair(&r, &a, &b, i, th[i], 0.5 + 3 * rng_unit(&r), 1e-3 + 100 * rng_unit(&r));
        sorted[i] = th[i];
    }
    qsort(sorted, N, sizeof *sorted, compare_dbl);
    double sum = 0, sum2 = 0;
    long long over[COMPARE_NTHRESH] = {0};
    for (int i = 0; i < N; i++) {
        sum += th[i];
        sum2 += th[i] * th[i];
        for (int k = 0; k < COMPARE_NTHRESH; k++) over[k] += th[i] > compare_angle_thresh[k];
    }
    compare_img va = view(&a), vb = view(&b);
    compare_stats s;
    assert_int_equal(compare_images(&va, &vb, NULL, &s), 0);
    assert_int_equal(s.compared, N);
    assert_float_equal(s.angle_max, 0.6, ANG_TOL);
    assert_float_equal(s.angle_mean, sum / N, ANG_TOL);
    assert_float_equal(s.angle_rms, sqrt(sum2 / N), ANG_TOL);
    /* nearest rank: ceil(0.99 * 200) = 198th smallest, ceil(0.999 * 200) = 200th */
    assert_float_equal(s.angle_p99, sorted[197], ANG_TOL);
    assert_float_equal(s.angle_p999, sorted[199], ANG_TOL);
    for (int k = 0; k < COMPARE_NTHRESH; k++) assert_int_equal(s.angle_over[k], over[k]);
    assert_int_equal(over[1], N - 16); /* 0.003..0.048 are not over 0.05 */
    /* the maximum 0.6 = 0.003 * 200 sits where (i * 37) % 200 == 199 */
    int imax = -1;
    for (int i = 0; i < N; i++)
        if ((i * 37) % N == N - 1) imax = i;
    assert_int_equal(s.angle_max_x, imax % W);
    assert_int_equal(s.angle_max_y, imax / W);
    assert_int_equal(s.bad_normal, 0);
    t_free(&a);
    t_free(&b);
}

/* Percentile = v[ceil(p n) - 1] of the ascending values, checked by hand. */
static void rank_case(int n, int i99, int i999)
{
    rng r;
    rng_seed(&r, (uint64_t)n);
    timg a = t_new(n, 1, 0), b = t_new(n, 1, 0);
    int *perm = malloc(sizeof(int) * (size_t)n);
    for (int i = 0; i < n; i++) perm[i] = i;
    for (int i = n - 1; i > 0; i--) { /* shuffle so the order in the image is no help */
        int j = (int)rng_below(&r, (uint64_t)i + 1), t = perm[i];
        perm[i] = perm[j];
        perm[j] = t;
    }
    /* the k-th smallest angle (0-based) is 0.01 (k + 1) degrees */
    for (int i = 0; i < n; i++) set_pair(&r, &a, &b, i, 0.01 * (perm[i] + 1), 1, 1);
    compare_img va = view(&a), vb = view(&b);
    compare_stats s;
    assert_int_equal(compare_images(&va, &vb, NULL, &s), 0);
    assert_int_equal(s.compared, n);
    assert_float_equal(s.angle_p99, 0.01 * (i99 + 1), ANG_TOL);
    assert_float_equal(s.angle_p999, 0.01 * (i999 + 1), ANG_TOL);
    free(perm);
    t_free(&a);
    t_free(&b);
}

static void test_percentile_ranks(void **st)
{
    (void)st;
    rank_case(1, 0, 0);
    rank_case(2, 1, 1);
    rank_case(100, 98, 99);   /* ceil(99) = 99th smallest */
    rank_case(101, 99, 100);  /* ceil(99.99) = 100 */
    rank_case(1000, 989, 998);
    rank_case(1001, 990, 999); /* ceil(990.99) = 991, ceil(999.999) = 1000 */
    rank_case(5000, 4949, 4994);
}

/* Random sizes and many equal angles, against a sorted oracle. */
static void test_percentile_random(void **st)
{
    (void)st;
    rng r;
    rng_seed(&r, 77);
    int rounds = tu_iters(40, 10);
    for (int t = 0; t < rounds; t++) {
        int n = 1 + (int)rng_below(&r, 3000), levels = 1 + (int)rng_below(&r, 12);
        timg a = t_new(n, 1, 1), b = t_new(n, 1, 1);
        double *v = malloc(sizeof(double) * (size_t)n);
        for (int i = 0; i < n; i++) {
            v[i] = 0.25 * (double)rng_below(&r, (uint64_t)levels);
            set_pair(&r, &a, &b, i, v[i], 1, 1);
        }
        qsort(v, (size_t)n, sizeof *v, compare_dbl);
        compare_img va = view(&a), vb = view(&b);
        compare_stats s;
        assert_int_equal(compare_images(&va, &vb, NULL, &s), 0);
        int k99 = (99 * n + 99) / 100 - 1, k999 = (999 * n + 999) / 1000 - 1;
        assert_float_equal(s.angle_p99, v[k99], ANG_TOL);
        assert_float_equal(s.angle_p999, v[k999], ANG_TOL);
        assert_float_equal(s.angle_max, v[n - 1], ANG_TOL);
        free(v);
        t_free(&a);
        t_free(&b);
    }
}

/* Robust angle: tiny, right, opposite; zero and NaN normals. */
static void test_angle_extremes(void **st)
{
    (void)st;
    timg a = t_new(5, 1, 1), b = t_new(5, 1, 1);
    const double tiny = 1e-6; /* degrees: acos would lose it entirely */
    for (int i = 0; i < 5; i++) { a.n[i * 3] = 1; a.n[i * 3 + 2] = 0; }
    b.n[0] = 1; b.n[1] = (float)tan(tiny * M_PI / 180); b.n[2] = 0;
    b.n[3] = 0; b.n[4] = 2; b.n[5] = 0;        /* 90 */
    b.n[6] = -7; b.n[7] = 0; b.n[8] = 0;       /* 180 */
    b.n[9] = 0; b.n[10] = 0; b.n[11] = 0;      /* zero normal, still covered by A */
    a.n[12] = NAN;                             /* not finite */
    compare_img va = view(&a), vb = view(&b);
    compare_stats s;
    unsigned char ex[5] = {0, 1, 1, 1, 1};
    assert_int_equal(compare_images(&va, &vb, ex, &s), 0);
    assert_int_equal(s.compared, 1);
    assert_float_equal(s.angle_max, tiny, tiny * 1e-6);
    ex[0] = 1; ex[1] = 0;
    assert_int_equal(compare_images(&va, &vb, ex, &s), 0);
    assert_float_equal(s.angle_max, 90, 1e-12);
    ex[1] = 1; ex[2] = 0;
    assert_int_equal(compare_images(&va, &vb, ex, &s), 0);
    assert_true(s.angle_max == 180);
    assert_int_equal(s.bad_normal, 0);
    assert_int_equal(compare_images(&va, &vb, NULL, &s), 0);
    assert_int_equal(s.compared, 5);
    assert_int_equal(s.bad_normal, 2);
    assert_true(s.angle_max == 180);
    assert_int_equal(s.angle_max_x, 2); /* first of the three 180s */
    assert_float_equal(s.angle_mean, (tiny + 90 + 3 * 180) / 5, 1e-9);
    t_free(&a);
    t_free(&b);
}

/* ---- colour ------------------------------------------------------------- */

static void test_colour_steps(void **st)
{
    (void)st;
    enum { W = 16, H = 4, N = W * H };
    rng r;
    rng_seed(&r, 3);
    timg a = t_new(W, H, 1), b = t_new(W, H, 1);
    double sq = 0, sum = 0;
    int max = 0, over1 = 0;
    long long hist[256] = {0};
    for (int i = 0; i < N; i++) {
        int k[3], d[3] = {i % 5, (i * 3) % 7 - 3, 0}, worst = 0;
        for (int c = 0; c < 3; c++) {
            k[c] = 10 + (int)rng_below(&r, 236);
            a.rgb[i * 3 + c] = (float)(k[c] / 255.0);
            b.rgb[i * 3 + c] = (float)((k[c] + d[c]) / 255.0);
            sq += d[c] * d[c];
            if (abs(d[c]) > worst) worst = abs(d[c]);
        }
        sum += worst;
        max = worst > max ? worst : max;
        over1 += worst > 1;
        hist[worst]++;
    }
    compare_img va = view(&a), vb = view(&b);
    compare_stats s;
    assert_int_equal(compare_images(&va, &vb, NULL, &s), 0);
    assert_int_equal(max, 4);
    assert_int_equal(s.color_max, 4);
    assert_float_equal(s.color_mean, sum / N, 1e-12);
    assert_int_equal(s.color_over1, over1);
    assert_float_equal(s.color_psnr, 10 * log10(255.0 * 255.0 * 3 * N / sq), 1e-9);
    for (int d = 0; d < 256; d++) assert_int_equal(s.color_hist[d], hist[d]);
    assert_true(s.angle_max == 0);
    t_free(&a);
    t_free(&b);
}

/* Quantization: round half up after clamping; NaN is 255 steps off. */
static void test_colour_quantize(void **st)
{
    (void)st;
    timg a = t_new(4, 1, 1), b = t_new(4, 1, 1);
    float av[12] = {1.7f, -0.2f, 0.5f, 2.0f, 0.0f, 0.0f, 0.1f, 0.2f, 0.3f, 0.5f, 0.5f, 0.5f};
    float bv[12] = {1.0f, 0.0f, 0.5f, 1.0f, -5.0f, 0.5f / 255, 0.1f, 0.2f, 0.3f, 0.5f, NAN, 0.5f};
    memcpy(a.rgb, av, sizeof av);
    memcpy(b.rgb, bv, sizeof bv);
    /* pixel 1 B: 255 * float(0.5/255) lies within 1e-7 of the half; the
       expected step follows from its exact double value, rounded half up */
    double h = 255.0 * (double)(0.5f / 255);
    int expect1 = h >= 0.5 ? 1 : 0;
    compare_img va = view(&a), vb = view(&b);
    compare_stats s;
    unsigned char ex[4] = {0, 1, 1, 1};
    assert_int_equal(compare_images(&va, &vb, ex, &s), 0);
    assert_int_equal(s.color_max, 0); /* clamped to 255 and 0 */
    ex[0] = 1; ex[1] = 0;
    assert_int_equal(compare_images(&va, &vb, ex, &s), 0);
    assert_int_equal(s.color_max, expect1);
    ex[1] = 1; ex[3] = 0;
    assert_int_equal(compare_images(&va, &vb, ex, &s), 0);
    assert_int_equal(s.color_max, 255);
    assert_float_equal(s.color_psnr, 10 * log10(255.0 * 255.0 * 3 / (255.0 * 255.0)), 1e-12);
    t_free(&a);
    t_free(&b);
}

static void test_half_up(void **st)
{
    (void)st;
    /* 255 * 0.5 = 127.5 exactly: half up gives 128 (truncation 127) */
    timg a = t_new(1, 1, 1), b = t_new(1, 1, 1);
    a.rgb[0] = 0.5f;
    b.rgb[0] = 127.0f / 255;
    a.rgb[1] = 0.5f;
    b.rgb[1] = 0.5f;
    compare_img va = view(&a), vb = view(&b);
    compare_stats s;
    assert_int_equal(compare_images(&va, &vb, NULL, &s), 0);
    assert_int_equal(s.color_max, 1); /* 128 - 127; truncation would give 0 */
    t_free(&a);
    t_free(&b);
}

/* ---- coverage and exclusion --------------------------------------------- */

static void test_coverage(void **st)
{
    (void)st;
    enum { N = 32 };
    timg a = t_new(8, 4, 1), b = t_new(8, 4, 0); /* b: coverage from N */
    a.a[0] = a.a[1] = a.a[2] = 0;
    a.a[3] = 0.5f;        /* not over 0.5 */
    a.a[4] = NAN;
    a.a[5] = 0.5000001f;  /* over */
    for (int k = 0; k < 3; k++) b.n[0 * 3 + k] = b.n[6 * 3 + k] = b.n[7 * 3 + k] = 0;
    b.n[8 * 3 + 0] = 0; b.n[8 * 3 + 1] = -0.0f; b.n[8 * 3 + 2] = 0;
    b.n[9 * 3 + 0] = 1e-30f; b.n[9 * 3 + 2] = 0; /* tiny but nonzero: covered */
    a.n[9 * 3 + 0] = 1; a.n[9 * 3 + 2] = 0;
    compare_img va = view(&a), vb = view(&b);
    compare_stats s;
    assert_int_equal(compare_images(&va, &vb, NULL, &s), 0);
    assert_int_equal(s.covered_a, N - 5);
    assert_int_equal(s.covered_b, N - 4);
    assert_int_equal(s.compared, N - 8);
    assert_int_equal(s.only_a, 3);  /* 6 7 8 */
    assert_int_equal(s.only_b, 4);  /* 1 2 3 4 */
    assert_int_equal(s.mismatch, 7);
    assert_true(s.angle_max == 0);  /* the tiny normal has the right direction */
    assert_int_equal(s.bad_normal, 0);
    t_free(&a);
    t_free(&b);
}

static void test_exclude(void **st)
{
    (void)st;
    enum { W = 10, N = 100 };
    rng r;
    rng_seed(&r, 5);
    timg a = t_new(W, W, 1), b = t_new(W, W, 1);
    unsigned char ex[N] = {0};
    for (int i = 0; i < N; i++) set_pair(&r, &a, &b, i, 0.2, 1, 1);
    set_pair(&r, &a, &b, 5, 30, 1, 1);
    set_pair(&r, &a, &b, 17, 45, 1, 1);
    b.rgb[17 * 3] = 1; /* 255 steps off, but excluded */
    b.a[33] = 0;
    a.a[50] = b.a[50] = 0;
    a.a[51] = b.a[51] = 0;
    ex[5] = ex[17] = ex[33] = ex[50] = 1;
    compare_img va = view(&a), vb = view(&b);
    compare_stats s;
    assert_int_equal(compare_images(&va, &vb, ex, &s), 0);
    assert_int_equal(s.excluded, 3);
    assert_int_equal(s.excluded_both, 2);
    assert_float_equal(s.excluded_angle_max, 45, ANG_TOL);
    assert_int_equal(s.compared, N - 5);
    assert_int_equal(s.mismatch, 0);
    assert_float_equal(s.angle_max, 0.2, ANG_TOL);
    assert_int_equal(s.color_max, 0);
    assert_int_equal(s.covered_a, N - 5);
    /* without the mask the same pixels count */
    assert_int_equal(compare_images(&va, &vb, NULL, &s), 0);
    assert_int_equal(s.compared, N - 3);
    assert_int_equal(s.mismatch, 1);
    assert_float_equal(s.angle_max, 45, ANG_TOL);
    assert_int_equal(s.color_max, 255);
    assert_int_equal(s.excluded, 0);
    t_free(&a);
    t_free(&b);
}

static void test_sizes(void **st)
{
    (void)st;
    timg a = t_new(4, 3, 1), b = t_new(3, 4, 1);
    compare_img va = view(&a), vb = view(&b);
    compare_stats s;
    unsigned char rgb[36];
    assert_int_equal(compare_images(&va, &vb, NULL, &s), -1);
    heatmap_scale five = {0, 0, 5}, zero = {0, 0, 0}, inverted = {1, 1, 0.5};
    assert_int_equal(compare_diff_image(&va, &vb, NULL, &five, rgb), -1);
    assert_int_equal(compare_diff_image(&va, &va, NULL, &zero, rgb), -1);
    assert_int_equal(compare_diff_image(&va, &va, NULL, &inverted, rgb), -1);
    t_free(&a);
    t_free(&b);
}

/* ---- printing and limits ------------------------------------------------ */

static void test_print(void **st)
{
    (void)st;
    rng r;
    rng_seed(&r, 6);
    timg a = t_new(6, 5, 1), b = t_new(6, 5, 1);
    for (int i = 0; i < 30; i++) set_pair(&r, &a, &b, i, 0.1 * i, 1, 1);
    b.rgb[4] = 3.0f / 255;
    a.a[7] = 0;
    compare_img va = view(&a), vb = view(&b);
    compare_stats s;
    assert_int_equal(compare_images(&va, &vb, NULL, &s), 0);
    FILE *f = tmpfile();
    compare_print(f, &s, "cmp.");
    rewind(f);
    char line[512], names[COMPARE_MAXLINES][64];
    int n = 0, hash_col = -1, val_end = -1;
    while (fgets(line, sizeof line, f)) {
        char name[64], value[64];
        int end;
        assert_true(n < COMPARE_MAXLINES);
        assert_int_equal(sscanf(line, "%63s %63s%n", name, value, &end), 2);
        assert_true(strncmp(name, "cmp.", 4) == 0);
        const char *h = strstr(line, "  # ");
        assert_non_null(h);
        assert_true(strlen(h) > 5); /* a description follows */
        if (hash_col < 0) { hash_col = (int)(h - line); val_end = end; }
        assert_int_equal((int)(h - line), hash_col); /* aligned */
        assert_int_equal(end, val_end);              /* values right-aligned */
        for (int k = 0; k < n; k++) assert_string_not_equal(names[k], name);
        strcpy(names[n++], name);
        double v = strcmp(value, "inf") ? strtod(value, NULL) : INFINITY;
        if (!strcmp(name, "cmp.pixels.compared")) assert_true(v == (double)s.compared);
        if (!strcmp(name, "cmp.coverage.mismatch")) assert_true(v == 1);
        if (!strcmp(name, "cmp.color.max")) assert_true(v == 3);
        if (!strcmp(name, "cmp.angle.max")) assert_float_equal(v, s.angle_max, 1e-5 * s.angle_max);
        if (!strcmp(name, "cmp.angle.p99")) assert_float_equal(v, s.angle_p99, 1e-5 * s.angle_p99);
        if (!strcmp(name, "cmp.angle.over_0.05")) assert_true(v == (double)s.angle_over[1]);
    }
    fclose(f);
    compare_line lines[COMPARE_MAXLINES];
    assert_int_equal(compare_stat_lines(&s, lines), n);
    assert_true(n >= 25);
    t_free(&a);
    t_free(&b);
}

static void test_check(void **st)
{
    (void)st;
    compare_stats s;
    memset(&s, 0, sizeof s);
    s.angle_max = 0.5;
    s.color_max = 3;
    s.mismatch = 2;
    FILE *f = tmpfile();
    compare_limits none = COMPARE_NO_LIMITS;
    assert_int_equal(compare_check(&s, &none, f), 0);
    compare_limits eq = {0.5, 3, 2}; /* equal is within */
    assert_int_equal(compare_check(&s, &eq, f), 0);
    assert_int_equal(ftell(f), 0);
    compare_limits lo = {0.4, 3, -1};
    assert_int_equal(compare_check(&s, &lo, f), 1);
    compare_limits lo2 = {-1, 2, 1};
    assert_int_equal(compare_check(&s, &lo2, f), 1);
    rewind(f);
    char l1[200], l2[200], l3[200];
    assert_non_null(fgets(l1, sizeof l1, f));
    assert_non_null(fgets(l2, sizeof l2, f));
    assert_non_null(fgets(l3, sizeof l3, f));
    assert_null(fgets(l1, sizeof l1, f)); /* nothing more */
    assert_non_null(strstr(l1, "angle.max 0.5 exceeds --max-angle 0.4"));
    assert_non_null(strstr(l2, "color.max 3 exceeds --max-color 2"));
    assert_non_null(strstr(l3, "coverage.mismatch 2 exceeds --max-mismatch 1"));
    fclose(f);
}

/* ---- colour maps and the difference image -------------------------------- */

static void rgb_is(const unsigned char *c, int r, int g, int b)
{
    if (c[0] != r || c[1] != g || c[2] != b)
        fail_msg("got (%d,%d,%d), want (%d,%d,%d)", c[0], c[1], c[2], r, g, b);
}

static void test_heatmap(void **st)
{
    (void)st;
    unsigned char c[3];
    heatmap_heat(0, c); rgb_is(c, 0, 0, 0);
    heatmap_heat(0.2, c); rgb_is(c, 0, 0, 255);
    heatmap_heat(0.4, c); rgb_is(c, 0, 255, 0);
    heatmap_heat(0.6, c); rgb_is(c, 255, 255, 0);
    heatmap_heat(0.8, c); rgb_is(c, 255, 0, 0);
    heatmap_heat(1, c); rgb_is(c, 255, 255, 255);
    heatmap_heat(0.125, c); rgb_is(c, 0, 0, 159);     /* 255 * 0.625 = 159.375 */
    heatmap_heat(0.5, c); rgb_is(c, 128, 255, 0);     /* 127.5 rounds up */
    heatmap_heat(0.875, c); rgb_is(c, 255, 96, 96);   /* 95.625 */
    heatmap_heat(-3, c); rgb_is(c, 0, 0, 0);
    heatmap_heat(7, c); rgb_is(c, 255, 255, 255);
    heatmap_heat(NAN, c); rgb_is(c, 255, 255, 255);
    heatmap_diverge(-1, c); rgb_is(c, 0, 0, 255);
    heatmap_diverge(0, c); rgb_is(c, 255, 255, 255);
    heatmap_diverge(1, c); rgb_is(c, 255, 0, 0);
    heatmap_diverge(-0.5, c); rgb_is(c, 128, 128, 255);
    heatmap_diverge(0.5, c); rgb_is(c, 255, 128, 128);
    heatmap_diverge(-9, c); rgb_is(c, 0, 0, 255);
    heatmap_diverge(NAN, c); rgb_is(c, 255, 255, 255);
    heatmap_sign(1e-3, 1e-6, c); rgb_is(c, HEATMAP_POSITIVE);
    heatmap_sign(-1e-3, 1e-6, c); rgb_is(c, HEATMAP_NEGATIVE);
    heatmap_sign(1e-7, 1e-6, c); rgb_is(c, HEATMAP_ZERO);
    heatmap_sign(-1e-6, 1e-6, c); rgb_is(c, HEATMAP_ZERO);
    heatmap_sign(NAN, 0, c); rgb_is(c, HEATMAP_ZERO);
}

static void test_diff_image(void **st)
{
    (void)st;
    rng r;
    rng_seed(&r, 8);
    timg a = t_new(8, 1, 1), b = t_new(8, 1, 1);
    const double deg[6] = {0, 1, 2, 5, 40, 0.5};
    for (int i = 0; i < 6; i++) set_pair(&r, &a, &b, i, deg[i], 1, 1);
    a.a[6] = 0;            /* only b */
    a.a[7] = b.a[7] = 0;   /* background */
    unsigned char ex[8] = {0, 0, 0, 0, 0, 1, 0, 0}, px[24];
    compare_img va = view(&a), vb = view(&b);
    heatmap_scale lin5 = {0, 0, 5}, lin10 = {0, 0, 10}, lin8 = {0, 0, 8};
    assert_int_equal(compare_diff_image(&va, &vb, ex, &lin5, px), 0);
    rgb_is(px + 0, 0, 0, 0);        /* 0 deg: black */
    rgb_is(px + 3, 0, 0, 255);      /* 1/5: blue */
    rgb_is(px + 6, 0, 255, 0);      /* 2/5: green */
    rgb_is(px + 9, 255, 255, 255);  /* at the scale: white */
    rgb_is(px + 12, 255, 255, 255); /* beyond: saturates */
    rgb_is(px + 15, HEATMAP_EXCLUDED);
    rgb_is(px + 18, HEATMAP_MISMATCH);
    rgb_is(px + 21, HEATMAP_BACKGROUND);
    assert_int_equal(compare_diff_image(&va, &vb, NULL, &lin10, px), 0);
    assert_int_equal(compare_diff_image(&va, &vb, NULL, &lin8, px), 0);
    rgb_is(px + 9, 255, 223, 0);    /* 5/8: yellow to red, 255 - 31.875 */
    rgb_is(px + 15, 0, 0, 80);      /* 0.5/8 = 0.0625: blue 255 * 0.3125 = 79.69 */
    /* the default log scale: a decade per stop from 1e-4 to 10 degrees */
    heatmap_scale lg;
    assert_int_equal(heatmap_scale_parse("log", &lg), 0);
    assert_int_equal(compare_diff_image(&va, &vb, NULL, &lg, px), 0);
    rgb_is(px + 0, 0, 0, 0);        /* 0 deg: black */
    rgb_is(px + 3, 255, 0, 0);      /* 1 deg: red */
    rgb_is(px + 12, 255, 255, 255); /* 40 deg: white */
    rgb_is(px + 15, 255, 77, 0);    /* 0.5 deg: t = log10(5000)/5 = 0.7398, 255 (1 - 0.699) = 76.76 */
    t_free(&a);
    t_free(&b);
}

/* Scale parsing, and the legend strip: below the image, as wide as it
 * needs, with the colour bar's colours in it. */
static void test_scale_legend(void **st)
{
    (void)st;
    heatmap_scale s;
    assert_int_equal(heatmap_scale_parse("log:0.01:100", &s), 0);
    assert_true(s.log && s.lo == 0.01 && s.hi == 100);
    assert_float_equal(heatmap_scale_t(&s, 1), 0.5, 1e-12);
    assert_float_equal(heatmap_scale_t(&s, 0.001), 0, 0);
    assert_float_equal(heatmap_scale_t(&s, NAN), 1, 0);
    assert_int_equal(heatmap_scale_parse("2.5", &s), 0);
    assert_true(!s.log && s.hi == 2.5);
    assert_float_equal(heatmap_scale_t(&s, 1), 0.4, 1e-12);
    static const char *const bad[] = {"0", "-1", "x", "log:", "log:1", "log:1:1", "log:0:1", "log:2:1", "1e999", "5deg"};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++)
        TU_CHECK(heatmap_scale_parse(bad[k], &s) == -1, "scale '%s' accepted", bad[k]);
    char txt[64];
    heatmap_scale_parse("log", &s);
    heatmap_scale_text(&s, txt, sizeof txt);
    assert_string_equal(txt, "log 0.0001 to 10");

    int w = 40, h = 10;
    unsigned char *img = malloc((size_t)w * h * 3), *out = NULL;
    for (int i = 0; i < w * h * 3; i++) img[i] = (unsigned char)(i * 7);
    heatmap_legend lg;
    char title[128];
    compare_diff_legend(&s, 1, &lg, title, sizeof title);
    assert_non_null(strstr(title, "log 0.0001 to 10"));
    assert_int_equal(lg.nkeys, 3);
    int ow, oh;
    assert_int_equal(heatmap_legend_draw(img, w, h, &lg, &out, &ow, &oh), 0);
    assert_true(ow > w && oh > h + 20); /* a 40-pixel image gets a wider strip */
    for (int y = 0; y < h; y++) assert_memory_equal(out + (size_t)y * ow * 3, img + (size_t)y * w * 3, (size_t)w * 3);
    int seen_red = 0, seen_key = 0;
    for (int i = w * h; i < ow * oh; i++) {
        const unsigned char *p = out + 3 * (size_t)i;
        seen_red |= p[0] == 255 && p[1] == 0 && p[2] == 0;
        seen_key |= p[0] == 255 && p[1] == 0 && p[2] == 255;
    }
    assert_true(seen_red && seen_key);
    free(out);
    free(img);
}

/* ---- through EXR files and the command ---------------------------------- */


/* Writes t as an EXR with the channels named (nch of R G B A N.X N.Y N.Z,
 * in the order given, a channel missing when its name is NULL). */
static void write_exr(const char *path, const timg *t, const char *const names[7])
{
    const char *use[7];
    int src[7], nch = 0;
    for (int k = 0; k < 7; k++)
        if (names[k]) { use[nch] = names[k]; src[nch++] = k; }
    size_t n = (size_t)t->w * t->h;
    float *px = malloc(n * (size_t)nch * sizeof(float));
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < nch; c++) {
            int k = src[c];
            px[i * nch + c] = k < 3 ? t->rgb[i * 3 + k] : k == 3 ? (t->a ? t->a[i] : 1) : t->n[i * 3 + k - 4];
        }
    assert_int_equal(image_write_exr(path, t->w, t->h, nch, use, px), 0);
    free(px);
}

static const char *const all_ch[7] = {"R", "G", "B", "A", "N.X", "N.Y", "N.Z"};

/* cli_compare with its output captured (tu_cap()->out, ->err). */
static int run_cmd(int argc, const char **argv)
{
    tu_capture_begin();
    int rc = cli_compare(argc, (char **)argv);
    tu_capture_end();
    return rc;
}

/* The value printed for name in the captured output. */
static double out_value(const char *name)
{
    const char *p = tu_cap()->out;
    size_t n = strlen(name);
    while (p && *p) {
        if (!strncmp(p, name, n) && p[n] == ' ') return strtod(p + n, NULL);
        p = strchr(p, '\n');
        if (p) p++;
    }
    fail_msg("no line %s in output", name);
    return 0;
}

static void test_command(void **st)
{
    (void)st;
    rng r;
    rng_seed(&r, 9);
    timg a = t_new(12, 9, 1), b = t_new(12, 9, 1);
    for (int i = 0; i < 12 * 9; i++) {
        set_pair(&r, &a, &b, i, i == 40 ? 3.0 : 0.25, 1, 1);
        for (int c = 0; c < 3; c++) a.rgb[i * 3 + c] = b.rgb[i * 3 + c] = (float)(i % 200) / 255;
    }
    b.rgb[10 * 3 + 1] = (float)(10 + 6) / 255;
    b.a[3] = 0;
    const char *pa = tu_path("a.exr"), *pb = tu_path("b.exr");
    write_exr(pa, &a, all_ch);
    write_exr(pb, &b, all_ch);
    /* the in-memory answer */
    compare_img va = view(&a), vb = view(&b);
    compare_stats s;
    assert_int_equal(compare_images(&va, &vb, NULL, &s), 0);

    const char *diff = tu_path("d.png");
    const char *av[] = {pa, pb, "--diff", diff};
    assert_int_equal(run_cmd(4, av), 0);
    assert_string_equal(tu_cap()->err, "");
    assert_true(out_value("pixels.compared") == 12 * 9 - 1);
    assert_true(out_value("coverage.only_a") == 1);
    assert_float_equal(out_value("angle.max"), 3.0, 1e-4);
    assert_float_equal(out_value("angle.mean"), s.angle_mean, 1e-5);
    assert_true(out_value("color.max") == 6);
    assert_true(out_value("angle.max_x") == 40 % 12 && out_value("angle.max_y") == 40 / 12);
    /* the PNG holds exactly the difference image (default scale), its
     * legend below */
    unsigned char *want = malloc(12 * 9 * 3);
    heatmap_scale sc;
    heatmap_scale_parse(HEATMAP_SCALE_DEFAULT, &sc);
    assert_int_equal(compare_diff_image(&va, &vb, NULL, &sc, want), 0);
    int w, h;
    float *got;
    assert_int_equal(image_read_rgb_float(diff, &w, &h, &got), 0);
    assert_true(w >= 12 && h > 9);
    for (int y = 0; y < 9; y++)
        for (int i = 0; i < 12 * 3; i++) assert_int_equal(lround(got[y * w * 3 + i] * 255), want[y * 36 + i]);
    free(got);
    remove(diff);

    /* --diff-scale changes the picture */
    const char *as[] = {pa, pb, "--diff", diff, "--diff-scale", "0.5"};
    assert_int_equal(run_cmd(6, as), 0);
    heatmap_scale half = {0, 0, 0.5};
    assert_int_equal(compare_diff_image(&va, &vb, NULL, &half, want), 0);
    assert_int_equal(image_read_rgb_float(diff, &w, &h, &got), 0);
    for (int y = 0; y < 9; y++)
        for (int i = 0; i < 12 * 3; i++) assert_int_equal(lround(got[y * w * 3 + i] * 255), want[y * 36 + i]);
    free(got);
    remove(diff);
    free(want);

    /* thresholds: equal passes, below fails with exit 1 and names the limit */
    const char *t1[] = {pa, pb, "--max-angle", "3.01", "--max-color", "6", "--max-mismatch", "1"};
    assert_int_equal(run_cmd(8, t1), 0);
    const char *t2[] = {pa, pb, "--max-angle", "2.9"};
    assert_int_equal(run_cmd(4, t2), 1);
    tu_one_line(tu_cap()->err, "--max-angle 2.9");
    const char *t3[] = {pa, pb, "--max-color=5"};
    assert_int_equal(run_cmd(3, t3), 1);
    tu_one_line(tu_cap()->err, "--max-color 5");
    const char *t4[] = {pa, pb, "--max-mismatch", "0", "--diff", diff};
    assert_int_equal(run_cmd(6, t4), 1);
    tu_one_line(tu_cap()->err, "--max-mismatch 0");
    assert_int_equal(access(diff, F_OK), 0); /* the picture is still written */
    remove(diff);

    /* no A channel: coverage from N */
    static const char *const no_a[7] = {"R", "G", "B", NULL, "N.X", "N.Y", "N.Z"};
    const char *pn = tu_path("noa.exr");
    write_exr(pn, &b, no_a);
    const char *t5[] = {pa, pn};
    assert_int_equal(run_cmd(2, t5), 0);
    assert_true(out_value("coverage.mismatch") == 0);
    remove(pn);
    remove(pa);
    remove(pb);
    assert_int_equal(tu_scratch_entries(), 0);
    t_free(&a);
    t_free(&b);
}

static void test_command_errors(void **st)
{
    (void)st;
    timg a = t_new(4, 4, 1), c = t_new(4, 5, 1);
    const char *pa = tu_path("a.exr"), *pc = tu_path("c.exr"), *pm = tu_path("m.exr");
    write_exr(pa, &a, all_ch);
    write_exr(pc, &c, all_ch);
    static const char *const no_ny[7] = {"R", "G", "B", "A", "N.X", NULL, "N.Z"};
    write_exr(pm, &a, no_ny);
    const char *diff = tu_path("d.png");
    char nodir[600];
    snprintf(nodir, sizeof nodir, "%s/nosuch/d.png", tu_scratch_dir());
    struct {
        int argc;
        const char *argv[6];
        const char *msg;
    } cases[] = {
        {4, {pa, pc, "--diff", diff}, "is 4x4 but"},
        {4, {pa, pm, "--diff", diff}, "has no channel N.Y"},
        {4, {tu_path("none.exr"), pa, "--diff", diff}, "cannot read"},
        {1, {pa}, "needs two images"},
        {3, {pa, pa, pa}, "too many arguments"},
        {4, {pa, pa, "--max-angle", "-1"}, "--max-angle"},
        {4, {pa, pa, "--max-angle", "abc"}, "--max-angle"},
        {4, {pa, pa, "--max-color", "2.5"}, "--max-color"},
        {4, {pa, pa, "--max-color", "256"}, "--max-color"},
        {4, {pa, pa, "--diff-scale", "0"}, "--diff-scale"},
        {4, {pa, pa, "--max-mismatch", "-3"}, "--max-mismatch"},
        {3, {pa, pa, "--bogus"}, "unknown option"},
        {3, {pa, pa, "--diff"}, "needs a value"},
        {4, {pa, pa, "--diff", nodir}, "cannot write"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        int rc = run_cmd(cases[k].argc, cases[k].argv);
        if (rc != 2) fail_msg("case %zu: exit %d, wanted 2", k, rc);
        tu_one_line(tu_cap()->err, cases[k].msg);
        assert_string_equal(tu_cap()->out, "");
        assert_int_equal(access(diff, F_OK), -1);
        assert_int_equal(tu_scratch_entries(), 3); /* the three inputs, nothing else */
    }
    const char *help[] = {"--help"};
    assert_int_equal(run_cmd(1, help), 0);
    assert_non_null(strstr(tu_cap()->out, "usage: pnsim compare"));
    t_free(&a);
    t_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_identical),       cmocka_unit_test(test_known_angles),
        cmocka_unit_test(test_percentile_ranks), cmocka_unit_test(test_percentile_random),
        cmocka_unit_test(test_angle_extremes),
        cmocka_unit_test(test_colour_steps),    cmocka_unit_test(test_colour_quantize),
        cmocka_unit_test(test_half_up),         cmocka_unit_test(test_coverage),
        cmocka_unit_test(test_exclude),         cmocka_unit_test(test_sizes),
        cmocka_unit_test(test_print),           cmocka_unit_test(test_check),
        cmocka_unit_test(test_heatmap),         cmocka_unit_test(test_diff_image),
        cmocka_unit_test(test_scale_legend),
        cmocka_unit_test(test_command),         cmocka_unit_test(test_command_errors),
    };
    return cmocka_run_group_tests(tests, tu_scratch_setup, tu_scratch_teardown);
}
