#include "setup/setup_tri.h"
#include "setup/fdiff.h"
#include "setup/nrmpersp.h"
#include "setup/nrmpoly.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { LAT_D = 16, LAT_N = (LAT_D + 1) * (LAT_D + 2) / 2 };

/* The degree-16 barycentric lattice of the triangle with corners P[k]. */
static void lattice(const double P[3][2], double x[LAT_N], double y[LAT_N])
{
    int n = 0;
    for (int i = 0; i <= LAT_D; i++)
        for (int j = 0; i + j <= LAT_D; j++, n++) {
            double a = (double)i / LAT_D, b = (double)j / LAT_D, c = 1 - a - b;
            x[n] = a * P[0][0] + b * P[1][0] + c * P[2][0];
            y[n] = a * P[0][1] + b * P[1][1] + c * P[2][1];
        }
}

/* Largest |P| at the lattice points (in P's own coordinates); cf in
 * poly_get_d's layout. */
static double lattice_maxabs(const double *cf, int d, const double x[LAT_N], const double y[LAT_N])
{
    double v[LAT_N], m = 0;
    poly_horner_d(cf, d, LAT_N, x, y, v);
    for (int p = 0; p < LAT_N; p++) {
        double r = fabs(v[p]);
        if (r > m) m = r;
    }
    return m;
}

/* The block exponent's sample points about the triangle's pixel centre
 * (xc, yc), as offsets from it. */
static void tri_lattice(const tri_setup *t, long *xc, long *yc, double *lx, double *ly)
{
    double X[3], Y[3], P[3][2];
    for (int k = 0; k < 3; k++) {
        X[k] = (double)t->rt.sx[k] / RASTER_SUBPIX - 0.5;
        Y[k] = (double)t->rt.sy[k] / RASTER_SUBPIX - 0.5;
    }
    *xc = lrint((X[0] + X[1] + X[2]) / 3);
    *yc = lrint((Y[0] + Y[1] + Y[2]) / 3);
    for (int k = 0; k < 3; k++) { P[k][0] = X[k] - *xc; P[k][1] = Y[k] - *yc; }
    lattice(P, lx, ly);
}

/* Largest |component| over the triangle, for the block exponent.
 * Evaluated in double about the triangle's own centre: far from it (at
 * the region origin, say) a degree-10 polynomial in double cancels
 * catastrophically. */
static double tri_maxabs(const tri_setup *t)
{
    double m = 0, cf[POLY_NCOEF];
    long xc, yc;
    double lx[LAT_N], ly[LAT_N];
    tri_lattice(t, &xc, &yc, lx, ly);
    poly local;
    poly_init(&local);
    for (int c = 0; c < 3; c++) {
        poly_translate_si(&local, &t->n[c], xc, yc);
        poly_get_d(&local, cf);
        double r = lattice_maxabs(cf, local.deg, lx, ly);
        m = r > m ? r : m;
    }
    poly_clear(&local);
    return m;
}

/* tri_maxabs from the fast data: fimg_affine_local_d gives the very
 * doubles poly_get_d gives.  0, or -1 (then use tri_maxabs). */
static int tri_maxabs_fast(const tri_setup *t, double *mx)
{
    double m = 0, cf[3];
    long xc, yc;
    double lx[LAT_N], ly[LAT_N];
    tri_lattice(t, &xc, &yc, lx, ly);
    for (int c = 0; c < 3; c++) {
        int d = fimg_affine_local_d(&t->fn[c], xc, yc, cf);
        if (d < 0) return -1;
        double r = lattice_maxabs(cf, d, lx, ly);
        m = r > m ? r : m;
    }
    *mx = m;
    return 0;
}

/* The same for the exact mode, from N(u,v) itself at the sample points'
 * (u,v): equal to the screen polynomial there, and well conditioned on
 * [0,1]^2, so no exact translation is needed. */
static double uv_maxabs(const poly Nuv[3], const fimg_patch *fp, const mesh_vert *const V[3])
{
    double P[3][2], m = 0, cf[POLY_NCOEF], lx[LAT_N], ly[LAT_N];
    for (int k = 0; k < 3; k++) { P[k][0] = V[k]->uv[0]; P[k][1] = V[k]->uv[1]; }
    lattice(P, lx, ly);
    for (int c = 0; c < 3; c++) {
        const double *d = cf;
        if (fp && fp->dbl) d = fp->cf[c]; /* the same doubles, once per patch */
        else poly_get_d(&Nuv[c], cf);
        double r = lattice_maxabs(d, Nuv[c].deg, lx, ly);
        m = r > m ? r : m;
    }
    return m;
}

