/* fuzz_verify — `pnsim vectors verify`: vec_verify reads a vector file
 * and recomputes every line with the clocked models (operands anywhere
 * in the units' contracts), comparing all outputs. */
#include "fuzz.h"
#include "vectors/vec.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FILE *f = fz_file(data, size);
    vec_verify_opts o = {5, NULL, NULL};
    vec_verify_result r;
    int rc = vec_verify(f, "fuzz.vec", &o, &r);
    fclose(f);
    if (rc < 0 || rc > 2) fz_fail("vec_verify: status %d", rc);
    if ((rc == 2) != (r.err[0] != 0)) fz_fail("status %d with message [%s]", rc, r.err);
    if (rc == 1 && (!r.mismatches || !r.report_len)) fz_fail("status 1 without a mismatch reported");
    if (rc == 0 && r.mismatches) fz_fail("status 0 with %llu mismatches", (unsigned long long)r.mismatches);
    vec_result_free(&r);
    return 0;
}
