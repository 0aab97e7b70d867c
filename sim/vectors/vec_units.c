/* vec_units.c — the unit registry: names, parameters, layouts and the
 * engine that runs a unit's models (the units themselves: vec_arith.c). */
#include "vectors/vec_unit.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const vec_unitdef *const units[VEC_NUNIT] = {
    &vec_unit_sqrt, &vec_unit_div, &vec_unit_mul, &vec_unit_fx, &vec_unit_pee,
    &vec_unit_renorm, &vec_unit_light, &vec_unit_envmap,
};
static const char *const set_names[VEC_NSET] = {"corner", "random", "exhaustive", "frame"};
static const char *const format_names[] = {"v1", "v2", "readmemh"};

const vec_unitdef *vec_unitdef_of(vec_unit u) { return units[u]; }
const char *vec_unit_name(vec_unit u) { return units[u]->name; }
const char *vec_set_name(vec_set s) { return set_names[s]; }
const char *vec_format_name(vec_format f) { return format_names[f]; }

const char *vec_unit_list(void)
{
    static char list[200];
    if (!list[0]) {
        size_t o = 0;
        for (int i = 0; i < VEC_NUNIT; i++)
            o += (size_t)snprintf(list + o, sizeof list - o, "%s%s", units[i]->name,
                                  i + 2 < VEC_NUNIT ? ", " : i + 2 == VEC_NUNIT ? " or " : "");
    }
    return list;
}

int vec_unit_parse(const char *s, vec_unit *u)
{
    for (int i = 0; i < VEC_NUNIT; i++)
        if (!strcmp(s, units[i]->name)) { *u = (vec_unit)i; return 0; }
    return -1;
}

int vec_set_parse(const char *s, vec_set *out)
{
    for (int i = 0; i < VEC_NSET; i++)
        if (!strcmp(s, set_names[i])) { *out = (vec_set)i; return 0; }
    return -1;
}

int vec_format_parse(const char *s, vec_format *out)
{
    for (int i = 0; i < 3; i++)
        if (!strcmp(s, format_names[i])) { *out = (vec_format)i; return 0; }
    return -1;
}

const vec_pdef *vec_unit_params(vec_unit u, int *n)
{
    *n = units[u]->np;
    return units[u]->p;
}

int vec_param_index(vec_unit u, const char *name)
{
    for (int i = 0; i < units[u]->np; i++)
        if (!strcmp(units[u]->p[i].name, name)) return i;
    return -1;
}

void vec_params_default(vec_params *p, vec_unit u)
{
    memset(p, 0, sizeof *p);
    p->unit = u;
    for (int i = 0; i < units[u]->np; i++) p->v[i] = units[u]->def[i];
}

void vec_params_from_config(vec_params *p, vec_unit u, const struct pn_config *c)
{
    vec_params_default(p, u);
    if (units[u]->config) units[u]->config(p, c);
}

void vec_param_value_str(const vec_params *p, int i, char *buf, size_t n)
{
    const vec_pdef *d = &units[p->unit]->p[i];
    if (d->names) snprintf(buf, n, "%s", d->names[p->v[i]]);
    else snprintf(buf, n, "%d", p->v[i]);
}

int vec_param_value_parse(vec_unit u, int i, const char *s, int *out)
{
    const vec_pdef *d = &units[u]->p[i];
    if (d->names) {
        for (int k = 0; d->names[k]; k++)
            if (!strcmp(s, d->names[k])) { *out = k; return 0; }
        return -1;
    }
    const char *t = s + (*s == '-' && d->lo < 0);
    if (*t < '0' || *t > '9' || strlen(t) > 6) return -1;
    for (const char *c = t; *c; c++)
        if (*c < '0' || *c > '9') return -1;
    *out = (int)strtol(s, NULL, 10);
    return 0;
}

/* "--in-width 200" on the command line, "in_width=200" in a header. */
static void pname(int cli, const char *key, const char *val, char *buf, size_t n)
{
    if (!cli) { snprintf(buf, n, "%s=%s", key, val); return; }
    size_t o = (size_t)snprintf(buf, n, "--");
    for (const char *k = key; *k && o + 1 < n; k++) buf[o++] = *k == '_' ? '-' : *k;
    snprintf(buf + o, n - o, " %s", val);
}

int vec_params_check(const vec_params *p, int cli, char *msg, size_t n)
{
    const vec_unitdef *u = units[p->unit];
    if (u->check) return u->check(p, cli, msg, n);
    for (int i = 0; i < u->np; i++) {
        const vec_pdef *d = &u->p[i];
        if (p->v[i] >= d->lo && p->v[i] <= d->hi) continue;
        char v[16], b[64];
        snprintf(v, sizeof v, "%d", p->v[i]);
        pname(cli, d->name, v, b, sizeof b);
        snprintf(msg, n, "%s is out of range for %s (%d..%d)", b, u->name, d->lo, d->hi);
        return -1;
    }
    return u->extra ? u->extra(p, cli, msg, n) : 0;
}

void vec_params_str(const vec_params *p, char *buf, size_t n)
{
    const vec_unitdef *u = units[p->unit];
    size_t o = 0;
    buf[0] = 0;
    for (int i = 0; i < u->np && o < n; i++) {
        char v[32];
        vec_param_value_str(p, i, v, sizeof v);
        o += (size_t)snprintf(buf + o, n - o, "%s%s=%s", i ? " " : "", u->p[i].name, v);
    }
}

