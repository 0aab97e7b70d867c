#include "sweep/plot.h"
#include "config/config.h"
#include "render/render.h"
#include <jansson.h>
#include "sweep/rows.h"
#include "util/afile.h"
#include "util/err.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

const char *plot_unit(const char *n)
{
    /* a frame statistic carries its unit in its declaration (render.c);
     * the configuration keys, accuracy and cost columns by their names */
    const char *u = render_stat_unit(n);
    if (u) return u;
    static const struct { const char *prefix, *unit; } units[] = {
        {"angle.over_", "pixels"},        {"angle.max_", "pixel"},           {"angle.bad_", "pixels"},
        {"angle.", "degrees"},            {"color.psnr", "dB"},              {"color.over_1_frac", "fraction"},
        {"color.over", "pixels"},         {"color.", "8-bit steps"},         {"pixels.", "pixels"},
        {"coverage.", "pixels"},          {"renorm.frac", "fraction bits"},  {"shade.frac", "fraction bits"},
        {"machine.clock_mhz", "MHz"},     {"machine.region", "processors per side"},
        {"hw.area.", "cells"},            {"area_cells", "cells"},           {"memory_bits", "bits per processor"},
        {"adder_bits", "bits"},           {"weighted", "bits"},
    };
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (!strncmp(n, units[i].prefix, strlen(units[i].prefix))) return units[i].unit;
    if (strstr(n, "bits") || strstr(n, "width")) return "bits";
    return "";
}

static int col_of(const rows_table *t, const char *name)
{
    for (int i = 0; i < t->ncol; i++)
        if (!strcmp(t->head[i], name)) return i;
    return -1;
}

static int num(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return *s && !*end && !errno && isfinite(*v);
}

static int ok_row(const rows_table *t, long long r) { return !strcmp(t->row[r][1], "ok"); }

/* Whether column c takes more than one value over the feasible rows. */
static int varies(const rows_table *t, int c)
{
    const char *first = NULL;
    for (long long r = 0; r < t->nrow; r++) {
        if (!ok_row(t, r)) continue;
        if (!first) first = t->row[r][c];
        else if (strcmp(first, t->row[r][c])) return 1;
    }
    return 0;
}

/* The distinct values of column c (feasible rows, first appearance order). */
static int groups(const rows_table *t, int c, const char **g, int max)
{
    int n = 0;
    if (c < 0) { g[0] = NULL; return 1; }
    for (long long r = 0; r < t->nrow && n < max; r++) {
        if (!ok_row(t, r)) continue;
        int seen = 0;
        for (int i = 0; i < n && !seen; i++) seen = !strcmp(g[i], t->row[r][c]);
        if (!seen) g[n++] = t->row[r][c];
    }
    return n;
}

/* The knobs a sweep swept: its sidecar's configuration axes (or the
 * optimizer's knobs), else every numeric configuration column that varies. */
static int swept(const char *csv, const rows_table *t, int *xs)
{
    char side[4200];
    int n = 0;
    snprintf(side, sizeof side, "%s.json", csv);
    json_t *o = json_load_file(side, 0, NULL), *list = NULL;
    json_t *opt = o ? json_object_get(o, "optimize") : NULL;
    if (opt) list = json_object_get(opt, "knobs");
    else if (o) list = json_object_get(o, "grid");
    size_t i;
    json_t *a;
    json_array_foreach(list, i, a) {
        const char *name = json_is_string(a) ? json_string_value(a) : json_string_value(json_object_get(a, "axis"));
        int c = name ? col_of(t, name) : -1, k = name ? config_key_find(name) : -1;
        if (c >= 0 && k >= 0 && config_key_kind(k) != CONFIG_ENUM && n < 256) xs[n++] = c;
    }
    json_decref(o);
    if (list) return n;
    for (int c = 0; c < t->ncol && n < 256; c++)
        if (config_key_find(t->head[c]) >= 0 && config_key_kind(config_key_find(t->head[c])) != CONFIG_ENUM &&
            varies(t, c))
            xs[n++] = c;
    return n;
}

/* The configuration of row r apart from column skip: its key columns. */
static int same_config(const rows_table *t, long long a, long long b, int skip)
{
    for (int c = 0; c < t->ncol; c++) {
        int k = config_key_find(t->head[c]);
        if (k >= 0 && c != skip && strcmp(t->row[a][c], t->row[b][c])) return 0;
    }
    return 1;
}

typedef struct pt { double x, y; } pt;

static int by_x(const void *a, const void *b)
{
    const pt *p = a, *q = b;
    return p->x < q->x ? -1 : p->x > q->x;
}

typedef struct series {
    const char *name;
    pt *p;
    int n;
} series;

/* Runs one gnuplot script writing path (through a temporary name). */
static int gnuplot(const char *path, const char *script)
{
    char tmp[AFILE_PATH_MAX];
    if (afile_claim(path, tmp, sizeof tmp)) return PN_EXIT_USAGE;
    FILE *g = popen("gnuplot", "w");
    if (!g) { afile_discard(tmp); return err_usage("plot: cannot run gnuplot (make deps installs gnuplot-nox)"); }
    fprintf(g, "set output '%s'\n%s", tmp, script);
    int st = pclose(g);
    if (st) {
        afile_discard(tmp);
        return err_usage("plot: gnuplot failed on %s (exit status %d)", path, st);
    }
    return afile_rename(tmp, path) ? PN_EXIT_USAGE : 0;
}

