#include "report/heatmap.h"
#include "report/text.h"
#include "util/err.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned char lerp8(int a, int b, double f)
{
    return (unsigned char)floor(a + (b - a) * f + 0.5);
}

static void set3(unsigned char rgb[3], int r, int g, int b)
{
    rgb[0] = (unsigned char)r; rgb[1] = (unsigned char)g; rgb[2] = (unsigned char)b;
}

void heatmap_heat(double t, unsigned char rgb[3])
{
    static const unsigned char stop[6][3] = {
        {0, 0, 0}, {0, 0, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}, {255, 255, 255}};
    if (!(t < 1)) t = 1; /* also NaN */
    if (t < 0) t = 0;
    double s = t * 5;
    int i = (int)s;
    if (i > 4) i = 4;
    double f = s - i;
    for (int c = 0; c < 3; c++) rgb[c] = lerp8(stop[i][c], stop[i + 1][c], f);
}

void heatmap_diverge(double s, unsigned char rgb[3])
{
    if (isnan(s)) s = 0;
    if (s > 1) s = 1;
    if (s < -1) s = -1;
    if (s < 0) set3(rgb, lerp8(255, 0, -s), lerp8(255, 0, -s), 255);
    else set3(rgb, 255, lerp8(255, 0, s), lerp8(255, 0, s));
}

void heatmap_sign(double v, double eps, unsigned char rgb[3])
{
    if (v > eps) set3(rgb, HEATMAP_POSITIVE);
    else if (v < -eps) set3(rgb, HEATMAP_NEGATIVE);
    else set3(rgb, HEATMAP_ZERO);
}

int heatmap_scale_parse(const char *s, heatmap_scale *out)
{
    char *end;
    if (!strcmp(s, "log")) { *out = (heatmap_scale){1, HEATMAP_LOG_LO, HEATMAP_LOG_HI}; return 0; }
    if (!strncmp(s, "log:", 4)) {
        double lo = strtod(s + 4, &end), hi;
        if (end == s + 4 || *end != ':') return -1;
        const char *h = end + 1;
        hi = strtod(h, &end);
        if (end == h || *end || !(lo > 0) || !(hi > lo) || !isfinite(hi)) return -1;
        *out = (heatmap_scale){1, lo, hi};
        return 0;
    }
    double v = strtod(s, &end);
    if (end == s || *end || !(v > 0) || !isfinite(v)) return -1;
    *out = (heatmap_scale){0, 0, v};
    return 0;
}

double heatmap_scale_t(const heatmap_scale *s, double v)
{
    if (isnan(v)) return 1;
    if (!s->log) return v / s->hi;
    if (!(v > s->lo)) return 0;
    return log10(v / s->lo) / log10(s->hi / s->lo);
}

void heatmap_scale_text(const heatmap_scale *s, char *buf, size_t n)
{
    if (s->log) snprintf(buf, n, "log %g to %g", s->lo, s->hi);
    else snprintf(buf, n, "linear 0 to %g", s->hi);
}

/* Tick positions t and values of a bar. */
static int ticks(const heatmap_scale *s, double t[16], double v[16])
{
    int n = 0;
    if (!s->log) {
        for (int k = 0; k <= 5; k++, n++) { t[n] = k / 5.0; v[n] = s->hi * k / 5.0; }
        return n;
    }
    t[n] = 0; v[n++] = s->lo;
    for (int e = (int)ceil(log10(s->lo) + 1e-9); e < log10(s->hi) - 1e-9 && n < 15; e++) {
        double x = pow(10, e);
        if (x > s->lo * (1 + 1e-9)) { t[n] = heatmap_scale_t(s, x); v[n++] = x; }
    }
    t[n] = 1; v[n++] = s->hi;
    return n;
}

int heatmap_legend_draw(const unsigned char *rgb, int w, int h, const heatmap_legend *lg, unsigned char **out,
                        int *ow, int *oh)
{
    static const unsigned char bgc[3] = {32, 32, 36}, fg[3] = {235, 235, 235};
    int px = w / 40 < 11 ? 11 : w / 40 > 18 ? 18 : w / 40;
    text_font *f = text_open(px);
    if (!f) return PN_EXIT_USAGE;
    int pad = px / 2 + 2, asc = text_ascent(f), lh = asc + text_descent(f);
    double tt[16], tv[16];
    char lab[16][24];
    int nt = lg->bar ? ticks(lg->bar, tt, tv) : 0, labw = 0;
    for (int k = 0; k < nt; k++) {
        snprintf(lab[k], sizeof lab[k], "%g", tv[k]);
        labw += text_width(f, lab[k]) + px;
    }
    int keyw = 0;
    for (int k = 0; k < lg->nkeys; k++) keyw += asc + 4 + text_width(f, lg->key[k]) + px;
    int need = text_width(f, lg->title);
    need = need > keyw ? need : keyw;
    need = need > labw ? need : labw;
    int W = w > need + 2 * pad ? w : need + 2 * pad;
    int H = h + pad + lh + pad / 2;
    int bar_y = H;
    if (lg->bar) H += px + 3 + lh + pad / 2;
    int key_y = H;
    if (lg->nkeys) H += lh + pad / 2;
    H += pad / 2;
    unsigned char *o = malloc((size_t)W * H * 3);
    if (!o) { text_close(f); return err_usage("legend: out of memory"); }
    for (size_t i = 0; i < (size_t)W * H; i++) memcpy(o + 3 * i, bgc, 3);
    for (int y = 0; y < h; y++) memcpy(o + (size_t)y * W * 3, rgb + (size_t)y * w * 3, (size_t)w * 3);
    text_draw(f, o, W, H, pad, h + pad + asc, lg->title, fg);
    if (lg->bar) {
        int x0 = pad, bw = W - 2 * pad, last = -1;
        for (int x = 0; x < bw; x++) {
            unsigned char c[3];
            heatmap_heat((x + 0.5) / bw, c);
            for (int y = bar_y; y < bar_y + px; y++) memcpy(o + ((size_t)y * W + x0 + x) * 3, c, 3);
        }
        for (int k = 0; k < nt; k++) {
            int tx = x0 + (int)lrint(tt[k] * (bw - 1)), lw = text_width(f, lab[k]);
            for (int y = bar_y + px; y < bar_y + px + 3; y++) memcpy(o + ((size_t)y * W + tx) * 3, fg, 3);
            int lx = tx - lw / 2;
            if (lx < pad / 2) lx = pad / 2;
            if (lx + lw > W - pad / 2) lx = W - pad / 2 - lw;
            if (lx <= last) continue; /* would overlap the previous label */
            text_draw(f, o, W, H, lx, bar_y + px + 3 + asc, lab[k], fg);
            last = lx + lw + px / 2;
        }
    }
    for (int k = 0, x = pad; k < lg->nkeys; k++) {
        for (int y = key_y + 1; y < key_y + 1 + asc; y++)
            for (int i = 0; i < asc; i++) memcpy(o + ((size_t)y * W + x + i) * 3, lg->keyrgb[k], 3);
        x += asc + 4;
        x += text_draw(f, o, W, H, x, key_y + asc, lg->key[k], fg) + px;
    }
    text_close(f);
    *out = o; *ow = W; *oh = H;
    return 0;
}
