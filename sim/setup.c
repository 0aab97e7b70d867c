#include "setup.h"
#include "bezier.h"
#include "camera.h"
#include "cmd.h"
#include "err.h"
#include "fdiff.h"
#include "fx.h"
#include "nrmpoly.h"
#include "opt.h"
#include "par.h"
#include "raster.h"
#include "shade.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Makes room for `need` elements of `size` bytes in *p (capacity *cap). */
static int grow(void **p, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap) return 0;
    size_t c = *cap ? *cap : 4096;
    while (c < need) c *= 2;
    void *np = realloc(*p, c * size);
    if (!np) return -1;
    *p = np;
    *cap = c;
    return 0;
}

static int put(cmdbuf *b, uint64_t w)
{
    if (grow((void **)&b->w, &b->cap, b->n + 1, sizeof *b->w)) return -1;
    b->w[b->n++] = w;
    return 0;
}

static int put_exact(cmdbuf *b, pee_i256 v)
{
    if (grow((void **)&b->exact, &b->capexact, b->nexact + 1, sizeof *b->exact)) return -1;
    b->exact[b->nexact++] = v;
    return 0;
}

/* Appends a TRI's words and side-band images. */
static int append(cmdbuf *b, const cmdbuf *src)
{
    if (grow((void **)&b->w, &b->cap, b->n + src->n, sizeof *b->w) ||
        grow((void **)&b->exact, &b->capexact, b->nexact + src->nexact, sizeof *b->exact))
        return -1;
    memcpy(b->w + b->n, src->w, src->n * sizeof *src->w);
    memcpy(b->exact + b->nexact, src->exact, src->nexact * sizeof *src->exact);
    b->n += src->n;
    b->nexact += src->nexact;
    return 0;
}

void cmdbuf_free(cmdbuf *b)
{
    free(b->w);
    free(b->exact);
    memset(b, 0, sizeof *b);
}

static void put_value(cmdbuf *b, pn_u128 v, int width)
{
    put(b, (uint64_t)v);
    if (CMD_VWORDS(width) > 1) put(b, (uint64_t)(v >> 64));
}

int setup_parse_mode(const char *s, setup_opts *o)
{
    long d;
    if (!strcmp(s, "linear")) { o->mode = SETUP_LINEAR; o->degree = 1; return 0; }
    if (!strcmp(s, "exact")) { o->mode = SETUP_EXACT; o->degree = 0; return 0; }
    if (!strncmp(s, "poly:", 5) && !opt_parse_long(s + 5, &d) && d >= 1 && d <= 12) {
        o->mode = d == 1 ? SETUP_LINEAR : SETUP_POLY;
        o->degree = (int)d;
        return 0;
    }
    return err_usage("--normals: '%s' is not linear, exact or poly:D with 1 <= D <= 12", s);
}

/* A signed constant in the shading format (RND: nearest, ties up). */
static uint64_t shade_const(double v, int frac)
{
    fx_fmt f = {1, 64, frac};
    return (uint64_t)fx_from_double(v, f, FX_RND, FX_SAT, NULL);
}

static void put_frame(cmdbuf *b, const scene *s, const shade_ctx *sc, const pn_config *cfg,
                      const setup_opts *o, int rx, int ry)
{
    put(b, CMD_HEADER(CMD_FRAME, 0, 0, 2 + CMD_LIGHT_WORDS));
    put(b, (uint64_t)(uint32_t)o->w | (uint64_t)(uint32_t)o->h << 32);
    put(b, (uint64_t)(uint32_t)rx | (uint64_t)(uint32_t)ry << 32);
    uint64_t lw[CMD_LIGHT_WORDS];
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
    lw[CMD_LIGHT_EXPONENT] = (uint64_t)lrint(sc->shininess);
    lw[CMD_LIGHT_ENV] = (uint64_t)sc->env_on;
    for (int i = 0; i < CMD_LIGHT_WORDS; i++) put(b, lw[i]);
}

/* The cube-map memory: S x S texels per face, sampled from the scene's
 * environment (shade_env at each texel's centre direction). */
