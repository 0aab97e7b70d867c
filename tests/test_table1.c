/* Table 1 of the seed paper (degree of the normal functions), verified
 * exactly, and the project's exact normal polynomials held to it.  For
 * each surface type and degree up to 4: random control points (and
 * weights) with small rational values; the unnormalized normal
 *   polynomial surfaces:  N = Pu x Pv
 *   rational surfaces:    M = w^3 (Pu x Pv) = w Xu x Xv - wv Xu x X - wu X x Xv,
 *                         P = X / w
 * (w^3 is the smallest power of w that clears the denominators; the test
 * also shows w^2 does not).
 *
 * Two independent computations must agree exactly:
 *   - the oracle: the surface in the monomial basis from its Bernstein
 *     form, its normal evaluated in exact rationals (GMP mpq) on a lattice;
 *     the degree is where the lattice's forward differences vanish, in u
 *     and in v separately for patches, in total (a + b) for triangles.  The
 *     lattice has K+1 = 3n+2 points per axis, beyond every candidate
 *     degree, so the difference table is the exact Newton form.
 *   - the project: the same normal built by sim/setup/nrmdeg.c (what pnsim
 *     table1 prints) from the same control points: H from Bernstein
 *     products in poly.c (equal to the oracle's own monomial expansion),
 *     the normal by poly_diff, poly_mul, poly_sub; and for polynomial
 *     patches sim/setup/nrmpoly.c's nrmpoly_patch from the Bezier net of
 *     sim/geom/bezier.c; degrees read off the coefficients (nrmdeg_degrees),
 *     and equal to the oracle at every lattice point.  A polynomial patch's normal composed with (u,v)
 *     affine in screen space (nrmpoly_compose, as triangle setup does) has
 *     total degree 2n + 2m - 3: the degree-(2n+2m-2) part is c_nm x c_nm.
 * Rational patches of n + m > 6 exceed POLY_MAX_DEG (16) in poly.c and are
 * checked by the oracle alone (pnsim draws no rational surfaces).
 * Results and derivation: docs/geometry.md. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <gmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "geom/bezier.h"
#include "setup/nrmdeg.h"
#include "setup/nrmpoly.h"
#include "setup/poly.h"
#include "util/rng.h"
#include "tu.h"

#define MAXN 4
#define MAXK (3 * MAXN + 2)

/* A surface in the monomial basis: c[comp][a][b] multiplies u^a v^b
 * (s^a t^b for triangles); comp 0..2 = X (w P for rational), 3 = w. */
typedef struct qsurf {
    int tri, n, m, rational;
    mpq_t c[4][MAXN + 1][MAXN + 1];
} qsurf;

static long binom(int n, int k)
{
    if (k < 0 || k > n) return 0;
    long r = 1;
    for (int i = 1; i <= k; i++) r = r * (n - k + i) / i;
    return r;
}

static long fact(int n) { long r = 1; for (int i = 2; i <= n; i++) r *= i; return r; }

static void qs_init(qsurf *s, int tri, int n, int m, int rational)
{
    s->tri = tri; s->n = n; s->m = tri ? n : m; s->rational = rational;
    for (int c = 0; c < 4; c++)
        for (int a = 0; a <= MAXN; a++)
            for (int b = 0; b <= MAXN; b++) mpq_init(s->c[c][a][b]);
}

static void qs_clear(qsurf *s)
{
    for (int c = 0; c < 4; c++)
        for (int a = 0; a <= MAXN; a++)
            for (int b = 0; b <= MAXN; b++) mpq_clear(s->c[c][a][b]);
}

/* A small random rational: numerator -8..8, denominator 1..dmax (or a
 * power of two up to 8 when dyadic, so that doubles hold it exactly). */
static void rand_q(rng *r, mpq_t x, int dyadic, int positive)
{
    long num = positive ? 1 + (long)rng_below(r, 4) : (long)rng_below(r, 17) - 8;
    unsigned long den = dyadic ? 1ul << rng_below(r, 4) : 1 + rng_below(r, 5);
    mpq_set_si(x, num, den);
    mpq_canonicalize(x);
}

