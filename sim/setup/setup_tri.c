#include "setup/setup_tri.h"
#include "setup/fdiff.h"
#include "setup/nrmpersp.h"
#include "setup/nrmpoly.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Largest |P| over the degree-16 barycentric lattice of the triangle with
 * corners P[k] (in P's own coordinates); cf in poly_get_d's layout. */
static double lattice_maxabs(const double *cf, int d, const double P[3][2])
{
    const int D = 16;
    double m = 0;
    for (int i = 0; i <= D; i++)
        for (int j = 0; i + j <= D; j++) {
            double a = (double)i / D, b = (double)j / D, c = 1 - a - b;
            double x = a * P[0][0] + b * P[1][0] + c * P[2][0], y = a * P[0][1] + b * P[1][1] + c * P[2][1];
            double r = fabs(poly_horner_d(cf, d, x, y));
            if (r > m) m = r;
        }
    return m;
}

/* Largest |component| over the triangle, for the block exponent.
 * Evaluated in double about the triangle's own centre: far from it (at
 * the region origin, say) a degree-10 polynomial in double cancels
 * catastrophically. */
static double tri_maxabs(const tri_setup *t)
{
    double X[3], Y[3], P[3][2], m = 0, cf[POLY_NCOEF];
    for (int k = 0; k < 3; k++) {
        X[k] = (double)t->rt.sx[k] / RASTER_SUBPIX - 0.5;
        Y[k] = (double)t->rt.sy[k] / RASTER_SUBPIX - 0.5;
    }
    long xc = lrint((X[0] + X[1] + X[2]) / 3), yc = lrint((Y[0] + Y[1] + Y[2]) / 3);
    for (int k = 0; k < 3; k++) { P[k][0] = X[k] - xc; P[k][1] = Y[k] - yc; }
    poly local;
    poly_init(&local);
    for (int c = 0; c < 3; c++) {
        poly_translate_si(&local, &t->n[c], xc, yc);
        poly_get_d(&local, cf);
        double r = lattice_maxabs(cf, local.deg, P);
        m = r > m ? r : m;
    }
    poly_clear(&local);
    return m;
}

/* The same for the exact mode, from N(u,v) itself at the sample points'
 * (u,v): equal to the screen polynomial there, and well conditioned on
 * [0,1]^2, so no exact translation is needed. */
static double uv_maxabs(const poly Nuv[3], const mesh_vert *const V[3])
{
    double P[3][2], m = 0, cf[POLY_NCOEF];
    for (int k = 0; k < 3; k++) { P[k][0] = V[k]->uv[0]; P[k][1] = V[k]->uv[1]; }
    for (int c = 0; c < 3; c++) {
        poly_get_d(&Nuv[c], cf);
        double r = lattice_maxabs(cf, Nuv[c].deg, P);
        m = r > m ? r : m;
    }
    return m;
}

/* The screen-space polynomials of one triangle. */
void setup_tri_polys(tri_setup *t, const scene *s, const mesh *m, const mesh_tri *tri, const poly Nuv[3],
                     const setup_opts *o)
{
    poly lam[3], u, v;
    for (int k = 0; k < 3; k++) poly_init(&lam[k]);
    poly_init(&u); poly_init(&v);
    nrmpoly_bary(&t->rt, lam);
    nrmpoly_affine(lam, t->dn, &t->depth);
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
            surface_pt sp;
            sf->eval(sf, uv[0], uv[1], &sp);
            double len = sqrt(sp.n[0] * sp.n[0] + sp.n[1] * sp.n[1] + sp.n[2] * sp.n[2]);
            for (int c = 0; c < 3; c++) val[l][c] = len > 0 ? sp.n[c] / len : 0;
        }
        nrmpoly_lagrange(lam, D, (const double(*)[3])val, t->n);
        free(val);
        t->deg = D;
    } else if (o->mode == SETUP_FLAT) {
        double f[3];
        mesh_facet_normal(m, tri, f);
        for (int c = 0; c < 3; c++) poly_from_doubles(&t->n[c], 0, &f[c]);
        t->deg = 0;
    } else if (o->mode == SETUP_EXACT_PERSP) {
        const double uv[3][2] = {{V[0]->uv[0], V[0]->uv[1]}, {V[1]->uv[0], V[1]->uv[1]}, {V[2]->uv[0], V[2]->uv[1]}};
        double w[3];
        nrmpersp_weights(t->zv, w);
        nrmpersp_compose(Nuv, lam, uv, w, t->n);
        t->deg = 0;
        for (int c = 0; c < 3; c++) t->deg = poly_degree(&t->n[c]) > t->deg ? poly_degree(&t->n[c]) : t->deg;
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
    /* block exponent: 2^(bexp-1) <= the largest component < 2^bexp */
    double mx;
    if (o->mode == SETUP_EXACT) mx = uv_maxabs(Nuv, V);
    else if (o->mode == SETUP_EXACT_PERSP) {
        const double uv[3][2] = {{V[0]->uv[0], V[0]->uv[1]}, {V[1]->uv[0], V[1]->uv[1]}, {V[2]->uv[0], V[2]->uv[1]}};
        double w[3];
        nrmpersp_weights(t->zv, w);
        mx = nrmpersp_maxabs(Nuv, uv, w);
    } else mx = tri_maxabs(t);
    t->bexp = 0;
    if (mx > 0) frexp(mx, &t->bexp);
}


