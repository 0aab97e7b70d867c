/* Scenes: the BPT reader (good and malformed files), the built-in scenes
 * and their errors, tessellation counts and welding, the blob and the
 * square's surfaces, and camera framing. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "geom/bezier.h"
#include "geom/blob.h"
#include "geom/bpt.h"
#include "geom/scene.h"
#include "geom/square.h"
#include "tu.h"


/* ---- BPT ----------------------------------------------------------------- */

static int read_text(const char *text, bezier_patch **pp, int *n)
{
    FILE *f = tu_text_file(text);
    int rc = bpt_read_stream(f, "mem.bpt", pp, n);
    fclose(f);
    return rc;
}

static void test_bpt_teapot_file(void **st)
{
    (void)st;
    bezier_patch *pp;
    int n;
    assert_int_equal(bpt_read("data/teapot.bpt", &pp, &n), 0);
    assert_int_equal(n, TEAPOT_NPATCH);
    for (int k = 0; k < n; k++) {
        bezier_patch q;
        bpt_patch_from_pts(3, 3, teapot_pts + 16 * k, &q);
        TU_CHECK(pp[k].du == 3 && pp[k].dv == 3, "patch %d degrees", k);
        TU_CHECK(!memcmp(pp[k].cp, q.cp, sizeof(double[16][3])), "patch %d differs from teapot_data.c", k);
    }
    free(pp);
    /* The four bottom patches are 28-31: flat-ish at z <= 0.15 around the
     * origin, which is their collapsed row. */
    for (int k = 0; k < TEAPOT_NPATCH; k++) {
        int low = 1;
        for (int i = 0; i < 16; i++) low &= teapot_pts[16 * k + i][2] <= 0.15;
        TU_CHECK(low == (k >= 28), "patch %d: bottom = %d", k, low);
    }
}

/* Point k of a (du,dv) patch is P_ij with i = k % (du+1), j = k / (du+1). */
static void test_bpt_order(void **st)
{
    (void)st;
    char text[8192];
    for (int du = 1; du <= 7; du++)
        for (int dv = 1; dv <= 7; dv += 2) {
            int len = snprintf(text, sizeof text, "2\n%d %d\n", du, dv);
            for (int k = 0; k < (du + 1) * (dv + 1); k++) len += snprintf(text + len, sizeof text - len, "%d 0.5 -1e-3\n", k);
            len += snprintf(text + len, sizeof text - len, "\t1  1 \r\n 1 2 3\n4 5 6\r\n7 8 9\n1e1 11 12\n\n\n");
            bezier_patch *pp;
            int n;
            assert_int_equal(read_text(text, &pp, &n), 0);
            assert_int_equal(n, 2);
            TU_CHECK(pp[0].du == du && pp[0].dv == dv, "degrees");
            for (int i = 0; i <= du; i++)
                for (int j = 0; j <= dv; j++) {
                    const double *c = pp[0].cp[i * (dv + 1) + j];
                    TU_CHECK(c[0] == j * (du + 1) + i && c[1] == 0.5 && c[2] == -1e-3, "(%d,%d) P_%d%d = %g", du, dv, i,
                          j, c[0]);
                }
            TU_CHECK(pp[1].du == 1 && pp[1].dv == 1 && pp[1].cp[1][0] == 7 && pp[1].cp[2][0] == 4 &&
                      pp[1].cp[3][0] == 10, "second patch, CR LF and tabs");
            free(pp);
        }
}