static void put_envmap(cmdbuf *b, const shade_ctx *sc, int S)
{
    size_t n = 6 * (size_t)S * S;
    put(b, CMD_HEADER(CMD_ENVMAP, 0, S, (n + 1) / 2));
    uint64_t word = 0;
    for (size_t i = 0; i < n; i++) {
        int face = (int)(i / ((size_t)S * S)), row = (int)(i / S % S), col = (int)(i % S);
        double s = (col + 0.5) / S * 2 - 1, t = (row + 0.5) / S * 2 - 1, R[3], rgb[3];
        /* invert shade.h's face table: direction whose (sc/ma, tc/ma) = (s, t) */
        switch (face) {
        case 0: R[0] = 1; R[1] = -t; R[2] = -s; break;
        case 1: R[0] = -1; R[1] = -t; R[2] = s; break;
        case 2: R[0] = s; R[1] = 1; R[2] = t; break;
        case 3: R[0] = s; R[1] = -1; R[2] = -t; break;
        case 4: R[0] = s; R[1] = -t; R[2] = 1; break;
        default: R[0] = -s; R[1] = -t; R[2] = -1; break;
        }
        shade_env(sc, R, rgb);
        uint64_t texel = (uint64_t)shade_to8(rgb[0]) << 16 | (uint64_t)shade_to8(rgb[1]) << 8 |
                         shade_to8(rgb[2]);
        word |= texel << (i & 1 ? 32 : 0);
        if (i & 1 || i + 1 == n) { put(b, word); word = 0; }
    }
}

typedef struct tri_setup {
    raster_tri rt;
    poly edge[3], depth, n[3];
    int deg;       /* normal degree */
    int shift;     /* 2^shift scales the normal polynomials into registers */
    double dn[3];  /* vertex depths mapped onto [0, 1) */
    int inited;    /* the polynomials are initialized */
} tri_setup;

static void poly_linear_si(poly *p, long a, long b, long c)
{
    poly_zero(p);
    poly_set_coef_si(p, 1, 0, a);
    poly_set_coef_si(p, 0, 1, b);
    poly_set_coef_si(p, 0, 0, c);
}

/* Largest |component| over sample points of the triangle, for the block
 * exponent.  Evaluated in double about the triangle's own centre: far from
 * it (at the region origin, say) a degree-10 polynomial in double cancels
 * catastrophically. */
static double tri_maxabs(const tri_setup *t)
{
    const int D = 16;
    double m = 0, X[3], Y[3];
    for (int k = 0; k < 3; k++) {
        X[k] = (double)t->rt.sx[k] / RASTER_SUBPIX - 0.5;
        Y[k] = (double)t->rt.sy[k] / RASTER_SUBPIX - 0.5;
    }
    long xc = lrint((X[0] + X[1] + X[2]) / 3), yc = lrint((Y[0] + Y[1] + Y[2]) / 3);
    poly local;
    poly_init(&local);
    double cf[POLY_NCOEF];
    for (int c = 0; c < 3; c++) {
        poly_translate_si(&local, &t->n[c], xc, yc);
        poly_get_d(&local, cf);
        int d = local.deg;
        for (int l = 0; l < (D + 1) * (D + 2) / 2; l++) {
            double w[3];
            nrmpoly_lattice(D, l, w);
            double x = w[0] * X[0] + w[1] * X[1] + w[2] * X[2] - xc, y = w[0] * Y[0] + w[1] * Y[1] + w[2] * Y[2] - yc;
            double r = fabs(poly_horner_d(cf, d, x, y));
            if (r > m) m = r;
        }
    }
    poly_clear(&local);
    return m;
}

/* The same for the exact mode, from N(u,v) itself at the sample points'
 * (u,v): equal to the screen polynomial there, and well conditioned on
 * [0,1]^2, so no exact translation is needed. */
static double uv_maxabs(const poly Nuv[3], const mesh_vert *const V[3])
{
    const int D = 16;
    double m = 0, cf[POLY_NCOEF];
    for (int c = 0; c < 3; c++) {
        poly_get_d(&Nuv[c], cf);
        int d = Nuv[c].deg;
        for (int l = 0; l < (D + 1) * (D + 2) / 2; l++) {
            double w[3];
            nrmpoly_lattice(D, l, w);
            double u = w[0] * V[0]->uv[0] + w[1] * V[1]->uv[0] + w[2] * V[2]->uv[0];
            double v = w[0] * V[0]->uv[1] + w[1] * V[1]->uv[1] + w[2] * V[2]->uv[1];
            double r = fabs(poly_horner_d(cf, d, u, v));
            if (r > m) m = r;
        }
    }
    return m;
}

