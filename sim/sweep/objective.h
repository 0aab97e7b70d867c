/* objective.h — what the optimizer (optimizer.h) asks of a row: targets
 * on its metrics, a hardware cost, and the Pareto front of error against
 * cost.
 *
 * Targets: "METRIC OP NUMBER" joined by commas, OP one of <= < >= > =
 * (e.g. 'angle.max<=0.01,color.over_1=0'); METRIC is a statistics column
 * of the CSV (rows.h).  A configuration meets them when its row is
 * feasible and every target holds, in every scene context.
 *
 * Costs (from the row's hardware columns):
 *   memory_bits  hw.pe.memory_bits_used: the PE memory map (bits per processor)
 *   adder_bits   the evaluators' adder bits, edge + depth + normal
 *   weighted     every bit of one renderer: processors x memory bits, plus
 *                the evaluators' adder and register bits
 *   area_cells   Yosys cells of the evaluators and every processor's
 *                renormalization datapath (cost.h; +inf where the area
 *                table has no family for the configuration) */
#ifndef OBJECTIVE_H
#define OBJECTIVE_H

#include "sweep/rows.h"

#define OBJECTIVE_MAX 16

typedef enum objective_op { OBJECTIVE_LE, OBJECTIVE_LT, OBJECTIVE_GE, OBJECTIVE_GT, OBJECTIVE_EQ } objective_op;
typedef enum objective_cost { OBJECTIVE_MEMORY, OBJECTIVE_ADDER, OBJECTIVE_WEIGHTED, OBJECTIVE_AREA } objective_cost;

typedef struct objective_target {
    int col;
    objective_op op;
    double v;
    char text[128];
} objective_target;

/* 0, or 2 after one message (malformed, unknown metric). */
int objective_parse_targets(const char *spec, const rows_cols *cols, objective_target *t, int *n);
int objective_parse_cost(const char *s, objective_cost *c);
const char *objective_cost_name(objective_cost c);
/* 1 if the row is feasible and meets every target. */
int objective_meets(const objective_target *t, int n, char *const *vals);
/* The cost of a feasible row (+inf if it has none). */
double objective_row_cost(objective_cost c, const rows_cols *cols, char *const *vals);
/* The value of column col in a feasible row (+inf if empty). */
double objective_value(int col, char *const *vals);
/* Indices of the points not dominated in (err, cost) (lower is better in
 * both; ties keep the first), sorted by cost: returns their count. */
int objective_pareto(const double *err, const double *cost, int n, int *idx);

#endif
