/* render.h — a frame through the machine: setup (setup.h) builds the
 * command stream, the machine (rtl_model/mach.h) consumes it; and the
 * comparison of that frame against the reference renderer. */
#ifndef RENDER_H
#define RENDER_H

#include "report/compare.h"
#include "config/config.h"
#include "mach.h"
#include "geom/mesh.h"
#include "geom/scene.h"
#include "setup/setup.h"
#include "report/stats.h"
#include "ref/ref.h"

typedef struct render_result {
    mach_frame f;
    mach_stats ms;
    setup_stats ss;
    size_t stream_words;
    double t_setup, t_machine;  /* wall seconds (not in stats: not deterministic) */
} render_result;

/* The hardware parameters of a configuration; threads >= 1 workers (the
 * frame and every statistic are the same for any count). */
void render_mach_cfg(const pn_config *cfg, int clocked, int threads, mach_cfg *mc);
/* The one validation of a configuration, for every command and for a
 * sweep's every point: the constraints between keys (config_check) and
 * the machine's (mach_check: unit parameters, the PE memory map).  0, or
 * -1 with one line in msg. */
int render_check(const pn_config *cfg, char *msg, size_t msglen);
/* 0, or 2 after one message (setup refused the scene or mode, the
 * configuration does not fit the machine). */
int render_run(const scene *s, const mesh *m, const pn_config *cfg, const setup_opts *o, int clocked,
               int threads, render_result *r);
/* render_run with an observer of the machine (obs, NULL: none); when keep
 * is not NULL it receives the stream and its side band (cmdbuf_free). */
int render_run_ext(const scene *s, const mesh *m, const pn_config *cfg, const setup_opts *o, int clocked,
                   int threads, const mach_obs *obs, cmdbuf *keep, render_result *r);
/* The machine alone on a stream (its side band when cb->nexact): r's
 * frame, machine statistics and stream size (r->ss is the caller's).  0,
 * or -1 with the machine's reason ("word N: ...") in msg. */
int render_machine(const pn_config *cfg, const cmdbuf *cb, int clocked, int threads, const mach_obs *obs,
                   render_result *r, char *msg, size_t msglen);
/* render_run from a shared exact setup (setup.h, built with threads
 * workers or any other count): bit for bit the frame and statistics
 * render_run gives for this configuration. */
int render_run_from(const setup_exact *e, const pn_config *cfg, int clocked, int threads, render_result *r);
void render_result_free(render_result *r);
/* The frame's statistics lines (cycles per phase and per triangle,
 * utilisation, unit busy cycles, overflow, drift, time, hardware and unit
 * latencies): the same names for every configuration (sweep columns). */
void render_stats(const render_result *r, const pn_config *cfg, const setup_opts *o, stats *st);
/* The same declarations as a Markdown table (name, unit, meaning), the one
 * in docs/machine.md. */
void render_stats_doc(FILE *f);
/* The unit of a frame statistic by name, from the same declarations; NULL
 * for a name they do not hold. */
const char *render_stat_unit(const char *name);
/* Cycles per region ("region.N.cycles"), as many as the frame has. */
void render_stats_regions(const render_result *r, stats *st);

/* What a frame is of: the first lines of render --stats and the scene
 * columns of a sweep row (scene, view, variant, tess, size, normals,
 * reference). */
typedef struct render_id {
    const char *scene, *view, *variant; /* view, variant: NULL for none */
    int tess;
    /* size and normal mode come from the setup_opts */
} render_id;
void render_stats_id(stats *st, const render_id *id, const setup_opts *o);
/* The reference mode a machine mode is compared with, by name: "linear",
 * "flat", "exact", or "exact --persp-uv" for exact-persp. */
const char *render_ref_mode(const setup_opts *o);

/* Excluded from comparisons (counted): pixels within one pixel of a
 * degenerate surface point, and pixels whose winning surface differs
 * between the two renderers (depth near-ties where surfaces meet). */
typedef struct render_cmp {
    compare_stats cs;
    long excl_degenerate, excl_depth;
    double t_ref;
} render_cmp;

/* The reference's matching mode: linear -> linear, flat -> flat, exact
 * and poly:D -> exact, exact-persp -> exact with perspective-correct
 * (u,v). */
void render_ref_opts(const setup_opts *o, ref_opts *ro);
/* Renders the reference in the matching mode on the same mesh and
 * compares.  diff: NULL, or
 * w*h*3 bytes for the normal-angle heat map on scale sc (its legend:
 * compare_diff_legend with excluded pixels).  0 or 2. */
int render_compare(const scene *s, const mesh *m, const setup_opts *o, const render_result *r,
                   render_cmp *out, const heatmap_scale *sc, unsigned char *diff);
/* The two halves: the reference for (s, m, o) on `threads` threads, and
 * the comparison against it (reusable for any number of frames). */
int render_ref(const scene *s, const mesh *m, const setup_opts *o, int threads, ref_image *out);
int render_compare_ref(const scene *s, const setup_opts *o, const ref_image *im, const render_result *r,
                       render_cmp *out, const heatmap_scale *sc, unsigned char *diff);
/* The accuracy lines of a comparison (compare.h's names but image.*, and
 * the excluded counts) for stats and sweep rows. */
void render_stats_cmp(stats *st, const render_cmp *c);

#endif
