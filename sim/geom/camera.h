/* camera.h — world to screen, shared by the reference renderer and the
 * machine's setup.
 *
 * Conventions
 *   Screen space: x right, y down, in pixels; the image is [0,W) x [0,H)
 *   and pixel (X,Y)'s centre is (X+0.5, Y+0.5) (see raster.h).
 *   View basis (orthonormal, right-handed world):
 *     f = normalize(at - eye)          forward, into the scene
 *     r = normalize(f x up)            screen right
 *     d = f x r                        screen down (world up maps to -y)
 *   For a world point P, q = P - eye and view depth z = q.f.
 *   Perspective:  x = W/2 + k (q.r)/z,  y = H/2 + k (q.d)/z,
 *                 k = (H/2) / tan(fovy/2)   (square pixels, fovy vertical)
 *   Orthographic: x = W/2 + s (q.r),    y = H/2 + s (q.d),   s = H/ortho_h
 *   Depth stored per vertex (smaller is nearer, affine in screen space over
 *   a planar triangle, so interpolating it with the screen barycentrics is
 *   exact):
 *     perspective   depth = 1 - zn/z   (0 at the near plane, -> 1 far away)
 *     orthographic  depth = z
 *   Near plane: zn = CAM_NEAR_FRAC * |at - eye|.  A vertex with z < zn is
 *   "behind the near plane"; triangles with such a vertex are culled whole
 *   and counted, never clipped (both camera kinds).
 *   Viewer: distant, V = -f for every pixel (unit, toward the viewer), in
 *   both camera kinds, as the machine's lighting assumes.
 */
#ifndef CAMERA_H
#define CAMERA_H

#include "geom/scene.h"

#define CAM_NEAR_FRAC 0.01

typedef struct camera_view {
    int ortho;
    int w, h;
    double eye[3];
    double f[3], r[3], d[3]; /* forward, right, down (unit) */
    double k;                /* perspective: pixels per unit of (q.r)/z */
    double s;                /* orthographic: pixels per world unit */
    double zn;               /* near plane distance */
    double V[3];             /* unit direction toward the (distant) viewer */
} camera_view;

typedef struct camera_pt {
    double x, y;   /* screen position, pixels */
    double depth;  /* as above; smaller is nearer */
    double z;      /* view depth q.f (perspective-correct weights use 1/z) */
    int behind;    /* 1 if z < zn */
} camera_pt;

/* Orbit: eye = at + dist (cos el cos az, cos el sin az, sin el), angles in
 * degrees, az from +x toward +y, el above the xy plane; up (0,0,1), or
 * where the view runs along z (|cos el| < 1e-6) the limit of the screen's
 * up as el tends there, (-sin el cos az, -sin el sin az, cos el).
 * Perspective with vertical field fovy; ortho_h = 2 dist tan(fovy/2). */
void camera_orbit(camera *c, const double at[3], double az, double el, double dist, double fovy);

/* Auto-framing.  Keeps the view direction (eye - at) and the up vector,
 * aims at target and sets the distance (perspective) or ortho_h
 * (orthographic) so that every point of pts projects within fill of the
 * half-width and half-height from the image centre and in front of the
 * near plane: for each point q = p - target, with a = q.r, b = q.d,
 * c = q.f, the distance D is the largest of k|a|/(fill W/2) - c,
 * k|b|/(fill H/2) - c and -c/(1 - CAM_NEAR_FRAC) (perspective; k as
 * below), the height the largest of H|a|/(fill W/2) and 2|b|/fill
 * (orthographic, the eye then at twice the points' largest distance from
 * target).  A model of one point gets distance or height 1.  0, or 2
 * after one message (eye at target, up along the view). */
#define CAMERA_FIT_FILL 0.8
int camera_fit(camera *c, const double target[3], const double (*pts)[3], long n, int w, int h, double fill);

/* The direction az degrees right of the line toward the viewer (V) and
 * el degrees above it (screen up, -d):
 *   cos el (cos az V + sin az r) - sin el d
 * az = el = 0 is V itself (a headlight). */
void camera_rel_dir(const camera_view *v, double az, double el, double out[3]);

/* Builds the view for a W x H image.  Returns 0, or 2 after printing one
 * line when the camera is unusable (eye == at, up parallel to the view
 * direction, fovy not in (0,180), ortho_h <= 0, size < 1). */
int camera_setup(camera_view *v, const camera *c, int w, int h);

/* Projects a world point. */
void camera_project(const camera_view *v, const double p[3], camera_pt *out);

/* The ray through screen point (x, y) in pixels, the inverse of
 * camera_project: every point o + t dir (t > 0) projects to (x, y).
 *   perspective   o = eye,  dir = normalize(f + a r + b d)
 *   orthographic  o = eye + a r + b d,  dir = f
 * with a = (x - W/2)/k, b = (y - H/2)/k (perspective; /s orthographic). */
void camera_ray(const camera_view *v, double x, double y, double o[3], double dir[3]);

#endif
