/* scenefile.c — scene keys, their layers and the scene file reader
 * (scenefile.h). */
#include "geom/scenefile.h"
#include "config/config.h"
#include "geom/material.h"
#include "geom/scene.h"
#include "util/err.h"
#include "util/ini.h"
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef enum {
    V_TEXT, V_MODEL, V_INT, V_SIZE, V_ENUM, V_VEC, V_DIR, V_RGB, V_REAL, V_ORBIT, V_ANGLE, V_PRESET, V_MAP
} vkind;

typedef struct kdesc {
    vkind kind;
    double lo, hi;               /* V_INT, V_RGB (closed), V_REAL (open) */
    const char *const *names;    /* V_ENUM */
    int group;
} kdesc;

static const char *const up_names[] = {"x", "y", "z", NULL};
static const char *const yesno[] = {"no", "yes", NULL};
static const char *const proj_names[] = {"perspective", "orthographic", NULL};
static const char *const on_names[] = {"auto", "yes", "no", NULL};

#define K(id) [SCENEFILE_K_##id]
static const kdesc desc[SCENEFILE_NKEY] = {
    K(MODEL) = {V_MODEL, 0, 0, 0, 0},
    K(VARIANT) = {V_TEXT, 0, 0, 0, 0},
    K(TESS) = {V_INT, 1, SCENE_MAX_TESS, 0, 0},
    K(SIZE) = {V_SIZE, 1, SCENE_MAX_SIZE, 0, 0},
    K(UP) = {V_ENUM, 0, 0, up_names, 0},
    K(BACKGROUND) = {V_RGB, 0, 1, 0, 0},
    K(VIEW) = {V_TEXT, 0, 0, 0, SCENEFILE_G_PLACE},
    K(ORBIT) = {V_ORBIT, 0, 0, 0, SCENEFILE_G_PLACE},
    K(EYE) = {V_VEC, 0, 0, 0, SCENEFILE_G_PLACE},
    K(AT) = {V_VEC, 0, 0, 0, SCENEFILE_G_PLACE},
    K(UPVEC) = {V_DIR, 0, 0, 0, 0},
    K(FIT) = {V_ENUM, 0, 0, yesno, 0},
    K(PROJECTION) = {V_ENUM, 0, 0, proj_names, 0},
    K(FOV) = {V_REAL, 0, 180, 0, 0},
    K(ORTHO_H) = {V_REAL, 0, INFINITY, 0, 0},
    K(LANGLE) = {V_ANGLE, 0, 0, 0, SCENEFILE_G_LIGHT},
    K(LDIR) = {V_DIR, 0, 0, 0, SCENEFILE_G_LIGHT},
    K(LCOLOR) = {V_RGB, 0, 4, 0, 0},
    K(LAMBIENT) = {V_RGB, 0, 4, 0, 0},
    K(PRESET) = {V_PRESET, 0, 0, 0, SCENEFILE_G_MATERIAL},
    K(MAMBIENT) = {V_RGB, 0, 1, 0, SCENEFILE_G_MATERIAL},
    K(MDIFFUSE) = {V_RGB, 0, 1, 0, SCENEFILE_G_MATERIAL},
    K(MSPECULAR) = {V_RGB, 0, 1, 0, SCENEFILE_G_MATERIAL},
    K(MSHININESS) = {V_INT, 0, MATERIAL_MAX_SHININESS, 0, SCENEFILE_G_MATERIAL},
    K(MREFLECT) = {V_RGB, 0, 1, 0, SCENEFILE_G_MATERIAL},
    K(ENV_ON) = {V_ENUM, 0, 0, on_names, 0},
    K(ENV_MAP) = {V_MAP, 0, 0, 0, 0},
    K(FACE_PX) = {V_RGB, 0, 1, 0, 0},
    K(FACE_NX) = {V_RGB, 0, 1, 0, 0},
    K(FACE_PY) = {V_RGB, 0, 1, 0, 0},
    K(FACE_NY) = {V_RGB, 0, 1, 0, 0},
    K(FACE_PZ) = {V_RGB, 0, 1, 0, 0},
    K(FACE_NZ) = {V_RGB, 0, 1, 0, 0},
};
#undef K