/* The exact depth and (linear or exact mode) normal polynomials with GMP,
 * as setup defines them; depth or n may be NULL. */
static void gmp_polys(const tri_setup *t, poly *depth, poly *n)
{
    poly lam[3], u, v;
    for (int k = 0; k < 3; k++) poly_init(&lam[k]);
    nrmpoly_bary(&t->rt, lam);
    if (depth) nrmpoly_affine(lam, t->dn, depth);
    if (n && t->nuv) {
        poly_init(&u); poly_init(&v);
        nrmpoly_affine(lam, t->ua, &u);
        nrmpoly_affine(lam, t->va, &v);
        nrmpoly_compose(t->nuv, &u, &v, n);
        poly_clear(&u); poly_clear(&v);
    } else if (n) {
        for (int c = 0; c < 3; c++) nrmpoly_affine(lam, t->na[c], &n[c]);
    }
    for (int k = 0; k < 3; k++) poly_clear(&lam[k]);
}

/* Builds t's GMP polynomials (poly:D's interpolant needs the surface,
 * flat the mesh, exact-persp the view depths). */
static void gmp_tri(tri_setup *t, const scene *s, const mesh *m, const mesh_tri *tri, const mesh_vert *const V[3],
                    const poly Nuv[3], const setup_opts *o)
{
    for (int k = 0; k < 3; k++) poly_init(&t->n[k]);
    poly_init(&t->depth);
    t->inited = 1;
    if (o->mode == SETUP_LINEAR || o->mode == SETUP_EXACT) {
        gmp_polys(t, &t->depth, t->n);
        return;
    }
    gmp_polys(t, &t->depth, NULL);
    poly lam[3];
    for (int k = 0; k < 3; k++) poly_init(&lam[k]);
    nrmpoly_bary(&t->rt, lam);
    if (o->mode == SETUP_FLAT) {
        double f[3];
        mesh_facet_normal(m, tri, f);
        for (int c = 0; c < 3; c++) poly_from_doubles(&t->n[c], 0, &f[c]);
    } else if (o->mode == SETUP_EXACT_PERSP) {
        const double uv[3][2] = {{V[0]->uv[0], V[0]->uv[1]}, {V[1]->uv[0], V[1]->uv[1]}, {V[2]->uv[0], V[2]->uv[1]}};
        double w[3];
        nrmpersp_weights(t->zv, w);
        nrmpersp_compose(Nuv, lam, uv, w, t->n);
    }
    if (o->mode != SETUP_POLY) {
        for (int k = 0; k < 3; k++) poly_clear(&lam[k]);
        return;
    }
    int D = o->degree, nl = (D + 1) * (D + 2) / 2;
    double(*val)[3] = malloc(sizeof(*val) * (size_t)nl);
    const surface *sf = &s->surf[tri->surf];
    for (int l = 0; l < nl; l++) {
        double w[3], uv[2] = {0, 0};
        nrmpoly_lattice(D, l, w);
        for (int k = 0; k < 3; k++) { uv[0] += w[k] * V[k]->uv[0]; uv[1] += w[k] * V[k]->uv[1]; }
        surface_pt sp;
        sf->eval(sf, uv[0], uv[1], &sp);
        double len = sqrt(sp.n[0] * sp.n[0] + sp.n[1] * sp.n[1] + sp.n[2] * sp.n[2]);
        for (int c = 0; c < 3; c++) val[l][c] = len > 0 ? sp.n[c] / len : 0;
    }
    nrmpoly_lagrange(lam, D, (const double(*)[3])val, t->n);
    free(val);
    for (int k = 0; k < 3; k++) poly_clear(&lam[k]);
}

/* The screen-space polynomials of one triangle: fast data where fimg.h
 * takes them, GMP polynomials otherwise. */