static void test_bpt_malformed(void **st)
{
    (void)st;
    static const struct { const char *text, *want; } cases[] = {
        {"", "mem.bpt:1: expected the patch count (an integer 1..1000000), got end of file"},
        {"\n\n", "mem.bpt:3: expected the patch count"},
        {"x\n", "mem.bpt:1: expected the patch count (an integer 1..1000000), got 'x'"},
        {"0\n", "mem.bpt:1: expected the patch count"},
        {"1.5\n", "mem.bpt:1: expected the patch count"},
        {"1 2\n", "mem.bpt:1: expected the patch count"},
        {"1\n3\n", "mem.bpt:2: expected the degrees 'du dv' of patch 1 of 1 (integers 1..7), got '3'"},
        {"1\n3 8\n", "mem.bpt:2: expected the degrees 'du dv' of patch 1 of 1"},
        {"1\n0 3\n", "mem.bpt:2: expected the degrees"},
        {"1\n3.0 3\n", "mem.bpt:2: expected the degrees"},
        {"1\n1 1\n0 0 0\n0 0\n", "mem.bpt:4: expected control point 2 of 4 of patch 1 ('x y z', finite numbers), got '0 0'"},
        {"1\n1 1\n0 0 0\n0 0 nan\n", "mem.bpt:4: expected control point 2 of 4"},
        {"1\n1 1\n0 0 0\n0 0 1e999\n", "mem.bpt:4: expected control point 2 of 4"},
        {"1\n1 1\n0 0 0\n0 0 1 4\n", "mem.bpt:4: expected control point 2 of 4"},
        {"1\n1 1\n0 0 0\n0 0 1x\n", "mem.bpt:4: expected control point 2 of 4"},
        {"1\n1 1\n0 0 0\n\n1 1 1\n", "mem.bpt:6: expected control point 3 of 4 of patch 1 ('x y z', finite numbers), got end of file"},
        {"1\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n1 1\n", "mem.bpt:7: expected end of file after 1 patches, got '1 1'"},
        {"2\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n", "mem.bpt:7: expected the degrees 'du dv' of patch 2 of 2 (integers 1..7), got end of file"},
        {"1\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 0 and a very long tail of text that goes on and on\n",
         "got '1 1 0 and a very long tail of text that goes...'"},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        bezier_patch *pp = (bezier_patch *)&pp;
        int n = -1;
        tu_capture_begin();
        int rc = read_text(cases[c].text, &pp, &n);
        const char *msg = tu_capture_end();
        char ctx[32];
        snprintf(ctx, sizeof ctx, "case %zu", c);
        TU_CHECK(rc == 2, "%s: rc %d", ctx, rc);
        TU_CHECK(pp == NULL && n == 0, "%s: output not cleared", ctx);
        tu_one_line(msg, cases[c].want);
    }
    /* a line past BPT_MAX_LINE is refused without reading it whole; a NUL
     * byte would hide the rest of its line from the parser */
    bezier_patch *pp;
    int n;
    static char lng[BPT_MAX_LINE + 16];
    memcpy(lng, "1\n1 1\n", 6);
    memset(lng + 6, '0', BPT_MAX_LINE + 1);
    tu_capture_begin();
    int rc = read_text(lng, &pp, &n);
    tu_one_line(tu_capture_end(), "mem.bpt:3: line longer than 4096 bytes");
    assert_int_equal(rc, 2);
    memset(lng + 6 + BPT_MAX_LINE, 0, 1);
    strcat(lng, "\n0 0 0\n");
    tu_capture_begin();
    rc = read_text(lng, &pp, &n); /* exactly BPT_MAX_LINE bytes: read, then parsed */
    tu_one_line(tu_capture_end(), "mem.bpt:3: expected control point 1 of 4");
    assert_int_equal(rc, 2);
    static const char nul[] = "1\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 0\0 junk\n";
    FILE *f = tu_bytes_file(nul, sizeof nul - 1);
    tu_capture_begin();
    rc = bpt_read_stream(f, "mem.bpt", &pp, &n);
    fclose(f);
    tu_one_line(tu_capture_end(), "mem.bpt:6: NUL byte in the line");
    assert_int_equal(rc, 2);
    tu_capture_begin();
    rc = bpt_read("/nonexistent/none.bpt", &pp, &n);
    tu_one_line(tu_capture_end(), "cannot read /nonexistent/none.bpt: No such file or directory");
    assert_int_equal(rc, 2);
    tu_capture_begin();
    rc = bpt_read("/tmp", &pp, &n);
    tu_one_line(tu_capture_end(), "cannot read /tmp: Is a directory");
    assert_int_equal(rc, 2);
}

/* ---- scenes ------------------------------------------------------------- */

static void check_scene_sane(const scene *s, const char *ctx)
{
    TU_CHECK(s->nsurf > 0 && s->surf, "%s: no surfaces", ctx);
    TU_CHECK(s->width == 512 && s->height == 512, "%s: size", ctx);
    TU_CHECK(s->tess >= 1, "%s: tess", ctx);
    TU_CHECK(fabs(tu_len3(s->light.dir) - 1) < 1e-12, "%s: light not unit", ctx);
    double d[3] = {s->cam.at[0] - s->cam.eye[0], s->cam.at[1] - s->cam.eye[1], s->cam.at[2] - s->cam.eye[2]};
    TU_CHECK(tu_len3(d) > 0 && s->cam.fovy_deg > 0 && s->cam.fovy_deg < 180, "%s: camera", ctx);
    for (int i = 0; i < s->nsurf; i++) TU_CHECK(s->surf[i].eval && s->surf[i].id == i, "%s: surface %d", ctx, i);
}

