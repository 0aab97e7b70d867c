/* setup_tri.h — one triangle's setup (setup.h): its exact edge, depth and
 * normal polynomials, block exponent, and its register images for one
 * region.  Internal to setup.c. */
#ifndef SETUP_TRI_H
#define SETUP_TRI_H

#include "setup/cmdbuf.h"
#include "setup/fdiff.h"
#include "config/config.h"
#include "geom/mesh.h"
#include "setup/poly.h"
#include "setup/raster.h"
#include "geom/scene.h"
#include "setup/setup.h"

typedef struct tri_setup {
    raster_tri rt;
    poly depth, n[3];          /* edges come straight from rt */
    int deg;       /* normal degree */
    int bexp;      /* block exponent: 2^(bexp-1) <= largest |component| < 2^bexp */
    double dn[3];  /* vertex depths mapped onto [0, 1) */
    double zv[3];  /* vertex view depths (camera.h z; exact-persp) */
    int inited;    /* the polynomials are initialized */
} tri_setup;

void setup_tri_init(tri_setup *t);
void setup_tri_clear(tri_setup *t);
/* The screen-space polynomials and block exponent; Nuv: the surface's
 * normal polynomials (exact and exact-persp only).  Independent of the configuration. */
void setup_tri_polys(tri_setup *t, const scene *s, const mesh *m, const mesh_tri *tri, const poly Nuv[3],
                     const setup_opts *o);

/* The exact differences of depth and normals at a region origin (x0, y0):
 * what a TRI's images need besides the configuration's scales and widths. */
typedef struct tri_diffs {
    fdiff_diffs depth, n[3];
} tri_diffs;
/* 0, or -1 if memory runs out; tmp is scratch. */
int setup_tri_diffs(tri_diffs *d, const tri_setup *t, int x0, int y0, poly *tmp);
void setup_tri_diffs_clear(tri_diffs *d);
/* The TRI payload shape of a configuration (cmd.h). */
cmd_tri_fmt setup_tri_fmt(const pn_config *cfg);
/* The TRI command for the region at (x0, y0) from its differences d; its
 * normal drift goes into st (drift_*).  0, or -1 if an image does not fit
 * or memory runs out. */
int setup_tri_put(cmdbuf *b, const tri_setup *t, const tri_diffs *d, int id, int x0, int y0, const pn_config *cfg,
                  setup_stats *st);

#endif
