/* nrmdeg.c — Table 1's normals as exact polynomials (nrmdeg.h). */
#include "setup/nrmdeg.h"
#include <stdlib.h>

void nrmdeg_net_init(nrmdeg_net *b, nrmdeg_kind kind, int n, int m)
{
    int tri = kind == NRMDEG_TRI || kind == NRMDEG_RTRI;
    b->kind = kind;
    b->n = n;
    b->m = tri ? n : m;
    b->npts = tri ? (n + 1) * (n + 2) / 2 : (n + 1) * (m + 1);
    b->p = malloc(sizeof *b->p * (size_t)b->npts);
    b->w = malloc(sizeof *b->w * (size_t)b->npts);
    for (int i = 0; i < b->npts; i++) {
        for (int c = 0; c < 3; c++) mpq_init(b->p[i][c]);
        mpq_init(b->w[i]);
        mpq_set_ui(b->w[i], 1, 1);
    }
}

void nrmdeg_net_clear(nrmdeg_net *b)
{
    for (int i = 0; i < b->npts; i++) {
        for (int c = 0; c < 3; c++) mpq_clear(b->p[i][c]);
        mpq_clear(b->w[i]);
    }
    free(b->p);
    free(b->w);
    b->p = NULL;
    b->w = NULL;
}

static long binom(int n, int k)
{
    long r = 1;
    for (int i = 1; i <= k; i++) r = r * (n - k + i) / i;
    return r;
}

/* out = c x^a y^b (1 - x - y)^k (1 - x)^p (1 - y)^q: every Bernstein
 * basis function (triangle or tensor) is one of these. */
static int basis(poly *out, long c, int a, int b, int k, int p, int q)
{
    poly f;
    poly_init(&f);
    poly_zero(out);
    poly_set_coef_si(out, a, b, c);
    int rc = 0;
    /* (1 - x - y), (1 - x), (1 - y) raised to their powers */
    const int pw[3] = {k, p, q}, cx[3] = {-1, -1, 0}, cy[3] = {-1, 0, -1};
    for (int t = 0; t < 3 && !rc; t++) {
        poly_zero(&f);
        poly_set_coef_si(&f, 0, 0, 1);
        if (cx[t]) poly_set_coef_si(&f, 1, 0, cx[t]);
        if (cy[t]) poly_set_coef_si(&f, 0, 1, cy[t]);
        for (int e = 0; e < pw[t] && !rc; e++) rc = poly_mul(out, out, &f);
    }
    poly_clear(&f);
    return rc;
}

int nrmdeg_homog(const nrmdeg_net *b, poly H[4])
{
    int tri = b->kind == NRMDEG_TRI || b->kind == NRMDEG_RTRI;
    int rat = b->kind == NRMDEG_RTRI || b->kind == NRMDEG_RPATCH, n = b->n, m = b->m, idx = 0, rc = 0;
    poly B, t;
    poly_init(&B);
    poly_init(&t);
    mpq_t x;
    mpq_init(x);
    for (int c = 0; c < 4; c++) poly_zero(&H[c]);
    for (int i = 0; i <= n; i++)
        for (int j = 0; j <= (tri ? n - i : m); j++, idx++) {
            if (rc) continue;
            if (tri) {
                long c = binom(n, i) * binom(n - i, j); /* n! / (i! j! k!) */
                rc = basis(&B, c, i, j, n - i - j, 0, 0);
            } else {
                rc = basis(&B, binom(n, i) * binom(m, j), i, j, 0, n - i, m - j);
            }
            for (int c = 0; c < 4 && !rc; c++) {
                /* X = sum w_ij P_ij B_ij, w = sum w_ij B_ij */
                if (c == 3) mpq_set(x, b->w[idx]);
                else mpq_set(x, b->p[idx][c]);
                if (c < 3 && rat) mpq_mul(x, x, b->w[idx]);
                if (c == 3 && !rat) mpq_set_ui(x, 1, 1);
                poly_scale_q(&t, &B, x);
                rc = poly_add(&H[c], &H[c], &t);
            }
        }
    mpq_clear(x);
    poly_clear(&B);
    poly_clear(&t);
    return rc ? -1 : 0;
}

/* o = a x b; 0, or -1 past POLY_MAX_DEG. */
static int cross(poly o[3], const poly a[3], const poly b[3])
{
    poly x, y;
    poly_init(&x);
    poly_init(&y);
    int rc = 0;
    for (int c = 0; c < 3 && !rc; c++) {
        int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
        rc = poly_mul(&x, &a[c1], &b[c2]) || poly_mul(&y, &a[c2], &b[c1]) || poly_sub(&o[c], &x, &y) ? -1 : 0;
    }
    poly_clear(&x);
    poly_clear(&y);
    return rc;
}

int nrmdeg_normal(const poly H[4], int rational, poly N[3])
{
    poly Hu[4], Hv[4], t1[3], t2[3];
    for (int c = 0; c < 4; c++) {
        poly_init(&Hu[c]);
        poly_init(&Hv[c]);
        poly_diff(&Hu[c], &H[c], 0);
        poly_diff(&Hv[c], &H[c], 1);
    }
    for (int c = 0; c < 3; c++) { poly_init(&t1[c]); poly_init(&t2[c]); }
    int rc = cross(N, Hu, Hv);
    if (!rc && rational) {
        for (int c = 0; c < 3 && !rc; c++) rc = poly_mul(&N[c], &N[c], &H[3]);
        rc = rc || cross(t1, Hu, H) || cross(t2, H, Hv) ? -1 : 0;
        for (int c = 0; c < 3 && !rc; c++)
            rc = poly_mul(&t1[c], &t1[c], &Hv[3]) || poly_mul(&t2[c], &t2[c], &Hu[3]) ||
                 poly_sub(&N[c], &N[c], &t1[c]) || poly_sub(&N[c], &N[c], &t2[c]) ? -1 : 0;
    }
    for (int c = 0; c < 4; c++) { poly_clear(&Hu[c]); poly_clear(&Hv[c]); }
    for (int c = 0; c < 3; c++) { poly_clear(&t1[c]); poly_clear(&t2[c]); }
    return rc;
}

void nrmdeg_degrees(const poly N[3], int *du, int *dv, int *dt)
{
    *du = *dv = *dt = -1;
    for (int c = 0; c < 3; c++)
        for (int a = 0; a <= N[c].deg; a++)
            for (int b = 0; a + b <= N[c].deg; b++) {
                if (!mpz_sgn(N[c].num[poly_idx(a, b)])) continue;
                if (a > *du) *du = a;
                if (b > *dv) *dv = b;
                if (a + b > *dt) *dt = a + b;
            }
}
