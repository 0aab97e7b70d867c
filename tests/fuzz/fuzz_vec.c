/* fuzz_vec — vector files, every version and format, through the
 * vec_reader_* API as pnsim trace and hil read them: the header, then
 * every line, until the end or the first malformed line. */
#include "fuzz.h"
#include "vectors/vec.h"
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FILE *f = fz_file(data, size);
    vec_reader *r = vec_reader_begin(f, "fuzz.vec");
    if (!r) fz_fail("vec_reader_begin: out of memory");
    const vec_layout *l = vec_reader_layout(r);
    pn_u128 v[VEC_MAXF];
    uint64_t line = 0, n = 0;
    int k;
    while ((k = vec_reader_next(r, v, &line)) == 1) {
        n++;
        for (int i = 0; i < l->nf; i++)
            if (v[i] > pn_mask(l->f[i].bits)) fz_fail("line %llu: field %s wider than %d bits", (unsigned long long)line, l->f[i].name, l->f[i].bits);
    }
    const char *err = vec_reader_error(r);
    if (k == 0 && err[0]) fz_fail("ended with a message: %s", err);
    if (k == -1 && (!err[0] || strchr(err, '\n'))) fz_fail("refused without one line: [%s]", err);
    if (k == -1 && vec_reader_next(r, v, &line) != -1) fz_fail("a failed reader went on");
    int has;
    const vec_header_info *h = vec_reader_header(r, &has);
    if (k == 0 && has && h->count != n) fz_fail("count %llu, read %llu", (unsigned long long)h->count, (unsigned long long)n);
    vec_reader_close(r);
    fclose(f);
    return 0;
}
