/* mach_tri.h — one region's worth of the machine: the processor array's
 * memories and the evaluators, driven by a region's REGION, TRI and SHADE
 * commands (machine.h describes what each does).  Internal to the machine;
 * machine.c runs one worker per thread over disjoint regions. */
#ifndef MACH_TRI_H
#define MACH_TRI_H

#include <stddef.h>
#include <stdint.h>
#include "mach_shade.h"
#include "machine.h"
#include "pee.h"
#include "pemem.h"

enum { EXPR_E0, EXPR_E1, EXPR_E2, EXPR_Z, EXPR_NX, EXPR_NY, EXPR_NZ, NEXPR };

/* What every worker reads and nobody writes once the frame is loaded. */
typedef struct mach_shared {
    const mach_cfg *c;
    mach_frame *f;             /* workers write disjoint pixels */
    uint64_t *region_cycles;   /* workers write disjoint regions */
    int R, w, h, rx, ry;
    pemem_map map;
    int fld_z, fld_n[3], fld_surf;
    mshade sh;                 /* lighting constants and cube map */
    const mach_exact *exact;   /* monitor side band, or NULL */
} mach_shared;

typedef struct mach {
    const mach_shared *s;
    const mach_cfg *c;
    mach_stats st;             /* this worker's counters */
    int R;
    pemem mem;
    pee_state pee[3];          /* edge, depth and normal evaluators */
    pn_u128 *val[NEXPR];       /* delivered values of the current TRI */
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
} mach;

/* The memory map of a configuration (fields as machine.h lists them). */
void mtri_map(const mach_cfg *c, pemem_map *map, int *z, int n[3], int *surf);
int mtri_init(mach *m, const mach_shared *s);
void mtri_free(mach *m);
/* The commands; 0, or -1 with the reason in m->msg. */
int mtri_region(mach *m, const uint64_t *p, unsigned idx);
int mtri_tri(mach *m, const uint64_t *p, unsigned nw, unsigned deg, unsigned id);
void mtri_shade(mach *m);

#endif
