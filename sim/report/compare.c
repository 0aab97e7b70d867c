#include "report/compare.h"
#include "report/heatmap.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

const double compare_angle_thresh[COMPARE_NTHRESH] = {0.01, 0.05, 0.1, 1.0};

enum { PX_NONE, PX_BOTH, PX_ONLY_A, PX_ONLY_B };

static double chv(const compare_img *m, int c, size_t i)
{
    return m->ch[c].p[i * (size_t)m->ch[c].stride];
}

static int covered(const compare_img *m, size_t i)
{
    if (m->ch[COMPARE_A].p) return chv(m, COMPARE_A, i) > 0.5; /* NaN: not covered */
    return chv(m, COMPARE_NX, i) != 0 || chv(m, COMPARE_NY, i) != 0 || chv(m, COMPARE_NZ, i) != 0;
}

static int classify(const compare_img *a, const compare_img *b, size_t i)
{
    int ca = covered(a, i), cb = covered(b, i);
    return ca && cb ? PX_BOTH : ca ? PX_ONLY_A : cb ? PX_ONLY_B : PX_NONE;
}

/* Unit normal of pixel i, or 0 if it is zero or not finite. */
static int unit_normal(const compare_img *m, size_t i, double n[3])
{
    for (int k = 0; k < 3; k++) n[k] = chv(m, COMPARE_NX + k, i);
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 0) || !isfinite(len)) return 0;
    for (int k = 0; k < 3; k++) n[k] /= len;
    return 1;
}

/* Angle in degrees; 180 and *bad = 1 when a normal is unusable. */
static double px_angle(const compare_img *a, const compare_img *b, size_t i, int *bad)
{
    double u[3], v[3];
    *bad = !unit_normal(a, i, u) || !unit_normal(b, i, v);
    if (*bad) return 180.0;
    double cx = u[1] * v[2] - u[2] * v[1];
    double cy = u[2] * v[0] - u[0] * v[2];
    double cz = u[0] * v[1] - u[1] * v[0];
    double dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    return atan2(sqrt(cx * cx + cy * cy + cz * cz), dot) * (180.0 / M_PI);
}

/* 8-bit quantization; -1 for NaN. */
static int q8(double v)
{
    if (isnan(v)) return -1;
    if (v <= 0) return 0;
    if (v >= 1) return 255;
    return (int)floor(255.0 * v + 0.5);
}

/* Per-pixel colour difference (max over channels) and its squared sum. */
static int px_color(const compare_img *a, const compare_img *b, size_t i, double *sq)
{
    int worst = 0;
    *sq = 0;
    for (int c = COMPARE_R; c <= COMPARE_B; c++) {
        int qa = q8(chv(a, c, i)), qb = q8(chv(b, c, i));
        int d = (qa < 0 || qb < 0) ? 255 : abs(qa - qb);
        *sq += (double)d * d;
        if (d > worst) worst = d;
    }
    return worst;
}

/* The k-th smallest of v[0..n-1] (0-based), partially reordering v:
 * Hoare/Wirth selection, linear on average and balanced on runs of equal
 * values (identical images give all zeros).  Afterwards v[k+1..] >= v[k]. */
static double select_kth(double *v, long long n, long long k)
{
    long long l = 0, r = n - 1;
    while (l < r) {
        double x = v[k];
        long long i = l, j = r;
        do {
            while (v[i] < x) i++;
            while (x < v[j]) j--;
            if (i <= j) {
                double t = v[i];
                v[i++] = v[j];
                v[j--] = t;
            }
        } while (i <= j);
        if (j < k) l = i;
        if (k < i) r = j;
    }
    return v[k];
}

/* Nearest rank: P = the ceil(num/den * n)-th smallest, n >= 1. */
static long long rank_index(long long n, long long num, long long den)
{
    long long k = (num * n + den - 1) / den;
    return k < 1 ? 0 : k - 1;
}

