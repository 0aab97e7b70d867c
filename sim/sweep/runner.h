/* runner.h — running rows: in-process, on all cores, and as a whole sweep
 * (resume, shards, crash safety, the final file).
 *
 * runner_eval runs n rows (of any contexts) on `threads` workers, each
 * taking the next row as it frees up (a row is one single-threaded
 * quantization, machine run and comparison); results are handed to done()
 * one at a time, in completion order, and never depend on the thread count.
 *
 * runner_sweep runs a grid (grid.h) to OUT:
 *   1. checks everything (scenes, views, modes, values, the output folder,
 *      an existing journal or output) before any work: exit 2 otherwise
 *   2. appends each finished row to OUT.journal (journal.h); rows already
 *      there, from an interrupted run of the same sweep, are skipped
 *   3. when every row of its shard is in, writes OUT (header and rows in
 *      grid order) and OUT.json (sidecar.h), then deletes the journal
 * so OUT is byte-identical however the sweep was run: in one go, on any
 * thread count, killed and resumed, or in shards merged by merge.h.  An
 * existing complete OUT of the same sweep is left as it is. */
#ifndef RUNNER_H
#define RUNNER_H

#include "config/config.h"
#include "sweep/context.h"
#include "sweep/grid.h"
#include "sweep/rows.h"

/* make(ctx, i, &row, cfg): row i's context, grid index and configuration
 * (called concurrently: must only read shared state); done(ctx, i, row,
 * vals): its values (cols->n strings, the callee frees them with
 * rows_fields_free), serialized; returns nonzero to stop the run. */
typedef const context *(*runner_make_fn)(void *ctx, long long i, long long *row, pn_config *cfg);
typedef int (*runner_done_fn)(void *ctx, long long i, long long row, char **vals);
/* 0, or 2 if done() stopped it or memory ran out. */
int runner_eval(const rows_cols *cols, long long n, int threads, runner_make_fn make, runner_done_fn done, void *ctx);

/* Progress on a terminal: "done/total rows, rate, ETA, best so far". */
typedef struct runner_progress {
    int on;                 /* stderr is a TTY and not --quiet */
    long long done, total, skipped;
    double t0, last;
    int best_col;           /* column of the "best" metric (lowest wins), or -1 */
    double best;
    long long best_row;
    char best_name[64];
} runner_progress;
void runner_progress_start(runner_progress *p, int on, long long total, long long skipped, const rows_cols *cols,
                           const char *best_metric);
void runner_progress_row(runner_progress *p, char *const *vals);
void runner_progress_end(runner_progress *p);

typedef struct runner_spec {
    const grid *g;
    const pn_config *base;     /* --config / --set applied, auto marks kept */
    const scenefile *keys;     /* the scene file and options every context shares, or NULL */
    const char *keys_text;     /* the same as text (scenefile_given), for the identity */
    int shard_i, shard_n;      /* 0/1 for the whole sweep */
    int threads;
    const char *out;           /* the CSV */
    const char *command;       /* the sweep's command line (sidecar.h) */
    int restart;               /* discard an existing journal and output */
    int quiet;                 /* no progress even on a terminal */
    const char *best;          /* progress: the metric whose lowest row is shown */
} runner_spec;
/* 0 done, or 2 after one message. */
int runner_sweep(const runner_spec *sp);

#endif
