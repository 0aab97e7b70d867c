/* fuzz_bpt — BPT files: bpt_read, and what an accepted file feeds (the
 * scene built from it, drawn small by the reference and the machine:
 * extreme but finite control points reach framing, setup and raster). */
#include "fuzz.h"
#include "geom/bezier.h"
#include "geom/bpt.h"
#include "geom/scene.h"
#include "ref/ref.h"
#include "render/render.h"
#include <stdlib.h>

static void draw(const char *path)
{
    char name[80];
    snprintf(name, sizeof name, "bpt:%s", path);
    scene s;
    fz_begin();
    int rc = scene_load(&s, name, NULL, NULL);
    fz_contract(rc, fz_end(), "scene_load");
    if (rc) return;
    mesh m = {0};
    fz_begin();
    rc = mesh_tessellate(&s, 1, &m);
    fz_contract(rc, fz_end(), "mesh_tessellate");
    if (!rc) {
        ref_opts ro = {.w = 16, .h = 12, .normals = REF_EXACT, .threads = 1};
        ref_image im;
        fz_begin();
        rc = ref_render_mesh(&s, &m, &ro, &im);
        fz_contract(rc, fz_end(), "ref_render_mesh");
        if (!rc) ref_image_free(&im);
        pn_config cfg;
        config_defaults(&cfg);
        cfg.region = 8;
        setup_opts so = {.mode = SETUP_EXACT, .w = 16, .h = 12, .threads = 1};
        render_result r = {0};
        fz_begin();
        rc = render_run(&s, &m, &cfg, &so, 0, 1, &r);
        fz_contract(rc, fz_end(), "render_run");
        render_result_free(&r);
    }
    mesh_free(&m);
    scene_free(&s);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fz_path(data, size);
    bezier_patch *pp;
    int n;
    fz_begin();
    int rc = bpt_read(path, &pp, &n);
    fz_contract(rc, fz_end(), "bpt_read");
    if (rc ? pp || n : !pp || n < 1 || n > BPT_MAX_PATCHES) fz_fail("bpt_read: status %d with %d patches", rc, n);
    for (int i = 0; i < n; i++)
        if (pp[i].du < 1 || pp[i].du > BEZIER_MAXDEG || pp[i].dv < 1 || pp[i].dv > BEZIER_MAXDEG)
            fz_fail("patch %d: degrees %d %d", i, pp[i].du, pp[i].dv);
    free(pp);
    if (!rc && n <= 64) draw(path);
    return 0;
}