/* One figure: the series as lines with points (front = 1: the Pareto
 * front drawn over every point). */
static int figure(const plot_spec *sp, const char *path, const char *title, const char *xname, const char *yname,
                  series *s, int ns, series *all)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    if (!f) return err_usage("out of memory");
    double lo = INFINITY, hi = 0, xlo = INFINITY, xhi = -INFINITY;
    int zeros = 0;
    for (int i = 0; i <= ns; i++) {
        const series *q = i < ns ? &s[i] : all;
        for (int k = 0; q && k < q->n; k++) {
            xlo = fmin(xlo, q->p[k].x);
            xhi = fmax(xhi, q->p[k].x);
            if (q->p[k].y > 0) { lo = fmin(lo, q->p[k].y); hi = fmax(hi, q->p[k].y); }
            else zeros++;
        }
    }
    int logy = hi > 0 && hi / lo > 100;
    fprintf(f, "set terminal pngcairo size %d,%d font ',10'\n", sp->width, sp->height);
    fprintf(f, "set title \"%s%s\" noenhanced\n", title, logy && zeros ? " (zeros not shown on the log scale)" : "");
    fprintf(f, "set xlabel \"%s%s%s%s\" noenhanced\n", xname, *plot_unit(xname) ? " (" : "", plot_unit(xname),
            *plot_unit(xname) ? ")" : "");
    fprintf(f, "set ylabel \"%s%s%s%s\" noenhanced\n", yname, *plot_unit(yname) ? " (" : "", plot_unit(yname),
            *plot_unit(yname) ? ")" : "");
    fprintf(f, "set grid\nset key outside right top noenhanced\n");
    if (xlo == xhi) fprintf(f, "set xrange [%.17g:%.17g]\n", xlo - 1, xhi + 1); /* one X: no empty range */
    if (logy) fprintf(f, "set logscale y\nset format y '10^{%%L}'\n");
    if (!isnan(sp->hline))
        fprintf(f, "set arrow from graph 0, first %.17g to graph 1, first %.17g nohead dt 2 lw 2 lc rgb '#cc0000'\n"
                   "set label \"%g\" at graph 0.01, first %.17g offset 0,0.7 tc rgb '#cc0000'\n",
                sp->hline, sp->hline, sp->hline, sp->hline);
    int blocks = 0;
    if (all) {
        fprintf(f, "$all << EOD\n");
        for (int k = 0; k < all->n; k++)
            if (!logy || all->p[k].y > 0) fprintf(f, "%.17g %.17g\n", all->p[k].x, all->p[k].y);
        fprintf(f, "EOD\n");
    }
    for (int i = 0; i < ns; i++) {
        fprintf(f, "$d%d << EOD\n", i);
        for (int k = 0; k < s[i].n; k++)
            if (!logy || s[i].p[k].y > 0) fprintf(f, "%.17g %.17g\n", s[i].p[k].x, s[i].p[k].y);
        fprintf(f, "EOD\n");
        blocks++;
    }
    fprintf(f, "plot ");
    if (all) fprintf(f, "$all using 1:2 with points pt 7 ps 0.5 lc rgb '#b0b0b0' title 'every feasible row'%s",
                     blocks ? ", " : "");
    for (int i = 0; i < ns; i++)
        fprintf(f, "$d%d using 1:2 with linespoints lw 2 pt 7 title \"%s%s\"%s", i, s[i].name ? s[i].name : yname,
                all ? " (Pareto front)" : "", i + 1 < ns ? ", " : "\n");
    if (!blocks) fprintf(f, "\n");
    fclose(f);
    int rc = gnuplot(path, text);
    free(text);
    if (!rc) printf("wrote %s\n", path);
    return rc;
}

