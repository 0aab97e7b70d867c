#include "cli/sceneopt.h"
#include "util/err.h"

int sceneopt_take(scene_args *a, int k, const optp *p)
{
    switch (k) {
    case 0: a->scene = p->val; break;
    case 1: if (opt_long(p, 1, SCENEOPT_MAX_TESS, &a->tess)) return PN_EXIT_USAGE; break;
    case 2: a->view = p->val; break;
    case 3: a->variant = p->val; break;
    case 4: if (opt_size(p, SCENEOPT_MAX_SIZE, &a->w, &a->h)) return PN_EXIT_USAGE; break;
    case 5: a->envmap = p->val; break;
    }
    return 0;
}

int sceneopt_load(scene_args *a, const char *cmd, scene *s)
{
    if (!a->scene) return err_usage("%s: --scene is required (see --help)", cmd);
    int rc = scene_load(s, a->scene, a->view, a->variant);
    if (rc) return rc;
    if (a->envmap && (rc = scene_set_envmap(s, a->envmap))) {
        scene_free(s);
        return rc;
    }
    if (!a->w) { a->w = s->width; a->h = s->height; }
    if (!a->tess) a->tess = s->tess;
    return 0;
}

const char *sceneopt_default_mode(const scene *s)
{
    int all_bez = s->nsurf > 0;
    for (int i = 0; i < s->nsurf; i++) all_bez &= s->surf[i].kind == SURFACE_BEZIER;
    return all_bez ? "exact" : "poly:4";
}
