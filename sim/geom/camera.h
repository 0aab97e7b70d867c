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