int setup_tri_diffs(tri_diffs *d, const tri_setup *t, int x0, int y0, poly *tmp)
{
    memset(d, 0, sizeof *d);
    poly_translate_si(tmp, &t->depth, x0, y0);
    int rc = fdiff_diffs_init(&d->depth, tmp);
    for (int c = 0; c < 3 && !rc; c++) {
        poly_translate_si(tmp, &t->n[c], x0, y0);
        rc = fdiff_diffs_init(&d->n[c], tmp);
    }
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

/* One expression's register image into reg/ex from its differences,
 * padded with zero registers to nreg (a lower-degree image is a prefix of
 * a higher one, pee.h). */
static int put_image(pn_u128 *reg, pee_i256 *ex, fdiff_img *im, const fdiff_diffs *d, int shift, int width, int nreg)
{
    if (fdiff_round(im, d, shift, width) || im->nreg > nreg) return -1;
    static const pee_i256 zero = {0, 0};
    for (int r = 0; r < nreg; r++) {
        reg[r] = r < im->nreg ? im->reg[r] : 0;
        ex[r] = r < im->nreg ? im->val[r] : zero;
    }
    return 0;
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
    fdiff_img im;
    unsigned z = cmd_tri_reg_index(d, CMD_TRI_Z, 0);
    if (put_image(reg + z, ex + z, &im, &dd->depth, cfg->depth_bits + gd, cfg->depth_width,
                  cmd_tri_expr_nreg(d, CMD_TRI_Z)))
        return -1;
    /* normals: the largest component lands near 2^(nb-2), one bit of
     * headroom below the stored range, above gn = nw - nb guard bits */
    int shift = (cfg->normal_bits - 2 - t->bexp) + (cfg->normal_width - cfg->normal_bits);
    /* drift: the bound at the triangle's farthest pixel from the region
     * origin (it grows with X and Y), and the measured worst, in stored LSBs */
    int R = cfg->region;
    int bx = (t->rt.x1 < x0 + R - 1 ? t->rt.x1 : x0 + R - 1) - x0;
    int by = (t->rt.y1 < y0 + R - 1 ? t->rt.y1 : y0 + R - 1) - y0;
    double lsb = ldexp(1, cfg->normal_width - cfg->normal_bits), worst = 0, meas = 0;
    for (int c = 0; c < 3; c++) {
        unsigned at = cmd_tri_reg_index(d, CMD_TRI_NX + c, 0);
        if (put_image(reg + at, ex + at, &im, &dd->n[c], shift, cfg->normal_width, cmd_tri_expr_nreg(d, CMD_TRI_NX + c)))
            return -1;
        double bd = fdiff_err_bound(&im, bx, by), md = drift_measured(&im, &t->rt, x0, y0, R);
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

void setup_tri_init(tri_setup *t)
{
    for (int k = 0; k < 3; k++) poly_init(&t->n[k]);
    poly_init(&t->depth);
}
void setup_tri_clear(tri_setup *t)
{
    for (int k = 0; k < 3; k++) poly_clear(&t->n[k]);
    poly_clear(&t->depth);
}

