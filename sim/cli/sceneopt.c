#include "cli/sceneopt.h"
#include "util/err.h"
#include "util/version.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char sceneopt_help[] =
    "  --scene NAME        teapot, teapot32, blob, square, or bpt:FILE (any BPT model)\n"
    "  --scene-file F.ini  the scene as keys (docs/geometry.md; data/scenes/ has every\n"
    "                      built-in scene); the options below override its keys\n"
    "  --variant V         square: true | displace | bump | both\n"
    "  --tess G            tessellation: G x G quads per patch (scene default)\n"
    "  --size WxH          image size (scene default)\n"
    "  --up x|y|z          the model's up axis (default z), turned to z-up\n"
    "  --view NAME         named camera view (teapot: spout)\n"
    "  --camera AZ,EL[,D]  orbit --at or the model's centre (degrees; without D:\n"
    "                      auto-framed)\n"
    "  --eye X,Y,Z         camera position; --at X,Y,Z the target (default: the centre)\n"
    "  --fov DEG           vertical field of view, 0 < DEG < 180; --ortho: orthographic\n"
    "  --fit               auto-framing: the model fills about 80% of the frame\n"
    "                      (the default for bpt: scenes)\n"
    "  --light AZ,EL       the light AZ degrees right of and EL above the view\n"
    "                      direction; --light headlight: from the eye\n"
    "  --light-dir X,Y,Z   the light's world direction (toward it); one light only\n"
    "  --material M        plastic | mirror | matte | FILE.ini\n"
    "  --envmap F,F,F,F,F,F  six cube-map face images (+X,-X,+Y,-Y,+Z,-Z) instead of\n"
    "                      the procedural colour box\n";

/* the key each option sets, in SCENEOPT_DEFS order (-1: handled here) */
static const int key_of[SCENEOPT_N] = {
    SCENEFILE_K_MODEL, SCENEFILE_K_TESS, SCENEFILE_K_VIEW, SCENEFILE_K_VARIANT, SCENEFILE_K_SIZE,
    SCENEFILE_K_ENV_MAP, -1, SCENEFILE_K_UP, SCENEFILE_K_ORBIT, SCENEFILE_K_EYE, SCENEFILE_K_AT,
    SCENEFILE_K_FOV, SCENEFILE_K_PROJECTION, SCENEFILE_K_FIT, SCENEFILE_K_LANGLE, SCENEFILE_K_LDIR,
    SCENEFILE_K_PRESET,
};

int sceneopt_take(scene_args *a, int k, const optp *p)
{
    char where[128];
    snprintf(where, sizeof where, "%s: --%s", p->cmd, p->name);
    const char *v = p->val;
    if (k != 0 && k != 6) a->nopt++;
    switch (k) {
    case 0: a->given = 1; break;
    case 6: a->file = p->val; a->given = 1; return 0;
    case 11: a->fov = 1; break;
    case 12: a->ortho = 1; v = "orthographic"; break;
    case 13: v = "yes"; break;
    case 14: case 15:
        if (a->nlight++)
            return err_usage("%s: a second light: the machine's lighting program takes one (docs/shading.md)", where);
        break;
    }
    return scenefile_set(&a->sf, SCENEFILE_CLI, key_of[k], v, where, NULL);
}

int sceneopt_keys(scene_args *a, const char *cmd)
{
    if (a->fov && a->ortho) return err_usage("%s: --fov and --ortho: give one (an orthographic view has no field of view)", cmd);
    if (a->fov && scenefile_set(&a->sf, SCENEFILE_CLI, SCENEFILE_K_PROJECTION, "perspective", "--fov", NULL))
        return PN_EXIT_USAGE;
    if (a->file && scenefile_read(&a->sf, a->file)) return PN_EXIT_USAGE;
    return 0;
}

int sceneopt_load(scene_args *a, const char *cmd, scene *s)
{
    memset(s, 0, sizeof *s);
    if (!a->given) return err_usage("%s: --scene or --scene-file is required (see --help)", cmd);
    if (sceneopt_keys(a, cmd)) return PN_EXIT_USAGE;
    int rc = scene_build(s, &a->sf);
    if (rc) return rc;
    a->w = s->width;
    a->h = s->height;
    a->tess = s->tess;
    return 0;
}

const char *sceneopt_default_mode(const scene *s)
{
    int all_bez = s->nsurf > 0;
    for (int i = 0; i < s->nsurf; i++) all_bez &= s->surf[i].kind == SURFACE_BEZIER;
    return all_bez ? "exact" : "poly:4";
}

void sceneopt_free(scene_args *a) { scenefile_free(&a->sf); }

/* The text f's writer produced, malloc'd (NULL if memory runs out). */
static char *text_of(void (*put)(FILE *, const void *), const void *arg)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&buf, &n);
    if (!f) return NULL;
    put(f, arg);
    if (fclose(f)) { free(buf); return NULL; }
    return buf;
}

static void put_scene(FILE *f, const void *s) { scenefile_write(f, s); }
static void put_config(FILE *f, const void *c) { config_write_ini(f, c, 0); }

static void meta(scene_prov *pv, const char *name, const char *value)
{
    if (value && pv->meta.n < IMAGE_META_MAX) {
        pv->meta.name[pv->meta.n] = name;
        pv->meta.value[pv->meta.n++] = value;
    }
}

int sceneopt_prov(scene_prov *pv, const scene_args *a, const scene *s, const char *cmd, int argc, char **argv,
                  const char *mode, const pn_config *cfg)
{
    memset(pv, 0, sizeof *pv);
    pv->command = opt_cmdline(cmd, argc, argv);
    pv->scene_ini = text_of(put_scene, s);
    pv->config_ini = cfg ? text_of(put_config, cfg) : NULL;
    size_t n = strlen(s->model) + strlen(s->view) + strlen(mode) + 128;
    pv->desc = malloc(n);
    pv->version = malloc(sizeof "pnsim " PNSIM_VERSION);
    if (!pv->command || !pv->scene_ini || (cfg && !pv->config_ini) || !pv->desc || !pv->version) {
        sceneopt_prov_free(pv);
        return err_usage("%s: out of memory", cmd);
    }
    snprintf(pv->desc, n, "pnsim %s: %s, view %s, %s, %dx%d", cmd, s->model, s->view, mode, a->w, a->h);
    strcpy(pv->version, "pnsim " PNSIM_VERSION);
    meta(pv, "Software", pv->version);
    meta(pv, "ImageDescription", pv->desc);
    meta(pv, "pnsim:version", PNSIM_VERSION);
    meta(pv, "pnsim:command", pv->command);
    meta(pv, "pnsim:scene", s->model);
    meta(pv, "pnsim:view", s->view);
    meta(pv, "pnsim:mode", mode);
    meta(pv, "pnsim:scene_file", a->file);
    meta(pv, "pnsim:resolved_scene", pv->scene_ini);
    meta(pv, "pnsim:config", pv->config_ini);
    return 0;
}

void sceneopt_prov_free(scene_prov *pv)
{
    free(pv->command);
    free(pv->scene_ini);
    free(pv->config_ini);
    free(pv->desc);
    free(pv->version);
    memset(pv, 0, sizeof *pv);
}