int compare_images(const compare_img *a, const compare_img *b, const unsigned char *exclude, compare_stats *st)
{
    memset(st, 0, sizeof *st);
    st->angle_max_x = st->angle_max_y = -1;
    st->color_psnr = INFINITY;
    if (a->w != b->w || a->h != b->h || a->w < 1 || a->h < 1) return -1;
    st->w = a->w;
    st->h = a->h;
    size_t n = (size_t)a->w * (size_t)a->h;
    double *ang = malloc(n * sizeof *ang);
    if (!ang) return -1;
    double sum = 0, sum2 = 0, csum = 0, csq = 0;
    long long m = 0;
    for (size_t i = 0; i < n; i++) {
        int cls = classify(a, b, i);
        if (cls == PX_NONE) continue;
        if (exclude && exclude[i]) {
            st->excluded++;
            if (cls == PX_BOTH) {
                int bad;
                double t = px_angle(a, b, i, &bad);
                if (st->excluded_both++ == 0 || t > st->excluded_angle_max) st->excluded_angle_max = t;
            }
            continue;
        }
        if (cls != PX_ONLY_B) st->covered_a++;
        if (cls != PX_ONLY_A) st->covered_b++;
        if (cls == PX_ONLY_A) { st->mismatch++; st->only_a++; continue; }
        if (cls == PX_ONLY_B) { st->mismatch++; st->only_b++; continue; }
        int bad;
        double t = px_angle(a, b, i, &bad);
        st->bad_normal += bad;
        if (m == 0 || t > st->angle_max) {
            st->angle_max = t;
            st->angle_max_x = (int)(i % (size_t)a->w);
            st->angle_max_y = (int)(i / (size_t)a->w);
        }
        for (int k = 0; k < COMPARE_NTHRESH; k++) st->angle_over[k] += t > compare_angle_thresh[k];
        sum += t;
        sum2 += t * t;
        ang[m++] = t;
        double sq;
        int d = px_color(a, b, i, &sq);
        st->color_hist[d]++;
        st->color_over1 += d > 1;
        if (d > st->color_max) st->color_max = d;
        csum += d;
        csq += sq;
    }
    st->compared = m;
    if (m > 0) {
        st->angle_mean = sum / (double)m;
        st->angle_rms = sqrt(sum2 / (double)m);
        long long k99 = rank_index(m, 99, 100), k999 = rank_index(m, 999, 1000);
        st->angle_p99 = select_kth(ang, m, k99);
        /* v[k99+1..] now holds the larger values: select within them */
        st->angle_p999 = k999 == k99 ? st->angle_p99
                                     : select_kth(ang + k99 + 1, m - k99 - 1, k999 - k99 - 1);
        st->color_mean = csum / (double)m;
        if (csq > 0) st->color_psnr = 10.0 * log10(255.0 * 255.0 * 3.0 * (double)m / csq);
    }
    free(ang);
    return 0;
}

int compare_diff_image(const compare_img *a, const compare_img *b, const unsigned char *exclude,
                       const heatmap_scale *sc, unsigned char *rgb)
{
    static const unsigned char bg[3] = {HEATMAP_BACKGROUND}, mis[3] = {HEATMAP_MISMATCH},
                               exc[3] = {HEATMAP_EXCLUDED};
    if (a->w != b->w || a->h != b->h || !(sc->hi > 0) || (sc->log && !(sc->lo > 0 && sc->hi > sc->lo))) return -1;
    size_t n = (size_t)a->w * (size_t)a->h;
    for (size_t i = 0; i < n; i++) {
        unsigned char *o = rgb + 3 * i;
        int cls = classify(a, b, i);
        if (cls == PX_NONE) memcpy(o, bg, 3);
        else if (exclude && exclude[i]) memcpy(o, exc, 3);
        else if (cls != PX_BOTH) memcpy(o, mis, 3);
        else {
            int bad;
            heatmap_heat(heatmap_scale_t(sc, px_angle(a, b, i, &bad)), o);
        }
    }
    return 0;
}

void compare_diff_legend(const heatmap_scale *sc, int with_excluded, heatmap_legend *lg, char *title, size_t tn)
{
    char range[64];
    heatmap_scale_text(sc, range, sizeof range);
    snprintf(title, tn, "normal angle between the images, degrees (%s)", range);
    *lg = (heatmap_legend){.title = title, .bar = sc, .nkeys = 2,
                           .key = {"covered in one only", "in neither", "excluded"},
                           .keyrgb = {{HEATMAP_MISMATCH}, {HEATMAP_BACKGROUND}, {HEATMAP_EXCLUDED}}};
    if (with_excluded) lg->nkeys = 3;
}

const char *compare_from_image(const image_f *img, compare_img *c)
{
    static const char *const names[COMPARE_NCH] = {"R", "G", "B", "N.X", "N.Y", "N.Z", "A"};
    memset(c, 0, sizeof *c);
    c->w = img->w;
    c->h = img->h;
    for (int k = 0; k < COMPARE_NCH; k++) {
        int idx = image_channel(img, names[k]);
        if (idx < 0) {
            if (k == COMPARE_A) continue;
            return names[k];
        }
        c->ch[k].p = img->px + idx;
        c->ch[k].stride = img->nch;
    }
    return NULL;
}

/* ---- statistics as lines ------------------------------------------------ */

static void line_i(compare_line *l, const char *name, long long v, const char *desc)
{
    snprintf(l->name, sizeof l->name, "%s", name);
    snprintf(l->value, sizeof l->value, "%lld", v);
    l->num = (double)v;
    l->desc = desc;
}

static void line_d(compare_line *l, const char *name, double v, const char *desc)
{
    snprintf(l->name, sizeof l->name, "%s", name);
    snprintf(l->value, sizeof l->value, "%.6g", v);
    l->num = v;
    l->desc = desc;
}

