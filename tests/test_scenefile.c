/* Scene files and the scene's keys (sim/geom/scenefile.h, scene.h,
 * material.h): the shipped files draw the built-in frames, layers and
 * their precedence, the resolved scene redraws its frame, materials, and
 * every bad input is one line naming the option or FILE:LINE. */
#include "tu.h"
#include "cli/cli.h"
#include "config/config.h"
#include "geom/camera.h"
#include "geom/scene.h"
#include "geom/scenefile.h"
#include "report/image.h"
#include "util/rng.h"
#include <sys/stat.h>

/* Writes text to the scratch file name; its path. */
static const char *put_file(const char *name, const char *text)
{
    const char *p = tu_path(name);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return p;
}

/* Everything a frame depends on besides the surfaces, bit for bit. */
static void same_scene(const scene *a, const scene *b, const char *ctx)
{
    TU_CHECK(a->nsurf == b->nsurf && a->tess == b->tess && a->width == b->width && a->height == b->height,
             "%s: surfaces, tess or size", ctx);
    for (int i = 0; i < a->nsurf; i++) {
        TU_CHECK(a->surf[i].kind == b->surf[i].kind && a->surf[i].par == b->surf[i].par, "%s: surface %d", ctx, i);
        if (a->surf[i].kind == SURFACE_BEZIER)
            TU_CHECK(!memcmp(&a->surf[i].bez, &b->surf[i].bez, sizeof a->surf[i].bez), "%s: patch %d", ctx, i);
    }
    const camera *p = &a->cam, *q = &b->cam;
    TU_CHECK(!memcmp(p->eye, q->eye, sizeof p->eye) && !memcmp(p->at, q->at, sizeof p->at) &&
             !memcmp(p->up, q->up, sizeof p->up) && p->ortho == q->ortho &&
             (p->ortho ? p->ortho_h == q->ortho_h : p->fovy_deg == q->fovy_deg), "%s: camera", ctx);
    TU_CHECK(!memcmp(a->light.dir, b->light.dir, sizeof a->light.dir) &&
             !memcmp(a->light.color, b->light.color, sizeof a->light.color), "%s: light", ctx);
    TU_CHECK(!memcmp(a->ambient, b->ambient, sizeof a->ambient), "%s: ambient", ctx);
    TU_CHECK(!memcmp(&a->mat, &b->mat, sizeof a->mat), "%s: material", ctx);
    TU_CHECK(a->env.enabled == b->env.enabled && !memcmp(a->env.face, b->env.face, sizeof a->env.face),
             "%s: environment", ctx);
    for (int f = 0; f < 6; f++)
        TU_CHECK((!a->env.image[f] && !b->env.image[f]) ||
                 (a->env.image[f] && b->env.image[f] && !strcmp(a->env.image[f], b->env.image[f])),
                 "%s: environment image %d", ctx, f);
    TU_CHECK(!memcmp(a->background, b->background, sizeof a->background), "%s: background", ctx);
}

static const struct { const char *file, *name, *view, *variant; } shipped[] = {
    {"teapot.ini", "teapot", NULL, NULL},         {"teapot_spout.ini", "teapot", "spout", NULL},
    {"teapot32.ini", "teapot32", NULL, NULL},     {"teapot32_spout.ini", "teapot32", "spout", NULL},
    {"blob.ini", "blob", NULL, NULL},             {"square.ini", "square", NULL, "true"},
    {"square_displace.ini", "square", NULL, "displace"}, {"square_bump.ini", "square", NULL, "bump"},
    {"square_both.ini", "square", NULL, "both"},
};
#define NSHIPPED (sizeof shipped / sizeof shipped[0])

/* Every shipped scene file builds the built-in scene, bit for bit. */
static void test_shipped_scenes(void **st)
{
    (void)st;
    for (size_t i = 0; i < NSHIPPED; i++) {
        char path[128];
        snprintf(path, sizeof path, "data/scenes/%s", shipped[i].file);
        scene a, b;
        TU_CHECK(tu_scene(&a, path, NULL) == 0, "%s", path);
        assert_int_equal(scene_load(&b, shipped[i].name, shipped[i].view, shipped[i].variant), 0);
        same_scene(&a, &b, path);
        scene_free(&a);
        scene_free(&b);
    }
}

