#include "setup/setup_tri.h"
#include "setup/fdiff.h"
#include "setup/nrmpoly.h"
#include <math.h>
#include <stdlib.h>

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

/* Builds t's GMP polynomials (poly:D's interpolant needs the surface). */
static void gmp_tri(tri_setup *t, const scene *s, const mesh_tri *tri, const mesh_vert *const V[3],
                    const setup_opts *o)
{
    for (int k = 0; k < 3; k++) poly_init(&t->n[k]);
    poly_init(&t->depth);
    t->inited = 1;
    if (o->mode != SETUP_POLY) {
        gmp_polys(t, &t->depth, t->n);
        return;
    }
    gmp_polys(t, &t->depth, NULL);
    poly lam[3];
    for (int k = 0; k < 3; k++) poly_init(&lam[k]);
    nrmpoly_bary(&t->rt, lam);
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
                     const fimg_patch *fp, const setup_opts *o, const pn_config *cfg)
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
    if (!o->gmp) {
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
    if (t->fast != (SETUP_FAST_DEPTH | SETUP_FAST_NORMALS)) gmp_tri(t, s, tri, V, o);
    if (o->mode == SETUP_LINEAR) {
        t->deg = 1;
    } else if (o->mode == SETUP_POLY) {
        t->deg = o->degree;
    } else {
        /* an invertible affine map keeps each component's degree */
        t->deg = 0;
        for (int c = 0; c < 3; c++) {
            int d = t->fast & SETUP_FAST_NORMALS ? fp->deg[c] : poly_degree(&t->n[c]);
            t->deg = d > t->deg ? d : t->deg;
        }
    }
    /* block exponent: the largest component lands near 2^(nb-2), one bit
     * of headroom below the stored range */
    double mx;
    if (o->mode == SETUP_EXACT) {
        mx = uv_maxabs(Nuv, fp, V);
    } else if (!(t->fast & SETUP_FAST_NORMALS) || tri_maxabs_fast(t, &mx)) {
        if (!t->inited) gmp_tri(t, s, tri, V, o);
        mx = tri_maxabs(t);
    }
    int e = 0;
    if (mx > 0) frexp(mx, &e);
    t->shift = (cfg->normal_bits - 2 - e) + (cfg->normal_width - cfg->normal_bits);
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

/* fdiff_make of p moved to the region origin. */
static int gmp_image(fdiff_img *im, const poly *p, int x0, int y0, int shift, int width, poly *tmp)
{
    poly_translate_si(tmp, p, x0, y0);
    return fdiff_make(im, tmp, shift, width);
}

static int depth_image(fdiff_img *im, const tri_setup *t, int x0, int y0, int shift, int width, poly *tmp)
{
    if (t->fast & SETUP_FAST_DEPTH && !fimg_affine_image(&t->fdepth, x0, y0, shift, width, im)) return 0;
    if (t->inited) return gmp_image(im, &t->depth, x0, y0, shift, width, tmp);
    poly d;
    poly_init(&d);
    gmp_polys(t, &d, NULL);
    int rc = gmp_image(im, &d, x0, y0, shift, width, tmp);
    poly_clear(&d);
    return rc;
}

static int normal_images(fdiff_img im[3], const tri_setup *t, int x0, int y0, int width, poly *tmp)
{
    if (t->fast & SETUP_FAST_NORMALS) {
        int rc = 0;
        if (t->nuv) rc = fimg_exact_images(t->fpatch, &t->fn[0], &t->fn[1], x0, y0, t->shift, width, im);
        else
            for (int c = 0; c < 3 && !rc; c++) rc = fimg_affine_image(&t->fn[c], x0, y0, t->shift, width, &im[c]);
        if (!rc) return 0;
    }
    if (t->inited) {
        for (int c = 0; c < 3; c++)
            if (gmp_image(&im[c], &t->n[c], x0, y0, t->shift, width, tmp)) return -1;
        return 0;
    }
    poly n[3];
    int rc = 0;
    for (int c = 0; c < 3; c++) poly_init(&n[c]);
    gmp_polys(t, NULL, n);
    for (int c = 0; c < 3 && !rc; c++) rc = gmp_image(&im[c], &n[c], x0, y0, t->shift, width, tmp);
    for (int c = 0; c < 3; c++) poly_clear(&n[c]);
    return rc;
}

cmd_tri_fmt setup_tri_fmt(const pn_config *cfg)
{
    return (cmd_tri_fmt){cfg->edge_width, cfg->depth_width, cfg->normal_width};
}

int setup_tri_put(cmdbuf *b, const tri_setup *t, int id, int x0, int y0, const pn_config *cfg, poly *tmp,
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
    fdiff_img im, ni[3];
    unsigned z = cmd_tri_reg_index(d, CMD_TRI_Z, 0);
    if (depth_image(&im, t, x0, y0, cfg->depth_bits + gd, cfg->depth_width, tmp) ||
        put_image(reg + z, ex + z, &im, cmd_tri_expr_nreg(d, CMD_TRI_Z)))
        return -1;
    /* drift at the triangle's farthest pixel from the region origin (the
     * bound grows with X and Y), in stored LSBs */
    int R = cfg->region;
    int bx = (t->rt.x1 < x0 + R - 1 ? t->rt.x1 : x0 + R - 1) - x0;
    int by = (t->rt.y1 < y0 + R - 1 ? t->rt.y1 : y0 + R - 1) - y0;
    double lsb = ldexp(1, cfg->normal_width - cfg->normal_bits), worst = 0;
    if (normal_images(ni, t, x0, y0, cfg->normal_width, tmp)) return -1;
    for (int c = 0; c < 3; c++) {
        unsigned at = cmd_tri_reg_index(d, CMD_TRI_NX + c, 0);
        if (put_image(reg + at, ex + at, &ni[c], cmd_tri_expr_nreg(d, CMD_TRI_NX + c))) return -1;
        double dr = fdiff_err_bound(&ni[c], bx, by);
        worst = dr > worst ? dr : worst;
    }
    worst /= lsb;
    if (worst > st->drift_max_lsb) st->drift_max_lsb = worst;
    st->drift_over_lsb += worst > 1;
    return cmdbuf_put_tri(b, &f, d, (unsigned)id, reg, ex);
}

void setup_tri_clear(tri_setup *t)
{
    for (int k = 0; k < 3; k++) poly_clear(&t->n[k]);
    poly_clear(&t->depth);
}