/* Random control points H = (w P, w), expanded to monomials. */
static void qs_random(qsurf *s, rng *r, int dyadic, mpq_t (*cp)[3], mpq_t *wout)
{
    mpq_t P[3], w, t;
    for (int c = 0; c < 3; c++) mpq_init(P[c]);
    mpq_init(w); mpq_init(t);
    int n = s->n, m = s->m, idx = 0;
    for (int i = 0; i <= n; i++)
        for (int j = 0; j <= (s->tri ? n - i : m); j++, idx++) {
            for (int c = 0; c < 3; c++) rand_q(r, P[c], dyadic, 0);
            if (cp)
                for (int c = 0; c < 3; c++) mpq_set(cp[idx][c], P[c]);
            if (s->rational) rand_q(r, w, 0, 1);
            else mpq_set_ui(w, 1, 1);
            if (wout) mpq_set(wout[idx], w);
            /* basis coefficients of this control point */
            if (!s->tri) {
                for (int a = i; a <= n; a++)
                    for (int b = j; b <= m; b++) {
                        long k = binom(n, i) * binom(n - i, a - i) * binom(m, j) * binom(m - j, b - j);
                        if ((a - i + b - j) & 1) k = -k;
                        for (int c = 0; c < 4; c++) {
                            mpq_set_si(t, k, 1);
                            if (c < 3) { mpq_mul(t, t, P[c]); }
                            mpq_mul(t, t, w);
                            mpq_add(s->c[c][a][b], s->c[c][a][b], t);
                        }
                    }
            } else {
                int k3 = n - i - j;
                long mult = fact(n) / (fact(i) * fact(j) * fact(k3));
                for (int p = 0; p <= k3; p++)
                    for (int q = 0; p + q <= k3; q++) {
                        long k = mult * fact(k3) / (fact(p) * fact(q) * fact(k3 - p - q));
                        if ((p + q) & 1) k = -k;
                        for (int c = 0; c < 4; c++) {
                            mpq_set_si(t, k, 1);
                            if (c < 3) mpq_mul(t, t, P[c]);
                            mpq_mul(t, t, w);
                            mpq_add(s->c[c][i + p][j + q], s->c[c][i + p][j + q], t);
                        }
                    }
            }
        }
    for (int c = 0; c < 3; c++) mpq_clear(P[c]);
    mpq_clear(w); mpq_clear(t);
}

static void cross_q(mpq_t o[3], mpq_t a[3], mpq_t b[3])
{
    mpq_t x, y;
    mpq_init(x); mpq_init(y);
    for (int c = 0; c < 3; c++) {
        int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
        mpq_mul(x, a[c1], b[c2]);
        mpq_mul(y, a[c2], b[c1]);
        mpq_sub(o[c], x, y);
    }
    mpq_clear(x); mpq_clear(y);
}

