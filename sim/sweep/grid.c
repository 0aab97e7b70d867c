#include "sweep/grid.h"
#include "config/config.h"
#include "setup/setup.h"
#include "util/err.h"
#include "util/opt.h"
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const scene_names[GRID_NSCENE] = {"scene", "view", "variant", "tess", "size", "normals"};

const char *grid_scene_name(int a) { return scene_names[a]; }

int grid_scene_find(const char *name)
{
    for (int a = 0; a < GRID_NSCENE; a++)
        if (!strcmp(scene_names[a], name)) return a;
    return -1;
}

void grid_init(grid *g)
{
    memset(g, 0, sizeof *g);
    for (int a = 0; a < GRID_NSCENE; a++) {
        snprintf(g->scene[a].name, sizeof g->scene[a].name, "%s", scene_names[a]);
        g->scene[a].key = -1;
    }
}

static void axis_free(grid_axis *a)
{
    for (int i = 0; i < a->n; i++) free(a->val[i]);
    free(a->val);
    a->val = NULL;
    a->n = 0;
}

void grid_free(grid *g)
{
    for (int a = 0; a < GRID_NSCENE; a++) axis_free(&g->scene[a]);
    for (int a = 0; a < g->nax; a++) axis_free(&g->ax[a]);
    g->nax = 0;
}

static int push(grid_axis *a, const char *v, size_t len)
{
    if ((a->n & (a->n - 1)) == 0) { /* n is 0 or a power of two: double (a range has up to 100000) */
        char **nv = realloc(a->val, sizeof *nv * (size_t)(a->n ? 2 * a->n : 1));
        if (!nv) return err_usage("out of memory");
        a->val = nv;
    }
    if (!(a->val[a->n] = strndup(v, len))) return err_usage("out of memory");
    a->n++;
    return 0;
}

static int parse_num(const char *s, size_t len, int integer, double *out)
{
    char buf[64], *end;
    if (!len || len >= sizeof buf) return -1;
    memcpy(buf, s, len);
    buf[len] = 0;
    errno = 0;
    if (integer) {
        long v = strtol(buf, &end, 10);
        if (*end || errno) return -1;
        *out = (double)v;
    } else {
        double v = strtod(buf, &end);
        if (*end || errno || !isfinite(v)) return -1;
        *out = v;
    }
    return 0;
}

static int cmp_str(const void *x, const void *y) { return strcmp(*(char *const *)x, *(char *const *)y); }

/* 0, or 2 after a message if a value appears twice (sorted: n log n, a
 * range may hold 100000 values). */
static int repeated(const grid_axis *a)
{
    char **s = malloc(sizeof *s * (size_t)(a->n ? a->n : 1));
    if (!s) return err_usage("out of memory");
    memcpy(s, a->val, sizeof *s * (size_t)a->n);
    qsort(s, (size_t)a->n, sizeof *s, cmp_str);
    int rc = 0;
    for (int i = 1; i < a->n && !rc; i++)
        if (!strcmp(s[i - 1], s[i])) rc = err_usage("--grid %s: value '%s' given twice", a->name, s[i]);
    free(s);
    return rc;
}

/* a..b or a..b:step into values (integer or %g reals). */
static int expand_range(grid_axis *a, const char *spec, const char *dots, int integer)
{
    const char *colon = strchr(dots + 2, ':');
    double lo, hi, step = 1;
    const char *hie = colon ? colon : dots + 2 + strlen(dots + 2);
    if (parse_num(spec, (size_t)(dots - spec), integer, &lo) || parse_num(dots + 2, (size_t)(hie - dots - 2), integer, &hi) ||
        (colon && parse_num(colon + 1, strlen(colon + 1), integer, &step)))
        return err_usage("--grid %s=%s: not a range a..b or a..b:step of %s", a->name, spec,
                         integer ? "integers" : "numbers");
    if (!(step > 0)) return err_usage("--grid %s=%s: the step must be positive", a->name, spec);
    if (lo > hi) return err_usage("--grid %s=%s: reversed range (%g > %g)", a->name, spec, lo, hi);
    double count = floor((hi - lo) / step * (1 + 1e-12)) + 1;
    if (count > 100000) return err_usage("--grid %s=%s: more than 100000 values", a->name, spec);
    for (long i = 0; i < (long)count; i++) {
        char v[64];
        double x = lo + (double)i * step;
        if (integer) snprintf(v, sizeof v, "%ld", (long)llround(x));
        else snprintf(v, sizeof v, "%.15g", x);
        if (push(a, v, strlen(v))) return PN_EXIT_USAGE;
    }
    return 0;
}

/* One value of a scene axis, checked without loading anything (scene
 * names and views are checked when the scenes load, before any work). */
