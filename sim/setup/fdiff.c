/* fdiff.c — polynomial to PEE register image, exactly (see fdiff.h). */
#include "setup/fdiff.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* U[n][k] = dx^k x^n at 0 = k! S2(n,k) (surjections); below 2^53 for n <= 16.
 * Built per call (289 small products): no shared state between threads. */
static void make_u(uint64_t U[POLY_MAX_DEG + 1][POLY_MAX_DEG + 1])
{
    memset(U, 0, sizeof(uint64_t) * (POLY_MAX_DEG + 1) * (POLY_MAX_DEG + 1));
    U[0][0] = 1;
    for (int n = 1; n <= POLY_MAX_DEG; n++)
        for (int k = 1; k <= n; k++)
            U[n][k] = (uint64_t)k * (U[n - 1][k] + U[n - 1][k - 1]);
}

/* Numerators of the exact differences over p->den:
 *   a[k][j] = (1/den) sum_{i>=k, l>=j} num[i][l] U[i][k] U[l][j],
 * as two one-variable passes (x, then y). */
static void newton_num(mpz_t *a, const poly *p, int d)
{
    uint64_t U[POLY_MAX_DEG + 1][POLY_MAX_DEG + 1];
    make_u(U);
    /* sizes: numerators plus the U factors (< 2^53 each pass) */
    size_t nb = 0;
    for (int i = 0; i < PEE_NREG(d); i++) {
        size_t x = mpz_sizeinbase(p->num[i], 2);
        if (x > nb) nb = x;
    }
    nb += 2 * 64;
    mpz_t b[PEE_MAX_NREG];
    for (int i = 0; i < PEE_NREG(d); i++) {
        mpz_init2(b[i], (mp_bitcnt_t)nb);
        mpz_realloc2(a[i], (mp_bitcnt_t)nb);
        mpz_set_ui(a[i], 0);
    }
    /* b[k][l] = sum_i num[i][l] U[i][k] */
    for (int l = 0; l <= d; l++)
        for (int i = 0; i + l <= d; i++) {
            mpz_srcptr c = p->num[poly_idx(i, l)];
            if (!mpz_sgn(c)) continue;
            for (int k = 0; k <= i; k++)
                if (U[i][k]) mpz_addmul_ui(b[pee_idx(k, l)], c, (unsigned long)U[i][k]);
        }
    /* a[k][j] = sum_l b[k][l] U[l][j] */
    for (int k = 0; k <= d; k++)
        for (int l = 0; k + l <= d; l++) {
            mpz_srcptr c = b[pee_idx(k, l)];
            if (!mpz_sgn(c)) continue;
            for (int j = 0; j <= l; j++)
                if (U[l][j]) mpz_addmul_ui(a[pee_idx(k, j)], c, (unsigned long)U[l][j]);
        }
    for (int i = 0; i < PEE_NREG(d); i++) mpz_clear(b[i]);
}

static int pdeg(const poly *p)
{
    int d = poly_degree(p);
    return d < 0 ? 0 : d;
}

void fdiff_exact(mpq_t *a, const poly *p)
{
    int d = pdeg(p);
    mpz_t n[PEE_MAX_NREG];
    for (int i = 0; i < PEE_NREG(d); i++) mpz_init(n[i]);
    newton_num(n, p, d);
    for (int i = 0; i < PEE_NREG(d); i++) {
        mpz_set(mpq_numref(a[i]), n[i]);
        mpz_set(mpq_denref(a[i]), p->den);
        mpq_canonicalize(a[i]);
        mpz_clear(n[i]);
    }
}

void fdiff_i256_to_mpz(mpz_t out, pee_i256 v)
{
    int neg = (pn_i128)v.hi < 0;
    if (neg) { v.lo = ~v.lo + 1; v.hi = ~v.hi + (v.lo == 0); }
    uint64_t w[4] = { (uint64_t)v.lo, (uint64_t)(v.lo >> 64), (uint64_t)v.hi,
                      (uint64_t)(v.hi >> 64) };
    mpz_import(out, 4, -1, sizeof(uint64_t), 0, 0, w);
    if (neg) mpz_neg(out, out);
}

