/* fuzz_rows — sweep CSV files, as merge, plot and --resume read them:
 * rows_parse on the bytes, then every accepted row through rows_encode
 * and rows_decode, which must give back the same fields. */
#include "fuzz.h"
#include "sweep/rows.h"
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rows_table t;
    fz_begin();
    int rc = rows_parse((const char *)data, size, "fuzz.csv", &t);
    fz_contract(rc, fz_end(), "rows_parse");
    if (rc) return 0;
    for (long long r = 0; r < t.nrow; r++) {
        char *line = rows_encode(t.row[r], t.ncol);
        if (!line) fz_fail("rows_encode: out of memory");
        size_t n = strlen(line);
        if (!n || line[n - 1] != '\n') fz_fail("row %lld: rows_encode wrote no LF", r);
        line[n - 1] = 0;
        char **v;
        int nv;
        if (rows_decode(line, &v, &nv)) fz_fail("row %lld: rows_decode refuses what rows_encode wrote", r);
        if (nv != t.ncol) fz_fail("row %lld: %d fields back, %d written", r, nv, t.ncol);
        for (int i = 0; i < nv; i++)
            if (strcmp(v[i], t.row[r][i])) fz_fail("row %lld field %d changed in a round trip", r, i);
        rows_fields_free(v, nv);
        free(line);
    }
    rows_table_free(&t);
    return 0;
}
