/* vec_capture.c — the frame set: observer hooks that copy operands out of
 * the machine, per-region lists, a merge in region order with a hash set
 * for the duplicates, and the writer's source. */
#include "vectors/vec_capture.h"
#include "mprog.h"
#include "vectors/vec_unit.h"
#include <stdlib.h>
#include <string.h>

/* Where an operand came from: a processor (x, y) or TRI k of region r,
 * expression e. */
typedef struct origin { int32_t a, b, e; } origin;

typedef struct rlist {
    pn_u128 *v; /* nin per entry */
    origin *o;
    size_t n, cap;
    int ntri, err;
} rlist;

struct vec_capture {
    vec_params p;
    vec_layout l;
    int nregions, R, D, nin, err;
    int stride; /* fields per captured entry (nin when the run began) */
    cmd_tri_fmt fmt;
    rlist *reg;
    mach_obs ob;
    /* merged */
    pn_u128 *v;
    origin *o;
    size_t n, next;
    uint64_t seen;
    vec_engine *eng;
    int64_t light[CMD_LIGHT_WORDS]; /* light: the FRAME's words and ENVMAP */
    const uint64_t *env;
    int have_frame;
};

static int put(vec_capture *c, int region, const pn_u128 *in, origin o)
{
    if (region < 0 || region >= c->nregions) return c->err = 1, -1;
    rlist *r = &c->reg[region];
    if (r->n == r->cap) {
        size_t cap = r->cap ? 2 * r->cap : 256;
        pn_u128 *v = realloc(r->v, cap * (size_t)c->stride * sizeof *v);
        if (v) r->v = v;
        origin *no = realloc(r->o, cap * sizeof *no);
        if (no) r->o = no;
        if (!v || !no) return r->err = 1, -1;
        r->cap = cap;
    }
    memcpy(r->v + r->n * (size_t)c->stride, in, (size_t)c->stride * sizeof *in);
    r->o[r->n++] = o;
    return 0;
}

/* renorm before its step, light after it, envmap after lighting: three
 * fields of memory */
static void o_pe(void *ctx, const mach_obs_view *ov, int pe, int step)
{
    vec_capture *c = ctx;
    vec_unit u = c->p.unit;
    if (step != (u == VEC_RENORM ? MPROG_S_TRIANGLES : u == VEC_LIGHT ? MPROG_S_RENORM : MPROG_S_LIGHTING)) return;
    pn_u128 in[VEC_MAXF] = {0};
    int f0 = u == VEC_ENVMAP ? MPROG_F_RX : MPROG_F_NX, nb = ov->mem->map->f[MPROG_F_NX].bits;
    for (int i = 0; i < 3; i++) in[i] = pemem_get(ov->mem, pe, f0 + i);
    if (u == VEC_LIGHT) { /* the unit normal in place (renorm.h), F+2 bits; covered */
        for (int i = 0; i < 3; i++) in[i] = pn_trunc((pn_u128)pn_sext(in[i], nb), c->p.v[0] + 2);
        in[3] = 1;
    }
    put(c, ov->region, in, (origin){ov->x0 + pe % ov->R, ov->y0 + pe / ov->R, -1});
}

static void o_tri(void *ctx, const mach_obs_view *ov, const cmd_view *cv)
{
    vec_capture *c = ctx;
    if (ov->region < 0 || ov->region >= c->nregions) { c->err = 1; return; }
    int k = c->reg[ov->region].ntri++, cell = c->p.v[0] == 0; /* vec_pee.c: part 0 = cell */
    unsigned d = cv->h.flags;
    pn_u128 in[PEE_MAX_NREG + 1];
    for (int e = CMD_TRI_NX; e <= CMD_TRI_NZ; e++) {
        memset(in, 0, sizeof in);
        const cmd_tri_fmt *f = &c->fmt;
        if (cell) {
            for (int j = 0; j <= c->D; j++)
                if (j <= (int)d) in[j] = cmd_tri_reg(cv->p, f, d, e, pee_idx(j, 0));
        } else {
            for (int i = 0; i < PEE_NREG((int)d); i++) in[i] = cmd_tri_reg(cv->p, f, d, e, i);
            in[PEE_NREG(c->D)] = (pn_u128)(c->R - 1);
        }
        put(c, ov->region, in, (origin){ov->region, k, e - CMD_TRI_NX});
    }
}

int vec_capture_check(const vec_params *p, int has_env, char *msg, size_t n)
{
    if (p->unit == VEC_RENORM || p->unit == VEC_PEE || p->unit == VEC_LIGHT || (p->unit == VEC_ENVMAP && has_env))
        return 0;
    if (p->unit == VEC_ENVMAP)
        snprintf(msg, n, "--set frame: this frame has no environment reflection (its FRAME's env_enabled is 0), so no envmap operands: give the scene a reflecting material (--material mirror)");
    else
        snprintf(msg, n, "--set frame captures renorm, light, envmap and pee; %s has no operands of its own in a frame "
                 "(docs/vectors.md)", vec_unit_name(p->unit));
    return -1;
}