void vec_file_name(const vec_params *p, vec_set set, char *buf, size_t n)
{
    const int *v = p->v;
    if (p->unit != VEC_SQRT && p->unit != VEC_DIV && p->unit != VEC_MUL) {
        snprintf(buf, n, "%s_%s.vec", units[p->unit]->name, set_names[set]);
        return;
    }
    char f[16] = "";
    if (p->unit == VEC_DIV) snprintf(f, sizeof f, "_f%d", v[VEC_P_FRAC]);
    snprintf(buf, n, "%s_w%d%s%s_r%d_%s.vec", vec_unit_name(p->unit), v[VEC_P_WIDTH], f,
             v[VEC_P_SIGNED] ? "_s" : "", v[VEC_P_RADIX], set_names[set]);
}

int vec_check_radix(const vec_params *p, int i, int cli, char *msg, size_t n)
{
    if (p->v[i] == 2 || p->v[i] == 4) return 0;
    char v[16], b[64];
    snprintf(v, sizeof v, "%d", p->v[i]);
    pname(cli, units[p->unit]->p[i].name, v, b, sizeof b);
    snprintf(msg, n, "%s: the radix is 2 or 4", b);
    return -1;
}

/* ---- layouts ---- */

void vec_layout_start(vec_layout *l) { l->nf = l->nin = 0; }

void vec_layout_add(vec_layout *l, const char *name, int bits)
{
    vec_field *f = &l->f[l->nf++];
    size_t n = strlen(name);
    if (n >= sizeof f->name) n = sizeof f->name - 1; /* names are short */
    memcpy(f->name, name, n);
    f->name[n] = 0;
    f->bits = bits;
    f->digits = (bits + 3) / 4;
}

void vec_layout_addn(vec_layout *l, const char *prefix, int i, int bits)
{
    char name[16];
    snprintf(name, sizeof name, "%s%d", prefix, i);
    vec_layout_add(l, name, bits);
}

void vec_layout_done(vec_layout *l, int nin)
{
    l->nin = nin;
    l->line_len = l->bits = 0;
    for (int i = l->nf - 1; i >= 0; i--) { /* the last field at bit 0 */
        l->f[i].off = l->bits;
        l->bits += l->f[i].bits;
        l->line_len += l->f[i].digits + 1;
    }
}

void vec_layout_of(const vec_params *p, vec_layout *l)
{
    vec_layout_start(l);
    units[p->unit]->layout(p, l);
}

int vec_field_index(const vec_layout *l, const char *name)
{
    for (int i = 0; i < l->nf; i++)
        if (!strcmp(l->f[i].name, name)) return i;
    return -1;
}

/* ---- the engine ---- */

struct vec_engine {
    const vec_unitdef *u;
    vec_params p;
    void *ctx;
};

vec_engine *vec_engine_new(const vec_params *p)
{
    vec_engine *e = calloc(1, sizeof *e);
    if (!e) return NULL;
    e->u = units[p->unit];
    e->p = *p;
    if (e->u->ctx_size && !(e->ctx = calloc(1, e->u->ctx_size))) { free(e); return NULL; }
    if (e->u->init && e->u->init(e->ctx, p)) { free(e->ctx); free(e); return NULL; }
    return e;
}

void vec_engine_free(vec_engine *e)
{
    if (!e) return;
    if (e->u->fini) e->u->fini(e->ctx);
    free(e->ctx);
    free(e);
}

void *vec_engine_ctx(vec_engine *e) { return e->ctx; }

void vec_engine_compute(vec_engine *e, pn_u128 *v, int clocked) { e->u->compute(e->ctx, &e->p, v, clocked); }

int vec_check_inputs(const vec_params *p, const pn_u128 *v, char *msg, size_t n)
{
    const vec_unitdef *u = units[p->unit];
    return u->check_in ? u->check_in(p, v, msg, n) : 0;
}

void vec_compute(const vec_params *p, pn_u128 *v, int clocked)
{
    vec_engine *e = vec_engine_new(p);
    if (!e) abort(); /* out of memory: no unit without scratch fails otherwise */
    vec_engine_compute(e, v, clocked);
    vec_engine_free(e);
}

/* ---- corner tables ---- */

static int tab_grow(vec_tab *t)
{
    if (t->n < t->cap) return 0;
    uint64_t cap = t->cap ? 2 * t->cap : 256;
    pn_u128 *nv = realloc(t->v, (size_t)cap * (size_t)t->nin * sizeof *nv);
    if (!nv) return -1;
    t->v = nv;
    t->cap = cap;
    return 0;
}

int vec_tab_add(vec_tab *t, const pn_u128 *in)
{
    if (tab_grow(t)) return -1;
    memcpy(t->v + (size_t)t->n * (size_t)t->nin, in, sizeof *in * (size_t)t->nin);
    t->n++;
    return 0;
}

int vec_tab_add_unique(vec_tab *t, const pn_u128 *in)
{
    size_t k = (size_t)t->nin;
    for (uint64_t i = 0; i < t->n; i++)
        if (!memcmp(t->v + (size_t)i * k, in, sizeof *in * k)) return 0;
    return vec_tab_add(t, in);
}
