/* vec_rvcd.h — a region's waveform: the clocked machine on a one-region
 * stream (pnc_cut_region), as a VCD (vcd.h), for `pnsim render --vcd`.
 *
 * Time: 10 units a clock ($timescale 1ns: a 100 MHz picture of any
 * clock), clk rising at 10 c for clock c of the region, counted from its
 * first TRI (each TRI mprog_tri_cycles(R) clocks, then SHADE's
 * renormalization and lighting latencies and one fbwrite clock).
 *
 *   region.clk, region.phase (0 coverage, 1 depth, 2 normals, 3 renorm,
 *   4 lighting, 5 fbwrite, 7 idle; mprog.h's TRI schedule), region.tri
 *   (the TRI's index in the region)
 *   edge.rowY_x, edge.rowY_v and the same in depth and normal: each
 *   evaluator's x-chain of row Y, the column it holds (all ones when idle)
 *   and its output e0, W bits of the unit's width
 *   pe_X_Y.en (inside the image), .cov, .pass (the current TRI's
 *   decisions as they arrive), .rgb (the frame-buffer pixel after SHADE)
 *   for each chosen processor (X, Y in the region). */
#ifndef VEC_RVCD_H
#define VEC_RVCD_H

#include <stddef.h>
#include <stdio.h>
#include "config/config.h"
#include "setup/cmdbuf.h"

#define VEC_RVCD_MAXPE 64

/* 0, or -1 with the reason in msg. */
int vec_rvcd_write(const pn_config *cfg, const cmdbuf *one, const int (*pe)[2], int npe, FILE *fp, char *msg,
                   size_t n);

#endif
