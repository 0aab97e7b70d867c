#include "sweep/optimizer.h"
#include "setup/fdiff.h"
#include "sweep/opteval.h"
#include "sweep/sidecar.h"
#include "util/afile.h"
#include "util/err.h"
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int optimizer_parse_knob(const char *s, optimizer_knob *k)
{
    const char *eq = strchr(s, '=');
    memset(k, 0, sizeof *k);
    snprintf(k->name, sizeof k->name, "%.*s", (int)(eq ? eq - s : (long)strlen(s)), s);
    k->key = config_key_find(k->name);
    if (k->key < 0) return err_usage("--knobs: unknown configuration key '%s'", k->name);
    if (config_key_kind(k->key) != CONFIG_INT) return err_usage("--knobs: %s is not an integer key", k->name);
    double lo, hi;
    config_key_range(k->key, &lo, &hi);
    k->lo = (int)lo;
    k->hi = (int)hi;
    if (eq) {
        int a, b, n = 0;
        if (sscanf(eq + 1, "%d..%d%n", &a, &b, &n) != 2 || eq[1 + n])
            return err_usage("--knobs: '%s' is not KEY or KEY=lo..hi", s);
        if (a > b) return err_usage("--knobs: %s: reversed range (%d > %d)", k->name, a, b);
        if (a < lo || b > hi) return err_usage("--knobs: %s: %d..%d is outside %g..%g", k->name, a, b, lo, hi);
        k->lo = a;
        k->hi = b;
    }
    return 0;
}

/* ---- the search ------------------------------------------------------------- */

static int knob_index(const optimizer_spec *sp, const char *name)
{
    for (int k = 0; k < sp->nknob; k++)
        if (!strcmp(sp->knob[k].name, name)) return k;
    return -1;
}

/* The theory's start (optimizer.h, step 1). */
static void theory_start(const opteval *o, int *x)
{
    const optimizer_spec *sp = o->sp;
    double t = INFINITY;
    int angle = rows_find(&o->cols, "angle.max");
    for (int i = 0; i < sp->ntgt; i++)
        if (sp->tgt[i].col == angle && (sp->tgt[i].op == OBJECTIVE_LE || sp->tgt[i].op == OBJECTIVE_LT))
            t = fmin(t, sp->tgt[i].v);
    int deg = 1;
    for (int c = 0; c < o->nctx; c++) deg = fmax(deg, setup_exact_degree(o->ctx[c].ex));
    for (int k = 0; k < sp->nknob; k++) x[k] = opteval_clamp(config_key_int(sp->base, sp->knob[k].key), sp->knob[k].lo, sp->knob[k].hi);
    if (o->rel) x[o->kw] = opteval_clamp(x[o->kw] - x[o->kb], o->lo[o->kw], o->hi[o->kw]);
    int kf = knob_index(sp, "renorm.frac"), kb = knob_index(sp, "normal.bits"), kw = knob_index(sp, "normal.width");
    double half = t / 2 * M_PI / 180;
    if (kf >= 0 && isfinite(t)) {
        int F = 4;
        while (F < 30 && asin(fmin(1, sqrt(3) * ldexp(1, -F) / (1 - ldexp(1, -F)))) > half) F++;
        x[kf] = opteval_clamp(F, sp->knob[kf].lo, sp->knob[kf].hi);
    }
    int frac = kf >= 0 ? x[kf] : sp->base->unit_frac;
    if (kb >= 0) {
        int nb = isfinite(t) ? (int)ceil(3 + log2(sqrt(3) / half)) : x[kb];
        x[kb] = opteval_clamp(nb > frac + 2 ? nb : frac + 2, sp->knob[kb].lo, sp->knob[kb].hi);
    }
    int bits = kb >= 0 ? x[kb] : sp->base->normal_bits;
    int R = sp->base->region;
    int g = fdiff_guard_bits(deg, R);
    if (kw >= 0) x[kw] = o->rel ? opteval_clamp(g, o->lo[kw], o->hi[kw]) : opteval_clamp(bits + g, o->lo[kw], o->hi[kw]);
}

/* The largest configuration the machine takes: every knob at its maximum,
 * then, knob by knob, lowered by bisection as far as the constraints
 * between keys need (e.g. shade.frac + 4 <= normal.bits).  0 if none. */
