/* setup.h — host-side triangle setup: scene + mesh -> the command stream
 * (rtl_model/cmd.h), the machine's only input.
 *
 * Per frame: FRAME (size, region grid, lighting constants quantized to the
 * shading format), ENVMAP (the cube-map memory), then per region in
 * row-major order: REGION, one TRI per triangle whose bounding box meets
 * the region (in mesh order), SHADE; END.
 *
 * Per TRI (exact arithmetic throughout, GMP):
 *   edges   raster.h's integer expressions, moved to the region's origin
 *   depth   the camera depth, mapped affinely onto [0, 1) over the frame's
 *           depth range, times 2^(depth.bits + gd), gd = depth.width -
 *           depth.bits - 1 guard bits
 *   normals nrmpoly.h's polynomials for the mode, times 2^S with the
 *           triangle's block exponent S chosen so the largest component
 *           over the triangle sits just below the stored range, times
 *           2^gn guard bits, gn = normal.width - normal.bits
 *   each quantized into register images by fdiff.h's rule.
 */
#ifndef SETUP_H
#define SETUP_H

#include <stddef.h>
#include <stdint.h>
#include "setup/cmdbuf.h"
#include "config/config.h"
#include "pee.h"
#include "geom/mesh.h"
#include "geom/scene.h"

typedef enum setup_mode { SETUP_LINEAR, SETUP_POLY, SETUP_EXACT, SETUP_FLAT, SETUP_EXACT_PERSP } setup_mode;

typedef struct setup_opts {
    setup_mode mode;
    int degree;  /* poly:D */
    int w, h;
    int threads; /* host threads (par.h); the stream does not depend on it */
} setup_opts;

typedef struct setup_stats {
    long tris, culled_near, culled_range, empty, tri_regions;
    int regions_x, regions_y;
    int normal_degree;
    double depth_min, depth_max;
    /* Normal drift (fdiff.h's bound at each TRI's farthest pixel), in
     * stored LSBs: the worst, and how many TRIs exceed one LSB (the guard
     * bits normal.width - normal.bits no longer cover the degree). */
    double drift_max_lsb;
    long drift_over_lsb;
    /* The same measured: the largest |delivered - exact| over each TRI's
     * covered pixels (setup knows both exactly), in stored LSBs. */
    double drift_meas_max_lsb;
    long drift_meas_over_lsb;
} setup_stats;

/* Parses "linear", "exact" (alias "parametric", as in pnsim ref),
 * "poly:D", "flat" (degree 0: the facet's plane normal, mesh.h),
 * "exact-persp" (exact at the perspective-correct (u,v), nrmpersp.h);
 * 0 or 2 (message printed). */
int setup_parse_mode(const char *s, setup_opts *o);
/* The mode's one name ("poly:3", "exact", ...) into buf. */
void setup_mode_name(const setup_opts *o, char *buf, size_t n);
/* Whether the mode needs the surface's exact normal polynomial. */
static inline int setup_mode_exact(setup_mode m) { return m == SETUP_EXACT || m == SETUP_EXACT_PERSP; }
/* Builds the stream; 0, or 2 after one message (a mode the scene cannot
 * do, a degree above normal.max_degree or the registers' range).  The same
 * as setup_exact_new, setup_quant, setup_exact_free. */
int setup_frame(const scene *s, const mesh *m, const pn_config *cfg, const setup_opts *o,
                cmdbuf *out, setup_stats *st);

/* Setup in two phases, so that many configurations share one frame's
 * exact work (sweeps):
 *   exact  (no configuration) projection, culling, raster set-up, depth
 *          range, every triangle's exact depth and normal polynomials and
 *          its block exponent; optionally (setup_exact_regions) the exact
 *          differences of every (triangle, region) pair for one region side
 *   quant  (per configuration) the checks against it, FRAME and ENVMAP in
 *          its formats, binning, and each TRI's register images: the
 *          differences scaled by 2^S, rounded (fdiff.h) and cut to W bits.
 * s and m must outlive the exact state; a const state may be shared by
 * concurrent setup_quant calls. */
typedef struct setup_exact setup_exact;
/* 0, or 2 after one message (a mode the scene cannot do). */
int setup_exact_new(const scene *s, const mesh *m, const setup_opts *o, setup_exact **out);
/* Keeps the differences at every region origin for region side R (memory
 * for speed: setup_quant with machine.region = R then only rounds).  0, or
 * 2 if memory runs out. */
int setup_exact_regions(setup_exact *e, int R, int threads);
/* The stream for one configuration on `threads` host threads. */
int setup_quant(const setup_exact *e, const pn_config *cfg, int threads, cmdbuf *out, setup_stats *st);
void setup_exact_free(setup_exact *e);
/* The highest normal degree of the frame's triangles. */
int setup_exact_degree(const setup_exact *e);

#endif
