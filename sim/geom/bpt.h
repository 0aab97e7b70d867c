/* bpt.h — the BPT Bezier patch file format, and the built-in teapot data.
 *
 * Format (text, line oriented; blank lines are ignored, CR LF accepted):
 *
 *   N                  patch count, 1..BPT_MAX_PATCHES
 *   du dv              per patch: degrees in u and v, 1..7 each
 *   x y z              (du+1)(dv+1) lines, one control point each
 *   ...
 *
 * Control point order: v-major.  The first du+1 points are the row v = 0
 * running along u (i = 0..du), then the row for j = 1, and so on:
 * point k of a patch is P_ij with i = k % (du+1), j = k / (du+1).  This is
 * the convention under which every patch of the Newell teapot has its
 * normal Su x Sv pointing out of the pot (checked by tests/test_bezier.c);
 * read the other way, all 32 point inward.
 *
 * A malformed file gives one line, "pnsim: FILE:LINE: expected WHAT, got
 * 'TEXT'", and status 2.  Numbers must be finite; integers must be plain
 * decimal integers; no text may follow the last patch.  A line is at most
 * BPT_MAX_LINE bytes and holds no NUL byte.
 */
#ifndef BPT_H
#define BPT_H

#include "geom/surface.h"
#include <stdio.h>

#define BPT_MAX_PATCHES 1000000
#define BPT_MAX_LINE 4096

/* Reads path; on success *out (malloc'd, caller frees) holds *n patches in
 * file order and 0 is returned; else one error line and 2. */
int bpt_read(const char *path, bezier_patch **out, int *n);
/* The same from an open stream; name is used in messages. */
int bpt_read_stream(FILE *f, const char *name, bezier_patch **out, int *n);

/* (du+1)(dv+1) points in file order -> a patch (layout of surface.h). */
void bpt_patch_from_pts(int du, int dv, const double (*pts)[3], bezier_patch *out);

/* sim/geom/teapot_data.c: the 32 bicubic patches of the Newell teapot exactly as
 * in data/teapot.bpt (16 points each, file order).  Patches 0-3 rim, 4-11
 * body, 12-15 handle, 16-19 spout, 20-27 lid, 28-31 bottom. */
#define TEAPOT_NPATCH 32
extern const double teapot_pts[TEAPOT_NPATCH * 16][3];

#endif