/* The screen-space polynomials of one triangle. */
static int tri_polys(tri_setup *t, const scene *s, const mesh *m, const mesh_tri *tri,
                     const double depth[3], const poly Nuv[3], const setup_opts *o, const pn_config *cfg)
{
    poly lam[3], u, v;
    for (int k = 0; k < 3; k++) poly_init(&lam[k]);
    poly_init(&u); poly_init(&v);
    nrmpoly_bary(&t->rt, lam);
    for (int e = 0; e < 3; e++) poly_linear_si(&t->edge[e], (long)t->rt.a[e], (long)t->rt.b[e], (long)t->rt.c[e]);
    nrmpoly_affine(lam, depth, &t->depth);
    const mesh_vert *V[3] = {&m->v[tri->v[0]], &m->v[tri->v[1]], &m->v[tri->v[2]]};
    if (o->mode == SETUP_LINEAR) {
        for (int c = 0; c < 3; c++) {
            double a[3] = {V[0]->n[c], V[1]->n[c], V[2]->n[c]};
            nrmpoly_affine(lam, a, &t->n[c]);
        }
        t->deg = 1;
    } else if (o->mode == SETUP_POLY) {
        int D = o->degree, nl = (D + 1) * (D + 2) / 2;
        double(*val)[3] = malloc(sizeof(*val) * (size_t)nl);
        const surface *sf = &s->surf[tri->surf];
        for (int l = 0; l < nl; l++) {
            double w[3], uv[2] = {0, 0};
            nrmpoly_lattice(D, l, w);
            for (int k = 0; k < 3; k++) { uv[0] += w[k] * V[k]->uv[0]; uv[1] += w[k] * V[k]->uv[1]; }
            surf_pt sp;
            sf->eval(sf, uv[0], uv[1], &sp);
            double len = sqrt(sp.n[0] * sp.n[0] + sp.n[1] * sp.n[1] + sp.n[2] * sp.n[2]);
            for (int c = 0; c < 3; c++) val[l][c] = len > 0 ? sp.n[c] / len : 0;
        }
        nrmpoly_lagrange(lam, D, (const double(*)[3])val, t->n);
        free(val);
        t->deg = D;
    } else {
        double a[3] = {V[0]->uv[0], V[1]->uv[0], V[2]->uv[0]}, b[3] = {V[0]->uv[1], V[1]->uv[1], V[2]->uv[1]};
        nrmpoly_affine(lam, a, &u);
        nrmpoly_affine(lam, b, &v);
        nrmpoly_compose(Nuv, &u, &v, t->n);
        t->deg = 0;
        for (int c = 0; c < 3; c++) {
            int d = poly_degree(&t->n[c]);
            t->deg = d > t->deg ? d : t->deg;
        }
    }
    for (int k = 0; k < 3; k++) poly_clear(&lam[k]);
    poly_clear(&u); poly_clear(&v);
    /* block exponent: the largest component lands near 2^(nb-2), one bit
     * of headroom below the stored range */
    double mx = o->mode == SETUP_EXACT ? uv_maxabs(Nuv, V) : tri_maxabs(t);
    int e = 0;
    if (mx > 0) frexp(mx, &e);
    t->shift = (cfg->normal_bits - 2 - e) + (cfg->normal_width - cfg->normal_bits);
    return 0;
}

/* One expression's register image, padded with zero registers to nreg
 * (a lower-degree image is a prefix of a higher one, pee.h).  drift: if
 * not NULL, the worst-case rounding drift (fdiff.h) at the pixel (bx, by),
 * in register units. */
