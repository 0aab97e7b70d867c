/* config.c — the machine configuration's keys: one table gives each its
 * section, name, kind, range, default and meaning; defaults, INI files,
 * --set, the printed INI and JSON all come from it. */
#include "config/config.h"
#include "config/autokey.h"
#include "util/err.h"
#include "util/ini.h"
#include "fx.h"
#include "util/opt.h"
#include <errno.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

typedef enum { K_INT, K_DOUBLE, K_ENUM, K_RADIX } kkind;

typedef struct key {
    const char *section, *name;
    kkind kind;
    size_t off;
    double lo, hi, def;
    const char *const *names; /* K_ENUM: value names, NULL-terminated */
    const char *what;
} key;

static const char *const renorm_names[] = {"divide", "reciprocal", NULL};
static const char *const qmode_names[] = {"TRN", "TRN_ZERO", "RND", "RND_ZERO", "RND_CONV", NULL};
static const char *const omode_names[] = {"WRAP", "SAT", NULL};

#define F(x) offsetof(pn_config, x)
static const key keys[] = {
    {"machine", "clock_mhz", K_DOUBLE, F(clock_mhz), 1, 10000, 40, 0, "modelled clock in MHz"},
    {"machine", "region", K_INT, F(region), 4, 512, 128, 0, "PE array side R: R x R processors, one screen region"},
    {"machine", "pe_memory_bits", K_INT, F(pe_memory_bits), 16, 4096, 208, 0, "local memory bits per processor"},
    {"edge", "width", K_INT, F(edge_width), 8, 128, 48, 0, "edge expression register width (bits)"},
    {"depth", "width", K_INT, F(depth_width), 8, 128, 48, 0, "depth expression register width (bits)"},
    {"depth", "bits", K_INT, F(depth_bits), 4, 64, 24, 0, "stored depth (unsigned bits)"},
    {"normal", "width", K_INT, F(normal_width), 4, 128, 96, 0, "normal expression register width (bits)"},
    {"normal", "bits", K_INT, F(normal_bits), 4, 32, 20, 0, "stored normal component (signed bits)"},
    {"normal", "qmode", K_ENUM, F(normal_qmode), 0, 4, FX_TRN, qmode_names, "register -> stored component quantization"},
    {"normal", "omode", K_ENUM, F(normal_omode), 0, 1, FX_SAT, omode_names, "register -> stored component overflow"},
    {"normal", "max_degree", K_INT, F(max_degree), 1, 12, 9, 0, "highest normal polynomial degree the evaluator takes (bicubic exact: 9)"},
    {"normal", "patch_bits", K_INT, F(patch_bits), 1, 16, 8, 0, "stored surface id (bits)"},
    {"renorm", "mode", K_ENUM, F(renorm), 0, 1, CONFIG_RENORM_DIVIDE, renorm_names, "three divides, or one reciprocal and three multiplies"},
    {"renorm", "frac", K_INT, F(unit_frac), 4, 30, 16, 0, "fraction bits of the unit normal"},
    {"renorm", "sqrt_radix", K_RADIX, F(sqrt_radix), 2, 4, 2, 0, "square-root unit radix"},
    {"renorm", "div_radix", K_RADIX, F(div_radix), 2, 4, 2, 0, "divide unit radix"},
    {"renorm", "mul_radix", K_RADIX, F(mul_radix), 2, 4, 2, 0, "multiplier radix"},
    {"shade", "frac", K_INT, F(shade_frac), 8, 30, 14, 0, "fraction bits of the lighting arithmetic (docs/machine.md: memory map)"},
    {"shade", "env_size", K_INT, F(env_size), 1, 1024, 64, 0, "environment cube-map texels per face side"},
};
#undef F
#define NKEYS (sizeof keys / sizeof keys[0])

static int apply_value(pn_config *c, const key *k, const char *val, const char *where);
static int *ip(pn_config *c, const key *k) { return (int *)((char *)c + k->off); }
static const int *cip(const pn_config *c, const key *k) { return (const int *)((const char *)c + k->off); }

void config_defaults(pn_config *c)
{
    memset(c, 0, sizeof *c);
    for (size_t i = 0; i < NKEYS; i++) {
        if (keys[i].kind == K_DOUBLE) *(double *)((char *)c + keys[i].off) = keys[i].def;
        else *ip(c, &keys[i]) = (int)keys[i].def;
    }
}

static const key *find(const char *sec, size_t seclen, const char *name)
{
    for (size_t i = 0; i < NKEYS; i++)
        if (strlen(keys[i].section) == seclen && !strncmp(keys[i].section, sec, seclen) &&
            !strcmp(keys[i].name, name))
            return &keys[i];
    return NULL;
}

/* where: "" or "FILE:LINE: " for messages */
static int apply(pn_config *c, const key *k, const char *val, const char *where)
{
    unsigned long long bit = 1ull << (k - keys);
    if (!strcmp(val, "auto")) {
        if (!autokey_has((int)(k - keys)))
            return err_usage("%s%s.%s: 'auto' is not allowed for this key (%s)", where, k->section, k->name,
                             autokey_list());
        c->auto_keys |= bit;
        return 0;
    }
    int rc = apply_value(c, k, val, where);
    if (!rc) c->auto_keys &= ~bit;
    return rc;
}

