/* grid.h — a sweep's grid: its axes and the order of its rows.
 *
 * An axis is a configuration key ("normal.bits", any key of config.h) or
 * a scene axis (scene, view, variant, tess, size, normals: what the frame
 * is of).  Its values come from a SPEC:
 *   a..b        every integer from a to b (a <= b)
 *   a..b:step   a, a+step, ... up to b (step > 0; reals allowed for real keys)
 *   v1,v2,...   these values, in this order (no repeats)
 * Every value is checked against its key's range before any work.
 *
 * Rows are the cross product in nested-loop order: the scene axes
 * outermost in the fixed order scene, view, variant, tess, size, normals,
 * then the configuration axes in the order given, the last one fastest.
 * Row r (0-based) of a grid with axis sizes n_0 .. n_k has the mixed-radix
 * digits of r in that order.  A scene axis that is not swept has one value,
 * "" (the scene's default).  Shard i of N holds the rows r with r mod N = i.
 */
#ifndef GRID_H
#define GRID_H

#include <stdio.h>

enum { GRID_SCENE, GRID_VIEW, GRID_VARIANT, GRID_TESS, GRID_SIZE, GRID_NORMALS, GRID_NSCENE };
#define GRID_MAX_AXES 32
#define GRID_MAX_ROWS 10000000LL

typedef struct grid_axis {
    char name[64];
    int key;        /* config key index, or -1 for a scene axis */
    int n;
    char **val;     /* n values as given (ranges expanded) */
} grid_axis;

typedef struct grid {
    grid_axis scene[GRID_NSCENE]; /* always present, n >= 1 */
    grid_axis ax[GRID_MAX_AXES];  /* configuration axes in order */
    int nax;
    long long nrows;
} grid;

/* The name of scene axis a ("scene", "view", ...), and the index of a
 * name, or -1. */
const char *grid_scene_name(int a);
int grid_scene_find(const char *name);

void grid_init(grid *g);
void grid_free(grid *g);
/* Adds axis NAME with SPEC ("--grid NAME=SPEC", or --view SPEC for a scene
 * axis).  0, or 2 after one message (unknown key, malformed or empty
 * spec, reversed range, a value out of range, an axis given twice). */
int grid_add(grid *g, const char *name, const char *spec);
/* Checks the whole grid (row count); 0 or 2. */
int grid_finish(grid *g);
/* The digits of row r: the scene axes' value indices in sc[GRID_NSCENE],
 * the configuration axes' in ix[nax]. */
void grid_digits(const grid *g, long long r, int *sc, int *ix);
/* Rows per scene context (the product of the configuration axes' sizes):
 * rows [c * per, (c + 1) * per) share their scene axes' values. */
long long grid_rows_per_context(const grid *g);
/* A canonical text of the grid (axes and values), for the sweep's identity. */
void grid_describe(const grid *g, FILE *f);

#endif