void setup_tri_polys(tri_setup *t, const scene *s, const mesh *m, const mesh_tri *tri, const poly Nuv[3],
                     const fimg_patch *fp, const setup_opts *o)
{
    const mesh_vert *V[3] = {&m->v[tri->v[0]], &m->v[tri->v[1]], &m->v[tri->v[2]]};
    for (int k = 0; k < 3; k++) {
        t->ua[k] = V[k]->uv[0];
        t->va[k] = V[k]->uv[1];
        for (int c = 0; c < 3; c++) t->na[c][k] = V[k]->n[c];
    }
    t->nuv = o->mode == SETUP_EXACT ? Nuv : NULL;
    t->fpatch = fp;
    t->fast = 0;
    t->inited = 0;
    if (!o->gmp && !o->measure) {
        if (!fimg_affine_init(&t->fdepth, &t->rt, t->dn)) t->fast |= SETUP_FAST_DEPTH;
        if (o->mode == SETUP_LINEAR) {
            int ok = 1;
            for (int c = 0; c < 3; c++) ok &= !fimg_affine_init(&t->fn[c], &t->rt, t->na[c]);
            if (ok) t->fast |= SETUP_FAST_NORMALS;
        } else if (o->mode == SETUP_EXACT && fp && fp->ok && !fimg_affine_init(&t->fn[0], &t->rt, t->ua) &&
                   !fimg_affine_init(&t->fn[1], &t->rt, t->va) && fimg_uv_invertible(&t->fn[0], &t->fn[1])) {
            t->fast |= SETUP_FAST_NORMALS;
        }
    }
    if (t->fast != (SETUP_FAST_DEPTH | SETUP_FAST_NORMALS)) gmp_tri(t, s, m, tri, V, Nuv, o);
    if (o->mode == SETUP_LINEAR) {
        t->deg = 1;
    } else if (o->mode == SETUP_POLY) {
        t->deg = o->degree;
    } else if (o->mode == SETUP_FLAT) {
        t->deg = 0;
    } else if (o->mode == SETUP_EXACT_PERSP) {
        t->deg = 0;
        for (int c = 0; c < 3; c++) t->deg = poly_degree(&t->n[c]) > t->deg ? poly_degree(&t->n[c]) : t->deg;
    } else {
        /* an invertible affine map keeps each component's degree */
        t->deg = 0;
        for (int c = 0; c < 3; c++) {
            int d = t->fast & SETUP_FAST_NORMALS ? fp->deg[c] : poly_degree(&t->n[c]);
            t->deg = d > t->deg ? d : t->deg;
        }
    }
    double mx;
    if (o->mode == SETUP_EXACT) {
        mx = uv_maxabs(Nuv, fp, V);
    } else if (o->mode == SETUP_EXACT_PERSP) {
        const double uv[3][2] = {{V[0]->uv[0], V[0]->uv[1]}, {V[1]->uv[0], V[1]->uv[1]}, {V[2]->uv[0], V[2]->uv[1]}};
        double w[3];
        nrmpersp_weights(t->zv, w);
        mx = nrmpersp_maxabs(Nuv, uv, w);
    } else if (!(t->fast & SETUP_FAST_NORMALS) || tri_maxabs_fast(t, &mx)) {
        if (!t->inited) gmp_tri(t, s, m, tri, V, Nuv, o);
        mx = tri_maxabs(t);
    }
    /* block exponent: 2^(bexp-1) <= the largest component < 2^bexp */
    t->bexp = 0;
    if (mx > 0) frexp(mx, &t->bexp);
}

void setup_tri_gmp(tri_setup *t)
{
    if (t->inited) return; /* poly:D's are built with the triangle */
    for (int k = 0; k < 3; k++) poly_init(&t->n[k]);
    poly_init(&t->depth);
    gmp_polys(t, &t->depth, t->n);
    t->inited = 1;
}

/* The differences of p moved to (x0, y0). */
static int diffs_at(fdiff_diffs *d, const poly *p, int x0, int y0, poly *tmp)
{
    poly_translate_si(tmp, p, x0, y0);
    return fdiff_diffs_init(d, tmp);
}

int setup_tri_diffs(tri_diffs *d, const tri_setup *t, int x0, int y0, poly *tmp)
{
    memset(d, 0, sizeof *d);
    poly own[4];
    const poly *dp = &t->depth, *np = t->n;
    if (!t->inited) { /* only where fimg.h declined a region */
        for (int k = 0; k < 4; k++) poly_init(&own[k]);
        gmp_polys(t, &own[0], &own[1]);
        dp = &own[0];
        np = &own[1];
    }
    int rc = diffs_at(&d->depth, dp, x0, y0, tmp);
    for (int c = 0; c < 3 && !rc; c++) rc = diffs_at(&d->n[c], &np[c], x0, y0, tmp);
    if (!t->inited)
        for (int k = 0; k < 4; k++) poly_clear(&own[k]);
    if (rc) setup_tri_diffs_clear(d);
    return rc;
}

