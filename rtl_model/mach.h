/* mach.h — the renderer: consumes a command stream (cmd.h) and produces
 * the frame, counting every cycle.
 *
 * Per region (REGION ... SHADE), on the region's R x R processors:
 *   REGION clears each processor's depth and surface (mregion.h).
 *   TRI    three evaluators (pee.h) — edge, depth, normal — start on the
 *          schedule of mprog.h, so each pixel's values arrive in the order
 *          its processor needs them, and each processor decides on arrival
 *          (mregion.h):
 *            covered  = E0 >= 0 and E1 >= 0 and E2 >= 0   (sign bits)
 *            z        = depth register >> gd, unsigned depth.bits (TRN, SAT)
 *            pass     = covered and z < Z        (ties keep the earlier)
 *            if pass: Z = z, n.c = normal register c >> gn, signed
 *                     normal.bits (normal.qmode, normal.omode), surface = id
 *          8R - 1 clocks.
 *   SHADE  every processor in lockstep runs renormalization (renorm.h) and
 *          lighting (light.h) on its stored normal (mshade.h); processors
 *          with no surface output the background colour.  The cost is the
 *          two programs' (data-independent) latencies, plus one clock to
 *          write the frame buffer.
 * Processors of a region that fall outside the image are disabled.  What
 * each processor stores where, and when, is the memory map of mprog.h;
 * cycles are booked per phase, region and TRI by mprog.h alone.
 *
 * Two speeds: with clocked = 1 every unit is clocked cycle by cycle; with
 * clocked = 0 the functional twins run.  Bits and cycle counts are the same.
 */
#ifndef MACH_H
#define MACH_H

#include <stddef.h>
#include <stdint.h>
#include "cmd.h"
#include "fx.h"
#include "pee.h"
#include "pemem.h"

typedef struct mach_cfg {
    int region, memory_bits;
    int edge_width, depth_width, depth_bits;
    int normal_width, normal_bits, normal_qmode, normal_omode, max_degree, patch_bits;
    int unit_frac, renorm_reciprocal, sqrt_radix, div_radix, mul_radix;
    int shade_frac;
    int clocked;
    int threads;   /* workers over disjoint regions; results do not depend on it */
} mach_cfg;

typedef struct mach_frame {
    int w, h;
    uint8_t *rgb;       /* 3 per pixel */
    float *n;           /* 3 per pixel: renormalized normal, 0 on background */
    int *surf;          /* surface id, -1 background */
} mach_frame;

/* Cycle phases, in program order: id, name, what the cycles do. */
#define MACH_PHASES(X)                                                                   \
    X(COVERAGE, "coverage", "edge expressions and coverage")                             \
    X(DEPTH, "depth", "depth expression and test")                                       \
    X(NORMALS, "normals", "normal expressions and stores")                               \
    X(RENORM, "renorm", "renormalization (sqrt, divides)")                               \
    X(LIGHTING, "lighting", "lighting and environment lookup")                           \
    X(FBWRITE, "fbwrite", "frame-buffer writes")

#define MACH_PH_ENUM(id, name, desc) MACH_PH_##id,
enum mach_phase { MACH_PHASES(MACH_PH_ENUM) MACH_NPHASE };
#undef MACH_PH_ENUM

/* The machine's counters, each a sum (over commands and processors), so
 * workers' counters merge by adding: field, stats name, unit, meaning. */
#define MACH_COUNTERS(X)                                                                                  \
    X(total_cycles, "frame.cycles", "cycles", "machine cycles for the frame")                            \
    X(regions, "region.count", "regions", "regions")                                                     \
    X(tris, "tri.commands", "commands", "TRI commands (triangle x region)")                              \
    X(pe_slots_tri, "pe.slots_tri", "processors", "processors inside the image, summed over TRI commands") \
    X(pe_covered, "pe.covered", "processors", "covered processors, summed over TRI commands")            \
    X(pe_pass, "pe.depth_pass", "processors", "processors passing the depth test, summed over TRIs")     \
    X(pe_slots_shade, "pe.slots_shade", "processors", "processors inside the image, summed over SHADEs")  \
    X(pe_shaded, "pe.shaded", "processors", "processors holding a surface, summed over SHADEs")          \
    X(busy_mul, "unit.mul.busy", "cycles", "multiplier busy cycles, summed over processors")             \
    X(busy_sqrt, "unit.sqrt.busy", "cycles", "square-root busy cycles, summed over processors")          \
    X(busy_div, "unit.div.busy", "cycles", "divider busy cycles, summed over processors")                \
    X(overflow_edge, "overflow.pee.edge", "values", "edge values out of register range at enabled pixels") \
    X(overflow_depth, "overflow.pee.depth", "values", "depth values out of register range at covered pixels") \
    X(overflow_normal, "overflow.pee.normal", "values", "normal values out of register range at stored pixels") \
    X(zero_normals, "renorm.zero_normals", "processors", "processors whose stored normal was zero")

/* Quantization event counters (fx_ctr: overflow, and of those saturated):
 * field, overflow name and meaning, saturate name and meaning. */
#define MACH_FX_COUNTERS(X)                                                                               \
    X(store_depth, "overflow.store.depth", "depth out of the stored range", "saturate.store.depth",      \
      "of those, saturated")                                                                              \
    X(store_normal, "overflow.store.normal", "normal components out of the stored range",                \
      "saturate.store.normal", "of those, saturated (normal.omode SAT)")                                  \
    X(shade_ctr, "overflow.shade", "lighting values out of their format", "saturate.shade",              \
      "of those, saturated (incl. colour clamps)")

