/* mregion.h — one region's processor array: the R x R processors'
 * memories and the three evaluators, driven by the region's REGION and
 * TRI commands (mach.h says what each does; mprog.h holds the map and the
 * schedule).  SHADE is mshade.h's.  mach.c runs one mregion per worker
 * over disjoint regions; tests drive one directly.
 *
 * Contract
 *   mregion_init   once per worker: allocates the memories (layout x->map)
 *                  and the evaluators; -1 (reason in m->msg) on no memory.
 *   mregion_begin  a REGION: the region must be in x's grid and r its own
 *                  origin; clears every processor's depth to all ones and
 *                  surface to all ones ("none"); marks processors outside
 *                  the image disabled.
 *   mregion_tri    a TRI (v: cmd_next's view; its length already checked):
 *                  degree <= max_degree, surface id below all ones, the
 *                  shaded flag set; runs the schedule (clocked or twin),
 *                  checks its length against mprog_tri_cycles and books it.
 * Both return 0, or -1 with the reason in m->msg.
 */
#ifndef MREGION_H
#define MREGION_H

#include <stddef.h>
#include <stdint.h>
#include "cmd.h"
#include "mach.h"
#include "pee.h"
#include "pemem.h"

/* What every region of a frame reads and nobody writes. */
typedef struct mregion_ctx {
    const mach_cfg *c;
    const pemem_map *map;      /* mprog_map of c */
    cmd_tri_fmt fmt;
    int w, h, rx, ry;          /* image and region grid (FRAME) */
    const mach_exact *exact;   /* monitor side band, or NULL */
    const mach_obs *obs;       /* observer, or NULL */
} mregion_ctx;

typedef struct mregion {
    const mregion_ctx *x;
    const mach_cfg *c;
    mach_stats st;             /* this worker's counters; region_cycles shared */
    int R;
    pemem mem;
    pee_state pee[3];          /* edge, depth and normal evaluators */
    pn_u128 *val[CMD_TRI_NEXPR]; /* delivered values of the current TRI */
    pn_u128 *win[3];           /* the twin's window buffers */
    uint64_t *e64[3];          /* the twin's edge values when edge.width <= 64 */
    uint8_t *inside;           /* processor inside the image */
    uint8_t *covered, *pass;
    int x0, y0;                /* current region origin */
    int region;                /* current region index, -1 none */
    size_t exact_at;           /* next side-band image */
    unsigned tri_id;           /* the current TRI's surface id */
    uint64_t n_in, n_cov, n_pass; /* the current TRI's processor counts */
    char msg[512];
} mregion;

/* What an observer is shown of m (mach.h). */
static inline mach_obs_view mregion_view(const mregion *m)
{
    mach_obs_view v = {m->region, m->x0, m->y0, m->R, &m->mem, m->inside, m->covered, m->pass,
                       (const pn_u128 *const *)m->val, m->pee};
    return v;
}

int mregion_init(mregion *m, const mregion_ctx *x, uint64_t *region_cycles);
void mregion_free(mregion *m);
int mregion_begin(mregion *m, const cmd_region *r);
int mregion_tri(mregion *m, const cmd_view *v);

#endif
