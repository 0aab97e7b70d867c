/* scene.c — the models, their default keys and views, and the building of
 * a scene from its keys (scene.h, scenefile.h, docs/geometry.md).  World
 * space is z-up throughout (the teapot data's own frame); a model whose
 * data is x- or y-up is turned into it. */
#include "geom/scene.h"
#include "geom/bezier.h"
#include "geom/blob.h"
#include "geom/bpt.h"
#include "geom/camera.h"
#include "geom/scenefile.h"
#include "geom/square.h"
#include "util/err.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the models' defaults, as scene-file keys ------------------------------ */

typedef struct kv { int k; const char *v; } kv;
#define KV_END {-1, NULL}

/* Every model: 512 x 512, z-up, white light and ambient light, the
 * colour box as environment (shown only by a reflecting material). */
static const kv common_keys[] = {
    {SCENEFILE_K_SIZE, "512x512"},         {SCENEFILE_K_UP, "z"},
    {SCENEFILE_K_BACKGROUND, "0.08, 0.08, 0.1"}, {SCENEFILE_K_FIT, "no"},
    {SCENEFILE_K_PROJECTION, "perspective"}, {SCENEFILE_K_LCOLOR, "1, 1, 1"},
    {SCENEFILE_K_LAMBIENT, "1, 1, 1"},     {SCENEFILE_K_ENV_ON, "auto"},
    /* +X -X +Y -Y +Z -Z: magenta side wall, blue other side, orange far
     * wall, grey wall behind the viewer (facing the object), green
     * ceiling, brown floor */
    {SCENEFILE_K_FACE_PX, "0.85, 0.15, 0.75"}, {SCENEFILE_K_FACE_NX, "0.15, 0.35, 0.85"},
    {SCENEFILE_K_FACE_PY, "0.90, 0.55, 0.15"}, {SCENEFILE_K_FACE_NY, "0.55, 0.55, 0.55"},
    {SCENEFILE_K_FACE_PZ, "0.20, 0.75, 0.25"}, {SCENEFILE_K_FACE_NZ, "0.45, 0.30, 0.15"},
    KV_END,
};

static const kv teapot_keys[] = {
    {SCENEFILE_K_TESS, "3"}, {SCENEFILE_K_LDIR, "-0.35, -0.65, 0.70"}, {SCENEFILE_K_PRESET, "plastic"}, KV_END,
};
/* Paper Figure 3: the whole pot, three-quarter view, a little above. */
static const kv teapot_default[] = {
    {SCENEFILE_K_ORBIT, "-62, 22, 13.0"}, {SCENEFILE_K_AT, "0.25, 0, 1.45"}, {SCENEFILE_K_FOV, "30"}, KV_END,
};
/* Paper Figure 4: close-up of the spout's elbow (patch 16). */
static const kv teapot_spout[] = {
    {SCENEFILE_K_ORBIT, "-80, 15, 6.5"}, {SCENEFILE_K_AT, "2.6, -0.2, 1.5"}, {SCENEFILE_K_FOV, "22"}, KV_END,
};
static const kv blob_keys[] = {
    {SCENEFILE_K_TESS, "8"},
    {SCENEFILE_K_LDIR, "0.3, -0.5, 0.8"},
    {SCENEFILE_K_PRESET, "mirror"},
    /* the box is seen only in reflections (it has no geometry) */
    {SCENEFILE_K_BACKGROUND, "0.05, 0.05, 0.06"},
    KV_END,
};
static const kv blob_default[] = {
    {SCENEFILE_K_ORBIT, "-90, 15, 5.0"}, {SCENEFILE_K_AT, "0, 0, 0"}, {SCENEFILE_K_FOV, "35"}, KV_END,
};
/* A low, grazing light (27 degrees above the plane) shows the relief;
 * satin grey: a broad, weak highlight. */