typedef struct mach_stats {
    uint64_t cycles[MACH_NPHASE];  /* booked by mprog.h */
#define MACH_C_FIELD(f, name, unit, desc) uint64_t f;
    MACH_COUNTERS(MACH_C_FIELD)
#undef MACH_C_FIELD
#define MACH_Q_FIELD(f, oname, odesc, sname, sdesc) fx_ctr f;
    MACH_FX_COUNTERS(MACH_Q_FIELD)
#undef MACH_Q_FIELD
    uint64_t *region_cycles;     /* per region index (booked by mprog.h) */
    int nregion;
    uint64_t mem_bits_used;      /* the memory map's size (hardware, not a sum) */
} mach_stats;

/* The declarations as data, for reports: one entry per counter. */
#define MACH_C_ENUM(f, name, unit, desc) MACH_C_##f,
enum { MACH_COUNTERS(MACH_C_ENUM) MACH_NCOUNTER };
#undef MACH_C_ENUM
#define MACH_Q_ENUM(f, oname, odesc, sname, sdesc) MACH_Q_##f,
enum { MACH_FX_COUNTERS(MACH_Q_ENUM) MACH_NFX_COUNTER };
#undef MACH_Q_ENUM
typedef struct mach_counter_info { const char *name, *unit, *desc; } mach_counter_info;
typedef struct mach_fx_info { const char *oname, *odesc, *sname, *sdesc; } mach_fx_info;
typedef struct mach_phase_info { const char *name, *desc; } mach_phase_info;
extern const mach_counter_info mach_counters[MACH_NCOUNTER];
extern const mach_fx_info mach_fx_counters[MACH_NFX_COUNTER];
extern const mach_phase_info mach_phases[MACH_NPHASE];

/* Adds s's counters and phase cycles to d (not region_cycles: workers
 * book disjoint regions into one array). */
void mach_stats_add(mach_stats *d, const mach_stats *s);

/* Model-only side band for the evaluator's overflow monitor: the exact
 * (unwrapped) register images of every TRI, in stream order, as setup
 * computed them (cmd_tri_nregs per TRI).  The stream carries registers
 * mod 2^W, from which the true value at a pixel cannot be known; without
 * the side band (a stream read from a file) the monitor reads the
 * sign-extended registers, which over-reports where setup's values
 * wrapped (documented in the stats). */
typedef struct mach_exact {
    const pee_i256 *img;
    size_t n;
} mach_exact;

/* ---- observers (model only, no hardware) --------------------------------
 * A test, a vector capture or a waveform dump sees the machine's state at
 * fixed points of each region's program through a mach_obs.  Each hook
 * may be NULL; with no observer (mach_run) the machine tests one pointer
 * per command and per shaded processor, nothing else.  Everything an
 * observer is shown is read-only and valid during the call only.  Regions
 * run on several workers: the calls for one region come from one thread,
 * in program order; calls for different regions may come at the same time
 * from different threads (keep per-region state).
 *
 *   region  after REGION: depth and surface cleared
 *   tri     after a TRI, every decision applied (c: its command)
 *   clock   clocked model only: after clock t (1 .. 8R - 1) of a TRI,
 *           values delivered so far and decisions on arrival applied
 *   pe      SHADE, a processor holding a surface (the others run with
 *           their writes disabled): after its step `step` (mprog.h:
 *           MPROG_S_TRIANGLES just before its renormalization,
 *           MPROG_S_RENORM, MPROG_S_LIGHTING)
 *   shade   after SHADE: the region's tile of f is written; renorm and
 *           lighting are the two programs' lockstep latencies
 */
typedef struct mach_obs_view {
    int region, x0, y0, R;          /* region index, origin, side */
    const pemem *mem;               /* the R x R memories, mprog.h's map */
    const uint8_t *inside;          /* [y R + x]: processor in the image */
    const uint8_t *covered, *pass;  /* the current TRI's decisions */
    /* delivered values of the current TRI (cmd_tri_expr, W-bit patterns):
     * Z where covered, NX..NZ where passed (elsewhere not meaningful) */
    const pn_u128 *const *val;
    const pee_state *pee;           /* the edge, depth and normal units */
} mach_obs_view;

typedef struct mach_obs {
    void *ctx;
    void (*region)(void *ctx, const mach_obs_view *v);
    void (*tri)(void *ctx, const mach_obs_view *v, const cmd_view *c);
    void (*clock)(void *ctx, const mach_obs_view *v, uint64_t t);
    void (*pe)(void *ctx, const mach_obs_view *v, int pe, int step);
    void (*shade)(void *ctx, const mach_obs_view *v, const mach_frame *f, uint64_t renorm, uint64_t lighting);
    /* Every PE memory word at power-up (the model's default 0): two runs
     * with different fills show which bits a program never wrote. */
    uint64_t mem_fill;
} mach_obs;

/* The TRI payload shape of a configuration. */
cmd_tri_fmt mach_tri_fmt(const mach_cfg *c);
/* 0 if the configuration is supported and its memory map fits, else -1
 * with a one-line reason in msg. */
int mach_check(const mach_cfg *c, char *msg, size_t msglen);
/* Runs a whole stream, regions on c->threads workers (the frame and the
 * statistics do not depend on the count).  0, or -1 with a reason (word
 * index) in msg. */
int mach_run(const mach_cfg *c, const uint64_t *w, size_t n, const mach_exact *exact, mach_frame *f,
             mach_stats *st, char *msg, size_t msglen);
/* The same, observed (obs may be NULL). */
int mach_run_obs(const mach_cfg *c, const uint64_t *w, size_t n, const mach_exact *exact, const mach_obs *obs,
                 mach_frame *f, mach_stats *st, char *msg, size_t msglen);
void mach_frame_free(mach_frame *f);
void mach_stats_free(mach_stats *st);

#endif