void setup_tri_diffs_clear(tri_diffs *d)
{
    fdiff_diffs_clear(&d->depth);
    for (int c = 0; c < 3; c++) fdiff_diffs_clear(&d->n[c]);
}


/* The largest |drift| of a normal image over the triangle's covered pixels
 * in the region: the PEE delivers sum r C(X,k) C(Y,j) exactly, so its
 * distance from 2^S P is sum (r - 2^S a) C(X,k) C(Y,j) (fdiff.h), evaluated
 * in double row by row. */
static double drift_measured(const fdiff_img *im, const raster_tri *rt, int x0, int y0, int R)
{
    int d = im->deg, xa = rt->x0 > x0 ? rt->x0 : x0, ya = rt->y0 > y0 ? rt->y0 : y0;
    int xb = rt->x1 < x0 + R - 1 ? rt->x1 : x0 + R - 1, yb = rt->y1 < y0 + R - 1 ? rt->y1 : y0 + R - 1;
    double worst = 0, cy[PEE_MAX_DEG + 2], cx[PEE_MAX_DEG + 2], g[PEE_MAX_DEG + 1];
    for (int y = ya; y <= yb; y++) {
        int Y = y - y0;
        /* C(Y, j) directly (Y <= R - 1 is small); g[k] = sum_j res[k][j] C(Y, j) */
        cy[0] = 1;
        for (int j = 1; j <= d; j++) cy[j] = cy[j - 1] * (Y - j + 1) / j;
        for (int k = 0; k <= d; k++) {
            g[k] = 0;
            for (int j = 0; k + j <= d; j++) g[k] += im->res[pee_idx(k, j)] * cy[j];
        }
        /* C(X, k) stepped along the row: C(X+1, k) = C(X, k) + C(X, k-1) */
        int X = xa - x0;
        cx[0] = 1;
        for (int k = 1; k <= d; k++) cx[k] = cx[k - 1] * (X - k + 1) / k;
        for (int x = xa; x <= xb; x++) {
            if (raster_covers(rt, x, y)) {
                double e = 0;
                for (int k = 0; k <= d; k++) e += g[k] * cx[k];
                e = fabs(e);
                worst = e > worst ? e : worst;
            }
            for (int k = d; k >= 1; k--) cx[k] += cx[k - 1];
        }
    }
    return worst;
}

/* One expression's register image into reg/ex, padded with zero
 * registers to nreg (a lower-degree image is a prefix of a higher one,
 * pee.h); -1 if the image has more. */
static int put_image(pn_u128 *reg, pee_i256 *ex, const fdiff_img *im, int nreg)
{
    if (im->nreg > nreg) return -1;
    static const pee_i256 zero = {0, 0};
    for (int r = 0; r < nreg; r++) {
        reg[r] = r < im->nreg ? im->reg[r] : 0;
        ex[r] = r < im->nreg ? im->val[r] : zero;
    }
    return 0;
}

/* The depth image and the three normal images at (x0, y0): from d when
 * given, else fimg.h's where it decides and the differences made here
 * where it does not. */
static int make_images(fdiff_img *zi, fdiff_img ni[3], const tri_setup *t, const tri_diffs *d, int x0, int y0,
                       int zshift, int nshift, const pn_config *cfg)
{
    int zw = cfg->depth_width, nw = cfg->normal_width, zok = 0, nok = 0;
    if (!d) {
        zok = t->fast & SETUP_FAST_DEPTH && !fimg_affine_image(&t->fdepth, x0, y0, zshift, zw, zi);
        if (t->fast & SETUP_FAST_NORMALS) {
            if (t->nuv) nok = !fimg_exact_images(t->fpatch, &t->fn[0], &t->fn[1], x0, y0, nshift, nw, ni);
            else {
                nok = 1;
                for (int c = 0; c < 3 && nok; c++) nok = !fimg_affine_image(&t->fn[c], x0, y0, nshift, nw, &ni[c]);
            }
        }
        if (zok && nok) return 0;
    }
    tri_diffs own;
    if (!d) {
        poly tmp;
        poly_init(&tmp);
        int rc = setup_tri_diffs(&own, t, x0, y0, &tmp);
        poly_clear(&tmp);
        if (rc) return -1;
    }
    const tri_diffs *dd = d ? d : &own;
    int rc = 0;
    if (!zok) rc = fdiff_round(zi, &dd->depth, zshift, zw);
    for (int c = 0; c < 3 && !rc && !nok; c++) rc = fdiff_round(&ni[c], &dd->n[c], nshift, nw);
    if (!d) setup_tri_diffs_clear(&own);
    return rc;
}

