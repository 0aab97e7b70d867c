/* raycast.h — a ray against a parametric surface itself (ref --normals
 * true): Newton's method on S(u,v) from a starting (u,v), after Kajiya's
 * two-plane formulation.
 *
 * The ray o + t d (d unit) is the intersection of two planes through o
 * with unit normals a, b (a, b, d orthonormal).  A point S(u,v) lies on
 * the ray iff
 *     F(u,v) = ((S - o).a, (S - o).b) = (0, 0)
 * and Newton's step solves J delta = -F with J = [Su.a Sv.a; Su.b Sv.b].
 *
 * Convergence: the iterate (u,v) is a hit when |F|_inf <= tol (a world
 * distance from the ray, which the caller scales to the scene), within
 * RAYCAST_MAX_ITER steps.  It is a failure (RAYCAST_NONE) when J is
 * singular (|det J| <= 1e-14 |Su||Sv|: the ray is tangent, or a
 * degenerate point), when an iterate leaves [-0.5, 1.5]^2, or when the
 * steps run out.  A hit is in the domain when u and v lie within
 * RAYCAST_DOMAIN_EPS of [0,1] (then clamped to it); else it belongs to a
 * neighbouring patch and is RAYCAST_OUTSIDE.  t = (S - o).d.
 */
#ifndef RAYCAST_H
#define RAYCAST_H

#include "geom/surface.h"

#define RAYCAST_MAX_ITER 30
#define RAYCAST_DOMAIN_EPS 1e-9

enum { RAYCAST_HIT = 0, RAYCAST_OUTSIDE = 1, RAYCAST_NONE = 2 };

typedef struct raycast_hit {
    double u, v;   /* clamped to [0,1] for a hit */
    double t;      /* ray parameter of S(u,v) */
    double resid;  /* |F|_inf at the last iterate */
    int iters;     /* Newton steps taken */
} raycast_hit;

/* Newton from (u0, v0) on sf's shading surface (eval) for the ray
 * (o, d); d unit.  Returns RAYCAST_HIT, RAYCAST_OUTSIDE or RAYCAST_NONE
 * and fills *h (u, v unclamped unless a hit). */
int raycast_newton(const surface *sf, const double o[3], const double d[3], double u0, double v0, double tol,
                   raycast_hit *h);

#endif