static int feasible_top(const opteval *o, int *top)
{
    const optimizer_spec *sp = o->sp;
    for (int k = 0; k < sp->nknob; k++) top[k] = o->hi[k];
    for (int pass = 0; pass < 4 && !opteval_feasible(o, top); pass++)
        for (int k = 0; k < sp->nknob && !opteval_feasible(o, top); k++) {
            int y[OPTIMIZER_MAX_KNOBS];
            memcpy(y, top, sizeof y);
            y[k] = o->lo[k];
            if (!opteval_feasible(o, y)) continue; /* this knob alone cannot make it */
            int a = o->lo[k], b = top[k];  /* a feasible, b not */
            while (b - a > 1) {
                y[k] = a + (b - a) / 2;
                if (opteval_feasible(o, y)) a = y[k];
                else b = y[k];
            }
            top[k] = a;
        }
    return opteval_feasible(o, top);
}

/* Moves x to the nearest configuration the machine takes by changing one
 * knob, the least change first (the lower value on a tie: cheaper); x is
 * left as it is if no single knob can do it. */
static void nearest_feasible(const opteval *o, int *x)
{
    const optimizer_spec *sp = o->sp;
    if (opteval_feasible(o, x)) return;
    int span = 0;
    for (int k = 0; k < sp->nknob; k++) span = fmax(span, o->hi[k] - o->lo[k]);
    for (int d = 1; d <= span; d++)
        for (int sgn = -1; sgn <= 1; sgn += 2)
            for (int k = 0; k < sp->nknob; k++) {
                int y[OPTIMIZER_MAX_KNOBS];
                memcpy(y, x, sizeof y);
                y[k] += sgn * d;
                if (y[k] < o->lo[k] || y[k] > o->hi[k] || !opteval_feasible(o, y)) continue;
                memcpy(x, y, sizeof y);
                return;
            }
}

/* Step 2: the least blend of x toward the feasible maxima that passes
 * (each blend moved to the nearest configuration the machine takes). */
static int repair(opteval *o, int *x)
{
    const optimizer_spec *sp = o->sp;
    int top[OPTIMIZER_MAX_KNOBS], y[OPTIMIZER_MAX_KNOBS], span = 1;
    if (!feasible_top(o, top)) return 0;
    for (int k = 0; k < sp->nknob; k++) {
        if (top[k] < x[k]) top[k] = x[k];
        span = fmax(span, top[k] - x[k]);
    }
    if (!opteval_passes(o, top)) return 0;
    int a = 0, b = span; /* a: fails (x itself), b: passes (top) */
    while (b - a > 1) {
        int m = a + (b - a) / 2;
        for (int k = 0; k < sp->nknob; k++) y[k] = x[k] + (int)ceil((double)(top[k] - x[k]) * m / span);
        nearest_feasible(o, y);
        if (opteval_passes(o, y)) b = m;
        else a = m;
        if (o->failed) return 0;
    }
    if (b == span) memcpy(x, top, sizeof top);
    else {
        for (int k = 0; k < sp->nknob; k++) x[k] = x[k] + (int)ceil((double)(top[k] - x[k]) * b / span);
        nearest_feasible(o, x);
    }
    return 1;
}

/* Step 3: each knob to its least passing value, until nothing moves. */
static void descend(opteval *o, int *x)
{
    const optimizer_spec *sp = o->sp;
    for (int moved = 1, pass = 0; moved && pass < 8 && !o->failed; pass++) {
        moved = 0;
        for (int k = 0; k < sp->nknob && !o->failed; k++) {
            int y[OPTIMIZER_MAX_KNOBS];
            memcpy(y, x, sizeof y);
            int a = o->lo[k] - 1, b = x[k]; /* a fails (below the range), b passes */
            while (b - a > 1) {
                y[k] = a + (b - a) / 2;
                if (opteval_passes(o, y)) b = y[k];
                else a = y[k];
            }
            if (b != x[k]) { x[k] = b; moved = 1; }
        }
    }
}

/* Step 4: trades between knobs that lower the cost: one knob down by
 * one or two steps (those that save the most first; a step that saves
 * nothing cannot pay for a trade), another up by the least that passes
 * again; `patience` fruitless trades in a row end it. */
typedef struct move { double saving; int i, d; } move;

/* The cost saved per step down knob i from x, from a point already
 * evaluated that differs from x only there; NAN if there is none. */
static double per_step(const opteval *o, const int *x, int i, double c0)
{
    for (int e = 0; e < o->nev; e++) {
        const opteval_point *v = &o->ev[e];
        int same = v->xs[i] < x[i] && isfinite(v->cost);
        for (int k = 0; k < o->sp->nknob && same; k++) same = k == i || v->xs[k] == x[k];
        if (same) return (c0 - v->cost) / (x[i] - v->xs[i]);
    }
    return NAN;
}

