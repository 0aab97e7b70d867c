/* Any model, any view (sim/geom/camera.h, scene.c): orbits, auto-framing
 * of models anywhere and of any size, the up axis, camera-relative lights
 * and the headlight on both renderers. */
#include "tu.h"
#include "config/config.h"
#include "geom/bpt.h"
#include "geom/camera.h"
#include "geom/scene.h"
#include "geom/scenefile.h"
#include "ref/ref.h"
#include "render/render.h"

/* The teapot's 32 patches through f(p), as a BPT file in the scratch
 * folder; its path. */
static const char *teapot_bpt(const char *name, void (*f)(double p[3], double a), double a)
{
    const char *path = tu_path(name);
    FILE *o = fopen(path, "w");
    assert_non_null(o);
    fprintf(o, "%d\n", TEAPOT_NPATCH);
    for (int i = 0; i < TEAPOT_NPATCH; i++) {
        fprintf(o, "3 3\n");
        for (int k = 0; k < 16; k++) {
            double p[3] = {teapot_pts[16 * i + k][0], teapot_pts[16 * i + k][1], teapot_pts[16 * i + k][2]};
            f(p, a);
            fprintf(o, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
        }
    }
    fclose(o);
    return path;
}

static void scale_shift(double p[3], double a)
{
    for (int k = 0; k < 3; k++) p[k] = p[k] * a + (a == 1 ? 700.0 * (k + 1) : 0);
}
/* z-up data as a y-up model has it: world (x, -z, y) = (X, Y, Z) */
static void to_yup(double p[3], double a)
{
    (void)a;
    double x = p[0], y = p[1], z = p[2];
    p[0] = x; p[1] = z; p[2] = -y;
}
static void as_is(double p[3], double a) { (void)p; (void)a; }
static void to_xup(double p[3], double a)
{
    (void)a;
    double x = p[0], y = p[1], z = p[2];
    p[0] = z; p[1] = y; p[2] = -x;
}

/* The largest |offset| from the image centre of any vertex of the
 * scene's tessellation at g, as a fraction of the half-frame (x and y
 * each), or 2 if one is behind the near plane. */
static double extent(const scene *s, int g)
{
    mesh m;
    camera_view v;
    assert_int_equal(mesh_tessellate(s, g, &m), 0);
    assert_int_equal(camera_setup(&v, &s->cam, s->width, s->height), 0);
    double e = 0;
    for (int i = 0; i < m.nv; i++) {
        camera_pt q;
        camera_project(&v, m.v[i].p, &q);
        if (q.behind) { e = 2; break; }
        e = fmax(e, fmax(fabs(q.x - 0.5 * s->width) / (0.5 * s->width), fabs(q.y - 0.5 * s->height) / (0.5 * s->height)));
    }
    mesh_free(&m);
    return e;
}

/* --fit frames a model far from the origin, a very small one and a very
 * large one: every vertex inside, the farthest at 80% of the half-frame
 * (the 9 x 9 framing samples are the vertices at tess 8). */
static void test_fit_any_model(void **st)
{
    (void)st;
    const double scales[] = {1, 1e-3, 1e4};
    const char *names[] = {"far.bpt", "small.bpt", "large.bpt"};
    for (int i = 0; i < 3; i++) {
        const char *path = teapot_bpt(names[i], scale_shift, scales[i]);
        char model[600];
        snprintf(model, sizeof model, "scene.model=bpt:%s", path);
        const char *views[][5] = {
            {model, NULL},
            {model, "scene.size=160x90", "camera.orbit=120,-35", NULL},
            {model, "camera.projection=orthographic", "scene.size=90x160", NULL},
            {model, "camera.orbit=-30,60", "scene.size=33x200", NULL},
        };
        for (int j = 0; j < 4; j++) {
            scene s;
            assert_int_equal(tu_scene(&s, NULL, views[j]), 0);
            double e = extent(&s, 8);
            TU_CHECK(e <= CAMERA_FIT_FILL * (1 + 1e-9) && e > CAMERA_FIT_FILL * (1 - 1e-9),
                     "%s view %d: extent %.12g", names[i], j, e);
            TU_CHECK(extent(&s, 32) < 0.9, "%s view %d: the finer mesh leaves the frame", names[i], j);
            TU_CHECK(s.fitted, "%s view %d: not fitted", names[i], j);
            scene_free(&s);
        }
    }
}

/* camera_fit on random points and directions: all within fill, one on it. */
static void test_fit_random(void **st)
{
    (void)st;
    rng g;
    rng_seed(&g, 1515);
    for (long it = 0; it < tu_iters(2000, 200); it++) {
        double pts[20][3], c[3] = {0, 0, 0};
        for (int i = 0; i < 20; i++)
            for (int k = 0; k < 3; k++) pts[i][k] = (rng_unit(&g) - 0.5) * 10 + (k == 0 ? 50 : 0);
        camera cam;
        camera_orbit(&cam, c, rng_unit(&g) * 360, rng_unit(&g) * 170 - 85, 1, 10 + rng_unit(&g) * 150);
        cam.ortho = it % 3 == 0;
        int w = 16 + (int)rng_below(&g, 300), h = 16 + (int)rng_below(&g, 300);
        double t[3] = {50, 0, 0};
        assert_int_equal(camera_fit(&cam, t, (const double(*)[3])pts, 20, w, h, 0.8), 0);
        camera_view v;
        assert_int_equal(camera_setup(&v, &cam, w, h), 0);
        double e = 0;
        for (int i = 0; i < 20; i++) {
            camera_pt q;
            camera_project(&v, pts[i], &q);
            TU_CHECK(!q.behind, "case %ld: point %d behind the near plane", it, i);
            e = fmax(e, fmax(fabs(q.x - 0.5 * w) / (0.5 * w), fabs(q.y - 0.5 * h) / (0.5 * h)));
        }
        TU_CHECK(fabs(e - 0.8) < 1e-9, "case %ld: extent %.12g", it, e);
    }
}

/* An orbit is the formula of camera.h; at the poles the up vector is the
 * limit of screen-up, so a view straight down works and keeps its roll. */
static void test_orbit(void **st)
{
    (void)st;
    double at[3] = {1, 2, 3};
    camera c;
    camera_orbit(&c, at, -62, 22, 13, 30);
    TU_CHECK(c.eye[0] == 1 + 13 * cos(22 * M_PI / 180) * cos(-62 * M_PI / 180) && c.up[2] == 1 && !c.ortho, "orbit");
    camera_view v, w;
    for (int s = -1; s <= 1; s += 2) {
        camera_orbit(&c, at, 30, 90 * s, 5, 30);
        assert_int_equal(camera_setup(&v, &c, 64, 64), 0);
        camera_orbit(&c, at, 30, 89.99 * s, 5, 30);
        assert_int_equal(camera_setup(&w, &c, 64, 64), 0);
        TU_CHECK(tu_angle3(v.d, w.d) < 1e-3 && tu_angle3(v.r, w.r) < 1e-3, "pole %d: the roll jumps", s);
    }
}

/* Camera-relative directions: the headlight is V, az 90 screen right,
 * el 90 screen up. */
static void test_rel_dir(void **st)
{
    (void)st;
    scene s;
    const char *kv[] = {"scene.model=teapot", NULL};
    assert_int_equal(tu_scene(&s, NULL, kv), 0);
    camera_view v;
    assert_int_equal(camera_setup(&v, &s.cam, 64, 64), 0);
    double o[3], up[3] = {-v.d[0], -v.d[1], -v.d[2]};
    camera_rel_dir(&v, 0, 0, o);
    TU_CHECK(!memcmp(o, v.V, sizeof o), "headlight is not V");
    camera_rel_dir(&v, 90, 0, o);
    TU_CHECK(tu_angle3(o, v.r) < 1e-15, "az 90 is not screen right");
    camera_rel_dir(&v, 0, 90, o);
    TU_CHECK(tu_angle3(o, up) < 1e-15, "el 90 is not screen up");
    camera_rel_dir(&v, -45, 30, o);
    TU_CHECK(fabs(tu_dot3(o, v.r) + cos(M_PI / 6) * sin(M_PI / 4)) < 1e-15 && fabs(tu_dot3(o, up) - 0.5) < 1e-15,
             "az -45 el 30");
    scene_free(&s);
}

/* --up y (x) on a y-up (x-up) model is the z-up model: the same control
 * points bit for bit, hence the same frame; a procedural surface turns
 * with its derivatives and normal. */
static void test_up_axis(void **st)
{
    (void)st;
    const char *z = teapot_bpt("zup.bpt", as_is, 0), *y = teapot_bpt("yup.bpt", to_yup, 0),
               *x = teapot_bpt("xup.bpt", to_xup, 0);
    char mz[600], my[600], mx[600];
    snprintf(mz, sizeof mz, "scene.model=bpt:%s", z);
    snprintf(my, sizeof my, "scene.model=bpt:%s", y);
    snprintf(mx, sizeof mx, "scene.model=bpt:%s", x);
    const char *kz[] = {mz, NULL}, *ky[] = {my, "scene.up=y", NULL}, *kx[] = {mx, "scene.up=x", NULL};
    scene a, b, c;
    assert_int_equal(tu_scene(&a, NULL, kz), 0);
    assert_int_equal(tu_scene(&b, NULL, ky), 0);
    assert_int_equal(tu_scene(&c, NULL, kx), 0);
    for (int i = 0; i < a.nsurf; i++)
        TU_CHECK(!memcmp(a.surf[i].bez.cp, b.surf[i].bez.cp, sizeof a.surf[i].bez.cp) &&
                 !memcmp(a.surf[i].bez.cp, c.surf[i].bez.cp, sizeof a.surf[i].bez.cp), "patch %d", i);
    TU_CHECK(!memcmp(&a.cam, &b.cam, sizeof a.cam) && !memcmp(&a.cam, &c.cam, sizeof a.cam), "framing differs");
    scene_free(&a);
    scene_free(&b);
    scene_free(&c);
    /* the square stood up: model z (its relief) becomes world -y */
    const char *sq[] = {"scene.model=square", "scene.variant=bump", NULL}, *sy[] = {"scene.model=square",
                        "scene.variant=bump", "scene.up=y", NULL};
    assert_int_equal(tu_scene(&a, NULL, sq), 0);
    assert_int_equal(tu_scene(&b, NULL, sy), 0);
    surface_pt p, q;
    a.surf[0].eval(&a.surf[0], 0.3, 0.6, &p);
    b.surf[0].eval(&b.surf[0], 0.3, 0.6, &q);
    double g[3], h[3], n[3];
    surface_position(&a.surf[0], 0.3, 0.6, g);
    surface_position(&b.surf[0], 0.3, 0.6, h);
    TU_CHECK(q.p[0] == p.p[0] && q.p[1] == -p.p[2] && q.p[2] == p.p[1] && q.n[1] == -p.n[2] && q.su[2] == p.su[1] &&
             q.svv[1] == -p.svv[2], "turned eval");
    TU_CHECK(h[0] == g[0] && h[1] == -g[2] && h[2] == g[1], "turned geometry (flat bump square)");
    tu_cross3(q.su, q.sv, n);
    TU_CHECK(tu_angle3(n, q.n) < 1e-12, "normal is still Su x Sv");
    scene_free(&a);
    scene_free(&b);
}

/* Headlight: no covered pixel darker than ambient alone where N.V > 0,
 * and clearly brighter where the diffuse term is worth two 8-bit steps,
 * on the reference and on the machine. */
static void test_headlight(void **st)
{
    (void)st;
    const char *mat = tu_path("hl.ini");
    FILE *f = fopen(mat, "w");
    fputs("[material]\nambient = 0.2, 0.1, 0.3\ndiffuse = 0.6, 0.5, 0.4\nspecular = 0.2, 0.2, 0.2\nshininess = 30\n", f);
    fclose(f);
    char mk[600];
    snprintf(mk, sizeof mk, "material.preset=%s", mat);
    const char *models[][2] = {{"scene.model=teapot", NULL}, {"scene.model=blob", "material.reflect=0,0,0"}};
    const char *views[] = {"camera.orbit=-62,22", "camera.orbit=150,-40"};
    for (int mi = 0; mi < 2; mi++)
        for (int vi = 0; vi < 2; vi++) {
            const char *kv[] = {models[mi][0], mk, views[vi], "light.angle=headlight", "scene.size=48x48",
                                models[mi][1], NULL};
            scene s;
            assert_int_equal(tu_scene(&s, NULL, kv), 0);
            int amb8[3];
            for (int k = 0; k < 3; k++) amb8[k] = (int)floor(255 * s.mat.ambient[k] + 0.5);
            camera_view v;
            assert_int_equal(camera_setup(&v, &s.cam, s.width, s.height), 0);
            mesh m;
            assert_int_equal(mesh_tessellate(&s, s.tess, &m), 0);
            ref_opts ro = {.w = 48, .h = 48, .normals = REF_EXACT, .threads = 2};
            ref_image im;
            assert_int_equal(ref_render_mesh(&s, &m, &ro, &im), 0);
            pn_config cfg;
            config_defaults(&cfg);
            cfg.region = 16;
            setup_opts so = {0};
            assert_int_equal(setup_parse_mode(s.surf[0].kind == SURFACE_BEZIER ? "exact" : "poly:4", &so), 0);
            so.w = so.h = 48;
            render_result r;
            assert_int_equal(render_run(&s, &m, &cfg, &so, 0, 2, &r), 0);
            long lit = 0;
            for (int p = 0; p < 48 * 48; p++) {
                for (int pass = 0; pass < 2; pass++) {
                    double n[3];
                    const unsigned char *rgb = pass ? r.f.rgb + 3 * p : im.rgb8 + 3 * p;
                    if (pass ? r.f.surf[p] < 0 : !im.alpha[p]) continue;
                    for (int k = 0; k < 3; k++) n[k] = pass ? r.f.n[3 * p + k] : im.n[3 * p + k];
                    double nv = tu_dot3(n, v.V);
                    if (!(nv > 0)) continue;
                    for (int k = 0; k < 3; k++)
                        TU_CHECK(rgb[k] >= amb8[k], "%s %s: pixel %d channel %d: %d below ambient %d (N.V %g)",
                                 models[mi][0], pass ? "machine" : "reference", p, k, rgb[k], amb8[k], nv);
                    if (nv > 2.0 / (255 * 0.4)) {
                        TU_CHECK(rgb[2] >= amb8[2] + 2, "%s %s: pixel %d unlit (N.V %g)", models[mi][0],
                                 pass ? "machine" : "reference", p, nv);
                        lit++;
                    }
                }
            }
            TU_CHECK(lit > 200, "%s: only %ld lit pixels checked", models[mi][0], lit);
            render_result_free(&r);
            ref_image_free(&im);
            mesh_free(&m);
            scene_free(&s);
        }
}

int main(void)
{
    const struct CMUnitTest t[] = {
        cmocka_unit_test(test_fit_any_model), cmocka_unit_test(test_fit_random), cmocka_unit_test(test_orbit),
        cmocka_unit_test(test_rel_dir),       cmocka_unit_test(test_up_axis),    cmocka_unit_test(test_headlight),
    };
    return cmocka_run_group_tests_name("camera", t, tu_scratch_setup, tu_scratch_teardown);
}