static int put_image(cmdbuf *b, const poly *p, int x0, int y0, int shift, int width, int nreg, poly *tmp,
                     int bx, int by, double *drift)
{
    fdiff_img im;
    poly_translate_si(tmp, p, x0, y0);
    if (fdiff_make(&im, tmp, shift, width) || im.nreg > nreg) return -1;
    if (drift) *drift = fdiff_err_bound(&im, bx, by);
    static const pee_i256 zero = {0, 0};
    for (int r = 0; r < nreg; r++) {
        put_value(b, r < im.nreg ? im.reg[r] : 0, width);
        put_exact(b, r < im.nreg ? im.val[r] : zero);
    }
    return 0;
}

static int put_tri(cmdbuf *b, const tri_setup *t, int id, int x0, int y0, const pn_config *cfg, poly *tmp,
                   setup_stats *st)
{
    int ne = (t->deg + 1) * (t->deg + 2) / 2;
    unsigned nw = 1u + 9 * CMD_VWORDS(cfg->edge_width) + 3 * CMD_VWORDS(cfg->depth_width) +
                  3 * (unsigned)ne * CMD_VWORDS(cfg->normal_width);
    put(b, CMD_HEADER(CMD_TRI, t->deg, id, nw));
    put(b, (uint64_t)1 << 16);
    int gd = cfg->depth_width - cfg->depth_bits - 1;
    for (int e = 0; e < 3; e++)
        if (put_image(b, &t->edge[e], x0, y0, 0, cfg->edge_width, 3, tmp, 0, 0, NULL)) return -1;
    if (put_image(b, &t->depth, x0, y0, cfg->depth_bits + gd, cfg->depth_width, 3, tmp, 0, 0, NULL)) return -1;
    /* drift at the triangle's farthest pixel from the region origin (the
     * bound grows with X and Y), in stored LSBs */
    int R = cfg->region;
    int bx = (t->rt.x1 < x0 + R - 1 ? t->rt.x1 : x0 + R - 1) - x0;
    int by = (t->rt.y1 < y0 + R - 1 ? t->rt.y1 : y0 + R - 1) - y0;
    double lsb = ldexp(1, cfg->normal_width - cfg->normal_bits), worst = 0;
    for (int c = 0; c < 3; c++) {
        double d;
        if (put_image(b, &t->n[c], x0, y0, t->shift, cfg->normal_width, ne, tmp, bx, by, &d)) return -1;
        worst = d > worst ? d : worst;
    }
    worst /= lsb;
    if (worst > st->drift_max_lsb) st->drift_max_lsb = worst;
    st->drift_over_lsb += worst > 1;
    return 0;
}

static void tri_init(tri_setup *t)
{
    for (int k = 0; k < 3; k++) { poly_init(&t->edge[k]); poly_init(&t->n[k]); }
    poly_init(&t->depth);
}
static void tri_clear(tri_setup *t)
{
    for (int k = 0; k < 3; k++) { poly_clear(&t->edge[k]); poly_clear(&t->n[k]); }
    poly_clear(&t->depth);
}

typedef struct polyjob {
    const scene *s;
    const mesh *m;
    const setup_opts *o;
    const pn_config *cfg;
    tri_setup *ts;
    const int *live;
    poly (*Nuv)[3];
    const char *have;
} polyjob;

static void patch_one(void *ctx, int i)
{
    polyjob *j = ctx;
    if (j->have[i]) nrmpoly_patch(&j->s->surf[i].bez, j->Nuv[i]); /* degree checked before */
}

static void polys_one(void *ctx, int t)
{
    polyjob *j = ctx;
    if (j->live[t] != 2) return;
    tri_init(&j->ts[t]);
    j->ts[t].inited = 1;
    const mesh_tri *tr = &j->m->t[t];
    tri_polys(&j->ts[t], j->s, j->m, tr, j->ts[t].dn, j->Nuv[tr->surf], j->o, j->cfg);
}

typedef struct emitpair {
    int tri, region, x0, y0;
    cmdbuf buf;
    setup_stats drift;
    int failed;
} emitpair;

typedef struct emitjob {
    const scene *s;
    const mesh *m;
    const pn_config *cfg;
    const tri_setup *ts;
    emitpair *pair;
    int n;
} emitjob;