static void trade(opteval *o, int *x)
{
    const optimizer_spec *sp = o->sp;
    for (int again = 1; again && !o->failed;) {
        again = 0;
        double c0 = opteval_cost(o, x);
        move mv[2 * OPTIMIZER_MAX_KNOBS];
        int nm = 0, idle = 0;
        for (int i = 0; i < sp->nknob; i++) {
            double ps = per_step(o, x, i, c0);
            if (isnan(ps) && x[i] > o->lo[i]) { /* learn it from one step down */
                int y[OPTIMIZER_MAX_KNOBS];
                memcpy(y, x, sizeof y);
                y[i]--;
                const opteval_point *e = opteval_eval(o, y);
                if (!e) return;
                ps = isfinite(e->cost) ? c0 - e->cost : NAN;
            }
            for (int d = 1; d <= 2 && x[i] - d >= o->lo[i] && ps > 0; d++) mv[nm++] = (move){d * ps, i, d};
        }
        for (int a = 1; a < nm; a++) /* most saving first, stable */
            for (int b = a; b > 0 && mv[b].saving > mv[b - 1].saving; b--) {
                move t = mv[b]; mv[b] = mv[b - 1]; mv[b - 1] = t;
            }
        for (int m = 0; m < nm && !again && idle < sp->patience && !o->failed; m++)
            for (int j = 0; j < sp->nknob && !again && idle < sp->patience; j++) {
                if (j == mv[m].i) continue;
                int y[OPTIMIZER_MAX_KNOBS];
                memcpy(y, x, sizeof y);
                y[mv[m].i] -= mv[m].d;
                for (int up = 1; up <= 2 * mv[m].d + 2 && y[j] < o->hi[j] && !o->failed; up++) {
                    y[j]++;
                    double c = opteval_cost(o, y);
                    if (c < c0) { memcpy(x, y, sizeof y); again = 1; break; }
                    if (isfinite(c)) break; /* passes but dearer: more of j only costs more */
                }
                idle += !again;
            }
        if (again) descend(o, x);
    }
}

/* fxpopt's manner: from the maxima, one step down at a time. */
static int greedy(opteval *o, int *x)
{
    const optimizer_spec *sp = o->sp;
    if (!feasible_top(o, x) || !opteval_passes(o, x)) return 0; /* fxpopt starts where every type is widest */
    int iters = 1, idle = 0, cap = sp->max_evals ? sp->max_evals : 50;
    for (int moved = 1; moved && iters < cap && idle < sp->patience && !o->failed;) {
        moved = 0;
        for (int k = 0; k < sp->nknob && iters < cap && idle < sp->patience; k++) {
            if (x[k] <= o->lo[k]) continue;
            x[k]--;
            iters++;
            if (opteval_passes(o, x)) { moved = 1; idle = 0; }
            else { x[k]++; idle++; }
        }
    }
    return 1;
}

/* ---- the run ---------------------------------------------------------------- */

static void identity(const optimizer_spec *sp, const rows_cols *cols, char *hex)
{
    sidecar_id id;
    sidecar_identity(sp->g, sp->base, sp->keys_text, cols, &id);
    char text[4096];
    int n = snprintf(text, sizeof text, "%s optimize 3 %s cost %s patience %d evals %d", id.hex,
                     sp->fxpopt ? "fxpopt" : "pnsim", objective_cost_name(sp->cost), sp->patience, sp->max_evals);
    for (int k = 0; k < sp->nknob; k++) n += snprintf(text + n, sizeof text - (size_t)n, " %s=%d..%d", sp->knob[k].name, sp->knob[k].lo, sp->knob[k].hi);
    for (int i = 0; i < sp->ntgt; i++) n += snprintf(text + n, sizeof text - (size_t)n, " %s", sp->tgt[i].text);
    uint64_t h = 14695981039346656037ull;
    for (int i = 0; i < n; i++) h = (h ^ (unsigned char)text[i]) * 1099511628211ull;
    snprintf(hex, 17, "%016llx", (unsigned long long)h);
}