/* Runs a command's entry point on a NULL-terminated word list. */
static int run(int (*cmd)(int, char **), const char *const *words)
{
    char *argv[64];
    int argc = 0;
    while (words[argc]) { argv[argc] = (char *)words[argc]; argc++; }
    tu_capture_begin();
    int rc = cmd(argc, argv);
    tu_capture_end();
    return rc;
}

static void same_pixels_rgb(const char *a, const char *b)
{
    int wa, ha, wb, hb;
    float *pa, *pb;
    assert_int_equal(image_read_rgb_float(a, &wa, &ha, &pa), 0);
    assert_int_equal(image_read_rgb_float(b, &wb, &hb, &pb), 0);
    TU_CHECK(wa == wb && ha == hb && !memcmp(pa, pb, sizeof *pa * 3 * (size_t)wa * ha), "%s and %s differ", a, b);
    free(pa);
    free(pb);
}

static void same_pixels_exr(const char *a, const char *b)
{
    image_f x, y;
    assert_int_equal(image_read_exr(a, &x), 0);
    assert_int_equal(image_read_exr(b, &y), 0);
    TU_CHECK(x.w == y.w && x.h == y.h && x.nch == y.nch, "%s: shape", a);
    for (int c = 0; c < x.nch; c++) {
        int d = image_channel(&y, x.names[c]);
        TU_CHECK(d >= 0, "%s: channel %s", b, x.names[c]);
        for (size_t p = 0; p < (size_t)x.w * x.h; p++)
            TU_CHECK(!memcmp(&x.px[p * x.nch + c], &y.px[p * y.nch + d], sizeof(float)), "%s: channel %s pixel %zu",
                     a, x.names[c], p);
    }
    image_free(&x);
    image_free(&y);
}

/* The same PNG and EXR pixels through the commands, from the file and
 * from the built-in path (the reference always; the machine for every
 * file, or the teapot's only under the sanitizers). */
static void test_shipped_frames(void **st)
{
    (void)st;
    for (size_t i = 0; i < NSHIPPED; i++) {
        char file[128];
        snprintf(file, sizeof file, "data/scenes/%s", shipped[i].file);
        const char *pa = tu_path("a.png"), *ea = tu_path("a.exr"), *pb = tu_path("b.png"), *eb = tu_path("b.exr");
        const char *fa[] = {"--scene-file", file, "--size", "40x32", "-o", pa, "--exr", ea, NULL};
        const char *fb[] = {"--scene", shipped[i].name, "--view", shipped[i].view ? shipped[i].view : "default",
                            "--size", "40x32", "-o", pb, "--exr", eb, shipped[i].variant ? "--variant" : NULL,
                            shipped[i].variant, NULL};
        assert_int_equal(run(cli_ref, fa), 0);
        assert_int_equal(run(cli_ref, fb), 0);
        same_pixels_rgb(pa, pb);
        same_pixels_exr(ea, eb);
        if (tu_san() && i) continue;
        const char *ma[] = {"--scene-file", file, "--size", "32x32", "--set", "machine.region=16", "-o", pa,
                            "--exr", ea, NULL};
        const char *mb[] = {"--scene", shipped[i].name, "--view", shipped[i].view ? shipped[i].view : "default",
                            "--size", "32x32", "--set", "machine.region=16", "-o", pb, "--exr", eb,
                            shipped[i].variant ? "--variant" : NULL, shipped[i].variant, NULL};
        assert_int_equal(run(cli_render, ma), 0);
        assert_int_equal(run(cli_render, mb), 0);
        same_pixels_rgb(pa, pb);
        same_pixels_exr(ea, eb);
    }
}

/* The centre of the bounding box of 9 x 9 positions per surface. */
static void centre_of(const scene *s, double c[3])
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < s->nsurf; i++)
        for (int a = 0; a <= 8; a++)
            for (int b = 0; b <= 8; b++) {
                double p[3];
                surface_position(&s->surf[i], a / 8.0, b / 8.0, p);
                for (int k = 0; k < 3; k++) { lo[k] = fmin(lo[k], p[k]); hi[k] = fmax(hi[k], p[k]); }
            }
    for (int k = 0; k < 3; k++) c[k] = 0.5 * (lo[k] + hi[k]);
}

