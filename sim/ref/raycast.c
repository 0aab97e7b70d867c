/* raycast.c — Newton on S(u,v) against a ray (raycast.h). */
#include "ref/raycast.h"
#include <math.h>

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* a, b completing the unit d to an orthonormal basis (the axis least
 * aligned with d seeds a, so the cross product is well conditioned). */
static void planes(const double d[3], double a[3], double b[3])
{
    double e[3] = {0, 0, 0};
    int k = fabs(d[0]) <= fabs(d[1]) ? (fabs(d[0]) <= fabs(d[2]) ? 0 : 2) : (fabs(d[1]) <= fabs(d[2]) ? 1 : 2);
    e[k] = 1;
    cross3(d, e, a);
    double l = sqrt(dot3(a, a));
    for (int i = 0; i < 3; i++) a[i] /= l;
    cross3(d, a, b);
}

int raycast_newton(const surface *sf, const double o[3], const double d[3], double u0, double v0, double tol,
                   raycast_hit *h)
{
    double a[3], b[3];
    planes(d, a, b);
    double u = u0, v = v0;
    h->iters = 0;
    for (;;) {
        surface_pt sp;
        sf->eval(sf, u, v, &sp);
        double r[3] = {sp.p[0] - o[0], sp.p[1] - o[1], sp.p[2] - o[2]};
        double f0 = dot3(r, a), f1 = dot3(r, b);
        h->u = u; h->v = v;
        h->t = dot3(r, d);
        h->resid = fmax(fabs(f0), fabs(f1));
        if (h->resid <= tol) break;
        if (h->iters == RAYCAST_MAX_ITER) return RAYCAST_NONE;
        double j00 = dot3(sp.su, a), j01 = dot3(sp.sv, a), j10 = dot3(sp.su, b), j11 = dot3(sp.sv, b);
        double det = j00 * j11 - j01 * j10;
        if (!(fabs(det) > 1e-14 * sqrt(dot3(sp.su, sp.su) * dot3(sp.sv, sp.sv)))) return RAYCAST_NONE;
        u -= (j11 * f0 - j01 * f1) / det;
        v -= (j00 * f1 - j10 * f0) / det;
        h->iters++;
        if (!(u >= -0.5 && u <= 1.5 && v >= -0.5 && v <= 1.5)) return RAYCAST_NONE;
    }
    if (u < -RAYCAST_DOMAIN_EPS || u > 1 + RAYCAST_DOMAIN_EPS || v < -RAYCAST_DOMAIN_EPS || v > 1 + RAYCAST_DOMAIN_EPS)
        return RAYCAST_OUTSIDE;
    h->u = u < 0 ? 0 : u > 1 ? 1 : u;
    h->v = v < 0 ? 0 : v > 1 ? 1 : v;
    return RAYCAST_HIT;
}