#define SCENEFILE_K_SEC(id, sec, name, opt) sec,
#define SCENEFILE_K_NAME(id, sec, name, opt) name,
#define SCENEFILE_K_OPT(id, sec, name, opt) opt,
static const char *const ksec[] = {SCENEFILE_KEYS(SCENEFILE_K_SEC)};
static const char *const kname[] = {SCENEFILE_KEYS(SCENEFILE_K_NAME)};
static const char *const kopt[] = {SCENEFILE_KEYS(SCENEFILE_K_OPT)};
#undef SCENEFILE_K_SEC
#undef SCENEFILE_K_NAME
#undef SCENEFILE_K_OPT

void scenefile_init(scenefile *sf) { memset(sf, 0, sizeof *sf); }

void scenefile_free(scenefile *sf)
{
    for (int l = 0; l < SCENEFILE_NLAYER; l++)
        for (int k = 0; k < SCENEFILE_NKEY; k++) { free(sf->val[l][k]); free(sf->where[l][k]); }
    free(sf->path);
    memset(sf, 0, sizeof *sf);
}

int scenefile_key(const char *section, const char *name)
{
    for (int k = 0; k < SCENEFILE_NKEY; k++)
        if (!strcmp(ksec[k], section) && !strcmp(kname[k], name)) return k;
    return -1;
}

int scenefile_is_section(const char *section)
{
    for (int k = 0; k < SCENEFILE_NKEY; k++)
        if (!strcmp(ksec[k], section)) return 1;
    return 0;
}

const char *scenefile_key_section(int k) { return ksec[k]; }
const char *scenefile_key_name(int k) { return kname[k]; }
int scenefile_group(int k) { return desc[k].group; }

/* ---- values ---------------------------------------------------------------- */

int scenefile_nums(const char *v, double *out, int n)
{
    int got = 0;
    const char *p = v;
    for (;;) {
        char *end;
        errno = 0;
        double x = strtod(p, &end);
        if (end == p || errno || !isfinite(x) || got == n) return -1;
        out[got++] = x;
        while (*end == ' ' || *end == '\t') end++;
        if (!*end) return got;
        if (*end != ',') return -1;
        p = end + 1;
    }
}

void scenefile_size(const char *v, int *w, int *h)
{
    if (sscanf(v, "%dx%d", w, h) != 2) *w = *h = 0;
}

int scenefile_enum(int k, const char *v)
{
    for (int i = 0; desc[k].names && desc[k].names[i]; i++)
        if (!strcmp(desc[k].names[i], v)) return i;
    return -1;
}

int scenefile_angle(const char *v, double *az, double *el)
{
    if (!strcmp(v, "headlight")) { *az = *el = 0; return 1; }
    double a[2] = {0, 0};
    scenefile_nums(v, a, 2);
    *az = a[0];
    *el = a[1];
    return 0;
}

int scenefile_map(const char *v, char *face[6])
{
    const char *p = v;
    for (int i = 0; i < 6; i++) face[i] = NULL;
    for (int i = 0; i < 6; i++) {
        const char *e = strchr(p, ',');
        size_t l = e ? (size_t)(e - p) : strlen(p);
        if (!(face[i] = strndup(p, l))) {
            for (int j = 0; j < i; j++) { free(face[j]); face[j] = NULL; }
            return -1;
        }
        p = e ? e + 1 : p + l;
    }
    return 0;
}

void scenefile_num(char *buf, size_t n, double v)
{
    if (v == floor(v) && fabs(v) < 1e15) { snprintf(buf, n, "%.0f", v); return; }
    for (int p = 1; p <= 17; p++) {
        snprintf(buf, n, "%.*g", p, v);
        if (strtod(buf, NULL) == v) return;
    }
}

static int bad(const char *where, const char *v, const char *what)
{
    return err_usage("%s: '%s' is not %s", where, v, what);
}