int fdiff_i256_from_mpz(pee_i256 *out, const mpz_t v)
{
    int neg = mpz_sgn(v) < 0;
    /* magnitude limit: 2^255 - 1 for v >= 0, 2^255 for v < 0 */
    size_t bl = mpz_sizeinbase(v, 2);
    if (bl > 256) return -1;
    if (bl == 256) {
        if (!neg || mpz_scan1(v, 0) != 255) return -1;   /* only -2^255 */
    }
    uint64_t w[4] = { 0, 0, 0, 0 };
    size_t cnt = 0;
    mpz_export(w, &cnt, -1, sizeof(uint64_t), 0, 0, v);
    pee_i256 r = { (pn_u128)w[0] | (pn_u128)w[1] << 64, (pn_u128)w[2] | (pn_u128)w[3] << 64 };
    if (neg) { r.lo = ~r.lo + 1; r.hi = ~r.hi + (r.lo == 0); }
    *out = r;
    return 0;
}

int fdiff_diffs_init(fdiff_diffs *d, const poly *p)
{
    d->deg = pdeg(p);
    d->nreg = PEE_NREG(d->deg);
    d->a = malloc(sizeof *d->a * (size_t)d->nreg);
    if (!d->a) return -1;
    for (int i = 0; i < d->nreg; i++) mpz_init(d->a[i]);
    mpz_init_set(d->den, p->den);
    newton_num(d->a, p, d->deg);
    return 0;
}

void fdiff_diffs_clear(fdiff_diffs *d)
{
    if (!d->a) return;
    for (int i = 0; i < d->nreg; i++) mpz_clear(d->a[i]);
    mpz_clear(d->den);
    free(d->a);
    d->a = NULL;
}

int fdiff_round(fdiff_img *im, const fdiff_diffs *dd, int s, int w)
{
    if (w < 1 || w > 128 || s > FDIFF_MAX_SHIFT || s < -FDIFF_MAX_SHIFT) return -1;
    int d = dd->deg, n = dd->nreg, sp = s > 0 ? s : 0, sn = s < 0 ? -s : 0;
    fdiff_img r;
    memset(&r, 0, sizeof r);
    r.deg = d; r.nreg = n; r.s = s; r.w = w;
    mpz_t num, den, half, q, rem;
    mpz_inits(num, den, half, q, rem, NULL);
    /* 2^S a/den + 1/2 = (a 2^(sp+1) + den 2^sn) / (den 2^(sn+1)) */
    mpz_mul_2exp(half, dd->den, (mp_bitcnt_t)sn);
    mpz_mul_2exp(den, half, 1);
    int rc = 0;
    for (int i = 0; i < n && !rc; i++) {
        mpz_mul_2exp(num, dd->a[i], (mp_bitcnt_t)(sp + 1));
        mpz_add(num, num, half);
        mpz_fdiv_qr(q, rem, num, den);
        r.inexact[i] = mpz_cmp(rem, half) != 0;
        /* r - 2^S a = (half - rem) / (2 half); eps = its magnitude, rounded up */
        mpz_sub(num, rem, half);
        if (mpz_sgn(num)) {
            long en, eh;
            double fn = mpz_get_d_2exp(&en, num), fh = mpz_get_d_2exp(&eh, half);
            r.res[i] = -ldexp(fn / fh, (int)(en - eh - 1));
            r.eps[i] = fabs(r.res[i]) * (1 + 0x1p-50);
            if (r.eps[i] > 0.5) r.eps[i] = 0.5;
        }
        if (fdiff_i256_from_mpz(&r.val[i], q)) { rc = -1; break; }
        r.reg[i] = r.val[i].lo & pn_mask(w);
        /* two's-complement width: bitlen(v) + 1 for v >= 0, bitlen(-v-1) + 1 */
        if (mpz_sgn(q) < 0) { mpz_neg(q, q); mpz_sub_ui(q, q, 1); }
        int b = mpz_sgn(q) ? (int)mpz_sizeinbase(q, 2) + 1 : 1;
        if (b > r.bits) r.bits = b;
    }
    mpz_clears(num, den, half, q, rem, NULL);
    if (!rc) *im = r;
    return rc;
}

