/* nrmpersp.c — exact-persp normal polynomials (nrmpersp.h). */
#include "setup/nrmpersp.h"
#include <math.h>

void nrmpersp_weights(const double z[3], double w[3])
{
    double zmin = fmin(z[0], fmin(z[1], z[2]));
    for (int k = 0; k < 3; k++) w[k] = zmin / z[k];
}

int nrmpersp_degree(const poly Nuv[3])
{
    int d = 0;
    for (int c = 0; c < 3; c++) d = poly_degree(&Nuv[c]) > d ? poly_degree(&Nuv[c]) : d;
    return d;
}

/* out = sum_k lam_k w_k a_k, exact (a = NULL: a_k = 1). */
static void weighted(const poly lam[3], const double w[3], const double *a, poly *out)
{
    poly t;
    poly_init(&t);
    poly_zero(out);
    for (int k = 0; k < 3; k++) {
        poly_scale_d(&t, &lam[k], w[k]);
        if (a) poly_scale_d(&t, &t, a[k]);
        poly_add(out, out, &t);
    }
    poly_clear(&t);
}

/* Homogeneous Horner, per component: Q_a = sum_b n_ab V^b W^(D-a-b) by
 * Q = n_{a,D-a}, then Q = Q V + n_ab W^(D-a-b) for b = D-a-1 .. 0; and
 * P = Q_D, then P = P U + Q_a for a = D-1 .. 0.  Every product is by an
 * affine U or V, so the cost stays quadratic in the coefficient count. */
void nrmpersp_compose(const poly Nuv[3], const poly lam[3], const double uv[3][2], const double w[3], poly out[3])
{
    int D = nrmpersp_degree(Nuv);
    double us[3] = {uv[0][0], uv[1][0], uv[2][0]}, vs[3] = {uv[0][1], uv[1][1], uv[2][1]};
    poly U, V, wp[POLY_MAX_DEG + 1], Q, t;
    poly_init(&U); poly_init(&V); poly_init(&Q); poly_init(&t);
    for (int i = 0; i <= D; i++) poly_init(&wp[i]);
    weighted(lam, w, us, &U);
    weighted(lam, w, vs, &V);
    poly_zero(&wp[0]);
    poly_set_coef_si(&wp[0], 0, 0, 1);
    if (D >= 1) weighted(lam, w, NULL, &wp[1]);
    for (int i = 2; i <= D; i++) poly_mul(&wp[i], &wp[i - 1], &wp[1]);
    mpq_t q;
    mpq_init(q);
    for (int c = 0; c < 3; c++) {
        poly *P = &out[c];
        poly_zero(P);
        for (int a = D; a >= 0; a--) {
            poly_zero(&Q);
            for (int b = D - a; b >= 0; b--) {
                if (b < D - a) poly_mul(&Q, &Q, &V);
                poly_get_coef_q(q, &Nuv[c], a, b);
                if (!mpq_sgn(q)) continue;
                poly_scale_q(&t, &wp[D - a - b], q);
                poly_add(&Q, &Q, &t);
            }
            if (a < D) poly_mul(P, P, &U);
            poly_add(P, P, &Q);
        }
    }
    mpq_clear(q);
    for (int i = 0; i <= D; i++) poly_clear(&wp[i]);
    poly_clear(&U); poly_clear(&V); poly_clear(&Q); poly_clear(&t);
}

double nrmpersp_maxabs(const poly Nuv[3], const double uv[3][2], const double w[3])
{
    const int L = 16;
    int D = nrmpersp_degree(Nuv);
    double cf[3][POLY_NCOEF], m = 0;
    for (int c = 0; c < 3; c++) poly_get_d(&Nuv[c], cf[c]);
    for (int i = 0; i <= L; i++)
        for (int j = 0; i + j <= L; j++) {
            double l[3] = {(double)i / L, (double)j / L, (double)(L - i - j) / L}, W = 0, U = 0, V = 0;
            for (int k = 0; k < 3; k++) {
                W += l[k] * w[k];
                U += l[k] * w[k] * uv[k][0];
                V += l[k] * w[k] * uv[k][1];
            }
            double s = pow(W, D);
            for (int c = 0; c < 3; c++) m = fmax(m, fabs(poly_horner_d(cf[c], Nuv[c].deg, U / W, V / W) * s));
        }
    return m;
}
