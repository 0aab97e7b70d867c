#include "setup/setup.h"
#include "geom/camera.h"
#include "cmd.h"
#include "util/err.h"
#include "fx.h"
#include "setup/nrmpoly.h"
#include "util/opt.h"
#include "util/par.h"
#include "setup/raster.h"
#include "setup/setup_tri.h"
#include "ref/shade.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

int setup_parse_mode(const char *s, setup_opts *o)
{
    long d;
    if (!strcmp(s, "linear")) { o->mode = SETUP_LINEAR; o->degree = 1; return 0; }
    if (!strcmp(s, "exact") || !strcmp(s, "parametric")) { o->mode = SETUP_EXACT; o->degree = 0; return 0; }
    if (!strcmp(s, "exact-persp")) { o->mode = SETUP_EXACT_PERSP; o->degree = 0; return 0; }
    if (!strcmp(s, "flat")) { o->mode = SETUP_FLAT; o->degree = 0; return 0; }
    if (!strncmp(s, "poly:", 5) && !opt_parse_long(s + 5, &d) && d >= 1 && d <= 12) {
        o->mode = d == 1 ? SETUP_LINEAR : SETUP_POLY;
        o->degree = (int)d;
        return 0;
    }
    return err_usage("--normals: '%s' is not flat, linear, exact, exact-persp or poly:D with 1 <= D <= 12", s);
}

void setup_mode_name(const setup_opts *o, char *buf, size_t n)
{
    static const char *const names[] = {"linear", "poly", "exact", "flat", "exact-persp"};
    if (o->mode == SETUP_POLY) snprintf(buf, n, "poly:%d", o->degree);
    else snprintf(buf, n, "%s", names[o->mode]);
}

/* A signed constant in the shading format (RND: nearest, ties up). */
static int64_t shade_const(double v, int frac)
{
    fx_fmt f = {1, 64, frac};
    return (int64_t)fx_from_double(v, f, FX_RND, FX_SAT, NULL);
}

static void put_frame(cmdbuf *b, const scene *s, const shade_ctx *sc, const pn_config *cfg,
                      const setup_opts *o, int rx, int ry)
{
    cmd_frame f = {(uint32_t)o->w, (uint32_t)o->h, (uint32_t)rx, (uint32_t)ry, {0}};
    int64_t *lw = f.light;
    int fs = cfg->shade_frac;
    for (int k = 0; k < 3; k++) {
        lw[CMD_LIGHT_L + k] = shade_const(sc->L[k], fs);
        lw[CMD_LIGHT_H + k] = shade_const(sc->H[k], fs);
        lw[CMD_LIGHT_V + k] = shade_const(sc->V[k], fs);
        lw[CMD_LIGHT_AMBIENT + k] = shade_const(sc->amb[k], fs);
        lw[CMD_LIGHT_DIFFUSE + k] = shade_const(sc->light[k] * sc->kd[k], fs);
        lw[CMD_LIGHT_SPECULAR + k] = shade_const(sc->light[k] * sc->ks[k], fs);
        lw[CMD_LIGHT_REFLECT + k] = shade_const(sc->env_on ? sc->kr[k] : 0, fs);
        lw[CMD_LIGHT_BACKGROUND + k] = shade_const(s->background[k], fs);
    }
    lw[CMD_LIGHT_EXPONENT] = lrint(sc->shininess);
    lw[CMD_LIGHT_ENV] = sc->env_on;
    uint64_t words[1 + CMD_FRAME_NWORDS];
    cmd_frame_pack(words, &f);
    cmdbuf_put_words(b, words, 1 + CMD_FRAME_NWORDS);
}

/* The cube-map memory: S x S texels per face, sampled from the scene's
 * environment (shade_env at each texel's centre direction). */
static void put_envmap(cmdbuf *b, const shade_ctx *sc, int S)
{
    size_t n = cmd_envmap_texels((unsigned)S);
    cmdbuf_put(b, cmd_envmap_header((unsigned)S));
    uint32_t even = 0;
    for (size_t i = 0; i < n; i++) {
        int face = (int)(i / ((size_t)S * S)), row = (int)(i / S % S), col = (int)(i % S);
        double R[3], rgb[3];
        shade_cube_dir(face, (col + 0.5) / S, (row + 0.5) / S, R);
        shade_env(sc, R, rgb);
        uint32_t texel = cmd_texel(shade_to8(rgb[0]), shade_to8(rgb[1]), shade_to8(rgb[2]));
        if (i & 1) cmdbuf_put(b, cmd_envmap_word(even, texel));
        else if (i + 1 == n) cmdbuf_put(b, cmd_envmap_word(texel, 0));
        else even = texel;
    }
}