int plot_run(const plot_spec *sp)
{
    rows_table t;
    int rc = rows_read(sp->csv, &t);
    if (rc) return rc;
    const char *yname = sp->y ? sp->y : "angle.max";
    int yc = col_of(&t, yname), st = col_of(&t, "status");
    if (st != 1) rc = err_usage("plot: %s is not a sweep CSV (no status column)", sp->csv);
    else if (yc < 0) rc = err_usage("plot: --y: unknown metric '%s' (not a column of %s)", yname, sp->csv);
    int xs[256], nx = 0, bc = -1;
    if (!rc && sp->x) {
        if ((xs[0] = col_of(&t, sp->x)) < 0) rc = err_usage("plot: --x: unknown column '%s' in %s", sp->x, sp->csv);
        nx = 1;
    } else if (!rc) {
        nx = swept(sp->csv, &t, xs);
    }
    if (!rc && sp->by && *sp->by && (bc = col_of(&t, sp->by)) < 0)
        rc = err_usage("plot: --by: unknown column '%s' in %s", sp->by, sp->csv);
    if (!rc && !sp->by) {
        int nc = col_of(&t, "normals"), vc = col_of(&t, "view");
        bc = nc >= 0 && varies(&t, nc) ? nc : vc >= 0 && varies(&t, vc) ? vc : -1;
    }
    if (!rc && system("command -v gnuplot >/dev/null 2>&1"))
        rc = err_usage("plot: gnuplot not found (make deps installs gnuplot-nox)");
    if (!rc && mkdir(sp->dir, 0755) && errno != EEXIST) rc = err_usage("plot: cannot make %s: %s", sp->dir, strerror(errno));
    const char *g[64];
    int ng = rc ? 0 : groups(&t, bc, g, 64);
    series s[64];
    pt *buf = rc ? NULL : malloc(sizeof *buf * (size_t)(t.nrow ? t.nrow : 1) * 2);
    if (!rc && !buf) rc = err_usage("out of memory");
    const char *scene = t.nrow ? t.row[0][col_of(&t, "scene") >= 0 ? col_of(&t, "scene") : 0] : "";
    /* Y against each knob: the lowest Y at each X over everything else */
    for (int i = 0; i < nx && !rc; i++) {
        int at = 0;
        for (int k = 0; k < ng; k++) {
            s[k] = (series){g[k], buf + at, 0};
            /* a configuration's Y is its worst over the scene contexts of
             * the group; at each X the best configuration counts */
            for (long long r = 0; r < t.nrow; r++) {
                double x, y;
                if (!ok_row(&t, r) || (bc >= 0 && strcmp(t.row[r][bc], g[k])) || !num(t.row[r][xs[i]], &x) ||
                    !num(t.row[r][yc], &y))
                    continue;
                int first = 1, all_ok = 1;
                for (long long q = 0; q < t.nrow; q++) {
                    if ((bc >= 0 && strcmp(t.row[q][bc], g[k])) || !same_config(&t, q, r, -1)) continue;
                    double v;
                    if (q < r) first = 0;
                    if (!ok_row(&t, q) || !num(t.row[q][yc], &v)) all_ok = 0;
                    else y = fmax(y, v);
                }
                if (!first || !all_ok) continue;
                int j = 0;
                while (j < s[k].n && s[k].p[j].x != x) j++;
                if (j == s[k].n) s[k].p[s[k].n++] = (pt){x, y};
                else s[k].p[j].y = fmin(s[k].p[j].y, y);
            }
            qsort(s[k].p, (size_t)s[k].n, sizeof *s[k].p, by_x);
            at += s[k].n;
        }
        char path[4200], title[512];
        snprintf(path, sizeof path, "%s/%s_vs_%s.png", sp->dir, yname, t.head[xs[i]]);
        snprintf(title, sizeof title, "%s: %s against %s%s", scene, yname, t.head[xs[i]],
                 nx > 1 && !sp->x ? ", best over the other knobs" : "");
        rc = figure(sp, path, title, t.head[xs[i]], yname, s, ng, NULL);
    }
    /* Y against the cost, with the Pareto front of each group */
    if (!rc) {
        rows_cols cols = {t.ncol, t.head, 0, 0, 0};
        series all = {NULL, buf, 0};
        double *e = malloc(sizeof *e * (size_t)(t.nrow ? t.nrow : 1)), *c = malloc(sizeof *c * (size_t)(t.nrow ? t.nrow : 1));
        int *idx = malloc(sizeof *idx * (size_t)(t.nrow ? t.nrow : 1));
        pt *front = malloc(sizeof *front * (size_t)(t.nrow ? t.nrow : 1));
        if (!e || !c || !idx || !front) rc = err_usage("out of memory");
        int at = 0;
        for (long long r = 0; r < t.nrow && !rc; r++) {
            double y, cost = objective_row_cost(sp->cost, &cols, t.row[r]);
            if (ok_row(&t, r) && num(t.row[r][yc], &y) && isfinite(cost)) all.p[all.n++] = (pt){cost, y};
        }
        for (int k = 0; k < ng && !rc; k++) {
            int n = 0;
            for (long long r = 0; r < t.nrow; r++) {
                double y, cost = objective_row_cost(sp->cost, &cols, t.row[r]);
                if (!ok_row(&t, r) || (bc >= 0 && strcmp(t.row[r][bc], g[k])) || !num(t.row[r][yc], &y) || !isfinite(cost))
                    continue;
                e[n] = y;
                c[n++] = cost;
            }
            int m = objective_pareto(e, c, n, idx);
            s[k] = (series){g[k], front + at, m};
            for (int i = 0; i < m; i++) s[k].p[i] = (pt){c[idx[i]], e[idx[i]]};
            at += m;
        }
        char path[4200], title[512];
        snprintf(path, sizeof path, "%s/pareto.png", sp->dir);
        snprintf(title, sizeof title, "%s: %s against cost, Pareto front", scene, yname);
        if (!rc) rc = figure(sp, path, title, objective_cost_name(sp->cost), yname, s, ng, &all);
        free(e); free(c); free(idx); free(front);
    }
    free(buf);
    rows_table_free(&t);
    return rc;
}