int fdiff_make(fdiff_img *im, const poly *p, int s, int w)
{
    if (w < 1 || w > 128 || s > FDIFF_MAX_SHIFT || s < -FDIFF_MAX_SHIFT) return -1;
    fdiff_diffs d;
    if (fdiff_diffs_init(&d, p)) return -1;
    int rc = fdiff_round(im, &d, s, w);
    fdiff_diffs_clear(&d);
    return rc;
}

pee_expr fdiff_expr(const fdiff_img *im, const uint8_t *enable, int tag)
{
    pee_expr e = { im->val, im->nreg, enable, tag };
    return e;
}

/* C(n, k) in double (n >= 0). */
static double binom_d(double n, int k)
{
    double c = 1;
    for (int i = 0; i < k; i++) c = c * (n - i) / (i + 1);
    return c < 0 ? 0 : c;
}

double fdiff_err_bound(const fdiff_img *im, int x, int y)
{
    double b = 0;
    for (int n = 0; n <= im->deg; n++)
        for (int j = 0; j <= n; j++)
            if (im->inexact[pee_idx(n - j, j)]) b += binom_d(x, n - j) * binom_d(y, j);
    return b / 2;
}

double fdiff_err_tight(const fdiff_img *im, int x, int y)
{
    double b = 0;
    for (int n = 0; n <= im->deg; n++)
        for (int j = 0; j <= n; j++)
            b += im->eps[pee_idx(n - j, j)] * binom_d(x, n - j) * binom_d(y, j);
    return b * (1 + 0x1p-45);
}

void fdiff_err_bound2(mpz_t out, const fdiff_img *im, int x, int y)
{
    mpz_t cx, cy;
    mpz_inits(cx, cy, NULL);
    mpz_set_ui(out, 0);
    for (int n = 0; n <= im->deg; n++)
        for (int j = 0; j <= n; j++)
            if (im->inexact[pee_idx(n - j, j)]) {
                mpz_bin_uiui(cx, (unsigned long)x, (unsigned long)(n - j));
                mpz_bin_uiui(cy, (unsigned long)y, (unsigned long)j);
                mpz_addmul(out, cx, cy);
            }
    mpz_clears(cx, cy, NULL);
}

/* sum_{k<=d} C(n, k), exact. */
static void binsum(mpz_t s, int d, unsigned long n)
{
    mpz_t c;
    mpz_init(c);
    mpz_set_ui(s, 0);
    for (int k = 0; k <= d; k++) {
        mpz_bin_uiui(c, n, (unsigned long)k);
        mpz_add(s, s, c);
    }
    mpz_clear(c);
}

double fdiff_region_bound(int d, int r)
{
    mpz_t s;
    mpz_init(s);
    binsum(s, d, (unsigned long)(2 * (r - 1)));
    double v = mpz_get_d(s) / 2;
    mpz_clear(s);
    return v;
}

/* Least g with s/2 < 2^g, i.e. s < 2^(g+1). */
static int guard_of(const mpz_t s) { return (int)mpz_sizeinbase(s, 2) - 1; }

int fdiff_guard_bits(int d, int r)
{
    mpz_t s;
    mpz_init(s);
    binsum(s, d, (unsigned long)(2 * (r - 1)));
    int g = guard_of(s);
    mpz_clear(s);
    return g;
}

