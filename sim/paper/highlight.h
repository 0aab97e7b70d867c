/* highlight.h — the specular highlight's connected components, to test
 * the paper's "the highlight distorts and eventually splits" in numbers.
 *
 * A covered pixel with unit normal N is in the highlight when its
 * Blinn-Phong term max(N.H, 0)^e (shade.h step 2, the scene's H and
 * shininess e) is at least the threshold (HIGHLIGHT_THRESHOLD = 0.5: half
 * the peak).  Components are 8-connected; a component of fewer than
 * min_size pixels is counted apart (specks at silhouettes). */
#ifndef HIGHLIGHT_H
#define HIGHLIGHT_H

#define HIGHLIGHT_THRESHOLD 0.5
#define HIGHLIGHT_MAXCOMP 64

typedef struct highlight_result {
    long pixels;                     /* in the highlight */
    int components;                  /* of at least min_size pixels */
    int specks;                      /* smaller ones */
    long size[HIGHLIGHT_MAXCOMP];    /* sizes of the largest, descending */
} highlight_result;

/* n: 3 floats per pixel (0 where uncovered), covered: 1/0 per pixel.
 * 0, or -1 if memory runs out. */
int highlight_components(int w, int h, const float *n, int nstride, const unsigned char *covered, const double H[3],
                         double shininess, double threshold, int min_size, highlight_result *r);

/* The same count for a reflection feature: the covered pixels whose
 * mirror direction R = 2(N.V)N - V (V toward the viewer, unit) falls on
 * cube face `face` (0..5, shade.h's order and face rule), the regions
 * an environment map paints one face's colour on.  Their creation,
 * splitting and annihilation are the paper's reflection events. */
int highlight_reflect_components(int w, int h, const float *n, int nstride, const unsigned char *covered,
                                 const double V[3], int face, int min_size, highlight_result *r);

#endif