/* The normal at (u,v): Pu x Pv times w^wpow (polynomial: wpow ignored). */
static void qs_normal(const qsurf *s, const mpq_t u, const mpq_t v, int wpow, mpq_t out[3])
{
    mpq_t up[MAXN + 1], vp[MAXN + 1], H[4], Hu[4], Hv[4], t, Pu[3], Pv[3], w2;
    for (int a = 0; a <= MAXN; a++) { mpq_init(up[a]); mpq_init(vp[a]); }
    for (int c = 0; c < 4; c++) { mpq_init(H[c]); mpq_init(Hu[c]); mpq_init(Hv[c]); }
    for (int c = 0; c < 3; c++) { mpq_init(Pu[c]); mpq_init(Pv[c]); }
    mpq_init(t); mpq_init(w2);
    mpq_set_ui(up[0], 1, 1); mpq_set_ui(vp[0], 1, 1);
    for (int a = 1; a <= MAXN; a++) { mpq_mul(up[a], up[a - 1], u); mpq_mul(vp[a], vp[a - 1], v); }
    int da = s->n, db = s->m;
    for (int c = 0; c < 4; c++)
        for (int a = 0; a <= da; a++)
            for (int b = 0; b <= db; b++) {
                const mpq_t *k = &s->c[c][a][b];
                if (!mpq_sgn(*k)) continue;
                mpq_mul(t, *k, up[a]); mpq_mul(t, t, vp[b]); mpq_add(H[c], H[c], t);
                if (a) { mpq_mul(t, *k, up[a - 1]); mpq_mul(t, t, vp[b]); mpq_set_si(w2, a, 1); mpq_mul(t, t, w2); mpq_add(Hu[c], Hu[c], t); }
                if (b) { mpq_mul(t, *k, up[a]); mpq_mul(t, t, vp[b - 1]); mpq_set_si(w2, b, 1); mpq_mul(t, t, w2); mpq_add(Hv[c], Hv[c], t); }
            }
    if (!s->rational) {
        cross_q(out, Hu, Hv);
    } else {
        /* quotient rule: Pu = (Xu w - X wu) / w^2 */
        mpq_mul(w2, H[3], H[3]);
        for (int c = 0; c < 3; c++) {
            mpq_mul(Pu[c], Hu[c], H[3]); mpq_mul(t, H[c], Hu[3]); mpq_sub(Pu[c], Pu[c], t); mpq_div(Pu[c], Pu[c], w2);
            mpq_mul(Pv[c], Hv[c], H[3]); mpq_mul(t, H[c], Hv[3]); mpq_sub(Pv[c], Pv[c], t); mpq_div(Pv[c], Pv[c], w2);
        }
        cross_q(out, Pu, Pv);
        for (int p = 0; p < wpow; p++)
            for (int c = 0; c < 3; c++) mpq_mul(out[c], out[c], H[3]);
    }
    for (int a = 0; a <= MAXN; a++) { mpq_clear(up[a]); mpq_clear(vp[a]); }
    for (int c = 0; c < 4; c++) { mpq_clear(H[c]); mpq_clear(Hu[c]); mpq_clear(Hv[c]); }
    for (int c = 0; c < 3; c++) { mpq_clear(Pu[c]); mpq_clear(Pv[c]); }
    mpq_clear(t); mpq_clear(w2);
}

/* Forward-difference table D[a][b] = du^a dv^b N(u0, v0) on the lattice
 * (u0 + a h, v0 + b h), a, b <= K (a + b <= K for triangles).  Returns
 * the degree found: *du, *dv the largest a (b) with a nonzero D[a][.]
 * (D[.][b]), *dt the largest nonzero a + b. */
static mpq_t T[MAXK + 1][MAXK + 1][3];

static void lattice_degree(const qsurf *s, int K, int wpow, int line, int *du, int *dv, int *dt)
{
    mpq_t u, v, h, x;
    mpq_init(u); mpq_init(v); mpq_init(h); mpq_init(x);
    mpq_set_ui(h, 1, 11);
    /* line: only the row b = 0 (u-differences at v0) */
    int KB = line ? 0 : K;
    for (int a = 0; a <= K; a++)
        for (int b = 0; b <= (s->tri ? K - a : KB); b++) {
            mpq_set_si(x, a, 1); mpq_mul(x, x, h); mpq_set_ui(u, 1, 7); mpq_add(u, u, x);
            mpq_set_si(x, b, 1); mpq_mul(x, x, h); mpq_set_ui(v, 2, 9); mpq_add(v, v, x);
            qs_normal(s, u, v, wpow, T[a][b]);
        }
    /* differences along u within each column, then along v */
    for (int b = 0; b <= KB; b++) {
        int top = s->tri ? K - b : K;
        for (int o = 1; o <= top; o++)
            for (int a = top; a >= o; a--)
                for (int c = 0; c < 3; c++) mpq_sub(T[a][b][c], T[a][b][c], T[a - 1][b][c]);
    }
    for (int a = 0; a <= K; a++) {
        int top = s->tri ? K - a : KB;
        for (int o = 1; o <= top; o++)
            for (int b = top; b >= o; b--)
                for (int c = 0; c < 3; c++) mpq_sub(T[a][b][c], T[a][b][c], T[a][b - 1][c]);
    }
    *du = *dv = *dt = -1;
    for (int a = 0; a <= K; a++)
        for (int b = 0; b <= (s->tri ? K - a : KB); b++) {
            int nz = mpq_sgn(T[a][b][0]) || mpq_sgn(T[a][b][1]) || mpq_sgn(T[a][b][2]);
            if (!nz) continue;
            if (a > *du) *du = a;
            if (b > *dv) *dv = b;
            if (a + b > *dt) *dt = a + b;
        }
    mpq_clear(u); mpq_clear(v); mpq_clear(h); mpq_clear(x);
}