static void test_scene_builtin(void **st)
{
    (void)st;
    scene s;
    static const struct { const char *name, *view, *variant; int nsurf, tess, env; } ok[] = {
        {"teapot", NULL, NULL, 28, 3, 0},        {"teapot", "default", NULL, 28, 3, 0},
        {"teapot", "spout", NULL, 28, 3, 0},     {"teapot32", NULL, NULL, 32, 3, 0},
        {"teapot32", "spout", NULL, 32, 3, 0},   {"blob", NULL, NULL, 1, 8, 1},
        {"blob", "default", NULL, 1, 8, 1},      {"square", NULL, NULL, 1, 64, 0},
        {"square", NULL, "true", 1, 64, 0},      {"square", NULL, "displace", 1, SQUARE_COARSE, 0},
        {"square", NULL, "bump", 1, 1, 0},       {"square", "default", "both", 1, SQUARE_COARSE, 0},
        {"bpt:data/teapot.bpt", NULL, NULL, 32, 3, 0},
    };
    for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
        char ctx[64];
        snprintf(ctx, sizeof ctx, "%s/%s/%s", ok[i].name, ok[i].view ? ok[i].view : "-",
                 ok[i].variant ? ok[i].variant : "-");
        TU_CHECK(scene_load(&s, ok[i].name, ok[i].view, ok[i].variant) == 0, "%s: load failed", ctx);
        check_scene_sane(&s, ctx);
        TU_CHECK(s.nsurf == ok[i].nsurf && s.tess == ok[i].tess && s.env.enabled == ok[i].env, "%s: nsurf %d tess %d",
              ctx, s.nsurf, s.tess);
        scene_free(&s);
        TU_CHECK(s.surf == NULL && s.nsurf == 0, "%s: not cleared by free", ctx);
    }
    /* teapot = the first 28 patches of teapot32; bpt: the same data */
    scene a, b;
    assert_int_equal(scene_load(&a, "teapot", NULL, NULL), 0);
    assert_int_equal(scene_load(&b, "bpt:data/teapot.bpt", NULL, NULL), 0);
    for (int k = 0; k < a.nsurf; k++)
        TU_CHECK(a.surf[k].kind == SURFACE_BEZIER && !memcmp(&a.surf[k].bez, &b.surf[k].bez, sizeof a.surf[k].bez),
              "teapot patch %d", k);
    scene_free(&a);
    scene_free(&b);
    /* the blob's box: the named colours, all six distinct */
    assert_int_equal(scene_load(&a, "blob", NULL, NULL), 0);
    TU_CHECK(a.env.face[4][1] > a.env.face[4][0] && a.env.face[4][1] > a.env.face[4][2], "ceiling (+Z) not green");
    TU_CHECK(a.env.face[0][0] > a.env.face[0][1] && a.env.face[0][2] > a.env.face[0][1], "side wall (+X) not magenta");
    TU_CHECK(a.env.face[3][0] == a.env.face[3][1] && a.env.face[3][1] == a.env.face[3][2], "facing wall not grey");
    TU_CHECK(a.cam.eye[1] < 0, "viewer not on the grey (-Y) side");
    for (int f = 0; f < 6; f++)
        for (int g = f + 1; g < 6; g++)
            TU_CHECK(memcmp(a.env.face[f], a.env.face[g], sizeof a.env.face[f]), "faces %d and %d equal", f, g);
    TU_CHECK(a.mat.diffuse[0] == 0 && a.mat.reflect[0] > 0.5 && a.mat.ambient[0] < 0.1, "blob material");
    scene_free(&a);
}

