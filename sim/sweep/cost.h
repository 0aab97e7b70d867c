/* cost.h — a row's cost in real cells, from the Yosys area table of the
 * Verilog units (docs/area.csv, report/area.h), beside the adder-bit and
 * memory-bit proxies of the statistics:
 *
 *   hw.area.pee_cells     the edge, depth and normal evaluators: each the
 *                         table's pee_xchain (one x-chain of d adders) at
 *                         its width and degree, times the evaluator's
 *                         adders over the chain's (pee_adders: R x-chains
 *                         and the y-stepper)
 *   hw.area.renorm_cells  one processor's renormalization datapath: the
 *                         table's renorm at normal.bits, renorm.frac and
 *                         the units' radix (all three alike)
 *   area_cells            the evaluators plus every processor's renorm
 * Interpolated in width by area_cells; a column is empty where the table
 * has no family for the configuration (the shipped one: renorm at frac 16,
 * evaluators of degree 1, 3 and 9) or there is no table.
 *
 * The table is docs/area.csv beside the pnsim executable, or the file
 * named by PNSIM_AREA; it is read once per process. */
#ifndef COST_H
#define COST_H

#include "config/config.h"

#define COST_NCOL 3

/* The column names, in order. */
extern const char *const cost_names[COST_NCOL];
/* The values for cfg (%.6g, or "" where unknown) into v[k] (n bytes each). */
void cost_values(const pn_config *cfg, char v[COST_NCOL][32]);
/* The table's path and a hash of its bytes for a sweep's identity ("none"
 * without a table). */
const char *cost_table_id(void);

#endif
