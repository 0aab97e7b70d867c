/* opteval.h — the optimizer's evaluated configurations (optimizer.h):
 * search points and their configurations, each evaluated once on every
 * scene context (one row each, journaled, replayed from an earlier run's
 * journal), whether it meets the targets and what it costs; and the
 * output: the CSV and sidecar of every evaluation, the Pareto front.
 * Internal to the optimizer. */
#ifndef OPTEVAL_H
#define OPTEVAL_H

#include "sweep/context.h"
#include "sweep/journal.h"
#include "sweep/optimizer.h"
#include "sweep/rows.h"

typedef struct opteval_point {
    int x[OPTIMIZER_MAX_KNOBS];   /* configuration values */
    int xs[OPTIMIZER_MAX_KNOBS];  /* the search point that asked for it */
    int pass, rest;   /* meets every target; every target but the first (the front's error axis) */
    double err, cost;
} opteval_point;

typedef struct opteval {
    const optimizer_spec *sp;
    /* search coordinates: normal.width is searched as its guard bits
     * above normal.bits when both are knobs (raising the stored width then
     * keeps the drift margin); lo/hi are the search ranges */
    int kw, kb, rel;
    int lo[OPTIMIZER_MAX_KNOBS], hi[OPTIMIZER_MAX_KNOBS];
    rows_cols cols;
    context *ctx;
    int nctx;
    journal j;
    char **jline;        /* journal lines by row, from an earlier run */
    long long njline;
    opteval_point *ev;
    int nev;
    long long rows;      /* rows written (evaluations x contexts) */
    char ***batch;       /* the current evaluation's rows, by context */
    const int *cur;      /* the configuration being evaluated */
    int failed;
} opteval;

static inline int opteval_clamp(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }

/* The configuration values a of search point x, and the configuration of a. */
void opteval_actual(const opteval *o, const int *x, int *a);
void opteval_config(const opteval *o, const int *a, pn_config *c);
/* Whether two value vectors are equal. */
int opteval_same(const opteval *o, const int *a, const int *b);
/* Search point x evaluated on every context (once); NULL if the run must
 * stop (o->failed says why). */
const opteval_point *opteval_eval(opteval *o, const int *x);
/* It meets every target; its cost if so, else +inf. */
int opteval_passes(opteval *o, const int *x);
double opteval_cost(opteval *o, const int *x);
/* Whether the machine takes x at all (render_check; nothing is drawn). */
int opteval_feasible(const opteval *o, const int *x);
/* "normal.bits=19 normal.width=67 ..." of configuration values x. */
void opteval_describe(const opteval *o, const int *x, char *buf, size_t n);
/* OPT.csv (every evaluation, in order) and its sidecar: 0 or 2. */
int opteval_write(const opteval *o, const char *hex, const int *best, int found, double grid_configs);
/* The Pareto front on stdout, marking best and the base. */
void opteval_front(const opteval *o, const int *best, int found, const int *base);

#endif