int fdiff_guard_bits_1d(int d, int n)
{
    mpz_t s;
    mpz_init(s);
    binsum(s, d, (unsigned long)n);
    int g = guard_of(s);
    mpz_clear(s);
    return g;
}

/* Safe bound on max |P| over the box from double coefficients c (degree d,
 * coordinates already shifted by the caller): nested Horner (in y for each
 * x power, then in x) plus the running bound gamma * sum |c| |x|^i |y|^j,
 * which covers the coefficients' rounding (< 2.5 ulp) and the 4d roundings
 * of the two Horner passes with margin.  *slack = largest error term
 * relative to the result (how loose the bound may be). */
static double maxabs_core(const double *c, int d, int x0, int y0, int x1, int y1,
                          double *slack)
{
    double ca[POLY_NCOEF];
    for (int i = 0; i < PEE_NREG(d); i++) {
        if (!isfinite(c[i])) { *slack = 0; return INFINITY; }
        ca[i] = fabs(c[i]);
    }
    double gamma = (4.0 * d + 16) * 0x1p-52, best = 0, worst_err = 0;
    for (int y = y0; y <= y1; y++) {
        double cx[POLY_MAX_DEG + 1], cax[POLY_MAX_DEG + 1], ay = fabs((double)y);
        for (int i = 0; i <= d; i++) {
            double v = 0, va = 0;
            for (int j = d - i; j >= 0; j--) {
                v = v * y + c[poly_idx(i, j)];
                va = va * ay + ca[poly_idx(i, j)];
            }
            cx[i] = v; cax[i] = va;
        }
        for (int x = x0; x <= x1; x++) {
            double v = 0, va = 0, ax = fabs((double)x);
            for (int i = d; i >= 0; i--) { v = v * x + cx[i]; va = va * ax + cax[i]; }
            double e = gamma * va, b = fabs(v) + e;
            if (b > best) best = b;
            if (e > worst_err) worst_err = e;
        }
    }
    *slack = best > 0 ? worst_err / best : 0;
    return best * (1 + 0x1p-40);
}

double fdiff_maxabs(const poly *p, int x0, int y0, int x1, int y1)
{
    if (x1 < x0 || y1 < y0) return 0;
    int d = pdeg(p);
    double c[POLY_NCOEF], slack;
    poly_get_d(p, c);
    double b = maxabs_core(c, d, x0, y0, x1, y1, &slack);
    if (slack <= 1e-12 || isinf(b)) return b;
    /* Cancellation in the power basis: re-expand exactly about the box
     * centre, where |x|, |y| are smallest, and keep the better bound. */
    int xc = x0 + (x1 - x0) / 2, yc = y0 + (y1 - y0) / 2;
    poly q;
    poly_init(&q);
    poly_translate_si(&q, p, xc, yc);
    poly_get_d(&q, c);
    double b2 = maxabs_core(c, d, x0 - xc, y0 - yc, x1 - xc, y1 - yc, &slack);
    poly_clear(&q);
    return b2 < b ? b2 : b;
}

int fdiff_max_scale(double maxabs, double err, int w)
{
    double lim = ldexp(1, w - 1);
    const int none = -FDIFF_MAX_SHIFT - 1;
    if (!(maxabs >= 0) || !(err >= 0) || isinf(maxabs)) return none;
    if (maxabs == 0) return err < lim ? FDIFF_MAX_SHIFT : none;
    int e;
    frexp(lim / maxabs, &e);
    int s = e;                       /* 2^(e-1) <= lim/maxabs < 2^e */
    if (s > FDIFF_MAX_SHIFT) s = FDIFF_MAX_SHIFT;
    if (s < -FDIFF_MAX_SHIFT) s = -FDIFF_MAX_SHIFT;
    for (; s >= -FDIFF_MAX_SHIFT; s--)
        if ((ldexp(maxabs, s) + err) * (1 + 0x1p-50) < lim) return s;
    return none;
}
