/* surface.h — parametric surfaces S(u,v), (u,v) in [0,1]^2.
 *
 * A surface knows its position and derivatives and its normal.  The normal
 * n is the unnormalized Su x Sv; where that vanishes (a collapsed edge, as
 * at the teapot lid's apex, or a sphere's pole) eval returns the limit
 * direction instead, scaled to unit length, and sets degenerate = 1.  It is
 * never NaN or zero.
 */
#ifndef SURFACE_H
#define SURFACE_H

typedef struct surface_pt {
    double p[3];                 /* position */
    double su[3], sv[3];         /* first partials */
    double suu[3], suv[3], svv[3]; /* second partials */
    double n[3];                 /* Su x Sv, or the unit limit at a degenerate point */
    int degenerate;
} surface_pt;

/* A tensor Bezier patch of degree (du, dv), du, dv <= 7.  Control point
 * (i, j), i along u (0..du), j along v (0..dv), is cp[i*(dv+1) + j]. */
typedef struct bezier_patch {
    int du, dv;
    double cp[64][3];
} bezier_patch;

typedef enum surface_kind { SURFACE_BEZIER, SURFACE_BLOB, SURFACE_SQUARE } surface_kind;

typedef struct surface surface;
struct surface {
    surface_kind kind;
    int id;          /* the patch's 0-based index in its file (EXR "patch") */
    bezier_patch bez;   /* valid when kind == SURFACE_BEZIER */
    const void *par; /* kind-specific parameters (blob, square), static data */
    /* The shading surface: position, derivatives, normal. */
    void (*eval)(const surface *s, double u, double v, surface_pt *out);
    /* Vertex positions for tessellation; NULL means eval's p.  (The
     * square's bump-only variant shades a displaced normal on flat
     * geometry.) */
    void (*geom)(const surface *s, double u, double v, double p[3]);
    /* A model turned to z-up (scene.c, --up x|y): eval and geom wrap these
     * originals and rotate what they give; NULL otherwise. */
    void (*eval0)(const surface *s, double u, double v, surface_pt *out);
    void (*geom0)(const surface *s, double u, double v, double p[3]);
    int up;          /* the model's own up axis the wrappers turn: 'x' or 'y' */
};

/* Helpers (sim/geom/surface.c). */

/* n / |n| (n is never zero by the eval contract). */
void surface_unit_normal(const surface_pt *pt, double out[3]);
/* Gaussian curvature K = (LN - M^2) / (EG - F^2) from the first and second
 * partials (L = Suu.n^, M = Suv.n^, N = Svv.n^, E = Su.Su, F = Su.Sv,
 * G = Sv.Sv).  At a degenerate point (EG - F^2 = 0, the parameterization
 * is singular) K is not defined by the partials and 0 is returned. */
double surface_gauss_curv(const surface_pt *pt);
/* Sign of K: -1 hyperbolic, +1 elliptic, 0 where |LN - M^2| is below
 * 1e-10 of its scale |Suu||Svv| + |Suv|^2 (parabolic, or planar) and at
 * degenerate points. */
int surface_curv_sign(const surface_pt *pt);
/* The tessellation position: geom if set, else eval's p. */
void surface_position(const surface *s, double u, double v, double p[3]);

#endif