static const kv square_keys[] = {
    {SCENEFILE_K_LDIR, "-0.7, 0.5, 0.44"},          {SCENEFILE_K_MAMBIENT, "0.15, 0.15, 0.15"},
    {SCENEFILE_K_MDIFFUSE, "0.75, 0.72, 0.66"},     {SCENEFILE_K_MSPECULAR, "0.35, 0.35, 0.35"},
    {SCENEFILE_K_MSHININESS, "40"},                 {SCENEFILE_K_MREFLECT, "0, 0, 0"},
    KV_END,
};
static const kv square_default[] = {
    {SCENEFILE_K_ORBIT, "-90, 45, 4.3"}, {SCENEFILE_K_AT, "0, 0.1, 0"}, {SCENEFILE_K_FOV, "34"}, KV_END,
};
static const kv bpt_keys[] = {
    {SCENEFILE_K_TESS, "3"}, {SCENEFILE_K_LDIR, "-0.35, -0.65, 0.70"}, {SCENEFILE_K_PRESET, "plastic"}, KV_END,
};
/* Any model: the teapot's side and height, auto-framed. */
static const kv bpt_default[] = {
    {SCENEFILE_K_ORBIT, "-62, 22"}, {SCENEFILE_K_FOV, "30"}, {SCENEFILE_K_FIT, "yes"}, KV_END,
};

typedef struct view_def { const char *name; const kv *keys; } view_def;
static const view_def teapot_views[] = {{"default", teapot_default}, {"spout", teapot_spout}, {NULL, NULL}};
static const view_def blob_views[] = {{"default", blob_default}, {NULL, NULL}};
static const view_def square_views[] = {{"default", square_default}, {NULL, NULL}};
static const view_def bpt_views[] = {{"default", bpt_default}, {NULL, NULL}};

typedef struct model_def { const char *name; const kv *keys; const view_def *views; } model_def;
static const model_def models[] = {
    {"teapot", teapot_keys, teapot_views},
    {"teapot32", teapot_keys, teapot_views},
    {"blob", blob_keys, blob_views},
    {"square", square_keys, square_views},
};
static const model_def bpt_model = {"bpt", bpt_keys, bpt_views};

int scene_builtin(const char *name)
{
    for (size_t i = 0; i < sizeof models / sizeof models[0]; i++)
        if (!strcmp(models[i].name, name)) return 1;
    return 0;
}

const char *scene_builtin_names(void) { return "teapot, teapot32, blob, square"; }

static const model_def *model_of(const char *name)
{
    for (size_t i = 0; i < sizeof models / sizeof models[0]; i++)
        if (!strcmp(models[i].name, name)) return &models[i];
    return &bpt_model;
}

static const view_def *view_of(const model_def *md, const char *name)
{
    for (const view_def *v = md->views; v->name; v++)
        if (!strcmp(v->name, name)) return v;
    return NULL;
}

/* ---- geometry ----------------------------------------------------------------- */

static int alloc_surf(scene *s, int n)
{
    s->surf = calloc((size_t)n, sizeof *s->surf);
    if (!s->surf) return err_usage("out of memory for %d surfaces", n);
    s->nsurf = n;
    return 0;
}

static int load_geometry(scene *s, const char *model, square_variant v)
{
    if (!strcmp(model, "teapot") || !strcmp(model, "teapot32")) {
        int n = model[6] ? TEAPOT_NPATCH : 28;
        if (alloc_surf(s, n)) return PN_EXIT_USAGE;
        for (int i = 0; i < n; i++) {
            bezier_patch p;
            bpt_patch_from_pts(3, 3, teapot_pts + 16 * i, &p);
            bezier_surface(&s->surf[i], &p, i);
        }
    } else if (!strcmp(model, "blob")) {
        if (alloc_surf(s, 1)) return PN_EXIT_USAGE;
        blob_surface(&s->surf[0]);
    } else if (!strcmp(model, "square")) {
        if (alloc_surf(s, 1)) return PN_EXIT_USAGE;
        square_surface(&s->surf[0], v);
    } else {
        bezier_patch *pp;
        int n;
        if (bpt_read(model + 4, &pp, &n)) return PN_EXIT_USAGE;
        if (alloc_surf(s, n)) { free(pp); return PN_EXIT_USAGE; }
        for (int i = 0; i < n; i++) bezier_surface(&s->surf[i], &pp[i], i);
        free(pp);
    }
    return 0;
}