/* Command line over file over the model, group by group. */
static void test_layers(void **st)
{
    (void)st;
    const char *file = put_file("layers.ini", "[scene]\nmodel = teapot\nsize = 80x60\n"
                                              "[camera]\neye = 0, -12, 4\nat = 0, 0, 1.5\nfov = 40\n"
                                              "[light]\ndir = 1, 0, 0\n"
                                              "[material]\npreset = mirror\ndiffuse = 0.1, 0.2, 0.3\n");
    scene s;
    assert_int_equal(tu_scene(&s, file, NULL), 0);
    TU_CHECK(s.width == 80 && s.height == 60 && s.cam.fovy_deg == 40 && s.cam.eye[1] == -12 && s.cam.at[2] == 1.5,
             "file keys");
    TU_CHECK(s.light.dir[0] == 1 && s.mat.reflect[0] == 0.85 && s.mat.diffuse[2] == 0.3 && s.env.enabled,
             "file light and material (mirror, diffuse changed, environment on)");
    scene_free(&s);
    /* a command-line placement replaces the file's whole (eye and at) */
    const char *orbit[] = {"camera.orbit=-90,0,10", "camera.fov=20", NULL};
    assert_int_equal(tu_scene(&s, file, orbit), 0);
    scene ref;
    double c[3];
    centre_of(&s, c);
    TU_CHECK(s.cam.fovy_deg == 20 && !memcmp(c, s.cam.at, sizeof c) && fabs(s.cam.eye[1] + 10 - c[1]) < 1e-12,
             "orbit around the model's centre, not the file's target (%g %g %g)", s.cam.at[0], s.cam.at[1],
             s.cam.at[2]);
    scene_free(&s);
    /* a preset on the command line drops the file's material keys; a
     * camera-relative light replaces the file's world one */
    const char *mat[] = {"material.preset=plastic", "light.angle=headlight", NULL};
    assert_int_equal(tu_scene(&s, file, mat), 0);
    TU_CHECK(s.mat.diffuse[2] == 0.10 && s.mat.reflect[0] == 0 && !s.env.enabled, "plastic, whole");
    camera_view v;
    assert_int_equal(camera_setup(&v, &s.cam, s.width, s.height), 0);
    TU_CHECK(!memcmp(s.light.dir, v.V, sizeof v.V) || tu_angle3(s.light.dir, v.V) < 1e-15, "headlight is V");
    scene_free(&s);
    /* a named view on the command line replaces the file's eye, with its
     * own field of view unless the command line gives one */
    const char *view[] = {"camera.view=spout", NULL}, *viewfov[] = {"camera.view=spout", "camera.fov=50", NULL};
    assert_int_equal(tu_scene(&s, file, view), 0);
    assert_int_equal(scene_load(&ref, "teapot", "spout", NULL), 0);
    TU_CHECK(!memcmp(s.cam.eye, ref.cam.eye, sizeof s.cam.eye) && s.cam.fovy_deg == 22, "spout view");
    scene_free(&s);
    scene_free(&ref);
    assert_int_equal(tu_scene(&s, file, viewfov), 0);
    TU_CHECK(s.cam.fovy_deg == 50, "command-line fov over the view's");
    scene_free(&s);
    /* the file's fov survives a command-line eye (not a placement key) */
    const char *eye[] = {"camera.eye=1,-9,3", NULL};
    assert_int_equal(tu_scene(&s, file, eye), 0);
    centre_of(&s, c);
    TU_CHECK(s.cam.fovy_deg == 40 && s.cam.eye[0] == 1 && !memcmp(c, s.cam.at, sizeof c),
             "eye without at aims at the centre, the file's fov kept");
    scene_free(&s);
}

/* The machine keys of a scene file come before every --config file and
 * --set; the scene's keys are skipped by the configuration and vice versa. */