/* A (triangle, region) pair: one TRI command, in stream order. */
typedef struct pair {
    int tri, region, x0, y0;
} pair;

/* The differences of every (triangle, region) pair for region side R. */
typedef struct regcache {
    int R, n;
    pair *pair;          /* in stream order */
    tri_diffs *diff;
} regcache;

static void regcache_free(regcache *c)
{
    for (int k = 0; k < c->n; k++) setup_tri_diffs_clear(&c->diff[k]);
    free(c->pair);
    free(c->diff);
}

struct setup_exact {
    const scene *s;
    const mesh *m;
    setup_opts o;
    shade_ctx sc;
    tri_setup *ts;
    int *live;           /* 2: set up and drawn */
    setup_stats base;    /* the configuration-independent counts */
    regcache *cache;     /* kept differences, one per region side */
    int ncache;
};

typedef struct polyjob {
    setup_exact *e;
    poly (*Nuv)[3];
    const char *have;
} polyjob;

static void patch_one(void *ctx, int i)
{
    polyjob *j = ctx;
    if (j->have[i]) nrmpoly_patch(&j->e->s->surf[i].bez, j->Nuv[i]); /* degree checked before */
}

static void polys_one(void *ctx, int t)
{
    polyjob *j = ctx;
    setup_exact *e = j->e;
    if (e->live[t] != 2) return;
    setup_tri_init(&e->ts[t]);
    e->ts[t].inited = 1;
    const mesh_tri *tr = &e->m->t[t];
    setup_tri_polys(&e->ts[t], e->s, e->m, tr, j->Nuv[tr->surf], &e->o);
}

void setup_exact_free(setup_exact *e)
{
    if (!e) return;
    for (int k = 0; k < e->ncache; k++) regcache_free(&e->cache[k]);
    free(e->cache);
    for (int t = 0; t < e->m->nt; t++)
        if (e->ts && e->ts[t].inited) setup_tri_clear(&e->ts[t]);
    free(e->ts); free(e->live);
    shade_free(&e->sc);
    free(e);
}

int setup_exact_degree(const setup_exact *e) { return e->base.normal_degree; }

