/* nearcurve.h — where the normal error is: the fraction of an image's
 * normal-error mass within k pixels of a parabolic curve, against the
 * fraction of the area there (the paper: "the greatest degree of error is
 * noticeable along the parabolic curve").
 *
 * Inputs, per pixel (row-major, w x h): the error e >= 0 (degrees; NaN
 * or negative = not compared) and the true surface's curvature sign K
 * (-1, 0, +1, as pnsim ref --aov curvature writes it) with its patch id.
 * A pixel is on a parabolic curve when it is compared and K = 0 there, or
 * a 4-neighbour of the same patch has the opposite sign (sign changes
 * across patch seams are not curves of the surface: the teapot's
 * curvature is discontinuous there).  d(p) is the exact Euclidean
 * distance from pixel p's centre to the nearest curve pixel's centre
 * (Felzenszwalb and Huttenlocher's two-pass lower-envelope transform).
 * For each k:
 *     mass(k) = sum_{d <= k} e / sum e,   area(k) = #{d <= k} / #compared
 * over compared pixels; mass / area is how much denser than average the
 * error is there (1: spread evenly). */
#ifndef NEARCURVE_H
#define NEARCURVE_H

#define NEARCURVE_MAXK 16

typedef struct nearcurve_result {
    long compared, curve;    /* pixels compared; of them on a curve */
    double total;            /* sum of e */
    int nk;
    double k[NEARCURVE_MAXK], mass[NEARCURVE_MAXK], area[NEARCURVE_MAXK];
} nearcurve_result;

/* Marks curve pixels (1) into on[w*h]. */
void nearcurve_mark(int w, int h, const double *e, const signed char *ksign, const int *patch, unsigned char *on);
/* Squared Euclidean distance to the nearest on pixel, into d2[w*h]
 * (INFINITY when there is none).  0, or -1 if memory runs out. */
int nearcurve_dist2(int w, int h, const unsigned char *on, double *d2);
/* The statistics for the nk radii k[] (<= NEARCURVE_MAXK).  0, or -1 if
 * memory runs out. */
int nearcurve_measure(int w, int h, const double *e, const signed char *ksign, const int *patch, int nk,
                      const double *k, nearcurve_result *r);

#endif
