/* scenefile.h — what a frame is of, as keys: a scene file (--scene-file
 * F.ini), the drawing commands' scene options, and the model's own
 * defaults, layered.  docs/geometry.md, "Scene files", is the reference.
 *
 * Keys (section, name, the option that sets it on the command line):
 *   [scene]        model (--scene)  variant (--variant)  tess (--tess)
 *                  size (--size)  up (--up)  background
 *   [camera]       view (--view)  orbit (--camera)  eye (--eye)  at (--at)
 *                  up_vector  fit (--fit)  projection (--ortho, --fov)
 *                  fov (--fov)  ortho_height
 *   [light]        angle (--light)  dir (--light-dir)  color  ambient
 *   [material]     preset (--material)  ambient  diffuse  specular
 *                  shininess  reflect
 *   [environment]  on  map (--envmap)  face_px face_nx face_py face_ny
 *                  face_pz face_nz
 * A scene file may also hold the machine configuration's sections
 * (config.h); those are read by config_resolve, and skipped here.
 *
 * Layers, lowest first: SCENEFILE_MODEL (the model's defaults, filled by
 * scene.c), SCENEFILE_FILE (the scene file), SCENEFILE_CLI (the command
 * line, wherever its options stand).  A key's value is the highest
 * layer's, except in three groups, which are taken whole from the highest
 * layer that sets any of their keys: the camera's placement (view, orbit,
 * eye, at), the light (angle, dir) and the material (all its keys).
 * Within one layer a group must be consistent (scenefile_check).
 *
 * Values are checked when set (scenefile_set) and kept as text, with
 * where they came from ("render: --fov" or "F.ini:4: camera.fov") for
 * messages.  Paths in a file layer (model, material preset, map) are
 * relative to the file's folder and stored joined to it.
 */
#ifndef SCENEFILE_H
#define SCENEFILE_H

#include <stdio.h>

enum scenefile_layer { SCENEFILE_MODEL, SCENEFILE_FILE, SCENEFILE_CLI, SCENEFILE_NLAYER };

#define SCENEFILE_KEYS(X)                                                        \
    X(MODEL, "scene", "model", "scene")                                          \
    X(VARIANT, "scene", "variant", "variant")                                    \
    X(TESS, "scene", "tess", "tess")                                             \
    X(SIZE, "scene", "size", "size")                                             \
    X(UP, "scene", "up", "up")                                                   \
    X(BACKGROUND, "scene", "background", NULL)                                   \
    X(VIEW, "camera", "view", "view")                                            \
    X(ORBIT, "camera", "orbit", "camera")                                        \
    X(EYE, "camera", "eye", "eye")                                               \
    X(AT, "camera", "at", "at")                                                  \
    X(UPVEC, "camera", "up_vector", NULL)                                        \
    X(FIT, "camera", "fit", "fit")                                               \
    X(PROJECTION, "camera", "projection", "ortho")                               \
    X(FOV, "camera", "fov", "fov")                                               \
    X(ORTHO_H, "camera", "ortho_height", NULL)                                   \
    X(LANGLE, "light", "angle", "light")                                         \
    X(LDIR, "light", "dir", "light-dir")                                         \
    X(LCOLOR, "light", "color", NULL)                                            \
    X(LAMBIENT, "light", "ambient", NULL)                                        \
    X(PRESET, "material", "preset", "material")                                  \
    X(MAMBIENT, "material", "ambient", NULL)                                     \
    X(MDIFFUSE, "material", "diffuse", NULL)                                     \
    X(MSPECULAR, "material", "specular", NULL)                                   \
    X(MSHININESS, "material", "shininess", NULL)                                 \
    X(MREFLECT, "material", "reflect", NULL)                                     \
    X(ENV_ON, "environment", "on", NULL)                                         \
    X(ENV_MAP, "environment", "map", "envmap")                                   \
    X(FACE_PX, "environment", "face_px", NULL)                                   \
    X(FACE_NX, "environment", "face_nx", NULL)                                   \
    X(FACE_PY, "environment", "face_py", NULL)                                   \
    X(FACE_NY, "environment", "face_ny", NULL)                                   \
    X(FACE_PZ, "environment", "face_pz", NULL)                                   \
    X(FACE_NZ, "environment", "face_nz", NULL)

