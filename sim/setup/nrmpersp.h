/* nrmpersp.h — the normal mode exact-persp: the patch's own normal at the
 * perspective-correct (u,v), as one polynomial per component in screen
 * pixel-index coordinates (X,Y), the same evaluator and cycles as exact.
 *
 * Over a triangle with vertex parameters (u_k, v_k) and view depths z_k,
 * perspective-correct interpolation is u = U/W, v = V/W with
 *     W = sum_k lam_k w_k,  U = sum_k lam_k w_k u_k,  V = sum_k lam_k w_k v_k,
 * lam_k the screen-affine barycentrics (nrmpoly_bary) and w_k = zmin/z_k
 * (any common positive factor of the w_k cancels; zmin = min z_k keeps
 * them in (0,1]; each w_k is the double nearest zmin/z_k, exact from
 * there on).  U, V, W are affine in (X,Y).  With N(u,v) =
 * sum_{a+b<=D} n_ab u^a v^b the surface's normal polynomial of total
 * degree D (9 for bicubic: the u^5 v^5 coefficient is c_33 x c_33 = 0),
 *     P_c(X,Y) = W^D N_c(U/W, V/W) = sum_{a+b<=D} n_ab U^a V^b W^(D-a-b)
 * is a polynomial of total degree <= D in (X,Y).  W > 0 in front of the
 * eye, so P has N's direction, and renormalization removes W^D: the
 * machine shades N at the perspective-correct (u,v) exactly as pnsim ref
 * --normals exact --persp-uv does, from different coefficients only. */
#ifndef NRMPERSP_H
#define NRMPERSP_H

#include "setup/poly.h"

/* w_k = zmin / z_k (z_k > 0). */
void nrmpersp_weights(const double z[3], double w[3]);
/* D: the highest total degree of the three components of Nuv. */
int nrmpersp_degree(const poly Nuv[3]);
/* out_c = P_c above, exact.  lam: nrmpoly_bary's weights of the caller's
 * vertices; uv[k], w[k] those vertices'. */
void nrmpersp_compose(const poly Nuv[3], const poly lam[3], const double uv[3][2], const double w[3], poly out[3]);
/* Largest |P_c| over the degree-16 barycentric lattice of the triangle
 * (for the block exponent), from N(u,v) in double at the lattice points'
 * perspective-correct (u,v): well conditioned, no screen polynomial. */
double nrmpersp_maxabs(const poly Nuv[3], const double uv[3][2], const double w[3]);

#endif