int setup_exact_new(const scene *s, const mesh *m, const setup_opts *o, setup_exact **out)
{
    *out = NULL;
    camera_view view;
    setup_exact *e = calloc(1, sizeof *e);
    if (!e) return err_usage("setup: out of memory");
    e->s = s; e->m = m; e->o = *o;
    setup_stats *st = &e->base;
    if (camera_setup(&view, &s->cam, o->w, o->h) || shade_init(&e->sc, s, view.V)) {
        free(e);
        return PN_EXIT_USAGE;
    }
    st->tris = m->nt;
    int rc = 0;
    camera_pt *cp = malloc(sizeof *cp * (size_t)(m->nv ? m->nv : 1));
    e->ts = calloc((size_t)(m->nt ? m->nt : 1), sizeof *e->ts);
    e->live = calloc((size_t)(m->nt ? m->nt : 1), sizeof *e->live);
    poly(*Nuv)[3] = calloc((size_t)s->nsurf, sizeof *Nuv);
    char *have = calloc((size_t)s->nsurf, 1);
    if (!cp || !e->ts || !e->live || (s->nsurf && (!Nuv || !have))) rc = err_usage("setup: out of memory");
    for (int i = 0; i < m->nv && !rc; i++) camera_project(&view, m->v[i].p, &cp[i]);
    double dmin = INFINITY, dmax = -INFINITY;
    for (int t = 0; t < m->nt && !rc; t++) {
        const mesh_tri *tr = &m->t[t];
        double xy[3][2];
        int behind = 0;
        for (int k = 0; k < 3; k++) {
            xy[k][0] = cp[tr->v[k]].x; xy[k][1] = cp[tr->v[k]].y;
            behind |= cp[tr->v[k]].behind;
        }
        if (behind) { st->culled_near++; continue; }
        int r = raster_setup(xy, o->w, o->h, &e->ts[t].rt);
        if (r == RASTER_RANGE) { st->culled_range++; continue; }
        if (r == RASTER_EMPTY) { st->empty++; continue; }
        e->live[t] = 1;
        for (int k = 0; k < 3; k++) {
            double d = cp[tr->v[k]].depth;
            dmin = d < dmin ? d : dmin;
            dmax = d > dmax ? d : dmax;
        }
    }
    double dscale = dmax > dmin ? (1 - 0x1p-20) / (dmax - dmin) : 0;
    st->depth_min = dmin; st->depth_max = dmax;
    /* surfaces first (shared, read-only afterwards), then the triangles'
     * polynomials in parallel */
    for (int t = 0; t < m->nt && !rc; t++) {
        if (!e->live[t]) continue;
        const mesh_tri *tr = &m->t[t];
        const surface *sf = &s->surf[tr->surf];
        if (setup_mode_exact(o->mode) && !have[tr->surf]) {
            const char *mn = o->mode == SETUP_EXACT ? "exact" : "exact-persp";
            if (sf->kind != SURFACE_BEZIER) {
                rc = err_usage("--normals %s: scene %s is not made of Bezier patches (use linear or poly:D)", mn,
                               s->name);
                break;
            }
            if (2 * sf->bez.du + 2 * sf->bez.dv - 2 > POLY_MAX_DEG) {
                rc = err_usage("--normals %s: patch %d's normal degree is beyond %d", mn, sf->id, POLY_MAX_DEG);
                break;
            }
            for (int c = 0; c < 3; c++) poly_init(&Nuv[tr->surf][c]);
            have[tr->surf] = 1;
        }
        for (int k = 0; k < 3; k++) {
            e->ts[t].dn[k] = (cp[tr->v[k]].depth - dmin) * dscale;
            e->ts[t].zv[k] = cp[tr->v[k]].z;
        }
        e->live[t] = 2;
    }
    polyjob pj = {e, Nuv, have};
    if (!rc) par_for(s->nsurf, o->threads, patch_one, &pj);
    if (!rc) par_for(m->nt, o->threads, polys_one, &pj);
    for (int t = 0; t < m->nt && !rc; t++)
        if (e->live[t] == 2 && e->ts[t].deg > st->normal_degree) st->normal_degree = e->ts[t].deg;
    for (int i = 0; i < s->nsurf; i++)
        if (have && have[i])
            for (int c = 0; c < 3; c++) poly_clear(&Nuv[i][c]);
    free(cp); free(Nuv); free(have);
    if (rc) setup_exact_free(e);
    else *out = e;
    return rc;
}

/* Every (triangle, region) pair for region side R, in stream order: by
 * region (row-major), then mesh order.  NULL if memory runs out. */
static pair *make_pairs(const setup_exact *e, int R, int *np)
{
    int rx = (e->o.w + R - 1) / R, ry = (e->o.h + R - 1) / R, n = 0;
    pair *p = malloc(sizeof *p * (size_t)(e->m->nt ? e->m->nt : 1) * (size_t)(rx * ry));
    if (!p) return NULL;
    for (int ry_ = 0; ry_ < ry; ry_++)
        for (int rx_ = 0; rx_ < rx; rx_++) {
            int x0 = rx_ * R, y0 = ry_ * R;
            for (int t = 0; t < e->m->nt; t++) {
                const raster_tri *rt = &e->ts[t].rt;
                if (e->live[t] != 2 || rt->x1 < x0 || rt->x0 >= x0 + R || rt->y1 < y0 || rt->y0 >= y0 + R) continue;
                p[n++] = (pair){t, ry_ * rx + rx_, x0, y0};
            }
        }
    *np = n;
    return p;
}

typedef struct diffjob {
    const setup_exact *e;
    regcache *c;
    int failed;
} diffjob;

static void diff_one(void *ctx, int k)
{
    diffjob *j = ctx;
    const pair *p = &j->c->pair[k];
    poly tmp;
    poly_init(&tmp);
    if (setup_tri_diffs(&j->c->diff[k], &j->e->ts[p->tri], p->x0, p->y0, &tmp)) j->failed = 1;
    poly_clear(&tmp);
}