/* model axes -> world (z-up), a proper rotation: up y turns about x
 * (+y to +z, +z to -y), up x about y (+x to +z, +z to -x).  Negation and
 * permutation only, so exact. */
static void turn(int up, double a[3])
{
    double x = a[0], y = a[1], z = a[2];
    if (up == 'y') { a[0] = x; a[1] = -z; a[2] = y; }
    if (up == 'x') { a[0] = -z; a[1] = y; a[2] = x; }
}

static void turned_eval(const surface *s, double u, double v, surface_pt *o)
{
    s->eval0(s, u, v, o);
    double *vec[7] = {o->p, o->su, o->sv, o->suu, o->suv, o->svv, o->n};
    for (int i = 0; i < 7; i++) turn(s->up, vec[i]);
}

static void turned_geom(const surface *s, double u, double v, double p[3])
{
    s->geom0(s, u, v, p);
    turn(s->up, p);
}

static void turn_surface(surface *s, int up)
{
    if (up == 'z') return;
    if (s->kind == SURFACE_BEZIER) { /* setup reads the control points */
        for (int i = 0; i < (s->bez.du + 1) * (s->bez.dv + 1); i++) turn(up, s->bez.cp[i]);
        return;
    }
    s->eval0 = s->eval;
    s->geom0 = s->geom;
    s->eval = turned_eval;
    s->geom = s->geom ? turned_geom : NULL;
    s->up = up;
}

/* 9 x 9 positions per surface, for framing; NULL if memory runs out. */
static double (*samples(const scene *s, long *n))[3]
{
    *n = (long)s->nsurf * 81;
    double(*p)[3] = malloc(sizeof *p * (size_t)*n);
    if (!p) return NULL;
    for (int i = 0; i < s->nsurf; i++)
        for (int a = 0; a <= 8; a++)
            for (int b = 0; b <= 8; b++) surface_position(&s->surf[i], a / 8.0, b / 8.0, p[81 * i + 9 * a + b]);
    return p;
}

/* The centre of the points' bounding box (of the sphere through its corners). */
static void centre(double (*p)[3], long n, double c[3])
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (long i = 0; i < n; i++)
        for (int k = 0; k < 3; k++) { lo[k] = fmin(lo[k], p[i][k]); hi[k] = fmax(hi[k], p[i][k]); }
    for (int k = 0; k < 3; k++) c[k] = 0.5 * (lo[k] + hi[k]);
}

/* ---- keys --------------------------------------------------------------------- */

static int put_keys(scenefile *sf, int layer, const kv *list, const char *where)
{
    for (const kv *e = list; e->v; e++)
        if (scenefile_set(sf, layer, e->k, e->v, where, NULL)) return PN_EXIT_USAGE;
    return 0;
}

/* A view named in a user layer becomes that layer's placement and, unless
 * the layer gives them, its field of view and fit. */
static int expand_view(scenefile *sf, int l, const model_def *md, const char *model)
{
    const char *name = sf->val[l][SCENEFILE_K_VIEW];
    if (!name) return 0;
    const view_def *vd = view_of(md, name);
    if (!vd) {
        char list[128] = "";
        for (const view_def *v = md->views; v->name; v++)
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", v == md->views ? "" : ", ", v->name);
        return err_usage("%s: unknown view '%s' for scene %s (%s)", sf->where[l][SCENEFILE_K_VIEW], name, model, list);
    }
    char *where = strdup(sf->where[l][SCENEFILE_K_VIEW]);
    if (!where) return err_usage("out of memory");
    int rc = 0;
    for (const kv *e = vd->keys; e->v && !rc; e++) {
        int placing = scenefile_group(e->k) == SCENEFILE_G_PLACE;
        if (placing || !sf->val[l][e->k]) rc = scenefile_set(sf, l, e->k, e->v, where, NULL);
    }
    free(where);
    return rc;
}