/* base/rel, or rel when it is absolute or base is empty; malloc'd. */
static char *join(const char *base, const char *rel, size_t len)
{
    int abs = rel[0] == '/' || !base || !*base || !strcmp(base, ".");
    size_t bl = abs ? 0 : strlen(base) + (base[strlen(base) - 1] != '/');
    char *s = malloc(bl + len + 1);
    if (!s) return NULL;
    if (!abs) { memcpy(s, base, strlen(base)); s[bl - 1] = '/'; }
    memcpy(s + bl, rel, len);
    s[bl + len] = 0;
    return s;
}

static int readable(const char *where, const char *path)
{
    if (access(path, R_OK)) return err_usage("%s: cannot read %s: %s", where, path, strerror(errno));
    return 0;
}

/* Checks v for key k; *out: the text to keep (malloc'd). 0 or 2. */
static int check(int k, const char *v, const char *where, const char *base, char **out)
{
    const kdesc *d = &desc[k];
    double x[3];
    long iv;
    char *end, what[128];
    int n;
    *out = NULL;
    if (!*v && k == SCENEFILE_K_MODEL) return err_usage("%s: no scene name (%s, bpt:FILE)", where, scene_builtin_names());
    if (!*v) return err_usage("%s: no value", where);
    switch (d->kind) {
    case V_TEXT: break;
    case V_MODEL:
        if (scene_builtin(v)) break;
        {
            const char *path = !strncmp(v, "bpt:", 4) ? v + 4 : v;
            size_t l = strlen(path);
            if (path == v && !(l > 4 && !strcmp(path + l - 4, ".bpt")))
                return err_usage("%s: unknown scene '%s' (%s, bpt:FILE)", where, v, scene_builtin_names());
            if (!*path) return err_usage("%s: scene bpt: needs a file name (bpt:FILE)", where);
            char *j = join(base, path, l);
            if (!j || !(*out = malloc(strlen(j) + 5))) { free(j); return err_usage("out of memory"); }
            sprintf(*out, "bpt:%s", j);
            free(j);
            if (readable(where, *out + 4)) { free(*out); *out = NULL; return PN_EXIT_USAGE; }
            return 0;
        }
    case V_INT:
        errno = 0;
        iv = strtol(v, &end, 10);
        if (*end || errno || iv < (long)d->lo || iv > (long)d->hi) {
            snprintf(what, sizeof what, "an integer in %ld..%ld", (long)d->lo, (long)d->hi);
            return bad(where, v, what);
        }
        break;
    case V_SIZE: {
        int a, b, c = 0;
        if (sscanf(v, "%dx%d%n", &a, &b, &c) != 2 || v[c] || a < d->lo || b < d->lo || a > d->hi || b > d->hi) {
            snprintf(what, sizeof what, "a size WxH with 1 <= W,H <= %d", (int)d->hi);
            return bad(where, v, what);
        }
        break;
    }
    case V_ENUM:
        if (scenefile_enum(k, v) < 0) {
            size_t o = (size_t)snprintf(what, sizeof what, "one of ");
            for (int i = 0; d->names[i]; i++) o += (size_t)snprintf(what + o, sizeof what - o, "%s%s", i ? "|" : "", d->names[i]);
            return bad(where, v, what);
        }
        break;
    case V_VEC:
    case V_DIR:
        if (scenefile_nums(v, x, 3) != 3) return bad(where, v, "a vector x,y,z (three finite numbers)");
        if (d->kind == V_DIR && !(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] > 0))
            return bad(where, v, "a direction (x,y,z not all zero)");
        break;
    case V_RGB:
        if (scenefile_nums(v, x, 3) != 3 || x[0] < d->lo || x[1] < d->lo || x[2] < d->lo || x[0] > d->hi ||
            x[1] > d->hi || x[2] > d->hi) {
            snprintf(what, sizeof what, "a colour r,g,b (three numbers in %g..%g)", d->lo, d->hi);
            return bad(where, v, what);
        }
        break;
    case V_REAL:
        if (scenefile_nums(v, x, 1) != 1 || !(x[0] > d->lo && x[0] < d->hi)) {
            if (isinf(d->hi)) snprintf(what, sizeof what, "a number above %g", d->lo);
            else snprintf(what, sizeof what, "a number in (%g, %g), ends excluded", d->lo, d->hi);
            return bad(where, v, what);
        }
        break;
    case V_ORBIT:
        n = scenefile_nums(v, x, 3);
        if (n < 2 || x[1] < -90 || x[1] > 90 || (n == 3 && !(x[2] > 0)))
            return bad(where, v, "az,el[,dist] in degrees (-90 <= el <= 90) and a distance above 0");
        break;
    case V_ANGLE:
        if (!strcmp(v, "headlight")) break;
        if (scenefile_nums(v, x, 2) != 2 || x[1] < -90 || x[1] > 90)
            return bad(where, v, "headlight or az,el in degrees from the view direction (-90 <= el <= 90)");
        break;
    case V_PRESET: {
        material m;
        if (!material_preset(v, &m)) break;
        size_t l = strlen(v);
        if (!(l > 4 && !strcmp(v + l - 4, ".ini")))
            return err_usage("%s: unknown material '%s' (%s, or FILE.ini)", where, v, material_preset_names());
        if (!(*out = join(base, v, l))) return err_usage("out of memory");
        if (readable(where, *out)) { free(*out); *out = NULL; return PN_EXIT_USAGE; }
        return 0;
    }
    case V_MAP: {
        int faces = 0, empty = 0;
        for (const char *p = v;; faces++) {
            const char *e = strchr(p, ',');
            empty |= (e ? e == p : !*p);
            if (!e) { faces++; break; }
            p = e + 1;
        }
        if (empty || faces != 6) return bad(where, v, "six comma-separated face images (+X,-X,+Y,-Y,+Z,-Z)");
        /* each face joined to base */
        char *acc = malloc(strlen(v) + 6 * (base ? strlen(base) + 1 : 0) + 8);
        if (!acc) return err_usage("out of memory");
        acc[0] = 0;
        const char *p = v;
        for (int i = 0; i < 6; i++) {
            const char *e = strchr(p, ',');
            size_t l = e ? (size_t)(e - p) : strlen(p);
            char *j = join(base, p, l);
            if (!j) { free(acc); return err_usage("out of memory"); }
            if (i) strcat(acc, ",");
            strcat(acc, j);
            free(j);
            p = e ? e + 1 : p + l;
        }
        *out = acc;
        return 0;
    }
    }
    if (!(*out = strdup(v))) return err_usage("out of memory");
    return 0;
}

