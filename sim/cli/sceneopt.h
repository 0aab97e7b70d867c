/* sceneopt.h — the options every drawing command (ref, render) shares:
 * what is drawn and how it is seen, parsed and applied one way, and the
 * frame's provenance written beside it.  A command lists SCENEOPT_DEFS
 * first in its opt_def table (indices 0 .. SCENEOPT_N-1) and hands those
 * indices to sceneopt_take.
 *
 * Each option sets a key of the command-line layer of the scene
 * (geom/scenefile.h), so a --scene-file is read first and every option
 * overrides it, wherever it stands (the rule of --config and --set).
 *   --scene NAME|bpt:FILE   --variant V   --tess G   --size WxH   --up x|y|z
 *   --view NAME   --camera az,el[,dist]   --eye x,y,z   --at x,y,z
 *   --fov DEG   --ortho   --fit
 *   --light az,el|headlight   --light-dir x,y,z   (one light)
 *   --material plastic|mirror|matte|FILE.ini   --envmap F1,...,F6
 *   --scene-file F.ini */
#ifndef SCENEOPT_H
#define SCENEOPT_H

#include "config/config.h"
#include "geom/scene.h"
#include "geom/scenefile.h"
#include "report/image.h"
#include "util/opt.h"

#define SCENEOPT_DEFS                                                                                     \
    {"scene", 1}, {"tess", 1}, {"view", 1}, {"variant", 1}, {"size", 1}, {"envmap", 1}, {"scene-file", 1}, \
    {"up", 1}, {"camera", 1}, {"eye", 1}, {"at", 1}, {"fov", 1}, {"ortho", 0}, {"fit", 0}, {"light", 1},  \
    {"light-dir", 1}, {"material", 1}
enum { SCENEOPT_N = 17 };

/* The options' help lines, for a command's --help. */
extern const char sceneopt_help[];

typedef struct scene_args {
    const char *file;   /* --scene-file, or NULL */
    int given;          /* --scene or --scene-file seen */
    int nlight, fov, ortho;
    int nopt;           /* options taken other than --scene and --scene-file */
    scenefile sf;       /* the command-line layer, then the file's */
    long tess;          /* resolved by sceneopt_load */
    int w, h;
} scene_args;

/* Option k (< SCENEOPT_N) with value p->val: 0, or 2 after one message. */
int sceneopt_take(scene_args *a, int k, const optp *p);
/* Checks the options against each other and reads the scene file into
 * a->sf, building nothing (a sweep builds one scene per context).  cmd
 * names the command in messages.  0 or 2. */
int sceneopt_keys(scene_args *a, const char *cmd);
/* Reads the scene file, builds the scene, fills in a's size and
 * tessellation.  cmd names the command in messages.  0 or 2. */
int sceneopt_load(scene_args *a, const char *cmd, scene *s);
/* The normal mode a drawing command defaults to: exact when every surface
 * is a Bezier patch, else poly:4. */
const char *sceneopt_default_mode(const scene *s);
void sceneopt_free(scene_args *a);

/* What made a frame, for its image metadata and stats: the command line,
 * the resolved scene (a scene file that redraws it) and, for the machine,
 * the resolved configuration. */
typedef struct scene_prov {
    char *command, *scene_ini, *config_ini, *desc, *version;
    image_meta meta;
} scene_prov;
/* mode: "exact normals", ...; cfg NULL for the reference.  0, or 2 when
 * memory runs out. */
int sceneopt_prov(scene_prov *pv, const scene_args *a, const scene *s, const char *cmd, int argc, char **argv,
                  const char *mode, const pn_config *cfg);
void sceneopt_prov_free(scene_prov *pv);

#endif
