/* nearcurve.c — normal-error mass near parabolic curves (nearcurve.h). */
#include "paper/nearcurve.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int compared(const double *e, size_t p) { return e[p] >= 0; }

void nearcurve_mark(int w, int h, const double *e, const signed char *ks, const int *patch, unsigned char *on)
{
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t p = (size_t)y * w + x;
            on[p] = 0;
            if (!compared(e, p) || patch[p] < 0) continue;
            if (ks[p] == 0) { on[p] = 1; continue; }
            const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
            for (int k = 0; k < 4; k++) {
                int X = x + dx[k], Y = y + dy[k];
                if (X < 0 || Y < 0 || X >= w || Y >= h) continue;
                size_t q = (size_t)Y * w + X;
                if (patch[q] == patch[p] && ks[q] == -ks[p]) on[p] = 1;
            }
        }
}

/* The 1-D squared distance transform of f[0..n) (lower envelope of
 * parabolas), into out; v, z scratch of n and n + 1. */
static void edt1(const double *f, int n, double *out, int *v, double *z)
{
    int k = -1;
    for (int q = 0; q < n; q++) {
        if (!isfinite(f[q])) continue;
        double s = -INFINITY;
        while (k >= 0) {
            s = ((f[q] + (double)q * q) - (f[v[k]] + (double)v[k] * v[k])) / (2.0 * (q - v[k]));
            if (s > z[k]) break;
            k--;
        }
        k++;
        v[k] = q;
        z[k] = k ? s : -INFINITY;
        z[k + 1] = INFINITY;
    }
    for (int q = 0, j = 0; q < n; q++) {
        if (k < 0) { out[q] = INFINITY; continue; }
        while (z[j + 1] < q) j++;
        double d = q - v[j];
        out[q] = d * d + f[v[j]];
    }
}

int nearcurve_dist2(int w, int h, const unsigned char *on, double *d2)
{
    int n = w > h ? w : h;
    double *f = calloc((size_t)n, sizeof *f), *o = malloc(sizeof *o * n), *z = malloc(sizeof *z * (n + 1));
    int *v = malloc(sizeof *v * n);
    if (!f || !o || !z || !v) { free(f); free(o); free(z); free(v); return -1; }
    for (size_t p = 0; p < (size_t)w * h; p++) d2[p] = on[p] ? 0 : INFINITY;
    for (int x = 0; x < w; x++) {
        for (int y = 0; y < h; y++) f[y] = d2[(size_t)y * w + x];
        edt1(f, h, o, v, z);
        for (int y = 0; y < h; y++) d2[(size_t)y * w + x] = o[y];
    }
    for (int y = 0; y < h; y++) {
        memcpy(f, d2 + (size_t)y * w, sizeof *f * w);
        edt1(f, w, o, v, z);
        memcpy(d2 + (size_t)y * w, o, sizeof *o * w);
    }
    free(f); free(o); free(z); free(v);
    return 0;
}

int nearcurve_measure(int w, int h, const double *e, const signed char *ks, const int *patch, int nk,
                      const double *k, nearcurve_result *r)
{
    size_t np = (size_t)w * h;
    unsigned char *on = malloc(np);
    double *d2 = malloc(np * sizeof *d2);
    if (!on || !d2 || nk > NEARCURVE_MAXK) { free(on); free(d2); return -1; }
    nearcurve_mark(w, h, e, ks, patch, on);
    if (nearcurve_dist2(w, h, on, d2)) { free(on); free(d2); return -1; }
    memset(r, 0, sizeof *r);
    r->nk = nk;
    double mass[NEARCURVE_MAXK] = {0};
    long area[NEARCURVE_MAXK] = {0};
    for (size_t p = 0; p < np; p++) {
        if (!compared(e, p)) continue;
        r->compared++;
        r->curve += on[p];
        r->total += e[p];
        for (int i = 0; i < nk; i++)
            if (d2[p] <= k[i] * k[i]) { mass[i] += e[p]; area[i]++; }
    }
    for (int i = 0; i < nk; i++) {
        r->k[i] = k[i];
        r->mass[i] = r->total > 0 ? mass[i] / r->total : 0;
        r->area[i] = r->compared ? (double)area[i] / r->compared : 0;
    }
    free(on);
    free(d2);
    return 0;
}