static void test_config_keys(void **st)
{
    (void)st;
    const char *file = put_file("cfg.ini", "[scene]\nmodel = blob\n[normal]\nbits = 18\nwidth = 70\n");
    const char *b19 = put_file("b19.ini", "[normal]\nbits = 19\n");
    pn_config c;
    config_args a = {.scene_file = file};
    assert_int_equal(config_resolve(&c, &a), 0);
    TU_CHECK(c.normal_bits == 18 && c.normal_width == 70, "scene file's machine keys");
    a.file[a.nfile++] = b19;
    assert_int_equal(config_resolve(&c, &a), 0);
    TU_CHECK(c.normal_bits == 19 && c.normal_width == 70, "--config over the scene file");
    a.set[a.nset++] = "normal.bits=17";
    assert_int_equal(config_resolve(&c, &a), 0);
    TU_CHECK(c.normal_bits == 17, "--set over both");
    scene s;
    assert_int_equal(tu_scene(&s, file, NULL), 0);
    scene_free(&s);
    const char *badk = put_file("cfgbad.ini", "[scene]\nmodel = blob\n[normal]\nbitz = 18\n");
    a = (config_args){.scene_file = badk};
    tu_capture_begin();
    int rc = config_resolve(&c, &a);
    tu_one_line(tu_capture_end(), "cfgbad.ini:4: unknown configuration key 'normal.bitz'");
    assert_int_equal(rc, 2);
}

/* The resolved scene is a scene file that builds the same scene, bit for
 * bit, for every kind of placement, light, material and up axis. */
static void test_resolved_redraws(void **st)
{
    (void)st;
    const char *mat = put_file("m.ini", "[material]\npreset = matte\nspecular = 0.2, 0.2, 0.2\nshininess = 7\n");
    char matkey[600];
    snprintf(matkey, sizeof matkey, "material.preset=%s", mat);
    const char *cases[][6] = {
        {"scene.model=teapot", NULL},
        {"scene.model=teapot", "camera.view=spout", "light.angle=30,20", NULL},
        {"scene.model=teapot32", "camera.orbit=40,-10", "camera.projection=orthographic", NULL},
        {"scene.model=blob", "camera.orbit=0,90", "light.angle=headlight", NULL},
        {"scene.model=square", "scene.variant=bump", "scene.up=y", "camera.fit=yes", NULL},
        {"scene.model=bpt:data/teapot.bpt", "scene.up=x", "scene.size=100x40", matkey, NULL},
        {"scene.model=teapot", "camera.eye=3,4,5", "camera.up_vector=0,1,1", "material.preset=mirror", NULL},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        scene a, b;
        TU_CHECK(tu_scene(&a, NULL, cases[i]) == 0, "case %zu", i);
        const char *p = tu_path("resolved.ini");
        FILE *f = fopen(p, "w");
        scenefile_write(f, &a);
        fclose(f);
        TU_CHECK(tu_scene(&b, p, NULL) == 0, "case %zu: the resolved scene does not read", i);
        char ctx[32];
        snprintf(ctx, sizeof ctx, "resolved case %zu", i);
        same_scene(&a, &b, ctx);
        TU_CHECK(!strcmp(a.model, b.model) && a.up == b.up, "%s: model", ctx);
        for (int k = 0; k < b.nsurf; k++) {
            surface_pt x, y;
            a.surf[k].eval(&a.surf[k], 0.3, 0.7, &x);
            b.surf[k].eval(&b.surf[k], 0.3, 0.7, &y);
            TU_CHECK(!memcmp(x.p, y.p, sizeof x.p) && !memcmp(x.n, y.n, sizeof x.n), "%s: surface %d", ctx, k);
        }
        scene_free(&a);
        scene_free(&b);
    }
}

/* Presets, a material file over its preset, and the zero base. */
static void test_materials(void **st)
{
    (void)st;
    material m;
    assert_int_equal(material_preset("plastic", &m), 0);
    TU_CHECK(m.diffuse[0] == 0.70 && m.shininess == 50 && m.reflect[0] == 0, "plastic");
    assert_int_equal(material_preset("mirror", &m), 0);
    TU_CHECK(m.diffuse[1] == 0 && m.reflect[2] == 0.85 && m.shininess == 80, "mirror");
    assert_int_equal(material_preset("matte", &m), 0);
    TU_CHECK(m.specular[0] == 0 && m.diffuse[1] == 0.72, "matte");
    TU_CHECK(material_preset("gold", &m) == -1, "no gold");
    const char *f = put_file("gold.ini", "# a gold-ish metal\n[material]\nspecular = 0.9, 0.8, 0.3\n"
                                         "preset = plastic\nshininess = 120\n");
    assert_int_equal(material_read(f, &m), 0);
    TU_CHECK(m.specular[1] == 0.8 && m.shininess == 120 && m.diffuse[0] == 0.70, "file over its preset");
    f = put_file("bare.ini", "[material]\ndiffuse = 0.5, 0.5, 0.5\n");
    assert_int_equal(material_read(f, &m), 0);
    TU_CHECK(m.ambient[0] == 0 && m.specular[0] == 0 && m.shininess == 1 && m.diffuse[2] == 0.5, "zero base");
}

