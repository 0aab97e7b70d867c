/* material.c — material presets and material files (material.h). */
#include "geom/material.h"
#include "geom/scenefile.h"
#include "util/err.h"
#include "util/ini.h"
#include <errno.h>
#include <stdio.h>
#include <string.h>

static void set3(double o[3], double x, double y, double z) { o[0] = x; o[1] = y; o[2] = z; }

int material_preset(const char *name, material *m)
{
    memset(m, 0, sizeof *m);
    if (!strcmp(name, "plastic")) {
        /* shiny red plastic: diffuse plus a white Blinn-Phong highlight */
        set3(m->ambient, 0.12, 0.03, 0.02);
        set3(m->diffuse, 0.70, 0.16, 0.10);
        set3(m->specular, 0.55, 0.55, 0.55);
        m->shininess = 50;
    } else if (!strcmp(name, "mirror")) {
        /* the paper's blob: no diffuse, little ambient, a small sharp
         * highlight, mostly the reflected environment */
        set3(m->ambient, 0.05, 0.05, 0.05);
        set3(m->specular, 0.4, 0.4, 0.4);
        m->shininess = 80;
        set3(m->reflect, 0.85, 0.85, 0.85);
    } else if (!strcmp(name, "matte")) {
        set3(m->ambient, 0.15, 0.15, 0.15);
        set3(m->diffuse, 0.75, 0.72, 0.66);
        m->shininess = 1;
    } else {
        return -1;
    }
    return 0;
}

const char *material_preset_names(void) { return "plastic, mirror, matte"; }

int material_read(const char *path, material *m)
{
    memset(m, 0, sizeof *m);
    m->shininess = 1;
    FILE *f = fopen(path, "r");
    if (!f) return err_usage("cannot read material %s: %s", path, strerror(errno));
    ini_reader r;
    ini_open(&r, f, path);
    char msg[700], where[400];
    int rc = 0, in = 0, seen[SCENEFILE_NKEY] = {0};
    scenefile sf;
    scenefile_init(&sf);
    for (int t; !rc && (t = ini_next(&r, msg, sizeof msg)) != INI_END;) {
        if (t == INI_ERR) { rc = err_usage("%s", msg); break; }
        if (t == INI_SECTION) {
            if (!(in = !strcmp(r.name, "material"))) rc = err_usage("%sunknown section [%s] (material)", r.where, r.name);
            continue;
        }
        int k = in ? scenefile_key("material", r.name) : -1;
        if (!in) { rc = err_usage("%skey '%s' is outside the [material] section", r.where, r.name); break; }
        if (k < 0) { rc = err_usage("%sunknown key 'material.%s'", r.where, r.name); break; }
        if (seen[k]) { rc = err_usage("%smaterial.%s given twice (first at line %d)", r.where, r.name, seen[k]); break; }
        seen[k] = r.line;
        snprintf(where, sizeof where, "%smaterial.%s", r.where, r.name);
        if (k == SCENEFILE_K_PRESET && material_preset(r.value, m)) {
            rc = err_usage("%s: unknown material '%s' (%s)", where, r.value, material_preset_names());
            break;
        }
        rc = scenefile_set(&sf, SCENEFILE_FILE, k, r.value, where, NULL);
    }
    fclose(f);
    /* explicit keys over the preset, whatever their order in the file */
    if (!rc) material_apply(m, &sf, SCENEFILE_FILE);
    scenefile_free(&sf);
    return rc;
}

void material_apply(material *m, const scenefile *sf, int layer)
{
    static const int rgb[4] = {SCENEFILE_K_MAMBIENT, SCENEFILE_K_MDIFFUSE, SCENEFILE_K_MSPECULAR,
                               SCENEFILE_K_MREFLECT};
    double *dst[4] = {m->ambient, m->diffuse, m->specular, m->reflect};
    for (int i = 0; i < 4; i++)
        if (sf->val[layer][rgb[i]]) scenefile_nums(sf->val[layer][rgb[i]], dst[i], 3);
    if (sf->val[layer][SCENEFILE_K_MSHININESS]) scenefile_nums(sf->val[layer][SCENEFILE_K_MSHININESS], &m->shininess, 1);
}