int compare_stat_lines(const compare_stats *st, compare_line *out)
{
    static const char *const over_desc[COMPARE_NTHRESH] = {
        "compared pixels with angle > 0.01 deg", "compared pixels with angle > 0.05 deg",
        "compared pixels with angle > 0.1 deg", "compared pixels with angle > 1 deg"};
    compare_line *l = out;
    line_i(l++, "image.width", st->w, "pixels per row");
    line_i(l++, "image.height", st->h, "rows");
    line_i(l++, "pixels.covered_a", st->covered_a, "covered in A (A > 0.5, or N nonzero), not excluded");
    line_i(l++, "pixels.covered_b", st->covered_b, "covered in B, not excluded");
    line_i(l++, "pixels.compared", st->compared, "covered in both, not excluded: the statistics below");
    line_i(l++, "pixels.excluded", st->excluded, "excluded by the caller's mask, covered in at least one");
    line_i(l++, "pixels.excluded_both", st->excluded_both, "excluded, covered in both");
    line_i(l++, "coverage.mismatch", st->mismatch, "covered in exactly one, not excluded");
    line_i(l++, "coverage.only_a", st->only_a, "covered in A only");
    line_i(l++, "coverage.only_b", st->only_b, "covered in B only");
    line_d(l++, "angle.max", st->angle_max, "normal angle error, degrees: maximum");
    line_i(l++, "angle.max_x", st->angle_max_x, "column of the first maximum (-1: none)");
    line_i(l++, "angle.max_y", st->angle_max_y, "row of the first maximum (0 = top)");
    line_d(l++, "angle.mean", st->angle_mean, "mean, degrees");
    line_d(l++, "angle.rms", st->angle_rms, "root mean square, degrees");
    line_d(l++, "angle.p99", st->angle_p99, "99th percentile (nearest rank), degrees");
    line_d(l++, "angle.p99_9", st->angle_p999, "99.9th percentile (nearest rank), degrees");
    for (int k = 0; k < COMPARE_NTHRESH; k++) {
        char name[40];
        snprintf(name, sizeof name, "angle.over_%g", compare_angle_thresh[k]);
        line_i(l++, name, st->angle_over[k], over_desc[k]);
    }
    line_i(l++, "angle.bad_normal", st->bad_normal, "compared pixels with a zero or non-finite normal (180 deg)");
    line_d(l++, "angle.excluded_max", st->excluded_angle_max, "maximum angle over excluded pixels covered in both");
    line_i(l++, "color.max", st->color_max, "colour difference, 8-bit steps (max over R,G,B): maximum");
    line_d(l++, "color.mean", st->color_mean, "mean, 8-bit steps");
    line_d(l++, "color.psnr_db", st->color_psnr, "PSNR of the 8-bit values over R,G,B, dB (inf: equal)");
    line_i(l++, "color.over_1", st->color_over1, "compared pixels more than 1 step apart");
    line_d(l++, "color.over_1_frac", st->compared ? (double)st->color_over1 / (double)st->compared : 0,
           "fraction of compared pixels more than 1 step apart");
    return (int)(l - out);
}

void compare_print(FILE *f, const compare_stats *st, const char *prefix)
{
    compare_line lines[COMPARE_MAXLINES];
    int n = compare_stat_lines(st, lines);
    int nw = 0, vw = 0;
    size_t pl = strlen(prefix);
    for (int i = 0; i < n; i++) {
        int a = (int)(pl + strlen(lines[i].name)), b = (int)strlen(lines[i].value);
        if (a > nw) nw = a;
        if (b > vw) vw = b;
    }
    for (int i = 0; i < n; i++)
        fprintf(f, "%s%-*s %*s  # %s\n", prefix, nw - (int)pl, lines[i].name, vw, lines[i].value,
                lines[i].desc);
}

int compare_check(const compare_stats *st, const compare_limits *lim, FILE *err)
{
    int fail = 0;
    if (lim->max_angle >= 0 && st->angle_max > lim->max_angle) {
        fprintf(err, "pnsim: compare: angle.max %.6g exceeds --max-angle %g\n", st->angle_max, lim->max_angle);
        fail = 1;
    }
    if (lim->max_color >= 0 && st->color_max > lim->max_color) {
        fprintf(err, "pnsim: compare: color.max %d exceeds --max-color %d\n", st->color_max, lim->max_color);
        fail = 1;
    }
    if (lim->max_mismatch >= 0 && st->mismatch > lim->max_mismatch) {
        fprintf(err, "pnsim: compare: coverage.mismatch %lld exceeds --max-mismatch %lld\n", st->mismatch,
                lim->max_mismatch);
        fail = 1;
    }
    return fail;
}