int optimizer_run(const optimizer_spec *sp)
{
    opteval o = {.sp = sp};
    if (rows_columns(&o.cols)) return PN_EXIT_USAGE;
    long long per = grid_rows_per_context(sp->g);
    o.nctx = (int)(sp->g->nrows / per);
    int rc = o.nctx > 64 ? err_usage("optimize: more than 64 scene contexts") : 0;
    context_desc d;
    for (int c = 0; c < o.nctx && !rc; c++) {
        const char *v[GRID_NSCENE];
        int sc[GRID_NSCENE], ix[GRID_MAX_AXES];
        grid_digits(sp->g, c * per, sc, ix);
        for (int a = 0; a < GRID_NSCENE; a++) v[a] = sp->g->scene[a].val[sc[a]];
        rc = context_check(v, sp->keys, &d);
        if (!rc) context_desc_free(&d);
    }
    char hex[17], jpath[4200];
    identity(sp, &o.cols, hex);
    snprintf(jpath, sizeof jpath, "%s.journal", sp->out);
    afile probe;
    if (!rc && afile_open(&probe, sp->out)) rc = PN_EXIT_USAGE;
    else if (!rc) afile_abort(&probe);
    if (!rc && sp->restart) unlink(jpath);
    if (!rc) rc = journal_open(&o.j, jpath, hex);
    if (rc) { rows_cols_free(&o.cols); return rc; }
    /* an earlier run's rows, replayed by row as the search asks for them */
    for (long long k = 0; k < o.j.n; k++) o.njline = o.j.row[k] + 1 > o.njline ? o.j.row[k] + 1 : o.njline;
    o.jline = calloc((size_t)(o.njline ? o.njline : 1), sizeof *o.jline);
    for (long long k = 0; k < o.j.n && o.jline; k++) o.jline[o.j.row[k]] = o.j.line[k];
    o.ctx = calloc((size_t)o.nctx, sizeof *o.ctx);
    if (!o.jline || !o.ctx) rc = err_usage("out of memory");
    int opened = 0;
    for (int c = 0; c < o.nctx && !rc; c++, opened++) {
        const char *v[GRID_NSCENE];
        int sc[GRID_NSCENE], ix[GRID_MAX_AXES];
        grid_digits(sp->g, c * per, sc, ix);
        for (int a = 0; a < GRID_NSCENE; a++) v[a] = sp->g->scene[a].val[sc[a]];
        rc = context_open(&o.ctx[c], v, sp->keys, sp->threads);
        if (!rc) rc = context_regions(&o.ctx[c], sp->base->region, sp->threads);
        if (rc) context_close(&o.ctx[c]);
    }
    int x[OPTIMIZER_MAX_KNOBS] = {0}, base[OPTIMIZER_MAX_KNOBS] = {0}, bs[OPTIMIZER_MAX_KNOBS] = {0};
    int best[OPTIMIZER_MAX_KNOBS] = {0}, found = 0;
    double grid_configs = 1;
    o.kw = knob_index(sp, "normal.width");
    o.kb = knob_index(sp, "normal.bits");
    o.rel = !sp->fxpopt && o.kw >= 0 && o.kb >= 0;
    for (int k = 0; k < sp->nknob; k++) {
        base[k] = bs[k] = opteval_clamp(config_key_int(sp->base, sp->knob[k].key), sp->knob[k].lo, sp->knob[k].hi);
        o.lo[k] = sp->knob[k].lo;
        o.hi[k] = sp->knob[k].hi;
        grid_configs *= sp->knob[k].hi - sp->knob[k].lo + 1;
    }
    if (o.rel) {
        const optimizer_knob *w = &sp->knob[o.kw], *b = &sp->knob[o.kb];
        o.lo[o.kw] = w->lo > b->hi ? w->lo - b->hi : 0;
        o.hi[o.kw] = w->hi - b->lo;
        bs[o.kw] = opteval_clamp(base[o.kw] - base[o.kb], o.lo[o.kw], o.hi[o.kw]);
    }
    if (!rc) {
        opteval_eval(&o, bs);
        if (sp->fxpopt) {
            found = greedy(&o, x);
        } else {
            theory_start(&o, x);
            nearest_feasible(&o, x);
            found = opteval_passes(&o, x) || repair(&o, x);
            if (found) descend(&o, x);
            if (found) trade(&o, x);
        }
        rc = o.failed;
    }
    if (!rc) {
        char bd[512];
        opteval_actual(&o, x, best);
        opteval_describe(&o, best, bd, sizeof bd);
        if (found)
            printf("optimize: cheapest meeting %s on %d context%s: %s (%s %g)\n", sp->tgt[0].text, o.nctx,
                   o.nctx > 1 ? "s" : "", bd, objective_cost_name(sp->cost), opteval_cost(&o, x));
        else
            printf("optimize: nothing within the knobs' ranges meets the targets\n");
        printf("optimize: %d evaluations (%lld rows) of a %.6g-configuration grid (%.6g rows), method %s\n", o.nev,
               o.rows, grid_configs, grid_configs * o.nctx, sp->fxpopt ? "fxpopt" : "pnsim");
        opteval_front(&o, best, found, base);
        rc = opteval_write(&o, hex, best, found, grid_configs);
        if (!rc) printf("wrote %s and %s.json\n", sp->out, sp->out);
    }
    for (int c = 0; c < opened; c++) context_close(&o.ctx[c]);
    free(o.ctx);
    free(o.jline);
    free(o.ev);
    journal_close(&o.j, rc == 0);
    rows_cols_free(&o.cols);
    return rc ? rc : found ? 0 : PN_EXIT_FAIL;
}