static int check_scene_value(int ax, const char *v)
{
    long t;
    int w, h, n = 0;
    setup_opts o;
    switch (ax) {
    case GRID_TESS:
        if (opt_parse_long(v, &t) || t < 1 || t > 256) return err_usage("--grid tess: '%s' is not an integer in 1..256", v);
        return 0;
    case GRID_SIZE:
        if (sscanf(v, "%dx%d%n", &w, &h, &n) != 2 || v[n] || w < 1 || h < 1 || w > 8192 || h > 8192)
            return err_usage("--grid size: '%s' is not a size WxH with 1 <= W,H <= 8192", v);
        return 0;
    case GRID_NORMALS: return setup_parse_mode(v, &o);
    default: return 0;
    }
}

int grid_add(grid *g, const char *name, const char *spec)
{
    int sa = grid_scene_find(name), key = sa < 0 ? config_key_find(name) : -1;
    if (sa < 0 && key < 0)
        return err_usage("--grid %s: unknown configuration key or scene axis (see pnsim config --defaults; "
                         "scene axes: scene view variant tess size normals)", name);
    grid_axis *a;
    if (sa >= 0) {
        a = &g->scene[sa];
        if (a->n) return err_usage("--grid %s: given twice", name);
    } else {
        for (int i = 0; i < g->nax; i++)
            if (g->ax[i].key == key) return err_usage("--grid %s: given twice", name);
        if (g->nax == GRID_MAX_AXES) return err_usage("--grid %s: more than %d axes", name, GRID_MAX_AXES);
        a = &g->ax[g->nax++];
        memset(a, 0, sizeof *a);
        snprintf(a->name, sizeof a->name, "%s", name);
        a->key = key;
    }
    if (!*spec) return err_usage("--grid %s: empty value list", name);
    const char *dots = strstr(spec, "..");
    config_kind kind = key >= 0 ? config_key_kind(key) : CONFIG_ENUM;
    if (dots) {
        int numeric = key >= 0 ? kind != CONFIG_ENUM : sa == GRID_TESS;
        if (!numeric) return err_usage("--grid %s=%s: a range needs a numeric key; list the values", name, spec);
        if (expand_range(a, spec, dots, kind != CONFIG_REAL)) return PN_EXIT_USAGE;
    } else {
        for (const char *p = spec;;) {
            const char *c = strchr(p, ',');
            size_t len = c ? (size_t)(c - p) : strlen(p);
            if (!len) return err_usage("--grid %s=%s: empty value in the list", name, spec);
            if (push(a, p, len)) return PN_EXIT_USAGE;
            if (!c) break;
            p = c + 1;
        }
    }
    /* every value must be valid for its key, and appear once */
    for (int i = 0; i < a->n; i++) {
        if (key >= 0) {
            char set[256], why[512];
            pn_config c;
            config_defaults(&c);
            snprintf(set, sizeof set, "%s=%s", name, a->val[i]);
            err_capture(why, sizeof why);
            int rc = config_set(&c, set);
            err_capture(NULL, 0);
            if (rc) return err_usage("--grid %s=%s: %s", name, spec, why);
        } else if (check_scene_value(sa, a->val[i])) {
            return PN_EXIT_USAGE;
        }
    }
    return repeated(a);
}

int grid_finish(grid *g)
{
    long long n = 1;
    for (int a = 0; a < GRID_NSCENE; a++) {
        if (!g->scene[a].n && push(&g->scene[a], "", 0)) return PN_EXIT_USAGE;
        n *= g->scene[a].n;
    }
    for (int a = 0; a < g->nax; a++) {
        n *= g->ax[a].n;
        if (n > GRID_MAX_ROWS) return err_usage("sweep: the grid has more than %lld rows", GRID_MAX_ROWS);
    }
    if (n > GRID_MAX_ROWS) return err_usage("sweep: the grid has more than %lld rows", GRID_MAX_ROWS);
    g->nrows = n;
    return 0;
}

void grid_digits(const grid *g, long long r, int *sc, int *ix)
{
    for (int a = g->nax - 1; a >= 0; a--) {
        ix[a] = (int)(r % g->ax[a].n);
        r /= g->ax[a].n;
    }
    for (int a = GRID_NSCENE - 1; a >= 0; a--) {
        sc[a] = (int)(r % g->scene[a].n);
        r /= g->scene[a].n;
    }
}

long long grid_rows_per_context(const grid *g)
{
    long long n = 1;
    for (int a = 0; a < g->nax; a++) n *= g->ax[a].n;
    return n;
}

static void describe_axis(const grid_axis *a, FILE *f)
{
    fprintf(f, "%s=", a->name);
    for (int i = 0; i < a->n; i++) fprintf(f, "%s%s", i ? "," : "", a->val[i]);
    fputc('\n', f);
}

void grid_describe(const grid *g, FILE *f)
{
    for (int a = 0; a < GRID_NSCENE; a++) describe_axis(&g->scene[a], f);
    for (int a = 0; a < g->nax; a++) describe_axis(&g->ax[a], f);
}
