/* vec_gen.c — the input sets (corner, random, exhaustive) over the units'
 * own generators, and the fast file writer (own hex formatting into a
 * large buffer, written in big blocks: no printf per field). */
#include "vectors/vec_unit.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static size_t add_unique(pn_u128 *out, size_t n, pn_u128 v)
{
    for (size_t i = 0; i < n; i++)
        if (out[i] == v) return n;
    out[n] = v;
    return n + 1;
}

size_t vec_corner_patterns(int w, pn_u128 *out)
{
    pn_u128 all = pn_mask(w);
    size_t n = 0;
    n = add_unique(out, n, 0);
    n = add_unique(out, n, 1);
    n = add_unique(out, n, all);
    for (int i = 0; i < w; i++) n = add_unique(out, n, (pn_u128)1 << i);
    for (int k = 1; k <= w; k++) n = add_unique(out, n, all ^ pn_mask(w - k));
    for (int k = 1; k <= w; k++) n = add_unique(out, n, pn_mask(k));
    for (int i = 0; i < w; i++) n = add_unique(out, n, all ^ ((pn_u128)1 << i));
    return n;
}

int vec_gen_init(vec_gen *g, const vec_params *p, vec_set set, uint64_t count,
                 uint64_t seed, char *msg, size_t n)
{
    const vec_unitdef *u = vec_unitdef_of(p->unit);
    vec_layout *l = malloc(sizeof *l);
    if (!l) { snprintf(msg, n, "out of memory"); return -1; }
    vec_layout_of(p, l);
    memset(g, 0, sizeof *g);
    g->p = *p;
    g->set = set;
    g->seed = set == VEC_RANDOM ? seed : 0;
    g->npat = vec_corner_patterns(l->f[0].bits, g->pat);
    g->tab.nin = l->nin;
    free(l);
    rng_seed(&g->r, g->seed);
    const char *none = NULL;
    if (set == VEC_FRAME) {
        snprintf(msg, n, "the frame set is captured from a rendered frame (--from-scene NAME or --stream F.pnc)");
        return -1;
    }
    switch (set) {
    case VEC_CORNER:
        if (!u->corner) { none = "corner"; break; }
        if (u->corner(p, &g->tab)) { snprintf(msg, n, "out of memory"); vec_gen_free(g); return -1; }
        g->count = g->tab.n;
        break;
    case VEC_RANDOM:
        if (!u->random) { none = "random"; break; }
        if (count == 0 || count > VEC_MAX_COUNT) {
            snprintf(msg, n, "--count %llu is out of range 1..2^%d", (unsigned long long)count, VEC_EXHAUSTIVE_LOG2_MAX);
            return -1;
        }
        g->count = count;
        break;
    default: {
        if (!u->exh_log2) { none = "exhaustive"; break; }
        int log2 = u->exh_log2(p, &g->count);
        if (log2 > VEC_EXHAUSTIVE_LOG2_MAX) {
            char w[32] = "";
            if (p->unit == VEC_SQRT || p->unit == VEC_DIV || p->unit == VEC_MUL)
                snprintf(w, sizeof w, " of width %d", p->v[VEC_P_WIDTH]);
            snprintf(msg, n, "the exhaustive %s set%s would hold 2^%d vectors (at most 2^%d)", u->name, w,
                     log2, VEC_EXHAUSTIVE_LOG2_MAX);
            return -1;
        }
        break;
    }
    }
    if (none) {
        snprintf(msg, n, "the %s unit has no %s set", u->name, none);
        return -1;
    }
    return 0;
}

void vec_gen_free(vec_gen *g)
{
    free(g->tab.v);
    g->tab.v = NULL;
    g->tab.n = g->tab.cap = 0;
}

int vec_gen_next(vec_gen *g, pn_u128 *v)
{
    if (g->next >= g->count) return 0;
    const vec_unitdef *u = vec_unitdef_of(g->p.unit);
    uint64_t i = g->next++;
    switch (g->set) {
    case VEC_CORNER:
        memcpy(v, g->tab.v + (size_t)i * (size_t)g->tab.nin, sizeof *v * (size_t)g->tab.nin);
        break;
    case VEC_RANDOM: u->random(g, i, v); break;
    default: u->exh_input(&g->p, i, v); break;
    }
    return 1;
}