int scenefile_set(scenefile *sf, int layer, int k, const char *v, const char *where, const char *base)
{
    char *keep, *w;
    if (check(k, v, where, base, &keep)) return PN_EXIT_USAGE;
    if (!(w = strdup(where))) { free(keep); return err_usage("out of memory"); }
    free(sf->val[layer][k]);
    free(sf->where[layer][k]);
    sf->val[layer][k] = keep;
    sf->where[layer][k] = w;
    return 0;
}

int scenefile_read(scenefile *sf, const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) return err_usage("cannot read scene file %s: %s", path, strerror(errno));
    free(sf->path);
    sf->path = strdup(path);
    char *base = strdup(path);
    if (!sf->path || !base) { fclose(f); free(base); return err_usage("out of memory"); }
    char *slash = strrchr(base, '/');
    if (slash) slash[slash == base] = 0;
    else base[0] = 0;
    ini_reader r;
    ini_open(&r, f, path);
    char sec[64] = "", msg[700], where[400];
    int line[SCENEFILE_NKEY] = {0}, rc = 0, config_sec = 0;
    for (int t; !rc && (t = ini_next(&r, msg, sizeof msg)) != INI_END;) {
        if (t == INI_ERR) { rc = err_usage("%s", msg); break; }
        if (t == INI_SECTION) {
            snprintf(sec, sizeof sec, "%s", r.name);
            config_sec = config_has_section(sec);
            if (!config_sec && !scenefile_is_section(sec))
                rc = err_usage("%sunknown section [%s] (scene, camera, light, material, environment, or the "
                               "machine configuration's)", r.where, r.name);
            continue;
        }
        if (!*sec) { rc = err_usage("%skey '%s' is outside any [section]", r.where, r.name); break; }
        if (config_sec) continue; /* config_resolve reads and checks these */
        int k = scenefile_key(sec, r.name);
        if (k < 0) { rc = err_usage("%sunknown key '%s.%s'", r.where, sec, r.name); break; }
        if (line[k]) { rc = err_usage("%s%s.%s given twice (first at line %d)", r.where, sec, r.name, line[k]); break; }
        line[k] = r.line;
        snprintf(where, sizeof where, "%s%s.%s", r.where, sec, r.name);
        rc = scenefile_set(sf, SCENEFILE_FILE, k, r.value, where, base);
    }
    fclose(f);
    free(base);
    return rc;
}