static int apply_value(pn_config *c, const key *k, const char *val, const char *where)
{
    if (k->kind == K_ENUM) {
        for (int i = 0; k->names[i]; i++)
            if (!strcmp(k->names[i], val)) { *ip(c, k) = i; return 0; }
        char list[128] = "";
        for (int i = 0; k->names[i]; i++) {
            strcat(list, i ? "|" : "");
            strcat(list, k->names[i]);
        }
        return err_usage("%s%s.%s: '%s' is not one of %s", where, k->section, k->name, val, list);
    }
    if (k->kind == K_DOUBLE) {
        char *end;
        double v = strtod(val, &end);
        if (!*val || *end || !(v >= k->lo && v <= k->hi))
            return err_usage("%s%s.%s: '%s' is not a number in %g..%g", where, k->section, k->name, val, k->lo, k->hi);
        *(double *)((char *)c + k->off) = v;
        return 0;
    }
    long v;
    if (k->kind == K_RADIX && (opt_parse_long(val, &v) || (v != 2 && v != 4)))
        return err_usage("%s%s.%s: '%s' is not a radix (2 or 4)", where, k->section, k->name, val);
    if (opt_parse_long(val, &v) || v < (long)k->lo || v > (long)k->hi)
        return err_usage("%s%s.%s: '%s' is not an integer in %ld..%ld", where, k->section, k->name, val,
                         (long)k->lo, (long)k->hi);
    *ip(c, k) = (int)v;
    return 0;
}

int config_set(pn_config *c, const char *a)
{
    const char *dot = strchr(a, '.'), *eq = strchr(a, '=');
    if (!dot || !eq || dot > eq)
        return err_usage("--set: '%s' is not section.key=value", a);
    char name[64];
    size_t n = (size_t)(eq - dot - 1);
    if (n >= sizeof name) n = sizeof name - 1;
    memcpy(name, dot + 1, n); name[n] = 0;
    const key *k = find(a, (size_t)(dot - a), name);
    if (!k) return err_usage("--set: unknown configuration key '%.*s'", (int)(eq - a), a);
    return apply(c, k, eq + 1, "");
}

int config_has_section(const char *sec)
{
    for (size_t i = 0; i < NKEYS; i++)
        if (!strcmp(keys[i].section, sec)) return 1;
    return 0;
}

/* scene: a scene file, whose other sections are skipped (the scene's
 * reader refuses the ones that are neither). */
static int load_fp(pn_config *c, FILE *f, const char *path, int scene);
static int load_file(pn_config *c, const char *path, int scene)
{
    FILE *f = fopen(path, "r");
    if (!f) return err_usage("cannot read %s %s: %s", scene ? "scene file" : "configuration", path, strerror(errno));
    int rc = load_fp(c, f, path, scene);
    fclose(f);
    return rc;
}

int config_load_fp(pn_config *c, FILE *f, const char *path) { return load_fp(c, f, path, 0); }

static int load_fp(pn_config *c, FILE *f, const char *path, int scene)
{
    ini_reader r;
    ini_open(&r, f, path);
    char sec[64] = "", msg[600];
    int rc = 0, k;
    while (!rc && (k = ini_next(&r, msg, sizeof msg)) != INI_END) {
        if (k == INI_ERR) { rc = err_usage("%s", msg); break; }
        if (k == INI_SECTION) {
            if (strlen(r.name) >= sizeof sec) { rc = err_usage("%sbad section header", r.where); break; }
            strcpy(sec, r.name);
            if (!config_has_section(sec) && !scene) rc = err_usage("%sunknown section [%s]", r.where, sec);
            continue;
        }
        if (scene && (!*sec || !config_has_section(sec))) continue;
        if (!*sec) { rc = err_usage("%skey '%s' is outside any [section]", r.where, r.name); break; }
        const key *kd = find(sec, strlen(sec), r.name);
        if (!kd) { rc = err_usage("%sunknown configuration key '%s.%s'", r.where, sec, r.name); break; }
        rc = apply(c, kd, r.value, r.where);
    }
    return rc;
}

int config_load_file(pn_config *c, const char *path) { return load_file(c, path, 0); }

/* Every constraint between keys, as config_write_ini states them; the
 * first two are config_check's, the rest the machine's (mach_check). */
static const char *const constraints[] = {
    "normal.bits <= normal.width",
    "depth.bits <= depth.width",
    "renorm.frac + 2 <= normal.bits (the unit normal is stored in place of n)",
    "the PE memory map fits machine.pe_memory_bits (docs/machine.md: memory map)",
};

int config_check(const pn_config *c, char *msg, size_t msglen)
{
    if (c->normal_bits > c->normal_width) {
        snprintf(msg, msglen, "normal.bits (%d) exceeds normal.width (%d)", c->normal_bits, c->normal_width);
        return -1;
    }
    if (c->depth_bits > c->depth_width) {
        snprintf(msg, msglen, "depth.bits (%d) exceeds depth.width (%d)", c->depth_bits, c->depth_width);
        return -1;
    }
    return 0;
}

