/* fuzz_grid — the sweep's grid specs: each line of the input is one
 * "--grid NAME=SPEC" (or a scene axis NAME=SPEC) given to grid_add, as
 * the command line gives them, then grid_finish (the row count). */
#include "fuzz.h"
#include "sweep/grid.h"
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    grid g;
    grid_init(&g);
    char *s = (char *)fz_str(data, size);
    int rc = 0;
    for (char *save = NULL, *a = strtok_r(s, "\n", &save); a && !rc; a = strtok_r(NULL, "\n", &save)) {
        char *eq = strchr(a, '=');
        if (!eq) continue;
        *eq = 0;
        fz_begin();
        rc = grid_add(&g, a, eq + 1);
        fz_contract(rc, fz_end(), "grid_add");
    }
    if (!rc) {
        fz_begin();
        rc = grid_finish(&g);
        fz_contract(rc, fz_end(), "grid_finish");
        if (!rc && (g.nrows < 1 || g.nrows > GRID_MAX_ROWS)) fz_fail("grid_finish took %lld rows", g.nrows);
    }
    grid_free(&g);
    return 0;
}