static void test_scene_errors(void **st)
{
    (void)st;
    char path[] = "/tmp/pnsim_test_scene_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    fputs("1\n3 3\n0 0 0\n", f);
    fclose(f);
    char bad_bpt[64], want_bpt[96];
    snprintf(bad_bpt, sizeof bad_bpt, "bpt:%s", path);
    snprintf(want_bpt, sizeof want_bpt, "%s:4: expected control point 2 of 16 of patch 1", path);
    const struct { const char *name, *view, *variant, *want; } cases[] = {
        {"teapot3", NULL, NULL, "unknown scene 'teapot3' (teapot, teapot32, blob, square, bpt:FILE)"},
        {"", NULL, NULL, "no scene name"},
        {"teapot", "top", NULL, "unknown view 'top' for scene teapot (default, spout)"},
        {"teapot32", "Spout", NULL, "unknown view 'Spout' for scene teapot32"},
        {"blob", "spout", NULL, "unknown view 'spout' for scene blob (default)"},
        {"square", "spout", "bump", "unknown view 'spout' for scene square"},
        {"teapot", NULL, "bump", "scene teapot has no variants"},
        {"blob", NULL, "true", "scene blob has no variants"},
        {"square", NULL, "flat", "unknown variant 'flat' for scene square (true, displace, bump, both)"},
        {"bpt:", NULL, NULL, "scene bpt: needs a file name"},
        {"bpt:/nonexistent.bpt", NULL, NULL, "cannot read /nonexistent.bpt"},
        {bad_bpt, NULL, NULL, want_bpt},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        scene s;
        tu_capture_begin();
        int rc = scene_load(&s, cases[i].name, cases[i].view, cases[i].variant);
        const char *msg = tu_capture_end();
        TU_CHECK(rc == 2, "case %zu: rc %d", i, rc);
        TU_CHECK(s.surf == NULL && s.nsurf == 0, "case %zu: scene not cleared", i);
        tu_one_line(msg, cases[i].want);
        scene_free(&s);
    }
    remove(path);
    scene s;
    mesh m;
    assert_int_equal(scene_load(&s, "blob", NULL, NULL), 0);
    tu_capture_begin();
    int rc = mesh_tessellate(&s, 0, &m);
    tu_one_line(tu_capture_end(), "tessellation 0 out of range 1..1024");
    assert_int_equal(rc, 2);
    TU_CHECK(m.v == NULL && m.nt == 0, "mesh not empty after error");
    tu_capture_begin();
    rc = mesh_tessellate(&s, 1025, &m);
    tu_one_line(tu_capture_end(), "tessellation 1025 out of range");
    assert_int_equal(rc, 2);
    scene_free(&s);
}

/* ---- tessellation ------------------------------------------------------- */

static void test_tess_counts(void **st)
{
    (void)st;
    static const struct { const char *name, *variant; int g, nt; } cases[] = {
        {"teapot", NULL, 3, 504},  {"teapot32", NULL, 3, 576}, {"blob", NULL, 8, 128},   {"blob", NULL, 7, 98},
        {"blob", NULL, 6, 72},     {"square", "true", 64, 8192}, {"square", "bump", 1, 2}, {"square", "both", 4, 32},
        {"teapot", NULL, 1, 56},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        scene s;
        mesh m;
        assert_int_equal(scene_load(&s, cases[i].name, NULL, cases[i].variant), 0);
        assert_int_equal(mesh_tessellate(&s, cases[i].g, &m), 0);
        int g = cases[i].g;
        TU_CHECK(m.nt == cases[i].nt, "%s g=%d: %d triangles, want %d", cases[i].name, g, m.nt, cases[i].nt);
        TU_CHECK(m.nv == s.nsurf * (g + 1) * (g + 1), "%s: %d vertices", cases[i].name, m.nv);
        for (int t = 0; t < m.nt; t++)
            for (int k = 0; k < 3; k++) TU_CHECK(m.t[t].v[k] >= 0 && m.t[t].v[k] < m.nv, "index");
        /* vertices: grid (u,v), their surface, unit normal = normalized eval n */
        for (int v = 0; v < m.nv; v++) {
            const mesh_vert *mv = &m.v[v];
            int k = v / ((g + 1) * (g + 1)), r = v % ((g + 1) * (g + 1));
            TU_CHECK(mv->surf == k && mv->uv[0] == (double)(r % (g + 1)) / g && mv->uv[1] == (double)(r / (g + 1)) / g,
                  "vertex %d uv/surf", v);
            const surface *sf = &s.surf[k];
            surface_pt pt;
            sf->eval(sf, mv->uv[0], mv->uv[1], &pt);
            double nh[3], p[3];
            surface_unit_normal(&pt, nh);
            TU_CHECK(!memcmp(nh, mv->n, sizeof nh), "vertex %d normal is not the unit eval normal", v);
            TU_CHECK(fabs(tu_len3(mv->n) - 1) < 1e-15, "vertex %d normal length", v);
            surface_position(sf, mv->uv[0], mv->uv[1], p);
            double d[3] = {p[0] - mv->p[0], p[1] - mv->p[1], p[2] - mv->p[2]};
            TU_CHECK(tu_len3(d) < 1e-7, "vertex %d position not the surface's (%g)", v, tu_len3(d));
        }
        mesh_free(&m);
        scene_free(&s);
    }
}

