/* plot.h — a sweep's CSV as PNG plots, drawn by gnuplot (pngcairo).
 *
 *   Y_vs_X.png  for each swept knob X (a configuration column whose value
 *               varies, or --x): Y against X, one curve per value of the
 *               --by column (default: normals, else view, when they
 *               vary); where other knobs vary too, each point is the best
 *               (lowest) Y over them at that X
 *   pareto.png  Y against the cost (objective.h), every feasible row as a
 *               point and the Pareto front as a line, per --by group
 * Axes are labelled with their units; Y is drawn on a log scale when its
 * positive values span more than two decades (zeros are then left out and
 * counted in the title); --hline draws a dashed reference line (a
 * target) on every plot.  Each PNG is written under a temporary name and
 * renamed when gnuplot succeeds. */
#ifndef PLOT_H
#define PLOT_H

#include "sweep/objective.h"

typedef struct plot_spec {
    const char *csv, *dir;
    const char *x;           /* one knob, or NULL: every swept knob */
    const char *y;           /* metric, default angle.max */
    const char *by;          /* grouping column, or NULL: automatic, "" none */
    objective_cost cost;
    int width, height;       /* pixels */
    double hline;            /* a reference line at this Y (a target), or NAN */
} plot_spec;

/* The unit of a column, for axis labels ("degrees", "bits", ...). */
const char *plot_unit(const char *name);
/* 0, or 2 after one message (unreadable CSV, unknown column, no gnuplot,
 * nothing to plot); prints each PNG written. */
int plot_run(const plot_spec *sp);

#endif