int config_arg(config_args *a, const optp *p, int is_config_file)
{
    int *n = is_config_file ? &a->nfile : &a->nset;
    if (*n == CONFIG_MAX_ARGS)
        return err_usage("%s: more than %d %s options", p->cmd, CONFIG_MAX_ARGS, is_config_file ? "--config" : "--set");
    (is_config_file ? a->file : a->set)[(*n)++] = p->val;
    return 0;
}

int config_resolve(pn_config *c, const config_args *a)
{
    config_defaults(c);
    if (a->scene_file && load_file(c, a->scene_file, 1)) return PN_EXIT_USAGE;
    for (int i = 0; i < a->nfile; i++)
        if (config_load_file(c, a->file[i])) return PN_EXIT_USAGE;
    for (int i = 0; i < a->nset; i++)
        if (config_set(c, a->set[i])) return PN_EXIT_USAGE;
    return 0;
}

/* The shortest %g form that reads back as the same double: a written
 * configuration (stats.txt, a stream file) is the one that ran. */
static void exact_double(FILE *f, double v)
{
    char b[40];
    for (int p = 6; p <= 17; p++) {
        snprintf(b, sizeof b, "%.*g", p, v);
        if (strtod(b, NULL) == v) break;
    }
    fputs(b, f);
}

static void value(FILE *f, const pn_config *c, const key *k, int quote)
{
    if (k->kind == K_DOUBLE) exact_double(f, *(const double *)((const char *)c + k->off));
    else if (k->kind == K_ENUM) fprintf(f, quote ? "\"%s\"" : "%s", k->names[*cip(c, k)]);
    else fprintf(f, "%d", *cip(c, k));
}

void config_write_ini(FILE *f, const pn_config *c, int comments)
{
    const char *sec = "";
    for (size_t i = 0; i < NKEYS; i++) {
        const key *k = &keys[i];
        if (strcmp(sec, k->section)) fprintf(f, "%s[%s]\n", i ? "\n" : "", sec = k->section);
        fprintf(f, "%s = ", k->name);
        value(f, c, k, 0);
        if (comments && k->kind == K_ENUM) {
            fprintf(f, "  # %s (", k->what);
            for (int j = 0; k->names[j]; j++) fprintf(f, "%s%s", j ? "|" : "", k->names[j]);
            fprintf(f, ")");
        } else if (comments && k->kind == K_RADIX) {
            fprintf(f, "  # %s (2|4)", k->what);
        } else if (comments) {
            fprintf(f, "  # %s (%g..%g)", k->what, k->lo, k->hi);
        }
        fputc('\n', f);
    }
    if (!comments) return;
    fprintf(f, "\n# Constraints between keys (a configuration that breaks one is refused):\n");
    for (size_t i = 0; i < sizeof constraints / sizeof constraints[0]; i++) fprintf(f, "#   %s\n", constraints[i]);
}

void config_write_json(FILE *f, const pn_config *c, const char *ind)
{
    const char *sec = NULL;
    fprintf(f, "{");
    for (size_t i = 0; i < NKEYS; i++) {
        const key *k = &keys[i];
        if (!sec || strcmp(sec, k->section)) {
            fprintf(f, "\n%s  \"%s\": {", ind, k->section);
            sec = k->section;
        } else {
            fputc(',', f);
        }
        fprintf(f, "\n%s    \"%s\": ", ind, k->name);
        value(f, c, k, 1);
        if (i + 1 == NKEYS || strcmp(keys[i + 1].section, sec)) fprintf(f, "\n%s  }%s", ind, i + 1 < NKEYS ? "," : "");
    }
    fprintf(f, "\n%s}", ind);
}

int config_nkeys(void) { return (int)NKEYS; }

int config_key_find(const char *name)
{
    const char *dot = strchr(name, '.');
    if (!dot) return -1;
    const key *k = find(name, (size_t)(dot - name), dot + 1);
    return k ? (int)(k - keys) : -1;
}

void config_key_name(int i, char *buf, size_t n) { snprintf(buf, n, "%s.%s", keys[i].section, keys[i].name); }

config_kind config_key_kind(int i)
{
    return keys[i].kind == K_DOUBLE ? CONFIG_REAL : keys[i].kind == K_ENUM ? CONFIG_ENUM : CONFIG_INT;
}

void config_key_value(const pn_config *c, int i, char *buf, size_t n)
{
    const key *k = &keys[i];
    if (k->kind == K_DOUBLE) snprintf(buf, n, "%g", *(const double *)((const char *)c + k->off));
    else if (k->kind == K_ENUM) snprintf(buf, n, "%s", k->names[*cip(c, k)]);
    else snprintf(buf, n, "%d", *cip(c, k));
}

int config_key_int(const pn_config *c, int i) { return *cip(c, &keys[i]); }
void config_key_set_int(pn_config *c, int i, int v) { *ip(c, &keys[i]) = v; }

void config_key_range(int i, double *lo, double *hi)
{
    *lo = keys[i].lo;
    *hi = keys[i].hi;
}
