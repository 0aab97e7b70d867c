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

#include "image.h"
#include <stdio.h>

enum { CMP_R, CMP_G, CMP_B, CMP_NX, CMP_NY, CMP_NZ, CMP_A, CMP_NCH };

/* One channel: pixel i (row-major, top row first) is p[i * stride]. */
typedef struct cmp_chan {
    const float *p;
    int stride;
} cmp_chan;

/* An image to compare.  Every channel but CMP_A must be set; a NULL
 * CMP_A means coverage comes from the normal. */
typedef struct cmp_img {
    int w, h;
    cmp_chan ch[CMP_NCH];
} cmp_img;

#define CMP_NTHRESH 4
extern const double cmp_angle_thresh[CMP_NTHRESH]; /* 0.01 0.05 0.1 1 degrees */

typedef struct cmp_stats {
    int w, h;
    long long covered_a, covered_b; /* not excluded */
    long long compared;
    long long mismatch, only_a, only_b;
    long long excluded, excluded_both; /* excluded pixels covered in >= 1, in both */
    double excluded_angle_max;         /* over excluded_both */
    long long bad_normal;              /* compared, a normal zero or not finite */
    double angle_max, angle_mean, angle_rms, angle_p99, angle_p999;
    int angle_max_x, angle_max_y;      /* first pixel with angle_max; -1 if none */
    long long angle_over[CMP_NTHRESH]; /* compared with angle > cmp_angle_thresh[k] */
    int color_max;
    double color_mean, color_psnr;
    long long color_hist[256];         /* compared pixels by colour difference */
    long long color_over1;             /* compared with colour difference > 1 */
} cmp_stats;

/* Compare a and b (same w, h; exclude may be NULL, else w*h bytes).
 * 0 on success; -1 if the sizes differ or memory runs out (nothing printed). */
int cmp_images(const cmp_img *a, const cmp_img *b, const unsigned char *exclude, cmp_stats *st);

/* The normal-angle difference as a heat map, w*h*3 bytes of 8-bit RGB:
 * hm_heat(angle / scale_deg) on compared pixels (saturating at scale_deg),
 * HM_MISMATCH, HM_EXCLUDED, HM_BACKGROUND elsewhere (heatmap.h).
 * scale_deg > 0.  0, or -1 if the sizes differ. */
int cmp_diff_image(const cmp_img *a, const cmp_img *b, const unsigned char *exclude,
                   double scale_deg, unsigned char *rgb);

/* Point c at the channels of an EXR image (R G B N.X N.Y N.Z, and A if
 * present).  NULL on success, else the name of the first missing channel. */
const char *cmp_from_image(const image_f *img, cmp_img *c);

/* The statistics as lines: name (without prefix), value as printed
 * (integers plain, reals %.6g, "inf" possible for PSNR), the value as a
 * double, and a description.  Returns the number of lines (<= CMP_MAXLINES). */
#define CMP_MAXLINES 40
typedef struct cmp_line {
    char name[40];
    char value[32];
    double num;
    const char *desc;
} cmp_line;
int cmp_stat_lines(const cmp_stats *st, cmp_line *out);

/* Print "prefixNAME  VALUE  # description" lines, names and values aligned. */
void cmp_print(FILE *f, const cmp_stats *st, const char *prefix);

/* Limits: a negative value means "not checked". */
typedef struct cmp_limits {
    double max_angle;       /* degrees, against angle_max */
    int max_color;          /* 8-bit steps, against color_max */
    long long max_mismatch; /* against mismatch */
} cmp_limits;
#define CMP_NO_LIMITS {-1, -1, -1}

/* 0 if every given limit holds, else 1, after printing one line
 * "pnsim: WHAT VALUE exceeds --OPTION LIMIT" to err per broken limit. */
int cmp_check(const cmp_stats *st, const cmp_limits *lim, FILE *err);

#endif