static void expect_bad(const char *file, const char *const *cli, const char *want)
{
    scene s;
    tu_capture_begin();
    int rc = tu_scene(&s, file, cli);
    const char *msg = tu_capture_end();
    TU_CHECK(rc == 2, "[%s] accepted", want);
    TU_CHECK(s.surf == NULL, "[%s]: scene not cleared", want);
    tu_one_line(msg, want);
}

static void test_errors(void **st)
{
    (void)st;
    const struct { const char *text, *want; } files[] = {
        {"[scene]\nmodel = nosuch.bpt\n", "f.ini:2: scene.model: cannot read "},
        {"[scene]\nmodel = kettle\n", "f.ini:2: scene.model: unknown scene 'kettle'"},
        {"[scene]\nmodel = teapot\n[lens]\n", "f.ini:3: unknown section [lens]"},
        {"[scene]\nmodel = teapot\nzoom = 2\n", "f.ini:3: unknown key 'scene.zoom'"},
        {"[camera]\nfov = 30\nfov = 40\n[scene]\nmodel = teapot\n", "f.ini:3: camera.fov given twice (first at line 2)"},
        {"[scene]\nmodel = teapot\n[camera]\nfov = 180\n", "f.ini:4: camera.fov: '180' is not a number in (0, 180)"},
        {"[scene]\nmodel = teapot\n[camera]\nfov = 0\n", "f.ini:4: camera.fov: '0' is not"},
        {"[scene]\nmodel = teapot\n[material]\npreset = gold\n", "f.ini:4: material.preset: unknown material 'gold'"},
        {"[scene]\nmodel = teapot\n[material]\npreset = nosuch.ini\n", "f.ini:4: material.preset: cannot read "},
        {"[scene]\nmodel = teapot\n[camera]\norbit = 10,20\neye = 1,2,3\n",
         "f.ini:4: camera.orbit and camera.eye both place the camera"},
        {"[scene]\nmodel = teapot\n[camera]\neye = 1,2,3\nat = 1,2,3\n", "f.ini:4: camera.eye: the eye is at the target"},
        {"[scene]\nmodel = teapot\n[light]\nangle = 10,10\ndir = 1,1,1\n",
         "f.ini:4: light.angle and light.dir give two lights: the machine's lighting program takes one"},
        {"[scene]\nmodel = teapot\n[camera]\nat = 1,2,3\n", "f.ini:4: camera.at needs camera.eye or camera.orbit"},
        {"[scene]\nmodel = teapot\n[camera]\nfit = yes\norbit = 1,2,3\n", "camera.fit and camera.orbit conflict"},
        {"[scene]\nmodel = teapot\n[camera]\norbit = 1,95\n", "f.ini:4: camera.orbit: '1,95' is not az,el[,dist]"},
        {"[scene]\nmodel = teapot\nvariant = bump\n", "f.ini:3: scene.variant: scene teapot has no variants"},
        {"[scene]\nmodel = teapot\n[camera]\nview = top\n", "f.ini:4: camera.view: unknown view 'top' for scene teapot (default, spout)"},
        {"[scene]\nmodel = teapot\n[light]\ndir = 0, 0, 0\n", "f.ini:4: light.dir: '0, 0, 0' is not a direction"},
        {"[scene]\nmodel = teapot\n[material]\nshininess = 2.5\n", "f.ini:4: material.shininess: '2.5' is not an integer"},
        {"[scene]\nmodel = teapot\n[material]\ndiffuse = 1, 2\n", "f.ini:4: material.diffuse: '1, 2' is not a colour"},
        {"[scene]\nmodel = teapot\n[environment]\nmap = a,b\n", "f.ini:4: environment.map: 'a,b' is not six"},
        {"[scene]\nmodel = teapot\n[scene]\nup = w\n", "f.ini:4: scene.up: 'w' is not one of x|y|z"},
        {"model = teapot\n", "f.ini:1: key 'model' is outside any [section]"},
        {"[camera]\nfov = 30\n", "no scene: --scene NAME or --scene-file F.ini"},
    };
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) expect_bad(put_file("f.ini", files[i].text), NULL, files[i].want);
    const char *light[] = {"scene.model=teapot", "light.angle=180,0", NULL};
    expect_bad(NULL, light, "light.angle=180,0: the light points straight away from the viewer");
    const char *mfile = put_file("mat.ini", "[material]\nshine = 3\n");
    char mk[600];
    snprintf(mk, sizeof mk, "material.preset=%s", mfile);
    const char *mat[] = {"scene.model=teapot", mk, NULL};
    expect_bad(NULL, mat, "mat.ini:2: unknown key 'material.shine'");
    tu_capture_begin();
    scenefile sf;
    scenefile_init(&sf);
    int rc = scenefile_read(&sf, "/nonexistent/s.ini");
    scenefile_free(&sf);
    tu_one_line(tu_capture_end(), "cannot read scene file /nonexistent/s.ini");
    assert_int_equal(rc, 2);
}