static const regcache *cache_of(const setup_exact *e, int R)
{
    for (int k = 0; k < e->ncache; k++)
        if (e->cache[k].R == R) return &e->cache[k];
    return NULL;
}

int setup_exact_regions(setup_exact *e, int R, int threads)
{
    if (cache_of(e, R)) return 0;
    regcache c = {R, 0, NULL, NULL};
    c.pair = make_pairs(e, R, &c.n);
    c.diff = c.pair ? calloc((size_t)(c.n ? c.n : 1), sizeof *c.diff) : NULL;
    regcache *grown = c.diff ? realloc(e->cache, sizeof *grown * (size_t)(e->ncache + 1)) : NULL;
    if (!grown) { free(c.pair); free(c.diff); return err_usage("setup: out of memory"); }
    e->cache = grown;
    diffjob j = {e, &c, 0};
    par_for(c.n, threads, diff_one, &j);
    if (j.failed) { regcache_free(&c); return err_usage("setup: out of memory"); }
    e->cache[e->ncache++] = c;
    return 0;
}

/* A TRI's words and side-band images (cmd.h): known before it is made,
 * so every TRI is written straight into its place in the stream. */
static size_t tri_words(const pn_config *c, int deg)
{
    cmd_tri_fmt f = setup_tri_fmt(c);
    return 1 + (size_t)cmd_tri_nwords(&f, (unsigned)deg);
}
static size_t tri_exacts(int deg) { return cmd_tri_nregs((unsigned)deg); }

typedef struct emitpair {
    size_t w, x;         /* where its words and images go */
    setup_stats drift;
    int failed;
} emitpair;

typedef struct emitjob {
    const setup_exact *e;
    const pn_config *cfg;
    const pair *pair;
    const tri_diffs *diff; /* kept differences, or NULL: computed per pair */
    emitpair *out;
    cmdbuf *stream;
} emitjob;

static void emit_one(void *ctx, int k)
{
    emitjob *j = ctx;
    emitpair *o = &j->out[k];
    const pair *p = &j->pair[k];
    const tri_setup *ts = &j->e->ts[p->tri];
    /* a fixed window of the stream: it cannot grow, and must fill exactly */
    size_t nw = tri_words(j->cfg, ts->deg), nx = tri_exacts(ts->deg);
    cmdbuf b = {j->stream->w + o->w, 0, nw, j->stream->exact + o->x, 0, nx, 1};
    tri_diffs own;
    const tri_diffs *d = j->diff ? &j->diff[k] : &own;
    if (!j->diff) {
        poly tmp;
        poly_init(&tmp);
        int rc = setup_tri_diffs(&own, ts, p->x0, p->y0, &tmp);
        poly_clear(&tmp);
        if (rc) { o->failed = 1; return; }
    }
    int id = j->e->s->surf[j->e->m->t[p->tri].surf].id;
    o->failed = setup_tri_put(&b, ts, d, id, p->x0, p->y0, j->cfg, &o->drift) != 0 || b.fixed != 1 || b.n != nw ||
                b.nexact != nx;
    if (!j->diff) setup_tri_diffs_clear(&own);
}

