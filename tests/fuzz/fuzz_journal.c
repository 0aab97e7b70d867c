/* fuzz_journal — a sweep's journal as --resume reopens it after a crash:
 * journal_parse on the bytes (sweep identity FZ_ID, that of the seeds); the valid part it
 * returns must lie inside the input, and parsing that part alone must
 * keep every row (a torn tail is cut, never a finished row). */
#include "fuzz.h"
#include "sweep/journal.h"
#include <string.h>

#define FZ_ID "fuzz shard 0/1"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    journal j, k;
    journal_init(&j);
    fz_begin();
    long long v = journal_parse(&j, (const char *)data, size, FZ_ID);
    const char *msg = fz_end();
    fz_contract(v < 0 ? 2 : 0, msg, "journal_parse");
    if (v > (long long)size) fz_fail("valid part %lld of %zu bytes", v, size);
    if (v >= 0) {
        journal_init(&k);
        fz_begin();
        long long w = journal_parse(&k, (const char *)data, (size_t)v, FZ_ID);
        fz_contract(w < 0 ? 2 : 0, fz_end(), "journal_parse of the valid part");
        if (w != v || k.n != j.n) fz_fail("the valid part reparsed: %lld bytes %lld rows, was %lld %lld", w, k.n, v, j.n);
        for (long long i = 0; i < j.n; i++)
            if (k.row[i] != j.row[i] || strcmp(k.line[i], j.line[i])) fz_fail("row %lld differs when reparsed", i);
        journal_close(&k, 0);
    }
    journal_close(&j, 0);
    return 0;
}
