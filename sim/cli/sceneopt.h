/* sceneopt.h — the options every drawing command (ref, render) shares:
 * --scene --tess --view --variant --size --envmap, parsed and applied one
 * way.  A command lists SCENEOPT_DEFS first in its opt_def table (indices
 * 0 .. SCENEOPT_N-1) and hands those indices to sceneopt_take. */
#ifndef SCENEOPT_H
#define SCENEOPT_H

#include "util/opt.h"
#include "geom/scene.h"

#define SCENEOPT_MAX_SIZE 8192
#define SCENEOPT_MAX_TESS 256

typedef struct scene_args {
    const char *scene, *view, *variant, *envmap;
    long tess; /* 0: the scene's default */
    int w, h;  /* 0: the scene's default */
} scene_args;

#define SCENEOPT_DEFS {"scene", 1}, {"tess", 1}, {"view", 1}, {"variant", 1}, {"size", 1}, {"envmap", 1}
enum { SCENEOPT_N = 6 };

/* Option k (< SCENEOPT_N) with value p->val: 0, or 2 after one message. */
int sceneopt_take(scene_args *a, int k, const optp *p);
/* Loads the scene, applies --envmap, fills in the defaults of a (size,
 * tessellation).  cmd names the command in messages.  0 or 2. */
int sceneopt_load(scene_args *a, const char *cmd, scene *s);
/* The normal mode a drawing command defaults to: exact when every surface
 * is a Bezier patch, else poly:4. */
const char *sceneopt_default_mode(const scene *s);

#endif