/* Three kinds of operand in the proportions 4:2:2: uniform w-bit patterns;
 * values of a uniformly chosen bit length, so small operands (and, signed,
 * small negative ones) are as common as large; corner patterns. */
pn_u128 vec_rand_operand(vec_gen *g, int w, int sgn, const pn_u128 *pat, size_t npat)
{
    uint64_t c = rng_next(&g->r);
    unsigned kind = (unsigned)(c & 7);
    c >>= 3;
    if (kind < 4) return rng_bits(&g->r, w);
    if (kind < 6) {
        int k = 1 + (int)(c % (unsigned)w);
        c /= (unsigned)w;
        pn_u128 v = rng_bits(&g->r, k);
        if (sgn && (c & 1)) v = pn_trunc(-v, w);
        return v;
    }
    return pat[c % npat];
}

void vec_rand_dir(rng *r, double d[3])
{
    double n2;
    do { /* rejection from the cube: uniform on the sphere */
        for (int i = 0; i < 3; i++) d[i] = 2 * rng_unit(r) - 1;
        n2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    } while (n2 > 1 || n2 < 1e-6);
    double s = 1 / sqrt(n2);
    for (int i = 0; i < 3; i++) d[i] *= s;
}

pn_u128 vec_fixed(double x, int f, int w)
{
    double y = nearbyint(ldexp(x, f)), hi = ldexp(1, w - 1) - 1, lo = -ldexp(1, w - 1);
    if (y > hi) y = hi;
    if (y < lo) y = lo;
    return pn_trunc((pn_u128)(pn_i128)y, w);
}

#define GEN_BUF (1u << 20)

int vec_write(FILE *fp, const vec_header_info *h, vec_source next, void *ctx)
{
    vec_layout *l = malloc(sizeof *l);
    pn_u128 *v = malloc(2 * VEC_MAXF * sizeof *v), *lim = v + VEC_MAXF;
    char *buf = NULL;
    int rc = 0, k;
    size_t o = 0, line = 0, cap = 0;
    if (!l || !v) { rc = -1; goto out; }
    vec_layout_of(&h->p, l);
    line = (size_t)(h->format == VEC_FMT_READMEMH ? (l->bits + 3) / 4 + 1 : l->line_len);
    cap = GEN_BUF > 8 * line ? GEN_BUF : 8 * line;
    if (!(buf = malloc(cap)) || !(o = vec_header(h, buf, cap))) { rc = -1; goto out; }
    for (int i = 0; i < l->nf; i++) lim[i] = pn_mask(l->f[i].bits);
    line += 4 + VEC_COMMENT_MAX;
    char comment[VEC_COMMENT_MAX];
    while ((comment[0] = 0, k = next(ctx, v, comment)) == 1) {
        for (int i = 0; i < l->nf; i++) /* a field must never be truncated */
            if (v[i] > lim[i]) { rc = -2; goto out; }
        o += h->format == VEC_FMT_READMEMH ? vec_format_word(l, v, buf + o) : vec_format_line(l, v, buf + o);
        if (comment[0] && h->format != VEC_FMT_V1) /* " // text" before the newline */
            o += (size_t)snprintf(buf + o - 1, VEC_COMMENT_MAX + 5, " // %.*s\n", VEC_COMMENT_MAX - 1, comment) - 1;
        if (o > cap - line) {
            if (fwrite(buf, 1, o, fp) != o) { rc = -1; goto out; }
            o = 0;
        }
    }
    if (k < 0 || (o && fwrite(buf, 1, o, fp) != o)) rc = -1;
out:
    free(buf);
    free(v);
    free(l);
    return rc;
}

/* The generator's next inputs with the twin's outputs. */
typedef struct gen_src { vec_gen *g; vec_engine *e; } gen_src;

static int gen_next(void *ctx, pn_u128 *v, char *comment)
{
    (void)comment;
    gen_src *s = ctx;
    if (!vec_gen_next(s->g, v)) return 0;
    vec_engine_compute(s->e, v, 0);
    return 1;
}

int vec_gen_write(vec_gen *g, vec_format fmt, FILE *fp)
{
    gen_src s = {g, vec_engine_new(&g->p)};
    if (!s.e) return -1;
    vec_header_info h = {fmt, g->p, g->set, g->seed, g->count, ""};
    int rc = vec_write(fp, &h, gen_next, &s);
    vec_engine_free(s.e);
    return rc;
}
