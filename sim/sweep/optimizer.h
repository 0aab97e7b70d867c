/* optimizer.h — the cheapest configuration that meets every target
 * (objective.h) on every scene context, searched one knob at a time.
 *
 * The anchor is MATLAB Fixed-Point Designer's fxpopt (allowable word
 * lengths, a tolerance, a bit-sum objective and patience).  Method
 * "pnsim" (the default) differs where the machine's theory helps:
 *   1. start  from the theory: renorm.frac from the renormalization bound
 *             asin(sqrt3 2^-F / (1 - 2^-F)) <= half the angle target,
 *             normal.bits from the stored-component bound
 *             sqrt3 2^-(bits-3) <= half the target (and frac + 2),
 *             normal.width = normal.bits + the guard bits of the frame's
 *             normal degree (fdiff_guard_bits); other knobs at the base.
 *             With both normal knobs, normal.width is searched as its
 *             guard bits above normal.bits
 *             A start the machine refuses (a constraint between keys) is
 *             moved to the nearest one it takes by one knob
 *   2. repair if the start fails, the smallest blend of it toward the
 *             largest configuration the machine takes that passes
 *             (bisection on the blend, each blend moved as above)
 *   3. descend knob by knob, the least passing value by bisection (the
 *             error falls as a knob grows), repeated until nothing moves
 *   4. trade  lower one knob by one or two steps (the moves that save
 *             the most first) and raise another by the least that passes
 *             again, keeping a cheaper point and descending from it, until
 *             `patience` trades in a row bring nothing
 * Method "fxpopt" is a greedy descent in fxpopt's manner (our own, not
 * MathWorks' code), for comparison: every knob at its maximum, then one
 * step down at a time, round robin, kept when it passes; stop after
 * MaxIterations (--max-evals, default 50 as fxpopt's) evaluations or
 * Patience (10) in a row without a new best.
 * The configuration the base names (knobs at their base values) is
 * evaluated first, so the shipped defaults can be placed on the front.
 * Every evaluation is one row per context in the output CSV (a sweep's
 * columns; row = evaluation x contexts + context), journaled like a
 * sweep (the search is deterministic, so a rerun replays and resumes). */
#ifndef OPTIMIZER_H
#define OPTIMIZER_H

#include "config/config.h"
#include "geom/scenefile.h"
#include "sweep/grid.h"
#include "sweep/objective.h"

#define OPTIMIZER_MAX_KNOBS 16

typedef struct optimizer_knob {
    char name[64];
    int key, lo, hi;
} optimizer_knob;

typedef struct optimizer_spec {
    const grid *g;            /* scene axes only */
    const pn_config *base;
    const scenefile *keys;    /* as runner_spec */
    const char *keys_text;
    optimizer_knob knob[OPTIMIZER_MAX_KNOBS];
    int nknob;
    objective_target tgt[OBJECTIVE_MAX];
    int ntgt;
    objective_cost cost;
    int fxpopt;               /* the comparison method */
    int patience;
    int max_evals;            /* fxpopt's MaxIterations (default 50); 0: no limit */
    int threads;
    const char *out;
    const char *command;
    int quiet, restart;
} optimizer_spec;

/* "normal.bits" or "normal.bits=8..32" (an integer key): 0 or 2. */
int optimizer_parse_knob(const char *s, optimizer_knob *k);
/* 0 found and written, 1 nothing in the ranges meets the targets (the
 * evaluations are still written), 2 after one message. */
int optimizer_run(const optimizer_spec *sp);

#endif
