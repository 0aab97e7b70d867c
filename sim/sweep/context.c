#include "sweep/context.h"
#include "config/autokey.h"
#include "util/err.h"
#include "util/opt.h"
#include "sweep/cost.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *nul(const char *v) { return v && *v ? v : NULL; }

/* The scene of the axis values v over the sweep's own scene keys (its
 * scene file and options, or NULL): each axis value is one more
 * command-line key. */
static int load_scene(scene *s, const char *const v[GRID_NSCENE], const scenefile *keys)
{
    static const struct { int axis, key; const char *where; } ax[] = {
        {GRID_SCENE, SCENEFILE_K_MODEL, "sweep: --scene"}, {GRID_VIEW, SCENEFILE_K_VIEW, "sweep: --view"},
        {GRID_VARIANT, SCENEFILE_K_VARIANT, "sweep: --variant"}, {GRID_TESS, SCENEFILE_K_TESS, "sweep: --tess"},
        {GRID_SIZE, SCENEFILE_K_SIZE, "sweep: --size"}};
    scenefile sf;
    memset(s, 0, sizeof *s);
    int rc = keys ? scenefile_copy(&sf, keys) : (scenefile_init(&sf), 0);
    for (size_t i = 0; !rc && i < sizeof ax / sizeof ax[0]; i++)
        if (nul(v[ax[i].axis])) rc = scenefile_set(&sf, SCENEFILE_CLI, ax[i].key, v[ax[i].axis], ax[i].where, NULL);
    if (!rc) rc = scenefile_check(&sf, SCENEFILE_CLI);
    if (!rc) rc = scene_build(s, &sf);
    scenefile_free(&sf);
    return rc;
}

/* The normal mode: as given, else exact for Bezier scenes and poly:4
 * otherwise (render's default). */
static int mode_of(const scene *s, const char *v, setup_opts *o)
{
    int all_bez = s->nsurf > 0;
    for (int i = 0; i < s->nsurf; i++) all_bez &= s->surf[i].kind == SURFACE_BEZIER;
    if (setup_parse_mode(*v ? v : all_bez ? "exact" : "poly:4", o)) return PN_EXIT_USAGE;
    if (setup_mode_exact(o->mode) && !all_bez)
        return err_usage("--normals exact: scene %s is not made of Bezier patches (use linear or poly:D)", s->name);
    return 0;
}

int context_check(const char *const v[GRID_NSCENE], const scenefile *keys, context_desc *d)
{
    scene s;
    memset(d, 0, sizeof *d);
    int rc = load_scene(&s, v, keys);
    if (rc) return rc;
    setup_opts o;
    rc = mode_of(&s, v[GRID_NORMALS], &o);
    d->w = s.width; /* with the axes' tess and size */
    d->h = s.height;
    d->tess = s.tess;
    snprintf(d->scene, sizeof d->scene, "%s", s.name);
    snprintf(d->view, sizeof d->view, "%s", s.view);
    snprintf(d->variant, sizeof d->variant, "%s", *v[GRID_VARIANT] ? v[GRID_VARIANT] : "none");
    setup_mode_name(&o, d->normals, sizeof d->normals);
    d->reference = render_ref_mode(&o);
    size_t n = 0;
    FILE *f = rc ? NULL : open_memstream(&d->resolved, &n);
    if (f) scenefile_write(f, &s);
    if (!rc && (!f || fclose(f))) rc = err_usage("out of memory");
    scene_free(&s);
    if (rc) context_desc_free(d);
    return rc;
}

void context_desc_free(context_desc *d)
{
    free(d->resolved);
    d->resolved = NULL;
}

int context_open(context *c, const char *const v[GRID_NSCENE], const scenefile *keys, int threads)
{
    memset(c, 0, sizeof *c);
    int rc = context_check(v, keys, &c->d);
    if (!rc) rc = load_scene(&c->s, v, keys);
    if (rc) return rc;
    setup_parse_mode(c->d.normals, &c->so);
    c->so.w = c->d.w;
    c->so.h = c->d.h;
    c->so.threads = threads;
    c->id = (render_id){c->s.name, c->d.view, *v[GRID_VARIANT] ? c->d.variant : NULL, c->d.tess};
    rc = mesh_tessellate(&c->s, c->d.tess, &c->m);
    if (!rc) rc = setup_exact_new(&c->s, &c->m, &c->so, &c->ex);
    if (!rc) rc = render_ref(&c->s, &c->m, &c->so, threads, &c->ref);
    if (rc) context_close(c);
    return rc;
}

int context_regions(context *c, int R, int threads) { return setup_exact_regions(c->ex, R, threads); }

void context_close(context *c)
{
    setup_exact_free(c->ex);
    ref_image_free(&c->ref);
    mesh_free(&c->m);
    scene_free(&c->s);
    context_desc_free(&c->d);
    memset(c, 0, sizeof *c);
}

int context_eval(const context *c, pn_config *cfg, render_result *r, render_cmp *cmp, char *why, size_t n)
{
    memset(r, 0, sizeof *r);
    err_capture(why, n);
    int rc = autokey_resolve(cfg);
    if (!rc && render_check(cfg, why, n)) rc = 1; /* the one validation every command uses */
    rc = rc || render_run_from(c->ex, cfg, 0, 1, r) || render_compare_ref(&c->s, &c->so, &c->ref, r, cmp, NULL, NULL);
    err_capture(NULL, 0);
    if (rc) {
        render_result_free(r);
        memset(r, 0, sizeof *r);
        for (char *p = why; *p; p++)
            if (*p == '\n' || *p == '\r') *p = ' ';
    }
    return rc ? 1 : 0;
}

static int put(char **v, int i, const char *s) { return (v[i] = strdup(s)) == NULL; }

static int put_stats(char **v, int at, const stats *st)
{
    for (int i = 0; i < st->n; i++)
        if (put(v, at + i, st->l[i].value)) return -1;
    return 0;
}

char **context_row(const context *c, const rows_cols *cols, long long row, const pn_config *cfg0)
{
    char **v = calloc((size_t)cols->n, sizeof *v), num[32], why[1024];
    if (!v) return NULL;
    pn_config cfg = *cfg0;
    render_result r;
    render_cmp cmp;
    int bad = context_eval(c, &cfg, &r, &cmp, why, sizeof why);
    snprintf(num, sizeof num, "%lld", row);
    stats ids = {0}, st = {0};
    render_stats_id(&ids, &c->id, &c->so);
    int fail = put(v, ROWS_ROW, num) || put(v, ROWS_STATUS, bad ? "infeasible" : "ok") ||
               put(v, ROWS_REASON, bad ? why : "") || put_stats(v, ROWS_FIRST_ID, &ids);
    for (int k = 0; k < cols->nkeys && !fail; k++) {
        char val[64];
        config_key_value(&cfg, k, val, sizeof val);
        fail = put(v, cols->first_key + k, val);
    }
    if (!bad) {
        render_stats(&r, &cfg, &c->so, &st);
        render_stats_cmp(&st, &cmp);
        fail = fail || st.n != cols->n - cols->first_stat - COST_NCOL || put_stats(v, cols->first_stat, &st);
        char cv[COST_NCOL][32];
        cost_values(&cfg, cv);
        for (int k = 0; k < COST_NCOL && !fail; k++) fail = put(v, cols->n - COST_NCOL + k, cv[k]);
        render_result_free(&r);
    }
    for (int i = 0; i < cols->n && !fail; i++)
        if (!v[i]) fail = put(v, i, "");
    stats_free(&ids);
    stats_free(&st);
    if (fail) {
        rows_fields_free(v, cols->n);
        return NULL;
    }
    return v;
}
