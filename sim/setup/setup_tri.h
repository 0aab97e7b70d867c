/* setup_tri.h — one triangle's setup (setup.h): its exact edge, depth and
 * normal polynomials, block exponent, and its register images for one
 * region (fimg.h where it decides, else GMP).  Internal to setup.c. */
#ifndef SETUP_TRI_H
#define SETUP_TRI_H

#include "setup/cmdbuf.h"
#include "setup/fdiff.h"
#include "setup/fimg.h"
#include "config/config.h"
#include "geom/mesh.h"
#include "setup/poly.h"
#include "setup/raster.h"
#include "geom/scene.h"
#include "setup/setup.h"

enum { SETUP_FAST_DEPTH = 1, SETUP_FAST_NORMALS = 2 };

typedef struct tri_setup {
    raster_tri rt;
    poly depth, n[3];          /* edges come straight from rt */
    int deg;       /* normal degree */
    int bexp;      /* block exponent: 2^(bexp-1) <= largest |component| < 2^bexp */
    double dn[3];  /* vertex depths mapped onto [0, 1) */
    double zv[3];  /* vertex view depths (camera.h z; exact-persp) */
    double na[3][3], ua[3], va[3]; /* per vertex: normal components [c][k], u, v */
    const poly *nuv;           /* exact mode: the surface's N(u,v) */
    const fimg_patch *fpatch;  /* exact mode: the same as balls */
    int fast;                  /* SETUP_FAST_*: images by fimg.h (GMP if it declines) */
    fimg_affine fdepth, fn[3]; /* linear: fn[c] per component; exact: fn[0] = u, fn[1] = v */
    int inited;    /* the GMP polynomials (depth, n) are built */
} tri_setup;

void setup_tri_clear(tri_setup *t);
/* The screen-space polynomials (or the data of their fast images: GMP
 * polynomials only where fimg.h declines, or o->gmp or o->measure ask for
 * them) and block exponent; Nuv, fp: the surface's normal polynomials
 * (exact and exact-persp only; fp may be NULL, and serves exact only;
 * flat, poly:D and exact-persp are GMP's).  Independent of the configuration;
 * t keeps Nuv and fp, which must outlive it. */
void setup_tri_polys(tri_setup *t, const scene *s, const mesh *m, const mesh_tri *tri, const poly Nuv[3],
                     const fimg_patch *fp, const setup_opts *o);
/* Builds the GMP polynomials if they are not (setup_tri_diffs then needs
 * no temporaries). */
void setup_tri_gmp(tri_setup *t);

/* The exact differences of depth and normals at a region origin (x0, y0):
 * what a TRI's images need besides the configuration's scales and widths. */
typedef struct tri_diffs {
    fdiff_diffs depth, n[3];
} tri_diffs;
/* 0, or -1 if memory runs out; tmp is scratch.  Always GMP. */
int setup_tri_diffs(tri_diffs *d, const tri_setup *t, int x0, int y0, poly *tmp);
void setup_tri_diffs_clear(tri_diffs *d);
/* The TRI payload shape of a configuration (cmd.h). */
cmd_tri_fmt setup_tri_fmt(const pn_config *cfg);
/* The TRI command for the region at (x0, y0) from its differences d; its
 * normal drift goes into st (drift_*).  d NULL: the fast path, fimg.h's
 * images (the same bits) where it decides, else the differences made here;
 * it books the drift bound but not the measured drift, which needs the
 * exact residuals (drift_meas_* stay 0).  0, or -1 if an image does not
 * fit or memory runs out. */
int setup_tri_put(cmdbuf *b, const tri_setup *t, const tri_diffs *d, int id, int x0, int y0, const pn_config *cfg,
                  setup_stats *st);

#endif
