/* sidecar.h — a sweep's identity and its JSON sidecar (OUT.csv.json).
 *
 * The identity is everything that decides the rows: the pnsim version, the
 * grid (every axis and value), the base configuration (with its auto
 * keys), the scene keys every context shares (--scene-file, --envmap,
 * the camera, light and material options: scenefile_given), and the columns.  Its FNV-1a 64 hash is the sweep id:
 * a journal, a resumed run and the shards of a merge must all carry the
 * same one.  The sidecar records
 *   pnsim_version, sweep_id, command (the command line minus the options
 *   that do not change the rows: -o, --shard, --threads, --restart,
 *   --quiet), contexts (every scene context resolved: scene, view,
 *   variant, tess, size, normals, reference, resolved_scene: the scene
 *   file that redraws it), grid, config, rows (of the
 *   whole sweep), shard ({index, count}, or null), rows_in_file
 * so a merged sweep's sidecar is byte-identical to the unsharded one's. */
#ifndef SIDECAR_H
#define SIDECAR_H

#include <jansson.h>
#include "config/config.h"
#include "sweep/context.h"
#include "sweep/grid.h"
#include "sweep/rows.h"

typedef struct sidecar_id {
    char hex[17];
} sidecar_id;

void sidecar_identity(const grid *g, const pn_config *base, const char *scene_keys, const rows_cols *cols,
                      sidecar_id *id);

/* The sidecar object (json_decref it). */
json_t *sidecar_build(const sidecar_id *id, const char *command, const grid *g, const context_desc *ctx,
                      int nctx, const pn_config *base, int shard_i, int shard_n, long long rows_in_file);
/* Writes obj to path through a temporary name (complete or absent): 0 or 2. */
int sidecar_write(const char *path, json_t *obj);
/* Reads path: the object, or NULL after one message. */
json_t *sidecar_read(const char *path);
/* Fields of a read sidecar; 0, or 2 after one message naming path. */
typedef struct sidecar_info {
    const char *sweep_id;
    long long rows, rows_in_file;
    int shard_i, shard_n;   /* 0/1 when not sharded */
} sidecar_info;
int sidecar_info_of(const json_t *obj, const char *path, sidecar_info *in);

#endif