static double num(const scenefile *sf, int k)
{
    double x = 0;
    const char *v = scenefile_get(sf, k, NULL, NULL);
    if (v) scenefile_nums(v, &x, 1);
    return x;
}

static void vec(const scenefile *sf, int k, double o[3])
{
    const char *v = scenefile_get(sf, k, NULL, NULL);
    o[0] = o[1] = o[2] = 0;
    if (v) scenefile_nums(v, o, 3);
}

static int camera_of(scene *s, const scenefile *sf)
{
    int lp, lf;
    const char *orbit = scenefile_get(sf, SCENEFILE_K_ORBIT, &lp, NULL), *where_eye;
    scenefile_get(sf, SCENEFILE_K_EYE, NULL, &where_eye);
    const char *at = scenefile_get(sf, SCENEFILE_K_AT, NULL, NULL);
    const char *fitv = scenefile_get(sf, SCENEFILE_K_FIT, &lf, NULL);
    int fit = fitv && scenefile_enum(SCENEFILE_K_FIT, fitv) == 1 && lf >= lp;
    double o[3] = {0, 0, 0}, target[3] = {0, 0, 0}, fov = num(sf, SCENEFILE_K_FOV);
    int n = orbit ? scenefile_nums(orbit, o, 3) : 0;
    fit |= orbit && n == 2;
    long np = 0;
    double(*pts)[3] = NULL;
    if (!at || fit) {
        if (!(pts = samples(s, &np))) return err_usage("out of memory");
        centre(pts, np, target);
    }
    if (at) vec(sf, SCENEFILE_K_AT, target);
    camera *c = &s->cam;
    if (orbit) {
        camera_orbit(c, target, o[0], o[1], n == 3 ? o[2] : 1, fov);
    } else {
        memset(c, 0, sizeof *c);
        vec(sf, SCENEFILE_K_EYE, c->eye);
        memcpy(c->at, target, sizeof target);
        c->up[2] = 1;
        c->fovy_deg = fov;
        double d[3] = {c->at[0] - c->eye[0], c->at[1] - c->eye[1], c->at[2] - c->eye[2]};
        if (!(d[0] || d[1] || d[2])) {
            free(pts);
            return err_usage("%s: the eye is at the target (%g, %g, %g): nothing to look along", where_eye ? where_eye : "camera",
                             c->at[0], c->at[1], c->at[2]);
        }
        c->ortho_h = 2 * sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * tan(fov * M_PI / 360);
    }
    if (scenefile_get(sf, SCENEFILE_K_UPVEC, NULL, NULL)) vec(sf, SCENEFILE_K_UPVEC, c->up);
    c->ortho = scenefile_enum(SCENEFILE_K_PROJECTION, scenefile_get(sf, SCENEFILE_K_PROJECTION, NULL, NULL)) == 1;
    int rc = 0;
    if (fit) rc = camera_fit(c, target, (const double(*)[3])pts, np, s->width, s->height, CAMERA_FIT_FILL);
    free(pts);
    s->fitted = fit;
    if (!rc && c->ortho && scenefile_get(sf, SCENEFILE_K_ORTHO_H, NULL, NULL)) c->ortho_h = num(sf, SCENEFILE_K_ORTHO_H);
    camera_view v;
    return rc ? rc : camera_setup(&v, c, s->width, s->height);
}