#define SCENEFILE_K_ENUM(id, sec, name, opt) SCENEFILE_K_##id,
enum scenefile_key { SCENEFILE_KEYS(SCENEFILE_K_ENUM) SCENEFILE_NKEY };
#undef SCENEFILE_K_ENUM

typedef struct scenefile {
    char *val[SCENEFILE_NLAYER][SCENEFILE_NKEY];   /* NULL: not set */
    char *where[SCENEFILE_NLAYER][SCENEFILE_NKEY]; /* for messages */
    char *path;                                    /* the scene file, or NULL */
} scenefile;

void scenefile_init(scenefile *sf);
void scenefile_free(scenefile *sf);

/* The key [section] name, or -1. */
int scenefile_key(const char *section, const char *name);
/* 1 if section is one of the scene's own. */
int scenefile_is_section(const char *section);
const char *scenefile_key_section(int k);
const char *scenefile_key_name(int k);

/* Sets key k of layer from text v after checking it (a second value for
 * a key of one layer replaces the first).  where: "render: --fov" or
 * "F:L: camera.fov", named by any message.  base: the folder relative
 * paths are taken from, or NULL.  0, or 2 after one message. */
int scenefile_set(scenefile *sf, int layer, int k, const char *v, const char *where, const char *base);
/* The group of key k (SCENEFILE_G_*, or SCENEFILE_G_NONE). */
enum scenefile_group { SCENEFILE_G_NONE, SCENEFILE_G_PLACE, SCENEFILE_G_LIGHT, SCENEFILE_G_MATERIAL };
int scenefile_group(int k);
/* Reads a scene file into SCENEFILE_FILE (path kept in sf->path): unknown
 * sections and keys, a key given twice, a bad value are errors naming
 * FILE:LINE.  0, or 2 after one message. */
int scenefile_read(scenefile *sf, const char *path);
/* The groups of one layer are consistent: one camera placement (view, or
 * orbit [at], or eye [at]; at alone has nothing to aim from), one light
 * (angle or dir: the machine's lighting program takes one light), one
 * projection option on the command line (--fov or --ortho), and fit
 * without an explicit eye or orbit distance.  0, or 2 after one message. */
int scenefile_check(const scenefile *sf, int layer);

/* Copies the keys of the file and command-line layers of from into sf
 * (freshly initialised), with from's path.  0, or 2 after one message. */
int scenefile_copy(scenefile *sf, const scenefile *from);
/* The keys the file and command-line layers set, as "layer section.key =
 * value" lines (a sweep's identity), malloc'd; NULL if memory runs out. */
char *scenefile_given(const scenefile *sf);

/* The value in effect for key k under the layer rules above, or NULL;
 * its layer and where if those are not NULL. */
const char *scenefile_get(const scenefile *sf, int k, int *layer, const char **where);

/* Parsers of values that scenefile_set accepted (so they cannot fail):
 * up to n numbers separated by commas (the count found is returned), an
 * image size, an enumerated key's index. */
int scenefile_nums(const char *v, double *out, int n);
void scenefile_size(const char *v, int *w, int *h);
int scenefile_enum(int k, const char *v);
/* "headlight" or "az, el": 1 for the headlight (az = el = 0). */
int scenefile_angle(const char *v, double *az, double *el);
/* The map's six face files, malloc'd (the caller frees them): 0, or -1
 * when memory runs out. */
int scenefile_map(const char *v, char *face[6]);

/* The resolved scene s as a scene file (every key; numbers that read
 * back to the same doubles; a BPT model and map images as absolute
 * paths): scene_build on it gives the same scene, so the same frame. */
struct scene;
void scenefile_write(FILE *f, const struct scene *s);

/* The shortest decimal that reads back as exactly v (%.17g at most). */
void scenefile_num(char *buf, size_t n, double v);

#endif
