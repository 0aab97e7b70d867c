#include "sweep/runner.h"
#include "sweep/journal.h"
#include "sweep/sidecar.h"
#include "util/afile.h"
#include "util/err.h"
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static void free_desc(context_desc *d, long long n)
{
    for (long long c = 0; d && c < n; c++) context_desc_free(&d[c]);
    free(d);
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* ---- parallel rows ------------------------------------------------------ */

typedef struct pool {
    const rows_cols *cols;
    long long n;
    atomic_llong next;
    atomic_int stop;
    runner_make_fn make;
    runner_done_fn done;
    void *ctx;
    pthread_mutex_t lock;
    int failed;
} pool;

static void *worker(void *arg)
{
    pool *p = arg;
    for (long long i; !atomic_load(&p->stop) && (i = atomic_fetch_add(&p->next, 1)) < p->n;) {
        long long row;
        pn_config cfg;
        const context *c = p->make(p->ctx, i, &row, &cfg);
        char **v = context_row(c, p->cols, row, &cfg);
        pthread_mutex_lock(&p->lock);
        if (!v) p->failed = 1;
        else if (!atomic_load(&p->stop) && p->done(p->ctx, i, row, v)) p->failed = 1;
        else if (atomic_load(&p->stop)) rows_fields_free(v, p->cols->n);
        if (p->failed) atomic_store(&p->stop, 1);
        pthread_mutex_unlock(&p->lock);
    }
    return NULL;
}

int runner_eval(const rows_cols *cols, long long n, int threads, runner_make_fn make, runner_done_fn done, void *ctx)
{
    enum { MAXT = 64 };
    pool p = {.cols = cols, .n = n, .make = make, .done = done, .ctx = ctx};
    atomic_init(&p.next, 0);
    atomic_init(&p.stop, 0);
    pthread_mutex_init(&p.lock, NULL);
    if (threads > MAXT) threads = MAXT;
    if (threads > n) threads = (int)n;
    pthread_t th[MAXT];
    int started = 0;
    for (int t = 1; t < threads; t++, started++)
        if (pthread_create(&th[t], NULL, worker, &p)) break;
    worker(&p);
    for (int t = 1; t <= started; t++) pthread_join(th[t], NULL);
    pthread_mutex_destroy(&p.lock);
    if (p.failed) return err_usage("sweep: stopped (a row could not be recorded, or out of memory)");
    return 0;
}

/* ---- progress ----------------------------------------------------------- */

void runner_progress_start(runner_progress *p, int on, long long total, long long skipped, const rows_cols *cols,
                           const char *best_metric)
{
    memset(p, 0, sizeof *p);
    p->on = on;
    p->total = total;
    p->skipped = skipped;
    p->done = skipped;
    p->t0 = p->last = now();
    p->best = INFINITY;
    p->best_row = -1;
    p->best_col = best_metric ? rows_find(cols, best_metric) : -1;
    snprintf(p->best_name, sizeof p->best_name, "%s", best_metric ? best_metric : "");
}

static void show(runner_progress *p, int final)
{
    double t = now() - p->t0, rate = t > 0 ? (double)(p->done - p->skipped) / t : 0;
    double eta = rate > 0 ? (double)(p->total - p->done) / rate : 0;
    char best[128] = "";
    if (p->best_row >= 0) snprintf(best, sizeof best, ", best %s %.4g (row %lld)", p->best_name, p->best, p->best_row);
    fprintf(stderr, "\rsweep: %lld/%lld rows, %.2f rows/s, ETA %02d:%02d:%02d%s\033[K%s", p->done, p->total, rate,
            (int)(eta / 3600), (int)fmod(eta / 60, 60), (int)fmod(eta, 60), best, final ? "\n" : "");
    fflush(stderr);
}

void runner_progress_row(runner_progress *p, char *const *vals)
{
    p->done++;
    if (p->best_col >= 0 && !strcmp(vals[ROWS_STATUS], "ok") && *vals[p->best_col]) {
        double v = strtod(vals[p->best_col], NULL);
        if (v < p->best) { p->best = v; p->best_row = strtoll(vals[ROWS_ROW], NULL, 10); }
    }
    double t = now();
    if (p->on && (t - p->last > 0.25 || p->done == p->total)) {
        p->last = t;
        show(p, 0);
    }
}

void runner_progress_end(runner_progress *p)
{
    if (p->on) show(p, 1);
}

/* ---- the sweep ---------------------------------------------------------- */

typedef struct sweep_state {
    const runner_spec *sp;
    const context *c;
    const rows_cols *cols;
    const long long *pending;
    journal *j;
    runner_progress *prog;
} sweep_state;

/* Row r's configuration: the base with the configuration axes' values. */
static void row_config(const grid *g, const pn_config *base, long long r, pn_config *cfg)
{
    int sc[GRID_NSCENE], ix[GRID_MAX_AXES];
    grid_digits(g, r, sc, ix);
    *cfg = *base;
    for (int a = 0; a < g->nax; a++) {
        char set[256];
        snprintf(set, sizeof set, "%s=%s", g->ax[a].name, g->ax[a].val[ix[a]]);
        config_set(cfg, set); /* checked by grid_add */
    }
}

static const context *make_row(void *ctx, long long i, long long *row, pn_config *cfg)
{
    sweep_state *s = ctx;
    *row = s->pending[i];
    row_config(s->sp->g, s->sp->base, *row, cfg);
    return s->c;
}

static int done_row(void *ctx, long long i, long long row, char **vals)
{
    (void)i;
    sweep_state *s = ctx;
    char *line = rows_encode(vals, s->cols->n);
    int rc = line ? journal_append(s->j, row, line) : err_usage("out of memory");
    runner_progress_row(s->prog, vals);
    free(line);
    rows_fields_free(vals, s->cols->n);
    return rc;
}

/* The scene-axis values of context c (its first row's digits). */
static void context_values(const grid *g, long long c, const char *v[GRID_NSCENE])
{
    int sc[GRID_NSCENE], ix[GRID_MAX_AXES];
    grid_digits(g, c * grid_rows_per_context(g), sc, ix);
    for (int a = 0; a < GRID_NSCENE; a++) v[a] = g->scene[a].val[sc[a]];
}

static int exists(const char *path) { return access(path, F_OK) == 0; }

/* OUT and its sidecar, rows in grid order. */
static int finish(const runner_spec *sp, const rows_cols *cols, const journal *j, const sidecar_id *id,
                  const context_desc *desc, long long nctx, long long mine, const char *side)
{
    const char **line = calloc((size_t)sp->g->nrows, sizeof *line);
    if (!line) return err_usage("out of memory");
    for (long long k = 0; k < j->n; k++)
        if (j->row[k] >= 0 && j->row[k] < sp->g->nrows && !line[j->row[k]]) line[j->row[k]] = j->line[k];
    json_t *sc = sidecar_build(id, sp->command, sp->g, desc, (int)nctx, sp->base, sp->shard_i, sp->shard_n, mine);
    int rc = sidecar_write(side, sc);
    json_decref(sc);
    afile f;
    char *head = rows_encode(cols->name, cols->n);
    if (!rc && (!head || afile_open(&f, sp->out))) rc = PN_EXIT_USAGE;
    if (!rc) {
        fputs(head, f.fp);
        for (long long r = sp->shard_i; r < sp->g->nrows; r += sp->shard_n)
            if (line[r]) fputs(line[r], f.fp);
        if (fflush(f.fp) || fsync(fileno(f.fp))) { afile_abort(&f); rc = err_usage("cannot write %s", sp->out); }
        else if (afile_commit(&f)) rc = PN_EXIT_USAGE;
    }
    free(head);
    free(line);
    return rc;
}

int runner_sweep(const runner_spec *sp)
{
    const grid *g = sp->g;
    rows_cols cols;
    if (rows_columns(&cols)) return PN_EXIT_USAGE;
    long long per = grid_rows_per_context(g), nctx = g->nrows / per;
    context_desc *desc = calloc((size_t)nctx, sizeof *desc);
    int rc = desc ? 0 : err_usage("out of memory");
    for (long long c = 0; c < nctx && !rc; c++) {
        const char *v[GRID_NSCENE];
        context_values(g, c, v);
        rc = context_check(v, sp->keys, &desc[c]);
    }
    sidecar_id id;
    sidecar_identity(g, sp->base, sp->keys_text, &cols, &id);
    char jpath[4200], side[4200], jid[64];
    snprintf(jpath, sizeof jpath, "%s.journal", sp->out);
    snprintf(side, sizeof side, "%s.json", sp->out);
    snprintf(jid, sizeof jid, "%s shard %d/%d", id.hex, sp->shard_i, sp->shard_n);
    long long mine = g->nrows / sp->shard_n + (sp->shard_i < g->nrows % sp->shard_n);
    afile probe;
    if (!rc && afile_open(&probe, sp->out)) rc = PN_EXIT_USAGE; /* the folder takes files */
    else if (!rc) afile_abort(&probe);
    if (!rc && sp->restart) { unlink(jpath); unlink(sp->out); unlink(side); }
    if (!rc && exists(sp->out) && !exists(jpath)) {
        /* finished before: this sweep's (leave it), or another file */
        json_t *o = exists(side) ? json_load_file(side, 0, NULL) : NULL;
        sidecar_info in;
        int same = o && !sidecar_info_of(o, side, &in) && !strcmp(in.sweep_id, id.hex) &&
                   in.shard_i == sp->shard_i && in.shard_n == sp->shard_n;
        json_decref(o);
        if (!same)
            rc = err_usage("%s holds another sweep (or no %s beside it); remove it or run with --restart",
                           sp->out, side);
        else
            printf("sweep: %s is complete (%lld rows of sweep %s)\n", sp->out, mine, id.hex);
        free_desc(desc, nctx);
        rows_cols_free(&cols);
        return rc;
    }
    journal j;
    if (!rc) rc = journal_open(&j, jpath, jid);
    if (rc) { free_desc(desc, nctx); rows_cols_free(&cols); return rc; }

    unsigned char *done = calloc((size_t)g->nrows / 8 + 1, 1);
    long long *pending = malloc(sizeof *pending * (size_t)(per ? per : 1)), skipped = 0;
    if (!done || !pending) rc = err_usage("out of memory");
    for (long long k = 0; k < j.n && !rc; k++) {
        long long r = j.row[k];
        if (r < 0 || r >= g->nrows || r % sp->shard_n != sp->shard_i || done[r / 8] >> (r % 8) & 1) continue;
        done[r / 8] |= (unsigned char)(1u << (r % 8));
        skipped++;
    }
    runner_progress prog;
    runner_progress_start(&prog, !sp->quiet && isatty(2), mine, skipped, &cols, sp->best);
    sweep_state st = {sp, NULL, &cols, pending, &j, &prog};
    double t0 = now();
    int region_key = config_key_find("machine.region");
    for (long long c = 0; c < nctx && !rc; c++) {
        long long np = 0;
        for (long long r = c * per; r < (c + 1) * per; r++)
            if (r % sp->shard_n == sp->shard_i && !(done[r / 8] >> (r % 8) & 1)) pending[np++] = r;
        if (!np) continue;
        const char *v[GRID_NSCENE];
        context_values(g, c, v);
        context ctx;
        if ((rc = context_open(&ctx, v, sp->keys, sp->threads))) break;
        /* the exact differences for every region side the rows use */
        int ax = -1;
        for (int a = 0; a < g->nax; a++)
            if (g->ax[a].key == region_key) ax = a;
        for (int i = 0; i < (ax < 0 ? 1 : g->ax[ax].n) && !rc; i++)
            rc = context_regions(&ctx, ax < 0 ? sp->base->region : atoi(g->ax[ax].val[i]), sp->threads);
        st.c = &ctx;
        if (!rc) rc = runner_eval(&cols, np, sp->threads, make_row, done_row, &st);
        context_close(&ctx);
    }
    runner_progress_end(&prog);
    double t = now() - t0;
    if (!rc) rc = finish(sp, &cols, &j, &id, desc, nctx, mine, side);
    if (!rc) {
        long long ran = prog.done - skipped, infeasible = 0;
        for (long long k = 0; k < j.n; k++) {
            const char *c = strchr(j.line[k], ',');
            infeasible += c && !strncmp(c, ",infeasible,", 12);
        }
        printf("sweep: %lld rows%s (%lld infeasible): %lld run in %.1f s (%.2f rows/s)", mine,
               sp->shard_n > 1 ? " in this shard" : "", infeasible, ran, t, t > 0 ? (double)ran / t : 0);
        if (skipped) printf(", %lld from an earlier run", skipped);
        printf("; wrote %s and %s\n", sp->out, side);
    }
    journal_close(&j, rc == 0);
    free(done);
    free(pending);
    free_desc(desc, nctx);
    rows_cols_free(&cols);
    return rc;
}
