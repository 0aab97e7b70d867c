/* fuzz_pnc — command-stream files (.pnc), as pnsim machine and vectors
 * gen --stream read them: pnc_read on the bytes, then every accepted file
 * written back with pnc_write and read again, which must give the same
 * stream and side band. */
#include "fuzz.h"
#include "stream/pnc.h"
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pnc_file f, g;
    fz_begin();
    int rc = pnc_read(fz_path(data, size), &f);
    fz_contract(rc, fz_end(), "pnc_read");
    if (rc) return 0;
    char *buf = NULL;
    size_t n = 0;
    FILE *fp = open_memstream(&buf, &n);
    if (!fp) fz_fail("open_memstream: out of memory");
    if (pnc_write(fp, &f.cfg, &f.host, &f.cb)) fz_fail("pnc_write refuses what pnc_read accepted");
    if (fclose(fp)) fz_fail("pnc_write: stream error");
    fz_begin();
    rc = pnc_read(fz_path((const uint8_t *)buf, n), &g);
    if (rc) fz_fail("pnc_read refuses what pnc_write wrote: %s", fz_end());
    fz_end();
    if (g.cb.n != f.cb.n || memcmp(g.cb.w, f.cb.w, f.cb.n * sizeof *f.cb.w))
        fz_fail("the stream changed in a write and read back");
    if (g.cb.nexact != f.cb.nexact || (f.cb.nexact && memcmp(g.cb.exact, f.cb.exact, f.cb.nexact * sizeof *f.cb.exact)))
        fz_fail("the side band changed in a write and read back");
    pnc_free(&g);
    pnc_free(&f);
    free(buf);
    return 0;
}
