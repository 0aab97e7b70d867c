/* heatmap.h — colour maps for difference and curvature images (8-bit RGB).
 *
 * heatmap_heat: t in [0,1] (clamped; NaN counts as 1) through six stops at
 * t = 0, 0.2, 0.4, 0.6, 0.8, 1:
 *     black (0,0,0)  blue (0,0,255)  green (0,255,0)
 *     yellow (255,255,0)  red (255,0,0)  white (255,255,255)
 * linear per channel between stops, rounded half up.
 *
 * heatmap_diverge: s in [-1,1] (clamped; NaN is 0): blue (0,0,255) at -1,
 * white at 0, red (255,0,0) at +1, linear per channel, rounded half up.
 *
 * heatmap_sign: the sign of a value with a dead band, for curvature maps:
 * v > eps red HEATMAP_POSITIVE, v < -eps blue HEATMAP_NEGATIVE, else HEATMAP_ZERO
 * (yellow, so the parabolic curves K = 0 stand out); NaN is HEATMAP_ZERO.
 *
 * Scales (--diff-scale): what value maps to which t of heatmap_heat.
 *   "DEG"         linear: t = v / DEG (0 black, DEG and above white)
 *   "log"         the default: log with lo = 1e-4, hi = 10: t = 0 for
 *                 v <= lo, else log10(v / lo) / log10(hi / lo), 1 at hi
 *                 and above (one decade per colour stop: black 1e-4,
 *                 blue 0.001, green 0.01, yellow 0.1, red 1, white 10)
 *   "log:LO:HI"   the same between LO and HI (0 < LO < HI)
 *
 * Legends: heatmap_legend appends a strip below an image (and widens it
 * if the strip needs more room, padding with the strip's colour): the
 * metric's name, a colour bar with its scale (tick labels at the decades
 * of a log scale, at every fifth of a linear one), and swatches for fixed
 * colours (mismatch, background, ...).  Text by text.h. */
#ifndef HEATMAP_H
#define HEATMAP_H

#include <stddef.h>

/* Fixed colours used by the difference image and the curvature map. */
#define HEATMAP_BACKGROUND 64, 64, 64  /* uncovered in both: dark grey */
#define HEATMAP_MISMATCH 255, 0, 255   /* covered in exactly one: magenta */
#define HEATMAP_EXCLUDED 0, 160, 160   /* masked out by the caller: teal */
#define HEATMAP_POSITIVE 220, 60, 40   /* elliptic, K > 0 */
#define HEATMAP_NEGATIVE 40, 90, 220   /* hyperbolic, K < 0 */
#define HEATMAP_ZERO 255, 230, 0       /* parabolic, |K| <= eps */

void heatmap_heat(double t, unsigned char rgb[3]);
void heatmap_diverge(double s, unsigned char rgb[3]);
void heatmap_sign(double v, double eps, unsigned char rgb[3]);

typedef struct heatmap_scale {
    int log;         /* 0 linear (0..hi), 1 log (lo..hi) */
    double lo, hi;
} heatmap_scale;

#define HEATMAP_SCALE_DEFAULT "log"
#define HEATMAP_LOG_LO 1e-4
#define HEATMAP_LOG_HI 10.0

/* Parses a --diff-scale value (above).  0, or -1 if malformed. */
int heatmap_scale_parse(const char *s, heatmap_scale *out);
/* t in [0,1] for value v (NaN: 1). */
double heatmap_scale_t(const heatmap_scale *s, double v);
/* "log 0.0001 to 10" or "linear 0 to 5". */
void heatmap_scale_text(const heatmap_scale *s, char *buf, size_t n);

#define HEATMAP_MAXKEYS 6
typedef struct heatmap_legend {
    const char *title;            /* the metric and its unit */
    const heatmap_scale *bar;     /* NULL: no colour bar */
    int nkeys;
    const char *key[HEATMAP_MAXKEYS];
    unsigned char keyrgb[HEATMAP_MAXKEYS][3];
} heatmap_legend;

/* rgb (w x h) with lg's strip below it, into a new malloc'd image
 * *out of *ow x *oh (ow >= w, oh > h).  0, or 2 after one message (no
 * font, out of memory). */
int heatmap_legend_draw(const unsigned char *rgb, int w, int h, const heatmap_legend *lg, unsigned char **out,
                        int *ow, int *oh);

#endif