cmd_tri_fmt setup_tri_fmt(const pn_config *cfg)
{
    return (cmd_tri_fmt){cfg->edge_width, cfg->depth_width, cfg->normal_width};
}

int setup_tri_put(cmdbuf *b, const tri_setup *t, const tri_diffs *dd, int id, int x0, int y0, const pn_config *cfg,
                  setup_stats *st)
{
    const cmd_tri_fmt f = setup_tri_fmt(cfg);
    const unsigned d = (unsigned)t->deg;
    pn_u128 reg[CMD_TRI_MAX_NREGS];
    pee_i256 ex[CMD_TRI_MAX_NREGS];
    int gd = cfg->depth_width - cfg->depth_bits - 1;
    /* edges: raster.h's integers moved to the region origin, exactly (the
     * rounding rule has nothing to round: registers C + A x0 + B y0, A, B) */
    for (int e = 0; e < 3; e++) {
        pn_i128 r[3] = {(pn_i128)t->rt.c[e] + (pn_i128)t->rt.a[e] * x0 + (pn_i128)t->rt.b[e] * y0,
                        t->rt.a[e], t->rt.b[e]};
        for (int k = 0; k < 3; k++) {
            unsigned at = cmd_tri_reg_index(d, CMD_TRI_E0 + e, k);
            reg[at] = (pn_u128)r[k];
            ex[at] = pee_i256_from_i128(r[k]);
        }
    }
    /* normals: the largest component lands near 2^(nb-2), one bit of
     * headroom below the stored range, above gn = nw - nb guard bits */
    int shift = (cfg->normal_bits - 2 - t->bexp) + (cfg->normal_width - cfg->normal_bits);
    fdiff_img zi, ni[3];
    unsigned z = cmd_tri_reg_index(d, CMD_TRI_Z, 0);
    if (make_images(&zi, ni, t, dd, x0, y0, cfg->depth_bits + gd, shift, cfg) ||
        put_image(reg + z, ex + z, &zi, cmd_tri_expr_nreg(d, CMD_TRI_Z)))
        return -1;
    /* drift: the bound at the triangle's farthest pixel from the region
     * origin (it grows with X and Y), and (from the differences) the
     * measured worst, in stored LSBs */
    int R = cfg->region;
    int bx = (t->rt.x1 < x0 + R - 1 ? t->rt.x1 : x0 + R - 1) - x0;
    int by = (t->rt.y1 < y0 + R - 1 ? t->rt.y1 : y0 + R - 1) - y0;
    double lsb = ldexp(1, cfg->normal_width - cfg->normal_bits), worst = 0, meas = 0;
    for (int c = 0; c < 3; c++) {
        unsigned at = cmd_tri_reg_index(d, CMD_TRI_NX + c, 0);
        if (put_image(reg + at, ex + at, &ni[c], cmd_tri_expr_nreg(d, CMD_TRI_NX + c))) return -1;
        double bd = fdiff_err_bound(&ni[c], bx, by), md = dd ? drift_measured(&ni[c], &t->rt, x0, y0, R) : 0;
        worst = bd > worst ? bd : worst;
        meas = md > meas ? md : meas;
    }
    worst /= lsb;
    meas /= lsb;
    if (worst > st->drift_max_lsb) st->drift_max_lsb = worst;
    st->drift_over_lsb += worst > 1;
    if (meas > st->drift_meas_max_lsb) st->drift_meas_max_lsb = meas;
    st->drift_meas_over_lsb += meas > 1;
    return cmdbuf_put_tri(b, &f, d, (unsigned)id, reg, ex);
}

void setup_tri_clear(tri_setup *t)
{
    if (!t->inited) return;
    for (int k = 0; k < 3; k++) poly_clear(&t->n[k]);
    poly_clear(&t->depth);
    t->inited = 0;
}
