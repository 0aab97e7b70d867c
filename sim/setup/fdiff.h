/* fdiff.h — exact conversion of a polynomial to the PEE's integer
 * forward-difference register image (the quantization rule of the hardware
 * interface), with its error bound and the range/guard-bit figures setup
 * needs to choose the scale S and the width W.
 *
 * Quantization rule (part of the hardware interface, docs/pee.md):
 *   P is an exact polynomial of total degree d <= 16 in region-local pixel
 *   coordinates (pixel (X,Y) at integer X, Y; 0,0 = the region's first
 *   pixel).  Its exact differences a[k][j] = dx^k dy^j P(0,0), k + j <= d,
 *   are scaled by 2^S and each rounded half up (RND):
 *       r[k][j] = floor(2^S a[k][j] + 1/2)
 *   then reduced mod 2^W (two's complement) into register pee_idx(k,j).
 *   Word order and meaning: pee.h.
 *
 * Error: the PEE then delivers V(X,Y) = sum r[k][j] C(X,k) C(Y,j) (mod 2^W)
 * exactly, and
 *       |V(X,Y) - 2^S P(X,Y)| <= 1/2 sum_{k,j inexact} C(X,k) C(Y,j)
 * (only registers the rounding changed contribute).  Over an R x R region
 * the worst case is at and, by Vandermonde's identity,
 *       1/2 sum_{k+j<=d} C(R-1,k) C(R-1,j) = 1/2 sum_{m<=d} C(2R-2, m):
 * the 2-D drift equals the 1-D drift over 2R-2 steps.
 */
#ifndef FDIFF_H
#define FDIFF_H

#include <gmp.h>
#include <stdint.h>
#include "pee.h"
#include "setup/poly.h"

#define FDIFF_MAX_SHIFT 4096   /* |S| limit */

typedef struct fdiff_img {
    int deg, nreg;                  /* nreg = PEE_NREG(deg) */
    int s, w;
    pee_i256 val[PEE_MAX_NREG];     /* r[k][j], exact */
    pn_u128 reg[PEE_MAX_NREG];      /* r[k][j] mod 2^W: the register words */
    uint8_t inexact[PEE_MAX_NREG];  /* 1 where rounding changed the value */
    double eps[PEE_MAX_NREG];       /* |r - 2^S a| <= 1/2, rounded up */
    double res[PEE_MAX_NREG];       /* r - 2^S a, signed (nearest double) */
    int bits;                       /* signed width the widest r[k][j] needs */
} fdiff_img;

/* Exact differences a[k][j] of P at (0,0), PEE_NREG(deg P) values into
 * initialised a[] (layout pee_idx). */
void fdiff_exact(mpq_t *a, const poly *p);
/* The exact differences of P at (0,0) as integer numerators over P's
 * denominator: the part of the image that depends on neither S nor W, so
 * one polynomial can be imaged at many scales and widths (sweeps). */
typedef struct fdiff_diffs {
    int deg, nreg;
    mpz_t den;
    mpz_t *a;      /* nreg numerators, layout pee_idx */
} fdiff_diffs;
/* 0, or -1 if memory runs out (d is then empty: clear is harmless). */
int fdiff_diffs_init(fdiff_diffs *d, const poly *p);
void fdiff_diffs_clear(fdiff_diffs *d);
/* fdiff_make from the differences: the same image, bit for bit. */
int fdiff_round(fdiff_img *im, const fdiff_diffs *d, int s, int w);
/* The register image of 2^S P for width W.  0, or -1 (W outside 1..128,
 * |S| > FDIFF_MAX_SHIFT, or a rounded difference outside the 256-bit range
 * [-2^255, 2^255): then S is far too large for any W-bit register). */
int fdiff_make(fdiff_img *im, const poly *p, int s, int w);
/* The image as a PEE expression. */
pee_expr fdiff_expr(const fdiff_img *im, const uint8_t *enable, int tag);

/* Error bound at pixel (x, y) >= 0: as a double, and exactly as twice the
 * bound (an integer). */
double fdiff_err_bound(const fdiff_img *im, int x, int y);
void   fdiff_err_bound2(mpz_t out, const fdiff_img *im, int x, int y);
/* Data-dependent bound sum eps[k][j] C(x,k) C(y,j) (rounded up): never above
 * fdiff_err_bound, and much tighter for smooth polynomials, whose high-order
 * differences are far below one unit and lose |2^S a| < 1/2, not 1/2. */
double fdiff_err_tight(const fdiff_img *im, int x, int y);
/* Worst case over an R x R region for any degree-d image: 1/2 sum_{m<=d}
 * C(2R-2, m). */
double fdiff_region_bound(int d, int r);
/* Guard bits g: the least g with that worst case below 2^g, i.e. the drift
 * stays under one unit of a stored LSB worth 2^g register units.  2-D (R x R
 * region) and 1-D (n steps of one variable, 1/2 sum_{k<=d} C(n,k)). */
int fdiff_guard_bits(int d, int r);
int fdiff_guard_bits_1d(int d, int n);

/* Safe upper bound on max |P(X,Y)| over integers x0 <= X <= x1,
 * y0 <= Y <= y1 (double Horner with a rigorous running error bound, redone
 * about the box centre when the power basis cancels; typically tight to
 * 1e-12 relative); 0 for an empty box, +inf if a coefficient overflows
 * double. */
double fdiff_maxabs(const poly *p, int x0, int y0, int x1, int y1);
/* Largest S (|S| <= FDIFF_MAX_SHIFT) with maxabs 2^S + err < 2^(W-1), so
 * every delivered value fits the signed W-bit range; -FDIFF_MAX_SHIFT - 1 if
 * none. */
int fdiff_max_scale(double maxabs, double err, int w);

/* pee_i256 <-> mpz. from: 0, or -1 if v is outside [-2^255, 2^255). */
void fdiff_i256_to_mpz(mpz_t out, pee_i256 v);
int  fdiff_i256_from_mpz(pee_i256 *out, const mpz_t v);

#endif