static void t_init(void)
{
    for (int a = 0; a <= MAXK; a++)
        for (int b = 0; b <= MAXK; b++)
            for (int c = 0; c < 3; c++) mpq_init(T[a][b][c]);
}

static void t_clear(void)
{
    for (int a = 0; a <= MAXK; a++)
        for (int b = 0; b <= MAXK; b++)
            for (int c = 0; c < 3; c++) mpq_clear(T[a][b][c]);
}

/* w^2 (Pu x Pv) is not a polynomial: along u it has no vanishing
 * difference up to order K + 1 (a polynomial quotient would have degree
 * <= 3n - 1 < K + 1). */
static int w2_is_not_polynomial(const qsurf *s, int K)
{
    qsurf line = *s; /* shallow copy, read only */
    line.tri = 0;
    int du, dv, dt;
    lattice_degree(&line, K + 1, 2, 1, &du, &dv, &dt);
    return du == K + 1;
}

/* ---- the project's side: nrmdeg.c (poly.c) and nrmpoly.c ------------------ */

static void polys_init(poly *p, int n)
{
    for (int i = 0; i < n; i++) poly_init(&p[i]);
}

static void polys_clear(poly *p, int n)
{
    for (int i = 0; i < n; i++) poly_clear(&p[i]);
}

/* The normal of s with the project's code: nrmdeg_homog builds H from the
 * control points cp (and weights) through poly.c's Bernstein products,
 * which must equal the oracle's own monomial expansion; nrmdeg_normal
 * gives Pu x Pv or w Xu x Xv - wv Xu x X - wu X x Xv (= w^3 Pu x Pv).
 * 0, or -1 past POLY_MAX_DEG. */
static int project_normal(const qsurf *s, mpq_t (*cp)[3], mpq_t *w, poly N[3])
{
    static const nrmdeg_kind kinds[2][2] = {{NRMDEG_PATCH, NRMDEG_RPATCH}, {NRMDEG_TRI, NRMDEG_RTRI}};
    nrmdeg_net b;
    nrmdeg_net_init(&b, kinds[s->tri][s->rational], s->n, s->m);
    for (int i = 0; i < b.npts; i++) {
        for (int c = 0; c < 3; c++) mpq_set(b.p[i][c], cp[i][c]);
        if (s->rational) mpq_set(b.w[i], w[i]);
    }
    poly H[4];
    polys_init(H, 4);
    int rc = nrmdeg_homog(&b, H);
    for (int c = 0; c < 4 && !rc; c++)
        for (int a = 0; a <= s->n; a++)
            for (int e = 0; e <= s->m; e++) {
                mpq_t q;
                mpq_init(q);
                poly_get_coef_q(q, &H[c], a, e);
                TU_CHECK(mpq_equal(q, s->c[c][a][e]), "nrmdeg_homog differs from the monomial expansion");
                mpq_clear(q);
            }
    if (!rc) rc = nrmdeg_normal(H, s->rational, N);
    polys_clear(H, 4);
    nrmdeg_net_clear(&b);
    return rc;
}

/* The project's N against the oracle at the lattice points of
 * lattice_degree (a + b <= K for triangles): exactly equal. */