vec_capture *vec_capture_new(const vec_params *p, const cmd_tri_fmt *fmt, int nregions, int R)
{
    vec_capture *c = calloc(1, sizeof *c);
    if (!c || !(c->reg = calloc((size_t)nregions, sizeof *c->reg))) { free(c); return NULL; }
    c->p = *p;
    vec_layout_of(p, &c->l);
    c->nin = c->stride = c->l.nin;
    c->nregions = nregions;
    c->R = R;
    c->fmt = *fmt;
    c->D = p->unit == VEC_PEE ? p->v[1] : 0; /* vec_pee.c: deg */
    c->ob = (mach_obs){.ctx = c};
    if (p->unit == VEC_PEE) c->ob.tri = o_tri;
    else c->ob.pe = o_pe;
    return c;
}

const mach_obs *vec_capture_obs(vec_capture *c) { return &c->ob; }
const vec_params *vec_capture_params(const vec_capture *c) { return &c->p; }

void vec_capture_frame(vec_capture *c, const int64_t light[CMD_LIGHT_WORDS], const uint64_t *env)
{
    /* the environment decides light's layout; the normal and the covered
     * bit lead both */
    c->p.v[vec_param_index(VEC_LIGHT, "env")] = light[CMD_LIGHT_ENV] != 0;
    vec_layout_of(&c->p, &c->l);
    c->nin = c->l.nin;
    memcpy(c->light, light, sizeof c->light);
    c->env = env;
    c->have_frame = 1;
}
uint64_t vec_capture_seen(const vec_capture *c) { return c->seen; }

static uint64_t mix(uint64_t h, uint64_t x)
{
    h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h ^= h >> 31;
    h *= 0xbf58476d1ce4e5b9ull;
    return h ^ (h >> 29);
}

static uint64_t hash_in(const pn_u128 *v, int nin)
{
    uint64_t h = 0x243f6a8885a308d3ull;
    for (int i = 0; i < nin; i++) h = mix(mix(h, (uint64_t)v[i]), (uint64_t)(v[i] >> 64));
    return h;
}

int64_t vec_capture_finish(vec_capture *c)
{
    size_t total = 0;
    for (int r = 0; r < c->nregions; r++) {
        if (c->reg[r].err) c->err = 1;
        total += c->reg[r].n;
    }
    c->seen = total;
    if (c->err || (c->p.unit == VEC_LIGHT && !c->have_frame)) return -1;

    size_t cap = 16;
    while (cap < 2 * total) cap *= 2;
    size_t *slot = malloc(cap * sizeof *slot); /* index + 1 into the merged list, 0 empty */
    c->v = malloc((total ? total : 1) * (size_t)c->nin * sizeof *c->v);
    c->o = malloc((total ? total : 1) * sizeof *c->o);
    if (!slot || !c->v || !c->o) { free(slot); return -1; }
    memset(slot, 0, cap * sizeof *slot);
    size_t nb = (size_t)c->nin * sizeof *c->v;
    for (int r = 0; r < c->nregions; r++) {
        rlist *L = &c->reg[r];
        for (size_t i = 0; i < L->n; i++) {
            pn_u128 in[VEC_MAXF] = {0};
            memcpy(in, L->v + i * (size_t)c->stride, (size_t)(c->stride < c->nin ? c->stride : c->nin) * sizeof *in);
            /* light: the frame's constants (and texel) before deduplication */
            if (c->p.unit == VEC_LIGHT) vec_light_frame_inputs(&c->p, c->light, c->env, in);
            size_t h = (size_t)hash_in(in, c->nin) & (cap - 1);
            while (slot[h] && memcmp(c->v + (slot[h] - 1) * (size_t)c->nin, in, nb)) h = (h + 1) & (cap - 1);
            if (slot[h]) continue;
            memcpy(c->v + c->n * (size_t)c->nin, in, nb);
            c->o[c->n++] = L->o[i];
            slot[h] = c->n;
        }
        free(L->v);
        free(L->o);
        L->v = NULL;
        L->o = NULL;
    }
    free(slot);
    return (int64_t)c->n;
}

static int cap_next(void *ctx, pn_u128 *v, char *comment)
{
    static const char *const ex[] = {"n.x", "n.y", "n.z"};
    vec_capture *c = ctx;
    if (c->next >= c->n) return 0;
    memcpy(v, c->v + c->next * (size_t)c->nin, (size_t)c->nin * sizeof *v);
    const origin *o = &c->o[c->next++];
    if (o->e < 0) snprintf(comment, VEC_COMMENT_MAX, "px %d,%d", (int)o->a, (int)o->b);
    else snprintf(comment, VEC_COMMENT_MAX, "region %d tri %d %s", (int)o->a, (int)o->b, ex[o->e]);
    vec_engine_compute(c->eng, v, 0);
    return 1;
}

int vec_capture_write(vec_capture *c, FILE *fp, const vec_header_info *h)
{
    if (!(c->eng = vec_engine_new(&c->p))) return -1;
    c->next = 0;
    int rc = vec_write(fp, h, cap_next, c);
    vec_engine_free(c->eng);
    c->eng = NULL;
    return rc;
}

void vec_capture_free(vec_capture *c)
{
    if (!c) return;
    for (int r = 0; r < c->nregions; r++) {
        free(c->reg[r].v);
        free(c->reg[r].o);
    }
    free(c->reg);
    free(c->v);
    free(c->o);
    free(c);
}