/* ---- layers ---------------------------------------------------------------- */

static int sets_group(const scenefile *sf, int l, int g)
{
    for (int k = 0; k < SCENEFILE_NKEY; k++)
        if (desc[k].group == g && sf->val[l][k]) return 1;
    return 0;
}

const char *scenefile_get(const scenefile *sf, int k, int *layer, const char **where)
{
    int g = desc[k].group;
    for (int l = SCENEFILE_NLAYER - 1; l >= 0; l--) {
        if (g ? !sets_group(sf, l, g) : !sf->val[l][k]) continue;
        if (layer) *layer = l;
        if (where) *where = sf->where[l][k];
        return sf->val[l][k];
    }
    if (layer) *layer = -1;
    if (where) *where = NULL;
    return NULL;
}

/* A key's name as its layer spells it: --option, or section.name. */
static const char *spelt(int layer, int k, char *buf, size_t n)
{
    if (layer == SCENEFILE_CLI && kopt[k]) snprintf(buf, n, "--%s", kopt[k]);
    else snprintf(buf, n, "%s.%s", ksec[k], kname[k]);
    return buf;
}

static int conflict(const scenefile *sf, int l, int a, int b, const char *why)
{
    char nb[64];
    return err_usage("%s and %s %s", sf->where[l][a], spelt(l, b, nb, sizeof nb), why);
}

int scenefile_check(const scenefile *sf, int l)
{
    char *const *v = sf->val[l];
    enum { VIEW = SCENEFILE_K_VIEW, ORBIT = SCENEFILE_K_ORBIT, EYE = SCENEFILE_K_EYE, AT = SCENEFILE_K_AT };
    const char *place = "both place the camera (give one)";
    if (v[VIEW] && v[ORBIT]) return conflict(sf, l, VIEW, ORBIT, place);
    if (v[VIEW] && v[EYE]) return conflict(sf, l, VIEW, EYE, place);
    if (v[VIEW] && v[AT]) return conflict(sf, l, VIEW, AT, place);
    if (v[ORBIT] && v[EYE]) return conflict(sf, l, ORBIT, EYE, place);
    char na[64], nb[64];
    if (v[AT] && !v[ORBIT] && !v[EYE])
        return err_usage("%s needs %s or %s (a target alone has no side to look from)", sf->where[l][AT],
                         spelt(l, EYE, na, sizeof na), spelt(l, ORBIT, nb, sizeof nb));
    if (v[SCENEFILE_K_LANGLE] && v[SCENEFILE_K_LDIR])
        return conflict(sf, l, SCENEFILE_K_LANGLE, SCENEFILE_K_LDIR,
                        "give two lights: the machine's lighting program takes one (docs/shading.md)");
    if (v[SCENEFILE_K_FIT] && scenefile_enum(SCENEFILE_K_FIT, v[SCENEFILE_K_FIT]) == 1) {
        double o[3];
        if (v[EYE]) return conflict(sf, l, SCENEFILE_K_FIT, EYE, "conflict: fit chooses where the eye is");
        if (v[ORBIT] && scenefile_nums(v[ORBIT], o, 3) == 3)
            return conflict(sf, l, SCENEFILE_K_FIT, ORBIT, "conflict: fit chooses the orbit's distance");
    }
    return 0;
}

