#include "sweep/sidecar.h"
#include "sweep/cost.h"
#include "util/afile.h"
#include "util/err.h"
#include "util/version.h"
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void sidecar_identity(const grid *g, const pn_config *base, const char *scene_keys, const rows_cols *cols,
                      sidecar_id *id)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    uint64_t h = 14695981039346656037ull;
    if (f) {
        fprintf(f, "pnsim sweep 1\nversion %s\narea %s\n%s", PNSIM_VERSION, cost_table_id(),
                scene_keys ? scene_keys : "");
        grid_describe(g, f);
        config_write_ini(f, base, 0);
        fprintf(f, "auto %llx\n", base->auto_keys);
        for (int i = 0; i < cols->n; i++) fprintf(f, "%s%s", i ? "," : "columns ", cols->name[i]);
        fclose(f);
        for (size_t i = 0; i < len; i++) h = (h ^ (unsigned char)text[i]) * 1099511628211ull;
    }
    free(text);
    snprintf(id->hex, sizeof id->hex, "%016llx", (unsigned long long)h);
}

static json_t *strings(char *const *v, int n)
{
    json_t *a = json_array();
    for (int i = 0; i < n; i++) json_array_append_new(a, json_string(v[i]));
    return a;
}

json_t *sidecar_build(const sidecar_id *id, const char *command, const grid *g, const context_desc *ctx,
                      int nctx, const pn_config *base, int shard_i, int shard_n, long long rows_in_file)
{
    json_t *o = json_object(), *cs = json_array(), *gr = json_array(), *cf = json_object(), *au = json_array();
    json_object_set_new(o, "pnsim_version", json_string(PNSIM_VERSION));
    json_object_set_new(o, "sweep_id", json_string(id->hex));
    json_object_set_new(o, "command", json_string(command));
    for (int c = 0; c < nctx; c++) {
        char size[32];
        snprintf(size, sizeof size, "%dx%d", ctx[c].w, ctx[c].h);
        json_array_append_new(cs, json_pack("{s:s,s:s,s:s,s:i,s:s,s:s,s:s,s:s?}", "scene", ctx[c].scene, "view",
                                            ctx[c].view, "variant", ctx[c].variant, "tess", ctx[c].tess, "size",
                                            size, "normals", ctx[c].normals, "reference", ctx[c].reference,
                                            "resolved_scene", ctx[c].resolved));
    }
    json_object_set_new(o, "contexts", cs);
    for (int a = 0; a < GRID_NSCENE; a++)
        if (g->scene[a].n > 1 || *g->scene[a].val[0])
            json_array_append_new(gr, json_pack("{s:s,s:o}", "axis", g->scene[a].name, "values",
                                                strings(g->scene[a].val, g->scene[a].n)));
    for (int a = 0; a < g->nax; a++)
        json_array_append_new(gr, json_pack("{s:s,s:o}", "axis", g->ax[a].name, "values",
                                            strings(g->ax[a].val, g->ax[a].n)));
    json_object_set_new(o, "grid", gr);
    for (int k = 0; k < config_nkeys(); k++) {
        char name[64], val[64];
        config_key_name(k, name, sizeof name);
        config_key_value(base, k, val, sizeof val);
        json_object_set_new(cf, name, json_string(val));
        if (base->auto_keys >> k & 1) json_array_append_new(au, json_string(name));
    }
    json_object_set_new(cf, "auto", au);
    json_object_set_new(o, "config", cf);
    json_object_set_new(o, "rows", json_integer(g->nrows));
    json_object_set_new(o, "shard", shard_n > 1 ? json_pack("{s:i,s:i}", "index", shard_i, "count", shard_n)
                                                : json_null());
    json_object_set_new(o, "rows_in_file", json_integer(rows_in_file));
    return o;
}

int sidecar_write(const char *path, json_t *obj)
{
    afile f;
    if (afile_open(&f, path)) return PN_EXIT_USAGE;
    if (json_dumpf(obj, f.fp, JSON_INDENT(2) | JSON_PRESERVE_ORDER) || fputc('\n', f.fp) == EOF) {
        afile_abort(&f);
        return err_usage("cannot write %s", path);
    }
    return afile_commit(&f) ? PN_EXIT_USAGE : 0;
}

json_t *sidecar_read(const char *path)
{
    json_error_t e;
    json_t *o = json_load_file(path, 0, &e);
    if (!o) err_msg("%s:%d: %s", path, e.line, e.text);
    else if (!json_is_object(o)) { err_msg("%s: not a sweep sidecar (no JSON object)", path); json_decref(o); o = NULL; }
    return o;
}

int sidecar_info_of(const json_t *o, const char *path, sidecar_info *in)
{
    memset(in, 0, sizeof *in);
    json_t *id = json_object_get(o, "sweep_id"), *rows = json_object_get(o, "rows"),
           *rif = json_object_get(o, "rows_in_file"), *sh = json_object_get(o, "shard");
    if (!json_is_string(id) || !json_is_integer(rows) || !json_is_integer(rif) || !sh)
        return err_usage("%s: not a pnsim sweep sidecar (sweep_id, rows, rows_in_file, shard)", path);
    in->sweep_id = json_string_value(id);
    in->rows = json_integer_value(rows);
    in->rows_in_file = json_integer_value(rif);
    in->shard_i = 0;
    in->shard_n = 1;
    if (json_is_object(sh)) {
        json_t *i = json_object_get(sh, "index"), *n = json_object_get(sh, "count");
        if (!json_is_integer(i) || !json_is_integer(n) || json_integer_value(n) < 2 || json_integer_value(i) < 0 ||
            json_integer_value(i) >= json_integer_value(n))
            return err_usage("%s: malformed shard (index, count)", path);
        in->shard_i = (int)json_integer_value(i);
        in->shard_n = (int)json_integer_value(n);
    } else if (!json_is_null(sh)) {
        return err_usage("%s: malformed shard (index, count)", path);
    }
    return 0;
}