static int light_of(scene *s, const scenefile *sf)
{
    const char *where, *angle = scenefile_get(sf, SCENEFILE_K_LANGLE, NULL, &where);
    camera_view v;
    camera_setup(&v, &s->cam, s->width, s->height); /* checked by camera_of */
    if (angle) {
        double az, el;
        scenefile_angle(angle, &az, &el);
        camera_rel_dir(&v, az, el, s->light.stated);
    } else {
        vec(sf, SCENEFILE_K_LDIR, s->light.stated);
        scenefile_get(sf, SCENEFILE_K_LDIR, NULL, &where);
    }
    const double *d = s->light.stated;
    double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), h[3];
    for (int k = 0; k < 3; k++) {
        s->light.dir[k] = d[k] / l;
        h[k] = s->light.dir[k] + v.V[k];
    }
    if (!(h[0] * h[0] + h[1] * h[1] + h[2] * h[2] > 1e-20))
        return err_usage("%s: the light points straight away from the viewer (L = -V has no half vector)", where);
    vec(sf, SCENEFILE_K_LCOLOR, s->light.color);
    vec(sf, SCENEFILE_K_LAMBIENT, s->ambient);
    return 0;
}

/* The material: the highest layer's preset (or none: all zero, shininess
 * 1), then the explicit keys of that layer and every one above it. */
static int material_of(scene *s, const scenefile *sf)
{
    int top = 0;
    for (int l = 0; l < SCENEFILE_NLAYER; l++)
        if (sf->val[l][SCENEFILE_K_PRESET]) top = l;
    const char *p = sf->val[top][SCENEFILE_K_PRESET];
    memset(&s->mat, 0, sizeof s->mat);
    s->mat.shininess = 1;
    snprintf(s->material_name, sizeof s->material_name, "%s", p ? p : "custom");
    if (p && material_preset(p, &s->mat) && material_read(p, &s->mat)) return PN_EXIT_USAGE;
    int custom = 0;
    for (int l = top; l < SCENEFILE_NLAYER; l++) {
        material_apply(&s->mat, sf, l);
        for (int k = SCENEFILE_K_MAMBIENT; k <= SCENEFILE_K_MREFLECT; k++) custom |= l > 0 && sf->val[l][k] != NULL;
    }
    if (custom) snprintf(s->material_name, sizeof s->material_name, "custom");
    return 0;
}

static int environment_of(scene *s, const scenefile *sf)
{
    for (int f = 0; f < 6; f++) vec(sf, SCENEFILE_K_FACE_PX + f, s->env.face[f]);
    const char *map = scenefile_get(sf, SCENEFILE_K_ENV_MAP, NULL, NULL);
    if (map && scenefile_map(map, s->env.image)) return err_usage("out of memory");
    int on = scenefile_enum(SCENEFILE_K_ENV_ON, scenefile_get(sf, SCENEFILE_K_ENV_ON, NULL, NULL));
    const double *r = s->mat.reflect;
    s->env.enabled = on == 1 || (on == 0 && (map || r[0] > 0 || r[1] > 0 || r[2] > 0));
    return 0;
}