static void emit_one(void *ctx, int k)
{
    emitjob *j = ctx;
    emitpair *e = &j->pair[k];
    /* exact sizes: a TRI's words and side-band images (cmd.h) */
    int deg = j->ts[e->tri].deg, ne = (deg + 1) * (deg + 2) / 2;
    const pn_config *c = j->cfg;
    e->buf.cap = 2u + 9 * CMD_VWORDS(c->edge_width) + 3 * CMD_VWORDS(c->depth_width) +
                 3 * (size_t)ne * CMD_VWORDS(c->normal_width);
    e->buf.capexact = 12 + 3 * (size_t)ne;
    e->buf.w = malloc(e->buf.cap * sizeof *e->buf.w);
    e->buf.exact = malloc(e->buf.capexact * sizeof *e->buf.exact);
    if (!e->buf.w || !e->buf.exact) { e->failed = 1; e->buf.cap = e->buf.capexact = 0; return; }
    poly tmp;
    poly_init(&tmp);
    e->failed = put_tri(&e->buf, &j->ts[e->tri], j->s->surf[j->m->t[e->tri].surf].id, e->x0, e->y0, j->cfg,
                        &tmp, &e->drift) != 0;
    poly_clear(&tmp);
}

int setup_frame(const scene *s, const mesh *m, const pn_config *cfg, const setup_opts *o,
                cmdbuf *out, setup_stats *st)
{
    memset(st, 0, sizeof *st);
    memset(out, 0, sizeof *out);
    cam_view view;
    shade_ctx sc;
    if (cam_setup(&view, &s->cam, o->w, o->h)) return PN_EXIT_USAGE;
    if (shade_init(&sc, s, view.V)) return PN_EXIT_USAGE;
    if (o->mode == SETUP_POLY && o->degree > cfg->max_degree) {
        shade_free(&sc);
        return err_usage("--normals poly:%d: degree above normal.max_degree (%d)", o->degree, cfg->max_degree);
    }
    int rc = 0, R = cfg->region;
    int rx = (o->w + R - 1) / R, ry = (o->h + R - 1) / R;
    st->regions_x = rx; st->regions_y = ry; st->tris = m->nt;
    cam_pt *cp = malloc(sizeof *cp * (size_t)(m->nv ? m->nv : 1));
    tri_setup *ts = calloc((size_t)(m->nt ? m->nt : 1), sizeof *ts);
    int *live = calloc((size_t)(m->nt ? m->nt : 1), sizeof *live);
    poly(*Nuv)[3] = calloc((size_t)s->nsurf, sizeof *Nuv);
    char *have = calloc((size_t)s->nsurf, 1);
    for (int i = 0; i < m->nv; i++) cam_project(&view, m->v[i].p, &cp[i]);
    double dmin = INFINITY, dmax = -INFINITY;
    for (int t = 0; t < m->nt; t++) {
        const mesh_tri *tr = &m->t[t];
        double xy[3][2];
        int behind = 0;
        for (int k = 0; k < 3; k++) {
            xy[k][0] = cp[tr->v[k]].x; xy[k][1] = cp[tr->v[k]].y;
            behind |= cp[tr->v[k]].behind;
        }
        if (behind) { st->culled_near++; continue; }
        int r = raster_setup(xy, o->w, o->h, &ts[t].rt);
        if (r == RASTER_RANGE) { st->culled_range++; continue; }
        if (r == RASTER_EMPTY) { st->empty++; continue; }
        live[t] = 1;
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
        if (!live[t]) continue;
        const mesh_tri *tr = &m->t[t];
        const surface *sf = &s->surf[tr->surf];
        if (sf->id < 0 || sf->id >= (1 << cfg->patch_bits) - 1) {
            rc = err_usage("scene %s: surface id %d does not fit normal.patch_bits (%d)", s->name, sf->id, cfg->patch_bits);
            break;
        }
        if (o->mode == SETUP_EXACT && !have[tr->surf]) {
            if (sf->kind != SURF_BEZIER) {
                rc = err_usage("--normals exact: scene %s is not made of Bezier patches (use linear or poly:D)", s->name);
                break;
            }
            if (2 * sf->bez.du + 2 * sf->bez.dv - 2 > POLY_MAX_DEG) {
                rc = err_usage("--normals exact: patch %d's normal degree is beyond %d", sf->id, POLY_MAX_DEG);
                break;
            }
            for (int c = 0; c < 3; c++) poly_init(&Nuv[tr->surf][c]);
            have[tr->surf] = 1;
        }
        for (int k = 0; k < 3; k++) ts[t].dn[k] = (cp[tr->v[k]].depth - dmin) * dscale;
        live[t] = 2;
    }
    polyjob pj = {s, m, o, cfg, ts, live, Nuv, have};
    if (!rc) par_for(s->nsurf, o->threads, patch_one, &pj);
    if (!rc) par_for(m->nt, o->threads, polys_one, &pj);
    for (int t = 0; t < m->nt && !rc; t++) {
        if (live[t] != 2) continue;
        if (ts[t].deg > cfg->max_degree)
            rc = err_usage("--normals %s: normal degree %d of surface %d is above normal.max_degree (%d)",
                           o->mode == SETUP_EXACT ? "exact" : "poly", ts[t].deg, s->surf[m->t[t].surf].id,
                           cfg->max_degree);
        if (ts[t].deg > st->normal_degree) st->normal_degree = ts[t].deg;
    }
    if (!rc) {
        put(out, CMD_HEADER(CMD_STREAM, 0, CMD_VERSION, 0));
        put_frame(out, s, &sc, cfg, o, rx, ry);
        put_envmap(out, &sc, cfg->env_size);
    }
    /* every (region, triangle) pair in stream order, imaged in parallel into
     * its own buffer, then concatenated */
    emitjob ej = {s, m, cfg, ts, NULL, 0};
    if (!rc) {
        ej.pair = malloc(sizeof *ej.pair * (size_t)(m->nt ? m->nt : 1) * (size_t)(rx * ry));
        if (!ej.pair) rc = err_usage("setup: out of memory");
    }
    for (int ry_ = 0; ry_ < ry && !rc; ry_++)
        for (int rx_ = 0; rx_ < rx && !rc; rx_++) {
            int x0 = rx_ * R, y0 = ry_ * R;
            for (int t = 0; t < m->nt; t++) {
                const raster_tri *rt = &ts[t].rt;
                if (live[t] != 2 || rt->x1 < x0 || rt->x0 >= x0 + R || rt->y1 < y0 || rt->y0 >= y0 + R) continue;
                ej.pair[ej.n++] = (emitpair){t, ry_ * rx + rx_, x0, y0, {0}, {0}, 0};
            }
        }
    if (!rc) par_for(ej.n, o->threads, emit_one, &ej);
    for (int k = 0, at = 0; k < rx * ry && !rc; k++) {
        put(out, CMD_HEADER(CMD_REGION, 0, k, 1));
        put(out, (uint64_t)(uint32_t)(k % rx * R) | (uint64_t)(uint32_t)(k / rx * R) << 32);
        for (; at < ej.n && ej.pair[at].region == k && !rc; at++) {
            emitpair *e = &ej.pair[at];
            if (e->failed) {
                rc = err_usage("setup: a register image does not fit (triangle %d)", e->tri);
                break;
            }
            if (append(out, &e->buf)) { rc = err_usage("setup: out of memory"); break; }
            if (e->drift.drift_max_lsb > st->drift_max_lsb) st->drift_max_lsb = e->drift.drift_max_lsb;
            st->drift_over_lsb += e->drift.drift_over_lsb;
            st->tri_regions++;
        }
        put(out, CMD_HEADER(CMD_SHADE, 0, 0, 0));
    }
    for (int k = 0; k < ej.n; k++) cmdbuf_free(&ej.pair[k].buf);
    free(ej.pair);
    if (!rc) put(out, CMD_HEADER(CMD_END, 0, 0, 0));
    for (int t = 0; t < m->nt; t++)
        if (ts[t].inited) tri_clear(&ts[t]);
    for (int i = 0; i < s->nsurf; i++)
        if (have[i])
            for (int c = 0; c < 3; c++) poly_clear(&Nuv[i][c]);
    free(cp); free(ts); free(live); free(Nuv); free(have);
    shade_free(&sc);
    if (rc) cmdbuf_free(out);
    return rc;
}
