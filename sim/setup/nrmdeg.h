/* nrmdeg.h — the unnormalized normal of every surface type of the paper's
 * Table 1 as exact polynomials (poly.c), and their degrees: what `pnsim
 * table1` prints and tests/test_table1.c holds to an independent oracle.
 *
 * A surface is given homogeneously, H = (X, w) with X = w P (w = 1 for a
 * polynomial surface), each component a polynomial in (u,v) (triangles:
 * the barycentric (s,t), the third 1 - s - t).  Its normal:
 *   polynomial  N = Pu x Pv
 *   rational    M = w Xu x Xv - wv Xu x X - wu X x Xv  (= w^3 Pu x Pv, the
 *               least power of w that clears the denominators;
 *               docs/geometry.md section 5)
 */
#ifndef NRMDEG_H
#define NRMDEG_H

#include "setup/poly.h"

typedef enum nrmdeg_kind { NRMDEG_TRI, NRMDEG_RTRI, NRMDEG_PATCH, NRMDEG_RPATCH, NRMDEG_NKIND } nrmdeg_kind;

/* Control points of a Bezier surface of degree n (triangles) or n x m:
 * patch point (i,j) at i*(m+1) + j (bezier_patch's layout); triangle
 * point (i,j,k), i+j+k = n, weight of s^i t^j (1-s-t)^k, in the order
 * i = 0..n, j = 0..n-i.  Coordinates and weights exact
 * rationals; weights ignored for polynomial kinds. */
typedef struct nrmdeg_net {
    nrmdeg_kind kind;
    int n, m;                /* m = n for triangles */
    int npts;
    mpq_t (*p)[3];
    mpq_t *w;
} nrmdeg_net;

/* Allocates and zeroes a net's points; nrmdeg_net_clear frees them. */
void nrmdeg_net_init(nrmdeg_net *b, nrmdeg_kind kind, int n, int m);
void nrmdeg_net_clear(nrmdeg_net *b);

/* H = (X, w) of the net in the monomial basis, from Bernstein products
 * built with poly.c.  0, or -1 past POLY_MAX_DEG. */
int nrmdeg_homog(const nrmdeg_net *b, poly H[4]);

/* The normal of H (above); rational selects M.  0, or -1 past
 * POLY_MAX_DEG (rational patches with n + m > 6). */
int nrmdeg_normal(const poly H[4], int rational, poly N[3]);

/* The highest power of u (du), of v (dv) and the total degree (dt) with a
 * nonzero coefficient in any of the three components; -1 for zero. */
void nrmdeg_degrees(const poly N[3], int *du, int *dv, int *dt);

#endif