/* Coincident vertices (within 1e-7) have identical bits. */
static int check_welded(const mesh *m, int *cross_pairs)
{
    int bad = 0;
    *cross_pairs = 0;
    for (int a = 0; a < m->nv; a++)
        for (int b = a + 1; b < m->nv; b++) {
            const double *p = m->v[a].p, *q = m->v[b].p;
            if (fabs(p[0] - q[0]) > 1e-7 || fabs(p[1] - q[1]) > 1e-7 || fabs(p[2] - q[2]) > 1e-7) continue;
            if (memcmp(p, q, sizeof(double[3]))) bad++;
            if (m->v[a].surf != m->v[b].surf) (*cross_pairs)++;
        }
    return bad;
}

static void remap_u(const bezier_patch *in, bezier_patch *out)
{
    *out = *in;
    for (int i = 0; i <= in->du; i++)
        memcpy(out->cp[i * (in->dv + 1)], in->cp[(in->du - i) * (in->dv + 1)], sizeof(double[3]) * (in->dv + 1));
}

static void test_tess_weld(void **st)
{
    (void)st;
    for (int g = 3; g <= 7; g += 2) {
        scene s;
        mesh m;
        assert_int_equal(scene_load(&s, "teapot32", NULL, NULL), 0);
        assert_int_equal(mesh_tessellate(&s, g, &m), 0);
        int cross;
        TU_CHECK(check_welded(&m, &cross) == 0, "teapot32 g=%d: coincident vertices differ", g);
        /* every patch border meets another patch somewhere */
        TU_CHECK(cross > 32 * g, "teapot32 g=%d: only %d shared vertices", g, cross);
        mesh_free(&m);
        scene_free(&s);
    }
    /* Two neighbours parameterized in opposite directions along their
     * shared edge: evaluated separately their border points differ in the
     * last bits; tessellated they must be identical. */
    bezier_patch up, low, lowr;
    bpt_patch_from_pts(3, 3, teapot_pts + 16 * 4, &up);  /* upper body, v = 1 at z = 0.9 */
    bpt_patch_from_pts(3, 3, teapot_pts + 16 * 8, &low); /* lower body, v = 0 at z = 0.9 */
    remap_u(&low, &lowr);
    surface sf[2];
    bezier_surface(&sf[0], &up, 0);
    bezier_surface(&sf[1], &lowr, 1);
    scene s;
    memset(&s, 0, sizeof s);
    snprintf(s.name, sizeof s.name, "weld");
    s.surf = sf;
    s.nsurf = 2;
    int raw_diff = 0;
    for (int g = 2; g <= 40; g++) {
        for (int i = 0; i <= g; i++) {
            surface_pt a, b;
            bezier_eval(&up, (double)i / g, 1, &a);
            bezier_eval(&lowr, (double)(g - i) / g, 0, &b);
            double d[3] = {a.p[0] - b.p[0], a.p[1] - b.p[1], a.p[2] - b.p[2]};
            TU_CHECK(tu_len3(d) < 1e-12, "the test patches do not share their edge");
            raw_diff += memcmp(a.p, b.p, sizeof a.p) != 0;
        }
        mesh m;
        assert_int_equal(mesh_tessellate(&s, g, &m), 0);
        int cross;
        TU_CHECK(check_welded(&m, &cross) == 0, "reversed neighbours g=%d: shared edge not welded", g);
        TU_CHECK(cross >= g + 1, "g=%d: shared edge has %d coincident pairs", g, cross);
        mesh_free(&m);
    }
    TU_CHECK(raw_diff > 0, "raw evaluation never differed: the weld test proves nothing");
}