/* ---- the resolved scene ------------------------------------------------------ */

static void put_nums(FILE *f, const char *key, const double *v, int n)
{
    char b[32];
    fprintf(f, "%s = ", key);
    for (int i = 0; i < n; i++) {
        scenefile_num(b, sizeof b, v[i]);
        fprintf(f, "%s%s", i ? ", " : "", b);
    }
    fputc('\n', f);
}

void scenefile_write(FILE *f, const scene *s)
{
    const camera *c = &s->cam;
    const material *m = &s->mat;
    fprintf(f, "[scene]\nmodel = %s\n", s->model);
    if (*s->variant) fprintf(f, "variant = %s\n", s->variant);
    fprintf(f, "tess = %d\nsize = %dx%d\nup = %c\n", s->tess, s->width, s->height, s->up);
    put_nums(f, "background", s->background, 3);
    fprintf(f, "\n[camera]\n");
    put_nums(f, "eye", c->eye, 3);
    put_nums(f, "at", c->at, 3);
    put_nums(f, "up_vector", c->up, 3);
    fprintf(f, "projection = %s\n", c->ortho ? "orthographic" : "perspective");
    put_nums(f, "fov", &c->fovy_deg, 1);
    if (c->ortho) put_nums(f, "ortho_height", &c->ortho_h, 1);
    fprintf(f, "\n[light]\n");
    put_nums(f, "dir", s->light.stated, 3);
    put_nums(f, "color", s->light.color, 3);
    put_nums(f, "ambient", s->ambient, 3);
    fprintf(f, "\n[material]\n");
    put_nums(f, "ambient", m->ambient, 3);
    put_nums(f, "diffuse", m->diffuse, 3);
    put_nums(f, "specular", m->specular, 3);
    put_nums(f, "shininess", &m->shininess, 1);
    put_nums(f, "reflect", m->reflect, 3);
    fprintf(f, "\n[environment]\non = %s\n", s->env.enabled ? "yes" : "no");
    if (s->env.image[0]) {
        fprintf(f, "map = ");
        for (int i = 0; i < 6; i++) {
            char *real = realpath(s->env.image[i], NULL);
            fprintf(f, "%s%s", i ? "," : "", real ? real : s->env.image[i]);
            free(real);
        }
        fputc('\n', f);
    }
    static const char *const face[6] = {"face_px", "face_nx", "face_py", "face_ny", "face_pz", "face_nz"};
    for (int i = 0; i < 6; i++) put_nums(f, face[i], s->env.face[i], 3);
}

int scenefile_copy(scenefile *sf, const scenefile *from)
{
    scenefile_init(sf);
    if (from->path && !(sf->path = strdup(from->path))) return err_usage("out of memory");
    for (int l = SCENEFILE_FILE; l <= SCENEFILE_CLI; l++)
        for (int k = 0; k < SCENEFILE_NKEY; k++)
            if (from->val[l][k] && scenefile_set(sf, l, k, from->val[l][k], from->where[l][k], NULL))
                return PN_EXIT_USAGE;
    return 0;
}

char *scenefile_given(const scenefile *sf)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&buf, &n);
    if (!f) return NULL;
    for (int l = SCENEFILE_FILE; l <= SCENEFILE_CLI; l++)
        for (int k = 0; k < SCENEFILE_NKEY; k++)
            if (sf->val[l][k])
                fprintf(f, "%s %s.%s = %s\n", l == SCENEFILE_FILE ? "file" : "options", scenefile_key_section(k),
                        scenefile_key_name(k), sf->val[l][k]);
    if (fclose(f)) { free(buf); return NULL; }
    return buf;
}
