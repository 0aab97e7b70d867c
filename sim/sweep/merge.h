/* merge.h — shards of one sweep (runner.h, --shard I/N) into the whole.
 *
 * Checks, before writing anything: every input has its sidecar; all carry
 * the same sweep id (same grid, configuration, scene, version, columns);
 * each shard I of N appears exactly once and none is missing; each is
 * complete (its sidecar's row count, and exactly the rows r = I mod N, once
 * each, in order); the headers agree.  The output (CSV and sidecar) is then
 * byte-identical to the unsharded sweep's. */
#ifndef MERGE_H
#define MERGE_H

/* 0, or 2 after one message (nothing written). */
int merge_run(char *const *in, int n, const char *out);

#endif