/* Paths in a scene file are the file's folder's: the model, a material
 * file, the map. */
static void test_relative_paths(void **st)
{
    (void)st;
    char dir[600], cmd[1400];
    snprintf(dir, sizeof dir, "%s/sub", tu_scratch_dir());
    assert_int_equal(mkdir(dir, 0755), 0);
    snprintf(cmd, sizeof cmd, "cp data/teapot.bpt %s/pot.bpt", dir);
    assert_int_equal(system(cmd), 0);
    put_file("sub/shiny.ini", "[material]\npreset = mirror\n");
    const char *f = put_file("sub/s.ini", "[scene]\nmodel = pot.bpt\n[material]\npreset = shiny.ini\n");
    scene s;
    assert_int_equal(tu_scene(&s, f, NULL), 0);
    TU_CHECK(s.nsurf == 32 && s.mat.reflect[0] == 0.85 && strstr(s.model, "/sub/pot.bpt") && s.model[4] == '/',
             "model and material from the file's folder (%s)", s.model);
    scene_free(&s);
    remove(tu_path("sub/shiny.ini"));
    remove(tu_path("sub/s.ini"));
    remove(tu_path("sub/pot.bpt"));
    rmdir(dir);
}

/* Shortest round-trip numbers. */
static void test_numbers(void **st)
{
    (void)st;
    rng g;
    rng_seed(&g, 15);
    char b[40];
    const double fixed[] = {0.1, -0.35, 13.0, 1e-300, -0.0, 5.908723891513106, 1e22, 123456789012345678.0};
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++) {
        scenefile_num(b, sizeof b, fixed[i]);
        double y = strtod(b, NULL);
        TU_CHECK(!memcmp(&y, &fixed[i], sizeof y), "%.17g printed %s", fixed[i], b);
    }
    scenefile_num(b, sizeof b, 0.1);
    assert_string_equal(b, "0.1");
    scenefile_num(b, sizeof b, 30);
    assert_string_equal(b, "30");
    for (long i = 0; i < tu_iters(100000, 10000); i++) {
        uint64_t u = rng_next(&g);
        double x;
        memcpy(&x, &u, sizeof x);
        if (!isfinite(x)) continue;
        scenefile_num(b, sizeof b, x);
        double y = strtod(b, NULL);
        TU_CHECK(!memcmp(&x, &y, sizeof x), "%.17g printed %s", x, b);
    }
}

int main(void)
{
    const struct CMUnitTest t[] = {
        cmocka_unit_test(test_shipped_scenes), cmocka_unit_test(test_shipped_frames),
        cmocka_unit_test(test_layers),         cmocka_unit_test(test_config_keys),
        cmocka_unit_test(test_resolved_redraws), cmocka_unit_test(test_materials),
        cmocka_unit_test(test_errors),         cmocka_unit_test(test_relative_paths),
        cmocka_unit_test(test_numbers),
    };
    return cmocka_run_group_tests_name("scenefile", t, tu_scratch_setup, tu_scratch_teardown);
}
