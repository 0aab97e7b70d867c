/* mach_shade.h — the machine's deferred-shading phase: each processor runs
 * renormalization (renorm.h) then lighting (light.h) on its stored normal.
 * Internal to machine.c. */
#ifndef MACH_SHADE_H
#define MACH_SHADE_H

#include <stddef.h>
#include <stdint.h>
#include "light.h"
#include "machine.h"
#include "pemem.h"
#include "renorm.h"

typedef struct mshade {
    renorm_cfg rc;
    light_cfg lc;
    light_frame fr;
    int64_t words[CMD_LIGHT_WORDS];
    uint64_t *env;     /* ENVMAP payload copy */
    int framed, ready; /* FRAME seen; constants (and map) loaded */
    int fld_u[3];      /* unit normal overwrites n.x n.y n.z */
    uint64_t busy_mul, busy_sqrt, busy_div, light_mul, light_div; /* per processor */
    unsigned light_latency;
} mshade;

typedef struct mshade_out {
    uint8_t rgb[3];
    float n[3];
    uint64_t cycles_renorm, cycles_light;
} mshade_out;

int mshade_check(const mach_cfg *c, char *msg, size_t msglen);
/* Scratch fields of the shading phases (pemem.h). */
void mshade_declare(const mach_cfg *c, pemem_map *map);
int mshade_frame(mshade *s, const mach_cfg *c, const uint64_t *words, char *msg, size_t msglen);
int mshade_envmap(mshade *s, const mach_cfg *c, unsigned size, const uint64_t *w, unsigned nw,
                  char *msg, size_t msglen);
/* Binds the memory map's fields and the per-processor busy cycles. */
void mshade_bind(mshade *s, const pemem_map *map);
/* One processor: n is its stored normal, has = it holds a surface. */
void mshade_pixel(const mshade *s, const mach_cfg *c, pemem *mem, int pe, int has, const pn_i128 n[3],
                  mshade_out *o, mach_stats *st);
/* The lockstep latencies of the two programs. */
void mshade_cycles(const mshade *s, const mach_cfg *c, mshade_out *o);
void mshade_free(mshade *s);

#endif
