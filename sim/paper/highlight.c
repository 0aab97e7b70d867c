/* highlight.c — highlight components (highlight.h). */
#include "paper/highlight.h"
#include "ref/shade.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int components(int w, int h, unsigned char *in, int min_size, highlight_result *r);

int highlight_components(int w, int h, const float *n, int nstride, const unsigned char *covered, const double H[3],
                         double shininess, double threshold, int min_size, highlight_result *r)
{
    size_t np = (size_t)w * h;
    unsigned char *in = calloc(np, 1);
    if (!in) return -1;
    for (size_t p = 0; p < np; p++) {
        if (!covered[p]) continue;
        const float *v = n + p * nstride;
        double l = sqrt((double)v[0] * v[0] + (double)v[1] * v[1] + (double)v[2] * v[2]);
        if (!(l > 0)) continue;
        double nh = (v[0] * H[0] + v[1] * H[1] + v[2] * H[2]) / l;
        in[p] = nh > 0 && pow(nh, shininess) >= threshold;
    }
    return components(w, h, in, min_size, r);
}

int highlight_reflect_components(int w, int h, const float *n, int nstride, const unsigned char *covered,
                                 const double V[3], int face, int min_size, highlight_result *r)
{
    size_t np = (size_t)w * h;
    unsigned char *in = calloc(np, 1);
    if (!in) return -1;
    for (size_t p = 0; p < np; p++) {
        if (!covered[p]) continue;
        const float *v = n + p * nstride;
        double N[3] = {v[0], v[1], v[2]}, l = sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]), s, t;
        if (!(l > 0)) continue;
        for (int k = 0; k < 3; k++) N[k] /= l;
        double nv = N[0] * V[0] + N[1] * V[1] + N[2] * V[2], R[3];
        for (int k = 0; k < 3; k++) R[k] = 2 * nv * N[k] - V[k];
        in[p] = shade_cube(R, &s, &t) == face;
    }
    return components(w, h, in, min_size, r);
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
