/* machine.h — the renderer: consumes a command stream (cmd.h) and produces
 * the frame, counting every cycle.
 *
 * Per region (REGION ... SHADE):
 *   TRI    three evaluators (pee.h) — edge, depth, normal — start at
 *          clocks 0, 3R and 4R on the triangle's 3 edges, depth and 3
 *          normal components, so each pixel's values arrive in the order
 *          its processor needs them, and each processor decides on arrival:
 *            covered  = E0 >= 0 and E1 >= 0 and E2 >= 0   (sign bits)
 *            z        = depth register >> gd, unsigned depth.bits (TRN, SAT)
 *            pass     = covered and z < Z        (ties keep the earlier)
 *            if pass: Z = z, n.c = normal register c >> gn, signed
 *                     normal.bits (normal.qmode, normal.omode), surface = id
 *          Processor work happens in the delivery clocks, so a TRI costs
 *          4R + pee_cycles(3) = 8R - 1 clocks, booked as coverage 3R,
 *          depth R, normals 4R - 1 (with the pipeline drain).
 *   SHADE  every processor in lockstep runs renormalization (renorm.h) and
 *          lighting (light.h) on its stored normal; processors with no
 *          surface output the background colour.  The cost is the two
 *          programs' (data-independent) latencies, plus one clock to write
 *          the frame buffer.
 * Processors of a region that fall outside the image are disabled.
 *
 * Two speeds: with clocked = 1 every unit is clocked cycle by cycle; with
 * clocked = 0 the functional twins run.  Bits and cycle counts are the same.
 */
#ifndef MACHINE_H
#define MACHINE_H

#include <stddef.h>
#include <stdint.h>
#include "fx.h"
#include "pee.h"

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

enum { MACH_PH_COVERAGE, MACH_PH_DEPTH, MACH_PH_NORMALS, MACH_PH_RENORM, MACH_PH_LIGHTING,
       MACH_PH_FBWRITE, MACH_NPHASE };

typedef struct mach_stats {
    uint64_t cycles[MACH_NPHASE];
    uint64_t total_cycles;
    uint64_t regions, tris;
    uint64_t *region_cycles;     /* per region index; malloc'd */
    int nregion;
    uint64_t pe_slots_tri;       /* sum over TRIs of processors inside the image */
    uint64_t pe_covered;         /* sum over TRIs of covered processors */
    uint64_t pe_pass;            /* sum over TRIs of processors passing depth */
    uint64_t pe_slots_shade, pe_shaded;
    uint64_t overflow_edge, overflow_depth, overflow_normal; /* evaluator monitor */
    fx_ctr store_depth, store_normal;  /* register -> memory quantization */
    fx_ctr shade_ctr;                  /* renormalization and lighting */
    uint64_t zero_normals;             /* renormalization saw |n| = 0 */
    uint64_t busy_mul, busy_sqrt, busy_div; /* per-processor unit busy cycles, summed */
    uint64_t mem_bits_used;
} mach_stats;

/* Model-only side band for the evaluator's overflow monitor: the exact
 * (unwrapped) register images of every TRI, in stream order, as setup
 * computed them.  The stream carries registers mod 2^W, from which the
 * true value at a pixel cannot be known; without the side band (a stream
 * read from a file) the monitor reads the sign-extended registers, which
 * over-reports where setup's values wrapped (documented in the stats). */
typedef struct mach_exact {
    const pee_i256 *img;
    size_t n;
} mach_exact;

/* 0 if the configuration is supported and its memory map fits, else -1
 * with a one-line reason in msg. */
int mach_check(const mach_cfg *c, char *msg, size_t msglen);
/* Runs a whole stream, regions on c->threads workers (the frame and the
 * statistics do not depend on the count).  0, or -1 with a reason (word
 * index) in msg. */
int mach_run(const mach_cfg *c, const uint64_t *w, size_t n, const mach_exact *exact, mach_frame *f,
             mach_stats *st, char *msg, size_t msglen);
void mach_frame_free(mach_frame *f);
void mach_stats_free(mach_stats *st);

#endif