/* Triangles are counter-clockwise seen from the normal's side. */
static void test_tess_orientation(void **st)
{
    (void)st;
    const char *names[] = {"blob", "teapot32", "square"};
    for (int c = 0; c < 3; c++) {
        scene s;
        mesh m;
        assert_int_equal(scene_load(&s, names[c], NULL, NULL), 0);
        assert_int_equal(mesh_tessellate(&s, 16, &m), 0);
        int degenerate = 0;
        for (int t = 0; t < m.nt; t++) {
            const mesh_vert *a = &m.v[m.t[t].v[0]], *b = &m.v[m.t[t].v[1]], *d = &m.v[m.t[t].v[2]];
            double e1[3], e2[3], fn[3], vn[3];
            for (int k = 0; k < 3; k++) {
                e1[k] = b->p[k] - a->p[k];
                e2[k] = d->p[k] - a->p[k];
                vn[k] = a->n[k] + b->n[k] + d->n[k];
            }
            tu_cross3(e1, e2, fn);
            if (tu_len3(fn) == 0) { degenerate++; continue; }
            TU_CHECK(tu_dot3(fn, vn) > 0, "%s triangle %d is clockwise", names[c], t);
        }
        /* only the blob's pole quads and the teapot's collapsed rows */
        TU_CHECK(degenerate == (c == 0 ? 32 : c == 1 ? 8 * 16 : 0), "%s: %d zero-area triangles", names[c], degenerate);
        mesh_free(&m);
        scene_free(&s);
    }
}

/* ---- framing -------------------------------------------------------------- */

/* Screen position in [-1,1]^2 (camera.h conventions, square image). */
static int project(const camera *c, const double p[3], double *x, double *y)
{
    double f[3], r[3], d[3], q[3];
    for (int k = 0; k < 3; k++) { f[k] = c->at[k] - c->eye[k]; q[k] = p[k] - c->eye[k]; }
    tu_unit3(f, f);
    tu_cross3(f, c->up, r);
    tu_unit3(r, r);
    tu_cross3(f, r, d);
    double z = tu_dot3(q, f), t = tan(c->fovy_deg * M_PI / 360);
    if (z <= 0) return -1;
    *x = tu_dot3(q, r) / z / t;
    *y = tu_dot3(q, d) / z / t;
    return 0;
}

static void test_framing(void **st)
{
    (void)st;
    const struct { const char *name, *variant; double margin; } cases[] = {
        {"teapot", NULL, 0.98}, {"teapot32", NULL, 0.98}, {"blob", NULL, 0.95},
        {"square", "true", 0.98}, {"square", "bump", 0.98}, {"bpt:data/teapot.bpt", NULL, 0.98},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        scene s;
        mesh m;
        assert_int_equal(scene_load(&s, cases[i].name, NULL, cases[i].variant), 0);
        assert_int_equal(mesh_tessellate(&s, 16, &m), 0);
        double ext = 0;
        for (int v = 0; v < m.nv; v++) {
            double x, y;
            TU_CHECK(project(&s.cam, m.v[v].p, &x, &y) == 0, "%s: vertex behind the camera", cases[i].name);
            TU_CHECK(fabs(x) < cases[i].margin && fabs(y) < cases[i].margin, "%s: vertex %d out of frame (%g,%g)",
                  cases[i].name, v, x, y);
            ext = fmax(ext, fmax(fabs(x), fabs(y)));
        }
        TU_CHECK(ext > 0.6, "%s: the object fills only %g of the frame", cases[i].name, ext);
        mesh_free(&m);
        scene_free(&s);
    }
    /* spout view: the spout (patch 16) fills the middle of the frame; the
     * body's far side is out of it */
    scene s;
    assert_int_equal(scene_load(&s, "teapot", "spout", NULL), 0);
    for (int j = 0; j <= 8; j++) {
        surface_pt q;
        s.surf[16].eval(&s.surf[16], 0.5, 0.3 + 0.05 * j, &q);
        double x, y;
        assert_int_equal(project(&s.cam, q.p, &x, &y), 0);
        TU_CHECK(fabs(x) < 0.7 && fabs(y) < 0.7, "spout elbow not central (%g,%g)", x, y);
    }
    const double far[3] = {-2, 0, 1};
    double x, y;
    TU_CHECK(project(&s.cam, far, &x, &y) || fabs(x) > 1 || fabs(y) > 1, "spout view shows the handle side");
    scene_free(&s);
}

/* ---- blob ------------------------------------------------------------------- */