static int equals_oracle(const qsurf *s, const poly N[3], int K)
{
    mpq_t u, v, h, x, want[3], got;
    mpq_inits(u, v, h, x, got, NULL);
    for (int c = 0; c < 3; c++) mpq_init(want[c]);
    mpq_set_ui(h, 1, 11);
    int ok = 1;
    for (int a = 0; a <= K && ok; a++)
        for (int b = 0; b <= (s->tri ? K - a : K) && ok; b++) {
            mpq_set_si(x, a, 1); mpq_mul(x, x, h); mpq_set_ui(u, 1, 7); mpq_add(u, u, x);
            mpq_set_si(x, b, 1); mpq_mul(x, x, h); mpq_set_ui(v, 2, 9); mpq_add(v, v, x);
            qs_normal(s, u, v, 3, want);
            for (int c = 0; c < 3; c++) {
                poly_eval_q(got, &N[c], u, v);
                ok &= mpq_equal(got, want[c]) != 0;
            }
        }
    mpq_clears(u, v, h, x, got, NULL);
    for (int c = 0; c < 3; c++) mpq_clear(want[c]);
    return ok;
}

/* A random affine (u,v) = A (X,Y) + t with small dyadic entries. */
static void random_affine(rng *r, poly *u, poly *v)
{
    poly *p[2] = {u, v};
    for (int k = 0; k < 2; k++) {
        poly_zero(p[k]);
        for (int i = 0; i < 3; i++) {
            long num = 1 + (long)rng_below(r, 7);
            poly_set_coef_si(p[k], i == 0, i == 1, rng_below(r, 2) ? num : -num);
        }
    }
}

static const int TRIALS = 2;

static void test_triangles(void **st)
{
    (void)st;
    rng r;
    rng_seed(&r, 31);
    t_init();
    poly N[3];
    polys_init(N, 3);
    mpq_t cp[(MAXN + 1) * (MAXN + 1)][3], w[(MAXN + 1) * (MAXN + 1)];
    for (int i = 0; i < (MAXN + 1) * (MAXN + 1); i++) {
        mpq_init(w[i]);
        for (int c = 0; c < 3; c++) mpq_init(cp[i][c]);
    }
    for (int rat = 0; rat <= 1; rat++)
        for (int n = 1; n <= MAXN; n++)
            for (int trial = 0; trial < TRIALS; trial++) {
                const char *kind = rat ? "rational" : "polynomial";
                qsurf s;
                qs_init(&s, 1, n, n, rat);
                qs_random(&s, &r, 0, cp, w);
                int K = 3 * n + 1, du, dv, dt, pu, pv, pt;
                lattice_degree(&s, K, 3, 0, &du, &dv, &dt);
                int want = rat ? 3 * n - 3 : 2 * n - 2, printed = rat ? 2 * n - 1 : 2 * n - 2;
                print_message("%s Bezier triangle, n = %d: normal total degree %d (printed %d)\n", kind, n, dt,
                              printed);
                TU_CHECK(dt == want, "%s triangle n=%d: degree %d, want %d", kind, n, dt, want);
                TU_CHECK(project_normal(&s, cp, w, N) == 0, "%s triangle n=%d: poly.c refused the normal", kind, n);
                nrmdeg_degrees(N, &pu, &pv, &pt);
                TU_CHECK(pt == want, "%s triangle n=%d: poly.c degree %d, want %d",
                         kind, n, pt, want);
                TU_CHECK(equals_oracle(&s, N, K), "%s triangle n=%d: poly.c normal differs from the oracle", kind, n);
                if (rat && n >= 2) TU_CHECK(w2_is_not_polynomial(&s, K), "w^2 (Pu x Pv) looks polynomial, n=%d", n);
                qs_clear(&s);
            }
    for (int i = 0; i < (MAXN + 1) * (MAXN + 1); i++) {
        mpq_clear(w[i]);
        for (int c = 0; c < 3; c++) mpq_clear(cp[i][c]);
    }
    polys_clear(N, 3);
    t_clear();
}

/* A polynomial patch through the project's path: bezier.c's normal net
 * to nrmpoly_patch's monomials, equal to poly.c's Pu x Pv; composed with
 * an affine (u,v) its total degree is 2n + 2m - 3. */