int scene_build(scene *s, scenefile *sf)
{
    memset(s, 0, sizeof *s);
    for (int k = 0; k < SCENEFILE_NKEY; k++) {
        free(sf->val[SCENEFILE_MODEL][k]);
        free(sf->where[SCENEFILE_MODEL][k]);
        sf->val[SCENEFILE_MODEL][k] = sf->where[SCENEFILE_MODEL][k] = NULL;
    }
    const char *where, *model = scenefile_get(sf, SCENEFILE_K_MODEL, NULL, NULL);
    if (!model) return err_usage("no scene: --scene NAME or --scene-file F.ini (%s, bpt:FILE)", scene_builtin_names());
    snprintf(s->name, sizeof s->name, "%s", model);
    const model_def *md = model_of(model);
    square_variant sv = SQUARE_TRUE;
    const char *variant = scenefile_get(sf, SCENEFILE_K_VARIANT, NULL, &where);
    int rc = 0;
    if (variant && strcmp(model, "square"))
        rc = err_usage("%s: scene %s has no variants (variant '%s'; variants are for square)", where, model, variant);
    else if (variant && square_variant_parse(variant, &sv))
        rc = err_usage("%s: unknown variant '%s' for scene square (true, displace, bump, both)", where, variant);
    char tess[16];
    snprintf(tess, sizeof tess, "%d", md == &models[3] ? square_default_tess(sv) : 3);
    const char *mw = "the model's defaults";
    if (!rc) rc = put_keys(sf, SCENEFILE_MODEL, common_keys, mw) || put_keys(sf, SCENEFILE_MODEL, md->keys, mw) ||
                  put_keys(sf, SCENEFILE_MODEL, md->views[0].keys, mw);
    if (!rc && md == &models[3]) rc = scenefile_set(sf, SCENEFILE_MODEL, SCENEFILE_K_TESS, tess, mw, NULL);
    for (int l = SCENEFILE_FILE; l < SCENEFILE_NLAYER && !rc; l++)
        rc = scenefile_check(sf, l) || expand_view(sf, l, md, model);
    if (rc) return PN_EXIT_USAGE;
    const char *view = scenefile_get(sf, SCENEFILE_K_VIEW, NULL, NULL);
    int lp;
    scenefile_get(sf, SCENEFILE_K_ORBIT, &lp, NULL);
    snprintf(s->view, sizeof s->view, "%s", view ? view : lp == SCENEFILE_MODEL ? "default" : "custom");
    if (md == &bpt_model) {
        char *real = realpath(model + 4, NULL);
        snprintf(s->model, sizeof s->model, "bpt:%s", real ? real : model + 4);
        free(real);
    } else {
        snprintf(s->model, sizeof s->model, "%s", model);
    }
    if (variant) snprintf(s->variant, sizeof s->variant, "%s", variant);
    s->up = "xyz"[scenefile_enum(SCENEFILE_K_UP, scenefile_get(sf, SCENEFILE_K_UP, NULL, NULL))];
    scenefile_size(scenefile_get(sf, SCENEFILE_K_SIZE, NULL, NULL), &s->width, &s->height);
    s->tess = (int)num(sf, SCENEFILE_K_TESS);
    vec(sf, SCENEFILE_K_BACKGROUND, s->background);
    rc = load_geometry(s, model, sv);
    for (int i = 0; i < s->nsurf && !rc; i++) turn_surface(&s->surf[i], s->up);
    if (!rc) rc = camera_of(s, sf);
    if (!rc) rc = light_of(s, sf);
    if (!rc) rc = material_of(s, sf);
    if (!rc) rc = environment_of(s, sf);
    if (rc) scene_free(s);
    return rc ? PN_EXIT_USAGE : 0;
}

int scene_load(scene *s, const char *name, const char *view, const char *variant)
{
    scenefile sf;
    scenefile_init(&sf);
    const char *w[3] = {"--scene", "--view", "--variant"}, *v[3] = {name, view, variant};
    static const int k[3] = {SCENEFILE_K_MODEL, SCENEFILE_K_VIEW, SCENEFILE_K_VARIANT};
    int rc = 0;
    for (int i = 0; i < 3 && !rc; i++)
        if (v[i]) rc = scenefile_set(&sf, SCENEFILE_CLI, k[i], v[i], w[i], NULL);
    if (!rc) rc = scene_build(s, &sf);
    else memset(s, 0, sizeof *s);
    scenefile_free(&sf);
    return rc;
}

void scene_free(scene *s)
{
    free(s->surf);
    for (int f = 0; f < 6; f++) free(s->env.image[f]);
    memset(s, 0, sizeof *s);
}

int scene_set_envmap(scene *s, const char *list)
{
    scenefile sf;
    scenefile_init(&sf);
    int rc = scenefile_set(&sf, SCENEFILE_CLI, SCENEFILE_K_ENV_MAP, list, "--envmap", NULL);
    if (!rc) {
        for (int i = 0; i < 6; i++) free(s->env.image[i]);
        if (scenefile_map(sf.val[SCENEFILE_CLI][SCENEFILE_K_ENV_MAP], s->env.image)) rc = err_usage("out of memory");
        else s->env.enabled = 1;
    }
    scenefile_free(&sf);
    return rc;
}
