/* compare.h — pixel-by-pixel comparison of two renders (machine against
 * reference), as printed by `pnsim compare` and `pnsim render --ref`.
 * docs/compare.md defines every statistic; in short, per pixel i:
 *
 *   covered(X)  A > 0.5 if X has an A channel, else any N component != 0
 *   compared    covered in both and not excluded
 *   mismatch    covered in exactly one and not excluded
 *   excluded    exclude[i] != 0 and covered in at least one (counted apart)
 *   angle       atan2(|a x b|, a . b) in degrees, a and b the normalized
 *               normals, in double; 180 if either normal is zero or not
 *               finite (counted as bad_normal)
 *   color       max over R,G,B of |q(a) - q(b)|, q(v) = round(255 v)
 *               half up, clamped to 0..255; a NaN channel counts 255
 *
 * Statistics are over compared pixels: angle max, mean, RMS, nearest-rank
 * percentiles P99 and P99.9 (sorted ascending v[0..n-1],
 * P_p = v[ceil(p n / 100) - 1]), counts over fixed angle thresholds;
 * colour max, mean, PSNR (over all three channels, 10 log10(255^2 / MSE),
 * +inf when equal or nothing is compared), count over 1 step.  With no
 * compared pixels every angle and colour statistic is 0 (PSNR +inf).
 * Everything is computed in row-major order in double: deterministic. */
#ifndef COMPARE_H
#define COMPARE_H

#include "report/heatmap.h"
#include "report/image.h"
#include <stdio.h>

enum { COMPARE_R, COMPARE_G, COMPARE_B, COMPARE_NX, COMPARE_NY, COMPARE_NZ, COMPARE_A, COMPARE_NCH };

/* One channel: pixel i (row-major, top row first) is p[i * stride]. */
typedef struct compare_chan {
    const float *p;
    int stride;
} compare_chan;

/* An image to compare.  Every channel but COMPARE_A must be set; a NULL
 * COMPARE_A means coverage comes from the normal. */
typedef struct compare_img {
    int w, h;
    compare_chan ch[COMPARE_NCH];
} compare_img;

#define COMPARE_NTHRESH 4
extern const double compare_angle_thresh[COMPARE_NTHRESH]; /* 0.01 0.05 0.1 1 degrees */

typedef struct compare_stats {
    int w, h;
    long long covered_a, covered_b; /* not excluded */
    long long compared;
    long long mismatch, only_a, only_b;
    long long excluded, excluded_both; /* excluded pixels covered in >= 1, in both */
    double excluded_angle_max;         /* over excluded_both */
    long long bad_normal;              /* compared, a normal zero or not finite */
    double angle_max, angle_mean, angle_rms, angle_p99, angle_p999;
    int angle_max_x, angle_max_y;      /* first pixel with angle_max; -1 if none */
    long long angle_over[COMPARE_NTHRESH]; /* compared with angle > compare_angle_thresh[k] */
    int color_max;
    double color_mean, color_psnr;
    long long color_hist[256];         /* compared pixels by colour difference */
    long long color_over1;             /* compared with colour difference > 1 */
} compare_stats;

/* Compare a and b (same w, h; exclude may be NULL, else w*h bytes).
 * 0 on success; -1 if the sizes differ or memory runs out (nothing printed). */
int compare_images(const compare_img *a, const compare_img *b, const unsigned char *exclude, compare_stats *st);

/* The normal-angle difference as a heat map, w*h*3 bytes of 8-bit RGB:
 * heatmap_heat(heatmap_scale_t(sc, angle)) on compared pixels,
 * HEATMAP_MISMATCH, HEATMAP_EXCLUDED, HEATMAP_BACKGROUND elsewhere
 * (heatmap.h).  0, or -1 if the sizes differ or the scale is not valid. */
int compare_diff_image(const compare_img *a, const compare_img *b, const unsigned char *exclude,
                       const heatmap_scale *sc, unsigned char *rgb);
/* The legend of that image (heatmap.h): its metric and scale in title
 * (tn bytes), the colour bar, the fixed colours (excluded only when the
 * caller masks pixels). */
void compare_diff_legend(const heatmap_scale *sc, int with_excluded, heatmap_legend *lg, char *title, size_t tn);

/* Point c at the channels of an EXR image (R G B N.X N.Y N.Z, and A if
 * present).  NULL on success, else the name of the first missing channel. */
const char *compare_from_image(const image_f *img, compare_img *c);

/* The statistics as lines: name (without prefix), value as printed
 * (integers plain, reals %.6g, "inf" possible for PSNR), the value as a
 * double, and a description.  Returns the number of lines (<= COMPARE_MAXLINES). */
#define COMPARE_MAXLINES 40
typedef struct compare_line {
    char name[40];
    char value[32];
    double num;
    const char *desc;
} compare_line;
int compare_stat_lines(const compare_stats *st, compare_line *out);

/* Print "prefixNAME  VALUE  # description" lines, names and values aligned. */
void compare_print(FILE *f, const compare_stats *st, const char *prefix);

/* Limits: a negative value means "not checked". */
typedef struct compare_limits {
    double max_angle;       /* degrees, against angle_max */
    int max_color;          /* 8-bit steps, against color_max */
    long long max_mismatch; /* against mismatch */
} compare_limits;
#define COMPARE_NO_LIMITS {-1, -1, -1}

/* 0 if every given limit holds, else 1, after printing one line
 * "pnsim: WHAT VALUE exceeds --OPTION LIMIT" to err per broken limit. */
int compare_check(const compare_stats *st, const compare_limits *lim, FILE *err);

#endif