static void test_blob(void **st)
{
    (void)st;
    surface b;
    blob_surface(&b);
    const double h = 1e-5;
    int neg = 0, pos = 0, total = 0, changes = 0;
    for (int j = 0; j <= 40; j++)
        for (int i = 0; i <= 40; i++) {
            double u = i / 40.0, v = j / 40.0;
            surface_pt c, a, bb, d, e;
            b.eval(&b, u, v, &c);
            /* outward, and the closed form n = r q - grad_T r */
            double q[3], g[3], l = tu_len3(c.p);
            tu_unit3(c.p, q);
            double r = blob_radius(q, g), gq = tu_dot3(g, q), nf[3];
            TU_CHECK(fabs(r - l) < 1e-14, "radius");
            for (int k = 0; k < 3; k++) nf[k] = r * q[k] - (g[k] - gq * q[k]);
            TU_CHECK(tu_dot3(c.n, c.p) > 0, "blob normal inward at (%g,%g)", u, v);
            TU_CHECK(tu_angle3(nf, c.n) < 1e-9, "blob normal off the closed form at (%g,%g): %g", u, v, tu_angle3(nf, c.n));
            TU_CHECK(c.degenerate == (j == 0 || j == 40), "blob degenerate flag at (%g,%g)", u, v);
            if (c.degenerate) {
                TU_CHECK(fabs(tu_len3(c.n) - 1) < 1e-15, "pole normal not unit");
                surface_pt in;
                b.eval(&b, u, j ? 1 - 1e-7 : 1e-7, &in);
                TU_CHECK(tu_angle3(in.n, c.n) < 1e-5, "pole limit off the nearby normal");
                TU_CHECK(c.p[0] == 0 && c.p[1] == 0, "pole not on the axis");
                continue;
            }
            b.eval(&b, u + h, v, &a);
            b.eval(&b, u - h, v, &bb);
            b.eval(&b, u, v + h, &d);
            b.eval(&b, u, v - h, &e);
            for (int k = 0; k < 3; k++) {
                double sc = 1 + fabs(c.suu[k]) + fabs(c.svv[k]);
                TU_CHECK(fabs((a.p[k] - bb.p[k]) / (2 * h) - c.su[k]) < 1e-6 * sc, "blob Su");
                TU_CHECK(fabs((d.p[k] - e.p[k]) / (2 * h) - c.sv[k]) < 1e-6 * sc, "blob Sv");
                TU_CHECK(fabs((a.su[k] - bb.su[k]) / (2 * h) - c.suu[k]) < 1e-5 * sc, "blob Suu");
                TU_CHECK(fabs((d.su[k] - e.su[k]) / (2 * h) - c.suv[k]) < 1e-5 * sc, "blob Suv");
                TU_CHECK(fabs((d.sv[k] - e.sv[k]) / (2 * h) - c.svv[k]) < 1e-5 * sc, "blob Svv");
            }
            double K = surface_gauss_curv(&c);
            neg += K < 0;
            pos += K > 0;
            total++;
        }
    /* saddles exist, and so do parabolic curves between them and the rest */
    TU_CHECK(neg > total / 20 && pos > total / 2, "blob curvature: %d of %d hyperbolic", neg, total);
    for (int j = 1; j < 40; j++) {
        int last = 0;
        for (int i = 0; i <= 80; i++) {
            surface_pt c;
            b.eval(&b, i / 80.0, j / 40.0, &c);
            int sg = surface_curv_sign(&c);
            if (sg && last && sg != last) changes++;
            if (sg) last = sg;
        }
    }
    TU_CHECK(changes >= 20, "only %d parabolic crossings", changes);
    /* the pole normal is one direction for every u */
    surface_pt p0, p1;
    b.eval(&b, 0, 1, &p0);
    b.eval(&b, 0.37, 1, &p1);
    TU_CHECK(!memcmp(p0.n, p1.n, sizeof p0.n) && !memcmp(p0.p, p1.p, sizeof p0.p), "north pole depends on u");
    /* the seam u = 0 / u = 1 is exact */
    b.eval(&b, 0, 0.3, &p0);
    b.eval(&b, 1, 0.3, &p1);
    TU_CHECK(!memcmp(p0.p, p1.p, sizeof p0.p), "seam not exact");
}

/* ---- square ---------------------------------------------------------------- */