static void check_nrmpoly(const qsurf *s, mpq_t (*cp)[3], const poly N[3], rng *r)
{
    int n = s->n, m = s->m;
    bezier_patch p;
    memset(&p, 0, sizeof p);
    p.du = n; p.dv = m;
    for (int i = 0; i < (n + 1) * (m + 1); i++)
        for (int c = 0; c < 3; c++) p.cp[i][c] = mpq_get_d(cp[i][c]); /* dyadic: exact */
    poly B[3], X[3], uv[2];
    polys_init(B, 3); polys_init(X, 3); polys_init(uv, 2);
    TU_CHECK(nrmpoly_patch(&p, B) == 0, "nrmpoly_patch %dx%d refused", n, m);
    for (int c = 0; c < 3; c++) TU_CHECK(poly_equal(&B[c], &N[c]), "nrmpoly_patch %dx%d != Pu x Pv", n, m);
    random_affine(r, &uv[0], &uv[1]);
    nrmpoly_compose(B, &uv[0], &uv[1], X);
    int dt = -1;
    for (int c = 0; c < 3; c++) dt = poly_degree(&X[c]) > dt ? poly_degree(&X[c]) : dt;
    TU_CHECK(dt == 2 * n + 2 * m - 3, "%dx%d patch in screen space: total degree %d, want %d", n, m, dt,
             2 * n + 2 * m - 3);
    polys_clear(B, 3); polys_clear(X, 3); polys_clear(uv, 2);
}

static void test_patches(void **st)
{
    (void)st;
    rng r;
    rng_seed(&r, 32);
    t_init();
    poly N[3];
    polys_init(N, 3);
    mpq_t cp[(MAXN + 1) * (MAXN + 1)][3], w[(MAXN + 1) * (MAXN + 1)];
    for (int i = 0; i < (MAXN + 1) * (MAXN + 1); i++) {
        mpq_init(w[i]);
        for (int c = 0; c < 3; c++) mpq_init(cp[i][c]);
    }
    for (int rat = 0; rat <= 1; rat++)
        for (int n = 1; n <= MAXN; n++)
            for (int m = 1; m <= MAXN; m++)
                for (int trial = 0; trial < (n + m <= 5 ? TRIALS : 1); trial++) {
                    const char *kind = rat ? "rational" : "polynomial";
                    qsurf s;
                    qs_init(&s, 0, n, m, rat);
                    qs_random(&s, &r, !rat, cp, w);
                    int K = 3 * (n > m ? n : m) + 1, du, dv, dt, pu, pv, pt;
                    lattice_degree(&s, K, 3, 0, &du, &dv, &dt);
                    int wu = rat ? 3 * n - 2 : 2 * n - 1, wv = rat ? 3 * m - 2 : 2 * m - 1;
                    int ru = rat ? 3 * n - 1 : 3 * n - 2, rv = rat ? 3 * m - 1 : 3 * m - 2;
                    if (trial == 0)
                        print_message("%s Bezier patch, %d x %d: normal degree %d x %d (printed %d x %d)\n", kind, n,
                                      m, du, dv, ru, rv);
                    TU_CHECK(du == wu && dv == wv, "%s patch %dx%d: degree %dx%d, want %dx%d", kind, n, m, du, dv,
                             wu, wv);
                    if (!rat || n + m <= 6) {
                        TU_CHECK(project_normal(&s, cp, w, N) == 0, "%s patch %dx%d: poly.c refused the normal", kind,
                                 n, m);
                        nrmdeg_degrees(N, &pu, &pv, &pt);
                        TU_CHECK(pu == wu && pv == wv, "%s patch %dx%d: poly.c degree %dx%d, want %dx%d", kind, n, m,
                                 pu, pv, wu, wv);
                        TU_CHECK(equals_oracle(&s, N, K), "%s patch %dx%d: poly.c normal differs from the oracle",
                                 kind, n, m);
                        if (!rat) check_nrmpoly(&s, cp, N, &r);
                    }
                    if (rat && n >= 2 && trial == 0)
                        TU_CHECK(w2_is_not_polynomial(&s, K), "w^2 (Pu x Pv) looks polynomial, %dx%d", n, m);
                    qs_clear(&s);
                }
    for (int i = 0; i < (MAXN + 1) * (MAXN + 1); i++) {
        mpq_clear(w[i]);
        for (int c = 0; c < 3; c++) mpq_clear(cp[i][c]);
    }
    polys_clear(N, 3);
    t_clear();
}

