/* context.h — what the rows of one scene context share: the scene, its
 * mesh, the exact setup (setup.h, exact phase) and the reference image of
 * one value of every scene axis (scene, view, variant, tess, size,
 * normals).  Built once; each row then pays only for quantization, the
 * machine and the comparison, and gets the same bits as `pnsim render`
 * with that configuration. */
#ifndef CONTEXT_H
#define CONTEXT_H

#include "config/config.h"
#include "geom/scene.h"
#include "geom/scenefile.h"
#include "ref/ref.h"
#include "render/render.h"
#include "setup/setup.h"
#include "sweep/grid.h"
#include "sweep/rows.h"


/* A context's scene axes as resolved (defaults filled in). */
typedef struct context_desc {
    char scene[64], view[64], variant[64], normals[16];
    int tess, w, h;
    const char *reference; /* "linear" or "parametric" */
    char *resolved;        /* the resolved scene as a scene file (scenefile_write): context_desc_free */
} context_desc;
void context_desc_free(context_desc *d);

/* Loads the scene of values v (GRID_NSCENE strings, "" = the scene's
 * default) over the sweep's scene keys (keys: its --scene-file and
 * camera, light and material options, or NULL) and checks the view, variant and normal mode against it, with
 * nothing built: 0 with the resolved values in d, or 2 after one message. */
int context_check(const char *const v[GRID_NSCENE], const scenefile *keys, context_desc *d);

typedef struct context {
    context_desc d;
    scene s;
    mesh m;
    setup_opts so;
    setup_exact *ex;
    ref_image ref;
    render_id id;
} context;

/* Builds the context on `threads` threads: 0, or 2 after one message. */
int context_open(context *c, const char *const v[GRID_NSCENE], const scenefile *keys, int threads);
/* Keeps the exact differences for region side R (setup_exact_regions). */
int context_regions(context *c, int R, int threads);
void context_close(context *c);

/* One configuration (auto keys resolved here, in place): 0 with the frame
 * and its comparison (render_result_free r after), or 1 if the
 * configuration is refused, with the reason in why. */
int context_eval(const context *c, pn_config *cfg, render_result *r, render_cmp *cmp, char *why, size_t n);
/* The same as a row's values (cols->n malloc'd strings); NULL if memory
 * runs out. */
char **context_row(const context *c, const rows_cols *cols, long long row, const pn_config *cfg);

#endif
