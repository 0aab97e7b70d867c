/* ref.h — the double-precision reference renderer: the floating-point truth
 * the fixed-point machine is checked against.
 *
 * Per triangle, in mesh order: project (camera.h; a vertex behind the near
 * plane culls the triangle), set up exact coverage (raster.h; zero-area and
 * off-screen triangles cover nothing), then for every covered pixel a
 * depth test against a double z-buffer (smaller depth is nearer; a tie
 * keeps the earlier triangle).  Depth is interpolated with the
 * screen-affine barycentrics lambda_i = e_i / area2 of the snapped
 * vertices.  Shading is deferred: once per pixel, for the winning
 * triangle only (identical to shading every fragment, as only the winner
 * counts):
 *   (u,v)  sum lambda_i uv_i; with persp_uv the perspective-correct
 *          sum (lambda_i/z_i) uv_i / sum (lambda_i/z_i), z_i = view depth
 *   N      REF_LINEAR      normalize(sum lambda_i n_i), the vertex normals
 *                          (if that sum vanishes: the normal of the vertex
 *                          with the largest lambda)
 *          REF_EXACT       normalize(the surface's eval normal at (u,v)):
 *                          parametric normal interpolation, the machine's
 *                          "exact" mode
 *          REF_FLAT        the facet's plane normal (p1-p0) x (p2-p0) of
 *                          the winning triangle, in mesh order (if it
 *                          vanishes: the mean of its vertex normals)
 *          REF_TRUE        the surface itself, ray cast: the scene is
 *                          tessellated at g = true_tess (default 64) only
 *                          to start Newton (raycast.h) on the pixel
 *                          centre's ray from the winning triangle's
 *                          perspective-correct (u,v) (where the ray meets
 *                          the facet's plane), then from the distinct
 *                          winners of the 8 neighbouring pixels; the first
 *                          hit in the patch's domain and in front of the
 *                          near plane gives (u,v), the normal, the depth.
 *                          Tolerance: REF_TRUE_TOL times the mesh's
 *                          bounding-box diagonal, as a distance from the
 *                          ray.  A covered pixel with no hit keeps the
 *                          tessellation's exact shading (counted:
 *                          true_fallback); an uncovered pixel with a hit
 *                          is covered (true_added: the real silhouette)
 *   colour shade.h with the view's V
 * Curvature sign (optional): surface_curv_sign (surface.h) at the pixel's
 * (u,v): the sign of LN - M^2 (that of the Gaussian curvature K), 0 where
 * it is negligible against its scale and at degenerate points.
 *
 * Threads: the image is cut into strips of REF_STRIP rows, strip k goes to
 * thread k mod T, and every strip sees its triangles in mesh order, so the
 * image is bit-identical for any thread count.
 */
#ifndef REF_H
#define REF_H

#include "geom/camera.h"
#include "geom/mesh.h"
#include "geom/scene.h"
#include "geom/surface.h"

#define REF_STRIP 16
#define REF_TRUE_TESS 64
#define REF_MAX_THREADS 64
#define REF_TRUE_TOL 1e-12

typedef enum ref_mode { REF_LINEAR, REF_EXACT, REF_TRUE, REF_FLAT, REF_NMODES } ref_mode;

/* --normals names: "linear", "exact" (also accepted as "parametric", its
 * former name in pnsim ref), "true", "flat".  The same names as pnsim
 * render's where the modes are the same.  0, or -1 for an unknown name. */
int ref_parse_mode(const char *s, ref_mode *m);
const char *ref_mode_name(ref_mode m);

typedef struct ref_opts {
    int w, h;
    ref_mode normals;
    int persp_uv;
    int curvature;  /* fill ksign */
    int threads;    /* 1..REF_MAX_THREADS */
    int true_tess;  /* g of REF_TRUE; 0 means REF_TRUE_TESS */
    double box;     /* > 0: the environment's box as walls of half-size box
                       (envbox.h), in front of whatever they hide */
} ref_opts;

typedef struct ref_stats {
    long tris;          /* triangles in the mesh */
    long culled_near;   /* a vertex behind the near plane */
    long culled_range;  /* a vertex beyond raster.h's coordinate range */
    long empty;         /* zero area or outside the viewport */
    long drawn;         /* set up and rasterized */
    long frags;         /* (pixel, triangle) coverage pairs */
    long covered;       /* pixels covered at least once */
    /* REF_TRUE: pixels shaded from a Newton hit on a covered pixel, on a
     * pixel the tessellation left uncovered, from the tessellation
     * (no hit); roots refused for facing the ray the other way than the
     * facet Newton started from; Newton steps in all, most in one search */
    long true_hit, true_added, true_fallback, true_flip, true_iters;
    int true_iter_max;
} ref_stats;

/* ref_image.hit (REF_TRUE) */
enum { REF_HIT_NONE = 0, REF_HIT_NEWTON = 1, REF_HIT_ADDED = 2, REF_HIT_FALLBACK = 3 };

typedef struct ref_image {
    int w, h;              /* pixel (x,y) is element y*w + x */
    double *rgb;           /* 3 per pixel in [0,1]; background colour */
    unsigned char *rgb8;   /* 3 per pixel */
    unsigned char *alpha;  /* coverage 0/1 */
    double *n;             /* 3 per pixel, unit world normal; 0 background */
    double *uv;            /* 2 per pixel; 0 background */
    int *patch;            /* surface id (patch index in its file); -1 */
    int *tri;              /* winning mesh triangle; -1 */
    double *depth;         /* camera.h depth; +inf background */
    int *cover;            /* triangles covering the pixel (coverage only) */
    signed char *ksign;    /* with curvature: -1, 0, +1; 0 background */
    unsigned char *hit;    /* REF_TRUE: REF_HIT_*; else NULL */
    double view[3];        /* V, the unit direction toward the viewer */
    ref_stats st;
} ref_image;

/* Renders mesh m of scene s (REF_TRUE starts Newton from m).  Returns 0,
 * or 2 after printing one line (bad camera or light, out of memory). */
int ref_render_mesh(const scene *s, const mesh *m, const ref_opts *o, ref_image *out);

/* Tessellates s at g = tess (or true_tess for REF_TRUE) and renders it. */
int ref_render(const scene *s, int tess, const ref_opts *o, ref_image *out);

void ref_image_free(ref_image *img);

/* The image as compare.h's seven float channels per pixel, in its order
 * R G B N.X N.Y N.Z A (px holds 7 w h floats). */
void ref_image_channels(const ref_image *img, float *px);

/* Angle in degrees between the normals of a and b (same size) over the
 * pixels covered in both: mean, max and the pixel count.  Returns the
 * count, or -1 when the sizes differ. */
long ref_normal_error(const ref_image *a, const ref_image *b, double *mean, double *max);

#endif
