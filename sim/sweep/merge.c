#include "sweep/merge.h"
#include "sweep/rows.h"
#include "sweep/sidecar.h"
#include "util/afile.h"
#include "util/err.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct shard {
    const char *path;
    json_t *side;
    sidecar_info in;
    rows_table t;
} shard;

/* One shard's rows: exactly r = i mod n in order, as many as its sidecar says. */
static int check_rows(const shard *s)
{
    long long want = s->in.rows / s->in.shard_n + (s->in.shard_i < s->in.rows % s->in.shard_n);
    if (s->in.rows_in_file != want || s->t.nrow != want)
        return err_usage("%s: %lld rows, shard %d/%d of %lld rows has %lld (incomplete or not a finished shard)",
                         s->path, s->t.nrow, s->in.shard_i, s->in.shard_n, s->in.rows, want);
    if (s->t.ncol < 1 || strcmp(s->t.head[0], "row")) return err_usage("%s: not a sweep CSV (no row column)", s->path);
    for (long long k = 0; k < s->t.nrow; k++) {
        char *end;
        long long r = strtoll(s->t.row[k][0], &end, 10), expect = s->in.shard_i + k * s->in.shard_n;
        if (*end || r != expect)
            return err_usage("%s:%lld: row %s, expected %lld (a row missing, duplicated or out of order)", s->path,
                             k + 2, s->t.row[k][0], expect);
    }
    return 0;
}

int merge_run(char *const *in, int n, const char *out)
{
    if (n < 1) return err_usage("sweep merge: no input shards (see --help)");
    shard *s = calloc((size_t)n, sizeof *s);
    if (!s) return err_usage("out of memory");
    int rc = 0;
    for (int i = 0; i < n && !rc; i++) {
        char side[4200];
        s[i].path = in[i];
        if (!strcmp(in[i], out)) { rc = err_usage("sweep merge: -o %s is also an input", out); break; }
        snprintf(side, sizeof side, "%s.json", in[i]);
        if (access(side, R_OK)) { rc = err_usage("sweep merge: %s has no sidecar %s", in[i], side); break; }
        if (!(s[i].side = sidecar_read(side))) { rc = PN_EXIT_USAGE; break; }
        if ((rc = sidecar_info_of(s[i].side, side, &s[i].in))) break;
        if (strcmp(s[i].in.sweep_id, s[0].in.sweep_id) || s[i].in.rows != s[0].in.rows)
            rc = err_usage("sweep merge: %s and %s are shards of different sweeps (ids %s and %s)", in[0], in[i],
                           s[0].in.sweep_id, s[i].in.sweep_id);
        else if (s[i].in.shard_n != s[0].in.shard_n)
            rc = err_usage("sweep merge: %s is shard %d/%d, %s shard %d/%d: different shard counts", in[0],
                           s[0].in.shard_i, s[0].in.shard_n, in[i], s[i].in.shard_i, s[i].in.shard_n);
        for (int k = 0; k < i && !rc; k++)
            if (s[k].in.shard_i == s[i].in.shard_i)
                rc = err_usage("sweep merge: shard %d/%d given twice (%s and %s)", s[i].in.shard_i, s[i].in.shard_n,
                               in[k], in[i]);
    }
    int N = rc ? 0 : s[0].in.shard_n;
    if (!rc && n != N) {
        for (int want = 0; want < N && !rc; want++) {
            int found = 0;
            for (int i = 0; i < n; i++) found |= s[i].in.shard_i == want;
            if (!found) rc = err_usage("sweep merge: shard %d/%d is missing", want, N);
        }
    }
    for (int i = 0; i < n && !rc; i++) {
        if ((rc = rows_read(in[i], &s[i].t)) || (rc = check_rows(&s[i]))) break;
        if (s[i].t.ncol != s[0].t.ncol) rc = err_usage("sweep merge: %s and %s have different columns", in[0], in[i]);
        for (int c = 0; c < s[i].t.ncol && !rc; c++)
            if (strcmp(s[i].t.head[c], s[0].t.head[c]))
                rc = err_usage("sweep merge: %s and %s have different columns", in[0], in[i]);
    }
    /* the whole sweep: rows interleaved back into grid order */
    if (!rc) {
        shard **by = calloc((size_t)N, sizeof *by);
        if (!by) rc = err_usage("out of memory");
        for (int i = 0; i < n && by; i++) by[s[i].in.shard_i] = &s[i];
        char side[4200];
        snprintf(side, sizeof side, "%s.json", out);
        json_t *o = rc ? NULL : json_deep_copy(s[0].side);
        if (o) {
            json_object_set_new(o, "shard", json_null());
            json_object_set_new(o, "rows_in_file", json_integer(s[0].in.rows));
        }
        afile f;
        char *head = rc ? NULL : rows_encode(s[0].t.head, s[0].t.ncol);
        if (!rc && (!o || !head)) rc = err_usage("out of memory");
        if (!rc && !(rc = sidecar_write(side, o)) && !(rc = afile_open(&f, out) ? PN_EXIT_USAGE : 0)) {
            fputs(head, f.fp);
            for (long long r = 0; r < s[0].in.rows; r++) fputs(by[r % N]->t.line[r / N], f.fp);
            if (afile_commit(&f)) rc = PN_EXIT_USAGE;
            if (rc) unlink(side);
        }
        if (!rc) printf("sweep merge: %d shards, %lld rows; wrote %s and %s\n", N, s[0].in.rows, out, side);
        free(head);
        json_decref(o);
        free(by);
    }
    for (int i = 0; i < n; i++) {
        json_decref(s[i].side);
        rows_table_free(&s[i].t);
    }
    free(s);
    return rc;
}
