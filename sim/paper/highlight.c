/* highlight.c — highlight components (highlight.h). */
#include "paper/highlight.h"
#include "ref/shade.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int components(int w, int h, unsigned char *in, int min_size, highlight_result *r);

/* v normalized into N; 0 for a zero (uncovered) normal. */
static int unit(const float *v, double N[3])
{
    double l = sqrt((double)v[0] * v[0] + (double)v[1] * v[1] + (double)v[2] * v[2]);
    if (!(l > 0)) return 0;
    for (int k = 0; k < 3; k++) N[k] = v[k] / l;
    return 1;
}

/* A feature: the highlight (dir = H, its exponent and threshold) or the
 * reflection of cube face `face` (dir = V). */
typedef struct feature {
    const double *dir;
    double shininess, threshold;
    int face; /* -1: the highlight */
} feature;

static int in_feature(const feature *f, const double N[3])
{
    double d = N[0] * f->dir[0] + N[1] * f->dir[1] + N[2] * f->dir[2], R[3], s, t;
    if (f->face < 0) return d > 0 && pow(d, f->shininess) >= f->threshold;
    for (int k = 0; k < 3; k++) R[k] = 2 * d * N[k] - f->dir[k];
    return shade_cube(R, &s, &t) == f->face;
}

static int count(int w, int h, const float *n, int nstride, const unsigned char *covered, const feature *f,
                 int min_size, highlight_result *r)
{
    size_t np = (size_t)w * h;
    unsigned char *in = calloc(np, 1);
    if (!in) return -1;
    for (size_t p = 0; p < np; p++) {
        double N[3];
        in[p] = covered[p] && unit(n + p * nstride, N) && in_feature(f, N);
    }
    return components(w, h, in, min_size, r);
}

int highlight_components(int w, int h, const float *n, int nstride, const unsigned char *covered, const double H[3],
                         double shininess, double threshold, int min_size, highlight_result *r)
{
    feature f = {H, shininess, threshold, -1};
    return count(w, h, n, nstride, covered, &f, min_size, r);
}

int highlight_reflect_components(int w, int h, const float *n, int nstride, const unsigned char *covered,
                                 const double V[3], int face, int min_size, highlight_result *r)
{
    feature f = {V, 0, 0, face};
    return count(w, h, n, nstride, covered, &f, min_size, r);
}

/* in: 1 marks the feature's pixels (consumed); the components of r. */
static int components(int w, int h, unsigned char *in, int min_size, highlight_result *r)
{
    size_t np = (size_t)w * h;
    int *stack = malloc(np * sizeof *stack);
    if (!stack) { free(in); return -1; }
    memset(r, 0, sizeof *r);
    for (size_t p = 0; p < np; p++) r->pixels += in[p];
    /* flood fill in row-major order of the seeds: deterministic */
    for (size_t s = 0; s < np; s++) {
        if (in[s] != 1) continue;
        long size = 0;
        int top = 0;
        stack[top++] = (int)s;
        in[s] = 2;
        while (top) {
            int p = stack[--top], x = p % w, y = p / w;
            size++;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++) {
                    int X = x + dx, Y = y + dy;
                    if (X < 0 || Y < 0 || X >= w || Y >= h) continue;
                    int q = Y * w + X;
                    if (in[q] == 1) { in[q] = 2; stack[top++] = q; }
                }
        }
        if (size < min_size) { r->specks++; continue; }
        /* keep the largest sizes, descending */
        int at = r->components < HIGHLIGHT_MAXCOMP ? r->components : HIGHLIGHT_MAXCOMP - 1;
        if (r->components >= HIGHLIGHT_MAXCOMP && size <= r->size[at]) { r->components++; continue; }
        while (at > 0 && r->size[at - 1] < size) { r->size[at] = r->size[at - 1]; at--; }
        r->size[at] = size;
        r->components++;
    }
    free(in);
    free(stack);
    return 0;
}
