#include "sweep/opteval.h"
#include "config/autokey.h"
#include "render/render.h"
#include "sweep/runner.h"
#include "sweep/sidecar.h"
#include "util/afile.h"
#include "util/err.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The configuration values of search point x. */
void opteval_actual(const opteval *o, const int *x, int *a)
{
    for (int k = 0; k < o->sp->nknob; k++) a[k] = x[k];
    if (o->rel) a[o->kw] = opteval_clamp(x[o->kb] + x[o->kw], o->sp->knob[o->kw].lo, o->sp->knob[o->kw].hi);
}

/* a: configuration values (actual). */
void opteval_config(const opteval *o, const int *a, pn_config *c)
{
    *c = *o->sp->base;
    for (int k = 0; k < o->sp->nknob; k++) {
        config_key_set_int(c, o->sp->knob[k].key, a[k]);
        c->auto_keys &= ~(1ull << o->sp->knob[k].key);
    }
}

static const context *make_eval(void *p, long long i, long long *row, pn_config *cfg)
{
    opteval *o = p;
    *row = o->rows + i;
    opteval_config(o, o->cur, cfg);
    return &o->ctx[i];
}

static int done_eval(void *p, long long i, long long row, char **vals)
{
    opteval *o = p;
    char *line = rows_encode(vals, o->cols.n);
    int rc = line ? journal_append(&o->j, row, line) : err_usage("out of memory");
    free(line);
    o->batch[i] = vals;
    return rc;
}

int opteval_same(const opteval *o, const int *a, const int *b)
{
    for (int k = 0; k < o->sp->nknob; k++)
        if (a[k] != b[k]) return 0;
    return 1;
}

/* Evaluates x on every context (rows from an earlier run's journal where
 * it has them), once; NULL if the run must stop. */
const opteval_point *opteval_eval(opteval *o, const int *xs)
{
    int x[OPTIMIZER_MAX_KNOBS] = {0};
    opteval_actual(o, xs, x);
    for (int e = 0; e < o->nev; e++)
        if (opteval_same(o, o->ev[e].x, x)) return &o->ev[e];
    if (o->failed) return NULL;
    opteval_point *grown = realloc(o->ev, sizeof *grown * (size_t)(o->nev + 1));
    if (!grown) { o->failed = err_usage("out of memory"); return NULL; }
    o->ev = grown;
    opteval_point *ev = &o->ev[o->nev];
    memset(ev, 0, sizeof *ev);
    memcpy(ev->x, x, sizeof ev->x);
    memcpy(ev->xs, xs, sizeof ev->xs);
    char **b[64] = {0};
    o->batch = b;
    o->cur = ev->x;
    int have = 0;
    for (int c = 0; c < o->nctx; c++) {
        long long r = o->rows + c;
        int n;
        if (r < o->njline && o->jline[r]) {
            char *l = strdup(o->jline[r]);
            if (l) l[strlen(l) - 1] = 0;
            if (!l || rows_decode(l, &b[c], &n) || n != o->cols.n) {
                free(l);
                o->failed = err_usage("%s: does not match this search; run with --restart", o->j.path);
                return NULL;
            }
            free(l);
            have++;
        }
    }
    if (have && have != o->nctx) {
        o->failed = err_usage("%s: does not match this search; run with --restart", o->j.path);
        return NULL;
    }
    if (!have && runner_eval(&o->cols, o->nctx, o->sp->threads, make_eval, done_eval, o)) {
        o->failed = PN_EXIT_USAGE;
        return NULL;
    }
    /* an earlier run's rows must be of this configuration */
    pn_config cfg;
    opteval_config(o, x, &cfg);
    for (int k = 0; k < o->sp->nknob && have; k++) {
        char v[64];
        config_key_value(&cfg, o->sp->knob[k].key, v, sizeof v);
        for (int c = 0; c < o->nctx; c++)
            if (strcmp(b[c][o->cols.first_key + o->sp->knob[k].key], v)) {
                o->failed = err_usage("%s: does not match this search; run with --restart", o->j.path);
                return NULL;
            }
    }
    ev->pass = ev->rest = 1;
    for (int c = 0; c < o->nctx; c++) {
        ev->pass &= objective_meets(o->sp->tgt, o->sp->ntgt, b[c]);
        ev->rest &= objective_meets(o->sp->tgt + 1, o->sp->ntgt - 1, b[c]);
        double e = objective_value(o->sp->tgt[0].col, b[c]), cost = objective_row_cost(o->sp->cost, &o->cols, b[c]);
        ev->err = c && ev->err > e ? ev->err : e;
        ev->cost = c && ev->cost > cost ? ev->cost : cost;
        rows_fields_free(b[c], o->cols.n);
    }
    o->rows += o->nctx;
    o->nev++;
    return ev;
}

int opteval_passes(opteval *o, const int *x)
{
    const opteval_point *e = opteval_eval(o, x);
    return e && e->pass;
}

double opteval_cost(opteval *o, const int *x)
{
    const opteval_point *e = opteval_eval(o, x);
    return e && e->pass ? e->cost : INFINITY;
}

/* Whether search point x is a configuration the machine takes (the one
 * validation every command uses; no frame is drawn). */
