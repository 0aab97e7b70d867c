/* shade.h — the lighting of BRIEF section 2 in double precision, written
 * as the sequence of steps a fixed-point shader mirrors one by one.
 *
 * Inputs per pixel: the unit shading normal N (world).  Per frame: the unit
 * light direction L (toward the light), the distant viewer's V (toward the
 * viewer, camera.h), H = normalize(L + V), colours from the scene.
 *
 *   1. nl   = N.L                 diff = max(nl, 0)
 *   2. nh   = N.H                 spec = max(nh, 0)^e     (pow; e = shininess)
 *   3. nv   = N.V                 R    = 2 nv N - V        (|R| = 1)
 *   4. env  = cube(R)             (below; 0 when the scene has no map)
 *   5. c_k  = amb_k mat.ambient_k
 *           + light_k (mat.diffuse_k diff + mat.specular_k spec)
 *           + mat.reflect_k env_k                 for k = R, G, B
 *   6. c_k  = min(max(c_k, 0), 1);   8-bit = floor(255 c_k + 1/2)
 * The specular term is not gated by N.L (as the formula says); the normal
 * is used as given (one-sided, never flipped toward the viewer).
 *
 * Cube map lookup (OpenGL's cube-map convention).  Faces in the scene's
 * order 0:+X 1:-X 2:+Y 3:-Y 4:+Z 5:-Z.  The major axis of R is x if
 * |Rx| >= |Ry| and |Rx| >= |Rz|, else y if |Ry| >= |Rz|, else z (ties go to
 * the earlier axis); the face is 2*axis + (R_axis < 0); ma = |R_axis|.
 *        face   sc    tc
 *         +X   -Rz   -Ry
 *         -X   +Rz   -Ry
 *         +Y   +Rx   +Rz
 *         -Y   +Rx   -Rz
 *         +Z   +Rx   -Ry
 *         -Z   -Rx   -Ry
 *   s = (sc/ma + 1)/2,  t = (tc/ma + 1)/2,  both in [0,1].
 * A procedural face is one colour (scene env.face).  An image face of
 * W x H texels is sampled nearest: column = min(floor(s W), W-1),
 * row = min(floor(t H), H-1), row 0 the image's top row.
 */
#ifndef SHADE_H
#define SHADE_H

#include "geom/scene.h"

typedef struct shade_ctx {
    double L[3], V[3], H[3];   /* unit */
    double amb[3];             /* ambient light times mat.ambient */
    double light[3];
    double kd[3], ks[3], kr[3];
    double shininess;
    int env_on;
    double face[6][3];         /* procedural colours */
    float *img[6];             /* face images (RGB float), or NULL */
    int iw[6], ih[6];
} shade_ctx;

/* Every intermediate of one pixel's shading (steps 1-6 above). */
typedef struct shade_terms {
    double nl, diff, nh, spec, nv;
    double R[3];
    int face;
    double s, t;
    double env[3];
    double rgb[3];             /* clamped to [0,1] */
} shade_terms;

/* Reads the scene's lighting and loads any environment images.  V is the
 * viewer direction.  Returns 0, or 2 after printing one line (a degenerate
 * light direction or L = -V, an unreadable face image). */
int shade_init(shade_ctx *c, const scene *s, const double V[3]);
void shade_free(shade_ctx *c);

/* Cube face (0..5) of direction R (nonzero) and its (s,t) in [0,1]. */
int shade_cube(const double R[3], double *s, double *t);
/* The inverse: a direction R (|R_axis| = 1) whose face is face and whose
 * (s,t) are s, t (the table above read backwards). */
void shade_cube_dir(int face, double s, double t, double R[3]);
/* Environment colour in direction R (zero when the map is off). */
void shade_env(const shade_ctx *c, const double R[3], double rgb[3]);
/* Shades unit normal N, keeping every intermediate. */
void shade_eval(const shade_ctx *c, const double N[3], shade_terms *o);
/* Shades unit normal N: clamped RGB in [0,1]. */
void shade_pixel(const shade_ctx *c, const double N[3], double rgb[3]);
/* floor(255 c + 1/2) after clamping c to [0,1]. */
unsigned char shade_to8(double c);

#endif