/* bezier_normal_patch_q (sim/geom/bezier.c) is exactly Pu x Pv: its net, evaluated
 * in exact Bernstein form, equals the independent monomial evaluation. */
static void bern_q(int n, const mpq_t t, mpq_t *b)
{
    mpq_t one_t, x;
    mpq_init(one_t); mpq_init(x);
    mpq_set_ui(one_t, 1, 1);
    mpq_sub(one_t, one_t, t);
    for (int i = 0; i <= n; i++) {
        mpq_set_si(b[i], binom(n, i), 1);
        for (int k = 0; k < i; k++) mpq_mul(b[i], b[i], t);
        for (int k = 0; k < n - i; k++) mpq_mul(b[i], b[i], one_t);
    }
    mpq_clear(one_t); mpq_clear(x);
}

static void test_normal_net_exact(void **st)
{
    (void)st;
    rng r;
    rng_seed(&r, 33);
    for (int n = 1; n <= MAXN; n++)
        for (int m = 1; m <= MAXN; m++) {
            qsurf s;
            qs_init(&s, 0, n, m, 0);
            mpq_t cp[(MAXN + 1) * (MAXN + 1)][3];
            for (int i = 0; i < (n + 1) * (m + 1); i++)
                for (int c = 0; c < 3; c++) mpq_init(cp[i][c]);
            qs_random(&s, &r, 1, cp, NULL);
            bezier_patch p;
            memset(&p, 0, sizeof p);
            p.du = n; p.dv = m;
            for (int i = 0; i < (n + 1) * (m + 1); i++)
                for (int c = 0; c < 3; c++) p.cp[i][c] = mpq_get_d(cp[i][c]); /* dyadic: exact */
            int cnt = 4 * n * m;
            mpq_t (*net)[3] = malloc(sizeof(mpq_t[3]) * (size_t)cnt);
            for (int i = 0; i < cnt; i++)
                for (int c = 0; c < 3; c++) mpq_init(net[i][c]);
            bezier_normal_patch_q(&p, net);
            mpq_t u, v, bu[2 * MAXN], bv[2 * MAXN], want[3], got[3], x;
            mpq_init(u); mpq_init(v); mpq_init(x);
            for (int k = 0; k < 2 * MAXN; k++) { mpq_init(bu[k]); mpq_init(bv[k]); }
            for (int c = 0; c < 3; c++) { mpq_init(want[c]); mpq_init(got[c]); }
            for (int a = 0; a < 6; a++)
                for (int b = 0; b < 6; b++) {
                    mpq_set_si(u, 2 * a - 1, 7);
                    mpq_set_si(v, 3 * b + 1, 13);
                    mpq_canonicalize(u);
                    mpq_canonicalize(v);
                    qs_normal(&s, u, v, 0, want);
                    bern_q(2 * n - 1, u, bu);
                    bern_q(2 * m - 1, v, bv);
                    for (int c = 0; c < 3; c++) {
                        mpq_set_ui(got[c], 0, 1);
                        for (int I = 0; I < 2 * n; I++)
                            for (int J = 0; J < 2 * m; J++) {
                                mpq_mul(x, bu[I], bv[J]);
                                mpq_mul(x, x, net[I * 2 * m + J][c]);
                                mpq_add(got[c], got[c], x);
                            }
                        TU_CHECK(mpq_equal(got[c], want[c]), "normal net %dx%d not exact at (%d,%d)", n, m, a, b);
                    }
                }
            mpq_clear(u); mpq_clear(v); mpq_clear(x);
            for (int k = 0; k < 2 * MAXN; k++) { mpq_clear(bu[k]); mpq_clear(bv[k]); }
            for (int c = 0; c < 3; c++) { mpq_clear(want[c]); mpq_clear(got[c]); }
            for (int i = 0; i < cnt; i++)
                for (int c = 0; c < 3; c++) mpq_clear(net[i][c]);
            free(net);
            for (int i = 0; i < (n + 1) * (m + 1); i++)
                for (int c = 0; c < 3; c++) mpq_clear(cp[i][c]);
            qs_clear(&s);
        }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_triangles),
        cmocka_unit_test(test_patches),
        cmocka_unit_test(test_normal_net_exact),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