int opteval_feasible(const opteval *o, const int *x)
{
    int a[OPTIMIZER_MAX_KNOBS];
    pn_config c;
    char why[1024];
    opteval_actual(o, x, a);
    opteval_config(o, a, &c);
    err_capture(why, sizeof why);
    int ok = !autokey_resolve(&c) && !render_check(&c, why, sizeof why);
    err_capture(NULL, 0);
    return ok;
}

/* x: configuration values. */
void opteval_describe(const opteval *o, const int *x, char *buf, size_t n)
{
    size_t at = 0;
    buf[0] = 0;
    for (int k = 0; k < o->sp->nknob && at < n; k++)
        at += (size_t)snprintf(buf + at, n - at, "%s%s=%d", k ? " " : "", o->sp->knob[k].name, x[k]);
}

int opteval_write(const opteval *o, const char *hex, const int *best, int found, double grid_configs)
{
    const optimizer_spec *sp = o->sp;
    const char **line = calloc((size_t)(o->rows ? o->rows : 1), sizeof *line);
    if (!line) return err_usage("out of memory");
    for (long long k = 0; k < o->j.n; k++)
        if (o->j.row[k] >= 0 && o->j.row[k] < o->rows) line[o->j.row[k]] = o->j.line[k];
    for (long long r = 0; r < o->rows; r++)
        if (!line[r] && r < o->njline) line[r] = o->jline[r];
    char side[4200], bestd[512];
    snprintf(side, sizeof side, "%s.json", sp->out);
    opteval_describe(o, best, bestd, sizeof bestd);
    context_desc *d = calloc((size_t)o->nctx, sizeof *d);
    for (int c = 0; c < o->nctx && d; c++) d[c] = o->ctx[c].d;
    sidecar_id id;
    snprintf(id.hex, sizeof id.hex, "%s", hex);
    json_t *js = d ? sidecar_build(&id, sp->command, sp->g, d, o->nctx, sp->base, 0, 1, o->rows) : NULL;
    free(d);
    if (js) {
        json_t *tg = json_array(), *kn = json_array();
        for (int i = 0; i < sp->ntgt; i++) json_array_append_new(tg, json_string(sp->tgt[i].text));
        for (int k = 0; k < sp->nknob; k++) json_array_append_new(kn, json_string(sp->knob[k].name));
        json_object_set_new(js, "rows", json_integer(o->rows));
        json_object_set_new(js, "optimize", json_pack("{s:s,s:s,s:o,s:o,s:i,s:f,s:s?}", "method", sp->fxpopt ? "fxpopt" : "pnsim",
                                                      "cost", objective_cost_name(sp->cost), "knobs", kn, "targets", tg,
                                                      "evaluations", o->nev, "grid_configurations", grid_configs,
                                                      "best", found ? bestd : NULL));
    }
    int rc = js ? sidecar_write(side, js) : err_usage("out of memory");
    json_decref(js);
    afile f;
    char *head = rows_encode(o->cols.name, o->cols.n);
    if (!rc && (!head || afile_open(&f, sp->out))) rc = PN_EXIT_USAGE;
    if (!rc) {
        fputs(head, f.fp);
        for (long long r = 0; r < o->rows; r++)
            if (line[r]) fputs(line[r], f.fp);
        if (afile_commit(&f)) rc = PN_EXIT_USAGE;
    }
    free(head);
    free(line);
    return rc;
}

void opteval_front(const opteval *o, const int *best, int found, const int *base)
{
    double *err = malloc(sizeof *err * (size_t)(o->nev ? o->nev : 1)), *cost = malloc(sizeof *cost * (size_t)(o->nev ? o->nev : 1));
    int *idx = malloc(sizeof *idx * (size_t)(o->nev ? o->nev : 1));
    if (!err || !cost || !idx) { free(err); free(cost); free(idx); return; }
    /* the front of the first target's metric against the cost, over the
     * configurations that meet every other target */
    for (int e = 0; e < o->nev; e++) {
        err[e] = o->ev[e].rest ? o->ev[e].err : INFINITY;
        cost[e] = o->ev[e].cost;
    }
    int m = objective_pareto(err, cost, o->nev, idx), base_on = 0;
    printf("optimize: Pareto front (%s against %s cost, where the other targets hold), %d of %d evaluations:\n",
           o->cols.name[o->sp->tgt[0].col], objective_cost_name(o->sp->cost), m, o->nev);
    for (int i = 0; i < m; i++) {
        char d[512];
        const opteval_point *e = &o->ev[idx[i]];
        opteval_describe(o, e->x, d, sizeof d);
        int is_best = found && opteval_same(o, e->x, best), is_base = opteval_same(o, e->x, base);
        base_on |= is_base;
        printf("  cost %-10.6g %s %-10.4g %s  %s%s%s\n", e->cost, o->cols.name[o->sp->tgt[0].col], e->err, d,
               e->pass ? "meets" : "misses", is_best ? "  <- cheapest meeting the targets" : "",
               is_base ? "  <- the base configuration" : "");
    }
    const opteval_point *b = NULL;
    for (int e = 0; e < o->nev; e++)
        if (opteval_same(o, o->ev[e].x, base)) b = &o->ev[e];
    if (b && !base_on)
        printf("optimize: the base configuration (cost %g, %s %.4g, %s) is not on the front\n", b->cost,
               o->cols.name[o->sp->tgt[0].col], b->err, b->pass ? "meets the targets" : "misses the targets");
    free(err); free(cost); free(idx);
}