static void test_square(void **st)
{
    (void)st;
    const square_par *pt = square_params(SQUARE_TRUE), *pd = square_params(SQUARE_DISPLACE);
    for (int k = 0; k < SQUARE_NTERM; k++) {
        double f = hypot(pt->fx[k], pt->fy[k]);
        TU_CHECK(f >= 2 && f <= 6 && fabs(pt->amp[k] * f - SQUARE_AMP) < 1e-15, "noise term %d", k);
    }
    surface s[4];
    for (int v = 0; v < 4; v++) square_surface(&s[v], (square_variant)v);
    const double h = 1e-5;
    double maxang_disp = 0, maxz = 0;
    for (int j = 0; j <= 32; j++)
        for (int i = 0; i <= 32; i++) {
            double u = i / 32.0, v = j / 32.0;
            surface_pt c[4];
            for (int k = 0; k < 4; k++) s[k].eval(&s[k], u, v, &c[k]);
            /* true, bump and both shade the same displaced surface */
            const size_t cmp = offsetof(surface_pt, degenerate);
            TU_CHECK(!memcmp(&c[0], &c[2], cmp) && !memcmp(&c[0], &c[3], cmp), "shading surfaces");
            double p[3];
            surface_position(&s[2], u, v, p);
            TU_CHECK(p[0] == 2 * u - 1 && p[1] == 2 * v - 1 && p[2] == 0, "bump geometry not flat");
            TU_CHECK(s[0].geom == NULL && s[1].geom == NULL && s[3].geom == NULL, "geom");
            maxang_disp = fmax(maxang_disp, tu_angle3(c[0].n, c[1].n));
            maxz = fmax(maxz, fabs(c[0].p[2]));
            for (int k = 0; k < 2; k++) {
                surface_pt a, b, d, e;
                s[k].eval(&s[k], u + h, v, &a);
                s[k].eval(&s[k], u - h, v, &b);
                s[k].eval(&s[k], u, v + h, &d);
                s[k].eval(&s[k], u, v - h, &e);
                /* Hermite second derivatives jump at cell borders */
                int border = k == 1 && (fmod(u * SQUARE_COARSE, 1) == 0 || fmod(v * SQUARE_COARSE, 1) == 0);
                double tol = border ? 1e-3 : 1e-6;
                for (int q = 0; q < 3; q++) {
                    TU_CHECK(fabs((a.p[q] - b.p[q]) / (2 * h) - c[k].su[q]) < tol, "square %d Su", k);
                    TU_CHECK(fabs((d.p[q] - e.p[q]) / (2 * h) - c[k].sv[q]) < tol, "square %d Sv", k);
                    if (border) continue;
                    TU_CHECK(fabs((a.su[q] - b.su[q]) / (2 * h) - c[k].suu[q]) < 1e-4, "square %d Suu", k);
                    TU_CHECK(fabs((d.su[q] - e.su[q]) / (2 * h) - c[k].suv[q]) < 1e-4, "square %d Suv", k);
                    TU_CHECK(fabs((d.sv[q] - e.sv[q]) / (2 * h) - c[k].svv[q]) < 1e-4, "square %d Svv", k);
                }
                double n[3];
                tu_cross3(c[k].su, c[k].sv, n);
                TU_CHECK(!memcmp(n, c[k].n, sizeof n) && !c[k].degenerate, "square normal");
            }
        }
    TU_CHECK(maxz > 0.02 && maxz < 0.2, "relief height %g", maxz);
    /* displace lacks the detail between vertices ... */
    TU_CHECK(maxang_disp > 20 * M_PI / 180, "displace normals too close to the true ones (%g rad)", maxang_disp);
    /* ... but matches the true surface at its nodes, and is C1 across cells */
    const int G = SQUARE_COARSE;
    for (int j = 0; j <= G; j++)
        for (int i = 0; i <= G; i++) {
            double u = (double)i / G, v = (double)j / G, dt[5], dd[5];
            double ht = square_height(pt, u, v, dt), hd = square_hermite(pd, u, v, dd);
            TU_CHECK(ht == hd, "displace height at node (%d,%d)", i, j);
            for (int k = 0; k < 2; k++) TU_CHECK(fabs(dt[k] - dd[k]) < 1e-13, "displace slope at node (%d,%d)", i, j);
            if (i > 0 && i < G) {
                double l[5], r[5];
                square_hermite(pd, u - 1e-13, v + 0.3 / G, l);
                square_hermite(pd, u + 1e-13, v + 0.3 / G, r);
                TU_CHECK(fabs(l[0] - r[0]) < 1e-9 && fabs(l[1] - r[1]) < 1e-9, "displace not C1 across u = %g", u);
            }
        }
    square_variant v;
    TU_CHECK(square_variant_parse("both", &v) == 0 && v == SQUARE_BOTH && square_variant_parse("Both", &v) == -1,
          "variant parse");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bpt_teapot_file), cmocka_unit_test(test_bpt_order),
        cmocka_unit_test(test_bpt_malformed),   cmocka_unit_test(test_scene_builtin),
        cmocka_unit_test(test_scene_errors),    cmocka_unit_test(test_tess_counts),
        cmocka_unit_test(test_tess_weld),       cmocka_unit_test(test_tess_orientation),
        cmocka_unit_test(test_framing),         cmocka_unit_test(test_blob),
        cmocka_unit_test(test_square),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