int setup_quant(const setup_exact *e, const pn_config *cfg, int threads, cmdbuf *out, setup_stats *st)
{
    const scene *s = e->s;
    const mesh *m = e->m;
    const setup_opts *o = &e->o;
    *st = e->base;
    memset(out, 0, sizeof *out);
    if (o->mode == SETUP_POLY && o->degree > cfg->max_degree)
        return err_usage("--normals poly:%d: degree above normal.max_degree (%d)", o->degree, cfg->max_degree);
    int R = cfg->region;
    int rx = (o->w + R - 1) / R, ry = (o->h + R - 1) / R;
    st->regions_x = rx; st->regions_y = ry;
    for (int t = 0; t < m->nt; t++) {
        if (e->live[t] != 2) continue;
        const surface *sf = &s->surf[m->t[t].surf];
        if (sf->id < 0 || sf->id >= (1 << cfg->patch_bits) - 1)
            return err_usage("scene %s: surface id %d does not fit normal.patch_bits (%d)", s->name, sf->id,
                             cfg->patch_bits);
    }
    for (int t = 0; t < m->nt; t++)
        if (e->live[t] == 2 && e->ts[t].deg > cfg->max_degree)
            return err_usage("--normals %s: normal degree %d of surface %d is above normal.max_degree (%d)",
                             setup_mode_exact(o->mode) ? (o->mode == SETUP_EXACT ? "exact" : "exact-persp") : "poly",
                             e->ts[t].deg, s->surf[m->t[t].surf].id, cfg->max_degree);
    cmdbuf_put(out, cmd_stream());
    put_frame(out, s, &e->sc, cfg, o, rx, ry);
    put_envmap(out, &e->sc, cfg->env_size);
    const regcache *rc_ = cache_of(e, R);
    int rc = 0, np = rc_ ? rc_->n : 0;
    const pair *pairs = rc_ ? rc_->pair : NULL;
    pair *own = NULL;
    if (!rc_ && !(pairs = own = make_pairs(e, R, &np))) rc = err_usage("setup: out of memory");
    emitjob ej = {e, cfg, pairs, rc_ ? rc_->diff : NULL, NULL, out};
    if (!rc && !(ej.out = calloc((size_t)(np ? np : 1), sizeof *ej.out))) rc = err_usage("setup: out of memory");
    /* the layout: per region REGION, its TRIs, SHADE; END */
    size_t w = out->n, x = 0;
    for (int k = 0, at = 0; k < rx * ry && !rc; k++) {
        w += 1 + CMD_REGION_NWORDS;
        for (; at < np && pairs[at].region == k; at++) {
            ej.out[at].w = w;
            ej.out[at].x = x;
            w += tri_words(cfg, e->ts[pairs[at].tri].deg);
            x += tri_exacts(e->ts[pairs[at].tri].deg);
        }
        w += 1;
    }
    w += 1;
    uint64_t *nw = rc ? NULL : realloc(out->w, w * sizeof *out->w);
    pee_i256 *nx = rc || !nw ? NULL : realloc(out->exact, (x ? x : 1) * sizeof *out->exact);
    if (nw) { out->w = nw; out->cap = w; }
    if (nx) { out->exact = nx; out->capexact = x ? x : 1; }
    if (!rc && (!nw || !nx)) rc = err_usage("setup: out of memory");
    if (!rc) par_for(np, threads, emit_one, &ej);
    for (int k = 0, at = 0; k < rx * ry && !rc; k++) {
        uint64_t rw[1 + CMD_REGION_NWORDS];
        cmd_region_pack(rw, &(cmd_region){(unsigned)k, (uint32_t)(k % rx * R), (uint32_t)(k / rx * R)});
        cmdbuf_put_words(out, rw, 1 + CMD_REGION_NWORDS);
        for (; at < np && pairs[at].region == k && !rc; at++) {
            emitpair *p = &ej.out[at];
            if (p->failed) {
                rc = err_usage("setup: a register image does not fit (triangle %d)", pairs[at].tri);
                break;
            }
            out->n += tri_words(cfg, e->ts[pairs[at].tri].deg);
            out->nexact += tri_exacts(e->ts[pairs[at].tri].deg);
            if (p->drift.drift_max_lsb > st->drift_max_lsb) st->drift_max_lsb = p->drift.drift_max_lsb;
            st->drift_over_lsb += p->drift.drift_over_lsb;
            if (p->drift.drift_meas_max_lsb > st->drift_meas_max_lsb)
                st->drift_meas_max_lsb = p->drift.drift_meas_max_lsb;
            st->drift_meas_over_lsb += p->drift.drift_meas_over_lsb;
            st->tri_regions++;
        }
        if (!rc) cmdbuf_put(out, cmd_shade());
    }
    free(ej.out);
    free(own);
    if (!rc) cmdbuf_put(out, cmd_end());
    if (rc) cmdbuf_free(out);
    return rc;
}

int setup_frame(const scene *s, const mesh *m, const pn_config *cfg, const setup_opts *o,
                cmdbuf *out, setup_stats *st)
{
    setup_exact *e;
    memset(st, 0, sizeof *st);
    memset(out, 0, sizeof *out);
    int rc = setup_exact_new(s, m, o, &e);
    if (rc) return rc;
    rc = setup_quant(e, cfg, o->threads, out, st);
    setup_exact_free(e);
    return rc;
}
