#include "sweep/objective.h"
#include "util/err.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int objective_parse_targets(const char *spec, const rows_cols *cols, objective_target *t, int *n)
{
    *n = 0;
    if (!*spec) return err_usage("--target: empty (e.g. 'angle.max<=0.01,color.over_1=0')");
    for (const char *p = spec;;) {
        const char *c = strchr(p, ',');
        size_t len = c ? (size_t)(c - p) : strlen(p);
        char item[128], name[96];
        if (!len || len >= sizeof item) return err_usage("--target '%s': an empty or overlong target", spec);
        memcpy(item, p, len);
        item[len] = 0;
        size_t k = strcspn(item, "<>=");
        if (!k || k >= sizeof name || !item[k]) return err_usage("--target '%s': '%s' is not METRIC<=NUMBER (or < >= > =)", spec, item);
        memcpy(name, item, k);
        name[k] = 0;
        const char *o = item + k, *num;
        objective_op op;
        if (!strncmp(o, "<=", 2)) op = OBJECTIVE_LE, num = o + 2;
        else if (!strncmp(o, ">=", 2)) op = OBJECTIVE_GE, num = o + 2;
        else if (*o == '<') op = OBJECTIVE_LT, num = o + 1;
        else if (*o == '>') op = OBJECTIVE_GT, num = o + 1;
        else op = OBJECTIVE_EQ, num = o + 1 + (o[1] == '=');
        char *end;
        errno = 0;
        double v = strtod(num, &end);
        if (!*num || *end || errno || !isfinite(v))
            return err_usage("--target '%s': '%s' is not METRIC<=NUMBER (or < >= > =)", spec, item);
        int col = rows_find(cols, name);
        if (col < cols->first_stat)
            return err_usage("--target: unknown metric '%s' (a statistics column: angle.max, color.over_1, ...)", name);
        if (*n == OBJECTIVE_MAX) return err_usage("--target: more than %d targets", OBJECTIVE_MAX);
        t[*n] = (objective_target){col, op, v, ""};
        snprintf(t[*n].text, sizeof t[*n].text, "%s", item);
        (*n)++;
        if (!c) break;
        p = c + 1;
    }
    return 0;
}

static const char *const kinds[] = {"memory_bits", "adder_bits", "weighted", "area_cells"};

int objective_parse_cost(const char *s, objective_cost *c)
{
    for (int i = 0; i < 4; i++)
        if (!strcmp(s, kinds[i])) { *c = (objective_cost)i; return 0; }
    return err_usage("--cost: '%s' is not memory_bits, adder_bits, weighted or area_cells", s);
}

const char *objective_cost_name(objective_cost c) { return kinds[c]; }

double objective_value(int col, char *const *vals)
{
    if (col < 0 || !*vals[col]) return INFINITY;
    return strtod(vals[col], NULL);
}

int objective_meets(const objective_target *t, int n, char *const *vals)
{
    if (strcmp(vals[ROWS_STATUS], "ok")) return 0;
    for (int i = 0; i < n; i++) {
        double x = objective_value(t[i].col, vals);
        int ok = t[i].op == OBJECTIVE_LE ? x <= t[i].v : t[i].op == OBJECTIVE_LT ? x < t[i].v
               : t[i].op == OBJECTIVE_GE ? x >= t[i].v : t[i].op == OBJECTIVE_GT ? x > t[i].v : x == t[i].v;
        if (!ok) return 0;
    }
    return 1;
}

static double col_sum(const rows_cols *cols, char *const *vals, const char *const *names)
{
    double s = 0;
    for (int i = 0; names[i]; i++) s += objective_value(rows_find(cols, names[i]), vals);
    return s;
}

double objective_row_cost(objective_cost c, const rows_cols *cols, char *const *vals)
{
    static const char *const adders[] = {"hw.pee.edge.adder_bits", "hw.pee.depth.adder_bits",
                                         "hw.pee.normal.adder_bits", NULL};
    static const char *const regs[] = {"hw.pee.edge.reg_bits", "hw.pee.depth.reg_bits", "hw.pee.normal.reg_bits", NULL};
    if (strcmp(vals[ROWS_STATUS], "ok")) return INFINITY;
    double mem = objective_value(rows_find(cols, "hw.pe.memory_bits_used"), vals);
    if (c == OBJECTIVE_MEMORY) return mem;
    if (c == OBJECTIVE_AREA) return objective_value(rows_find(cols, "area_cells"), vals);
    if (c == OBJECTIVE_ADDER) return col_sum(cols, vals, adders);
    return objective_value(rows_find(cols, "hw.pe.count"), vals) * mem + col_sum(cols, vals, adders) +
           col_sum(cols, vals, regs);
}

int objective_pareto(const double *err, const double *cost, int n, int *idx)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        if (!isfinite(err[i]) || !isfinite(cost[i])) continue;
        int dominated = 0;
        for (int j = 0; j < n && !dominated; j++) {
            if (j == i || !isfinite(err[j]) || !isfinite(cost[j])) continue;
            int le = err[j] <= err[i] && cost[j] <= cost[i], lt = err[j] < err[i] || cost[j] < cost[i];
            dominated = le && (lt || j < i); /* an equal point earlier wins */
        }
        if (!dominated) idx[m++] = i;
    }
    for (int a = 1; a < m; a++) /* by cost, then error */
        for (int b = a; b > 0; b--) {
            int x = idx[b - 1], y = idx[b];
            if (cost[x] > cost[y] || (cost[x] == cost[y] && err[x] > err[y])) { idx[b - 1] = y; idx[b] = x; }
            else break;
        }
    return m;
}
