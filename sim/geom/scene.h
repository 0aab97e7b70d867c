/* scene.h — what is drawn: surfaces, camera, light, material, environment
 * and the default image size.  Built-in scenes need no input file; any
 * scene is also a set of keys (scenefile.h) resolved by scene_build. */
#ifndef SCENE_H
#define SCENE_H

#include "geom/material.h"
#include "geom/mesh.h"
#include "geom/surface.h"

#define SCENE_MAX_SIZE 8192
#define SCENE_MAX_TESS 256

typedef struct camera {
    int ortho;          /* 0 perspective, 1 orthographic */
    double eye[3], at[3], up[3];
    double fovy_deg;    /* perspective: full vertical field of view */
    double ortho_h;     /* orthographic: world height of the view */
} camera;

typedef struct light {
    double dir[3];      /* unit vector toward the light (directional) */
    double stated[3];   /* the world direction dir was normalized from */
    double color[3];
} light;

/* The environment cube map: a procedural colour box, or six images given
 * in the order +X -X +Y -Y +Z -Z (world axes). */
typedef struct envmap {
    int enabled;
    double face[6][3];  /* procedural face colours, same order */
    char *image[6];     /* file names, or NULL for procedural */
} envmap;

typedef struct scene {
    char name[64];      /* as given: teapot, bpt:FILE (cut to fit) */
    char model[4200];   /* the model key as resolved (bpt: an absolute path) */
    char variant[16];   /* square's variant, or "" */
    char view[64];      /* the named view drawn, or "custom" */
    char material_name[64]; /* the preset or file the material came from */
    int up;             /* the model's up axis, 'x' 'y' or 'z' */
    int fitted;         /* the camera was placed by auto-framing */
    surface *surf;
    int nsurf;
    camera cam;
    light light;
    double ambient[3];  /* ambient light colour */
    material mat;
    envmap env;
    double background[3];
    int width, height;  /* default image size */
    int tess;           /* default tessellation (g or n) */
} scene;

/* 1 if name is a built-in model (teapot, teapot32, blob, square). */
int scene_builtin(const char *name);
const char *scene_builtin_names(void);

/* Builds the scene the keys of sf say (scenefile.h; its SCENEFILE_MODEL
 * layer is filled here with the model's own defaults, replacing what it
 * held).  Returns 0, or 2 after one message naming the option or
 * FILE:LINE at fault; on error *s is left zeroed (safe to scene_free).
 * docs/geometry.md gives every model's defaults and the rules. */
struct scenefile;
int scene_build(scene *s, struct scenefile *sf);

/* Loads a scene by name: "teapot", "teapot32", "blob", "square", "bpt:FILE".
 * view: NULL or a named view ("default", teapot: "spout").
 * variant: NULL or the square's "true|displace|bump|both" (NULL = true;
 * any variant for another scene is an error).
 * Returns 0, or 2 after printing one error line (unknown scene, view or
 * variant, unreadable or malformed file); on error *s is left zeroed (safe
 * to scene_free).  World space is z-up; every scene is 512 x 512 with
 * perspective camera, light, material and default tessellation as listed
 * in docs/geometry.md.  Surface i has id i (its index in the BPT file for
 * Bezier scenes).  The surfaces' par data is static: surfaces may be
 * copied and outlive the scene. */
int scene_load(scene *s, const char *name, const char *view, const char *variant);
void scene_free(scene *s);
/* "--envmap F1,F2,F3,F4,F5,F6": six face images in the order +X -X +Y -Y
 * +Z -Z replace the procedural box (and turn the environment on; only
 * materials with a reflect weight show it).  0, or 2 after one message. */
int scene_set_envmap(scene *s, const char *list);

/* Tessellates every surface into g x g quads (two triangles each),
 * 1 <= g <= 1024.  Surface k's vertex (i,j) is at (u,v) = (i/g, j/g), index
 * k(g+1)^2 + j(g+1) + i; quad (i,j) gives triangles (00,10,11), (00,11,01),
 * counter-clockwise seen from the normal's side; zero-area triangles at
 * collapsed edges are kept.  Border vertices that coincide within 1e-9 of
 * the bounding-box diagonal get bit-identical positions, so shared edges
 * are watertight.  Returns 0, or 2 after printing an error (out is then
 * zeroed; mesh_free on it is harmless). */
int mesh_tessellate(const scene *s, int g, mesh *out);

#endif
