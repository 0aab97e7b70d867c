/* The reference renderer: camera known values, shading formulas against
 * hand-computed values, cube-map lookup, and whole renders of analytic
 * surfaces (planes, paraboloid, saddle) whose right answers are known,
 * then the built-in scenes: a watertight height field, thread-count
 * independence and the refinement check on the teapot. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "geom/bezier.h"
#include "geom/camera.h"
#include "report/image.h"
#include "setup/raster.h"
#include "ref/ref.h"
#include "util/rng.h"
#include "geom/scene.h"
#include "ref/shade.h"
#include "tu.h"

static double angle_deg(const double a[3], const double b[3]) { return tu_angle3(a, b) * 180.0 / M_PI; }

/* ---- analytic test surfaces: z = h(x,y) over x = 2u-1, y = 2v-1 --------- */

typedef struct hpar { double a, b, z0; } hpar; /* z = z0 + a x^2/2 + b y^2/2 */

static void height_eval(const surface *s, double u, double v, surface_pt *o)
{
    const hpar *h = s->par;
    double x = 2 * u - 1, y = 2 * v - 1;
    memset(o, 0, sizeof *o);
    o->p[0] = x; o->p[1] = y; o->p[2] = h->z0 + 0.5 * (h->a * x * x + h->b * y * y);
    o->su[0] = 2; o->su[2] = 2 * h->a * x;
    o->sv[1] = 2; o->sv[2] = 2 * h->b * y;
    o->suu[2] = 4 * h->a;
    o->svv[2] = 4 * h->b;
    o->n[0] = o->su[1] * o->sv[2] - o->su[2] * o->sv[1];
    o->n[1] = o->su[2] * o->sv[0] - o->su[0] * o->sv[2];
    o->n[2] = o->su[0] * o->sv[1] - o->su[1] * o->sv[0];
}

static const hpar PLANE = {0, 0, 0}, PLANE_UP = {0, 0, 0.5}, BOWL = {1, 1, 0}, SADDLE = {1, -1, 0};

static void make_surface(surface *s, int id, const hpar *h)
{
    memset(s, 0, sizeof *s);
    s->kind = SURFACE_SQUARE;
    s->id = id;
    s->par = h;
    s->eval = height_eval;
}

static void base_scene(scene *sc, surface *surf, int nsurf)
{
    memset(sc, 0, sizeof *sc);
    strcpy(sc->name, "test");
    sc->surf = surf;
    sc->nsurf = nsurf;
    sc->cam = (camera){.ortho = 1, .eye = {0, 0, 5}, .at = {0, 0, 0}, .up = {0, 1, 0}, .ortho_h = 2.5};
    sc->light = (light){.dir = {0, 0, 1}, .color = {1, 1, 1}};
    sc->mat.diffuse[0] = sc->mat.diffuse[1] = sc->mat.diffuse[2] = 0.8;
    sc->mat.shininess = 10;
    sc->background[2] = 0.25;
    sc->width = sc->height = 100;
}

/* n x n grid over the surface's (u,v), alternating or random diagonals. */
static void grid_mesh(mesh *m, const surface *surf, int nsurf, int n, rng *r)
{
    int per = (n + 1) * (n + 1);
    m->nv = nsurf * per;
    m->nt = nsurf * 2 * n * n;
    m->v = calloc(m->nv, sizeof *m->v);
    m->t = calloc(m->nt, sizeof *m->t);
    assert_non_null(m->v);
    assert_non_null(m->t);
    int t = 0;
    for (int s = 0; s < nsurf; s++) {
        for (int j = 0; j <= n; j++)
            for (int i = 0; i <= n; i++) {
                mesh_vert *v = &m->v[s * per + j * (n + 1) + i];
                surface_pt sp;
                v->uv[0] = (double)i / n; v->uv[1] = (double)j / n;
                surf[s].eval(&surf[s], v->uv[0], v->uv[1], &sp);
                double l = sqrt(tu_dot3(sp.n, sp.n));
                for (int k = 0; k < 3; k++) { v->p[k] = sp.p[k]; v->n[k] = sp.n[k] / l; }
                v->surf = s;
            }
        for (int j = 0; j < n; j++)
            for (int i = 0; i < n; i++) {
                int a = s * per + j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
                int diag = r ? (int)rng_below(r, 2) : (i + j) & 1;
                int t1[3] = {a, b, c}, t2[3] = {a, c, d};
                if (diag) { t1[2] = d; t2[0] = b; }
                m->t[t].surf = s; memcpy(m->t[t++].v, t1, sizeof t1);
                m->t[t].surf = s; memcpy(m->t[t++].v, t2, sizeof t2);
            }
    }
}

static void free_mesh(mesh *m) { free(m->v); free(m->t); m->v = NULL; m->t = NULL; }

static ref_opts opts(int w, int h, ref_mode mode)
{
    return (ref_opts){.w = w, .h = h, .normals = mode, .threads = 1};
}

/* ---- camera ---------------------------------------------------------------- */

static void test_camera_known(void **st)
{
    (void)st;
    camera c = {.ortho = 0, .eye = {0, 0, 5}, .at = {0, 0, 0}, .up = {0, 1, 0}, .fovy_deg = 90};
    camera_view v;
    assert_int_equal(camera_setup(&v, &c, 200, 100), 0);
    assert_true(fabs(v.k - 50) < 1e-12);
    camera_pt p;
    double p1[3] = {1, 0, 0}, p2[3] = {0, 1, 0}, p3[3] = {0, 0, 2.5}, p4[3] = {0, 0, 4.96}, p5[3] = {1, -2, 0};
    camera_project(&v, p1, &p);
    assert_true(fabs(p.x - 110) < 1e-12 && fabs(p.y - 50) < 1e-12 && fabs(p.z - 5) < 1e-12);
    assert_true(fabs(p.depth - (1 - 0.05 / 5)) < 1e-15);
    assert_int_equal(p.behind, 0);
    camera_project(&v, p2, &p);
    assert_true(fabs(p.x - 100) < 1e-12 && fabs(p.y - 40) < 1e-12);
    camera_project(&v, p3, &p);
    assert_true(fabs(p.x - 100) < 1e-12 && fabs(p.y - 50) < 1e-12 && fabs(p.depth - 0.98) < 1e-15);
    camera_project(&v, p4, &p); /* z = 0.04 < zn = 0.05 */
    assert_int_equal(p.behind, 1);
    assert_true(fabs(v.V[0]) < 1e-15 && fabs(v.V[1]) < 1e-15 && fabs(v.V[2] - 1) < 1e-15);
    /* orthographic: 100/2.5 = 40 pixels per unit */
    c.ortho = 1; c.ortho_h = 2.5;
    assert_int_equal(camera_setup(&v, &c, 200, 100), 0);
    camera_project(&v, p5, &p);
    assert_true(fabs(p.x - 140) < 1e-12 && fabs(p.y - 130) < 1e-12 && fabs(p.depth - 5) < 1e-12);
    /* a side view: eye on +x looking at the origin, z up */
    camera s = {.ortho = 0, .eye = {10, 0, 0}, .at = {0, 0, 0}, .up = {0, 0, 1}, .fovy_deg = 60};
    assert_int_equal(camera_setup(&v, &s, 64, 64), 0);
    double q[3] = {0, 1, 1};
    camera_project(&v, q, &p);
    double k = 32 / tan(M_PI / 6);
    /* right = f x up = (-1,0,0) x (0,0,1) = (0,1,0); down = (0,0,-1) */
    assert_true(fabs(p.x - (32 + k * 0.1)) < 1e-9 && fabs(p.y - (32 - k * 0.1)) < 1e-9);
    /* depth is affine in screen space over a plane (perspective) */
    double a3[3] = {0.3, -1, 2}, b3[3] = {-2, 1.5, -1}, m3[3];
    camera_pt pa, pb, pm;
    camera_project(&v, a3, &pa);
    camera_project(&v, b3, &pb);
    for (int i = 0; i < 3; i++) m3[i] = 0.25 * a3[i] + 0.75 * b3[i];
    camera_project(&v, m3, &pm);
    double t = (pm.x - pa.x) / (pb.x - pa.x);
    assert_true(fabs(pm.y - (pa.y + t * (pb.y - pa.y))) < 1e-9); /* a line stays a line */
    assert_true(fabs(pm.depth - (pa.depth + t * (pb.depth - pa.depth))) < 1e-12);
}

static void test_camera_bad(void **st)
{
    (void)st;
    camera_view v;
    camera c = {.ortho = 0, .eye = {1, 2, 3}, .at = {1, 2, 3}, .up = {0, 1, 0}, .fovy_deg = 40};
    assert_int_equal(camera_setup(&v, &c, 10, 10), 2);
    c.at[2] = 0; c.up[0] = 0; c.up[1] = 0; c.up[2] = 1;
    assert_int_equal(camera_setup(&v, &c, 10, 10), 2); /* up parallel to the view */
    c.up[1] = 1; c.up[2] = 0; c.fovy_deg = 0;
    assert_int_equal(camera_setup(&v, &c, 10, 10), 2);
    c.fovy_deg = 180;
    assert_int_equal(camera_setup(&v, &c, 10, 10), 2);
    c.ortho = 1; c.ortho_h = 0;
    assert_int_equal(camera_setup(&v, &c, 10, 10), 2);
    c.ortho_h = 1;
    assert_int_equal(camera_setup(&v, &c, 10, 10), 0);
}

/* ---- shading -------------------------------------------------------------- */

static void test_shade_formulas(void **st)
{
    (void)st;
    scene sc;
    base_scene(&sc, NULL, 0);
    sc.light.dir[0] = 1; sc.light.dir[1] = 0; sc.light.dir[2] = 1; /* normalized by shade_init */
    sc.light.color[0] = 1; sc.light.color[1] = 0.5; sc.light.color[2] = 0.25;
    for (int k = 0; k < 3; k++) {
        sc.ambient[k] = 0.5;
        sc.mat.ambient[k] = 0.1 * (k + 1);
        sc.mat.diffuse[k] = 0.3;
        sc.mat.specular[k] = 0.4;
        sc.mat.reflect[k] = 0.2;
    }
    sc.mat.shininess = 10;
    sc.env.enabled = 1;
    for (int f = 0; f < 6; f++) for (int k = 0; k < 3; k++) sc.env.face[f][k] = 0.1 * f + 0.01 * k;
    double V[3] = {0, 0, 1};
    shade_ctx c;
    assert_int_equal(shade_init(&c, &sc, V), 0);
    /* N = +z: N.L = cos 45, N.H = cos 22.5, R = V = +z (face 4, centre) */
    double N[3] = {0, 0, 1};
    shade_terms t;
    shade_eval(&c, N, &t);
    double nl = sqrt(0.5), nh = cos(M_PI / 8), spec = pow(nh, 10);
    assert_true(fabs(t.nl - nl) < 1e-15 && fabs(t.nh - nh) < 1e-15 && fabs(t.spec - spec) < 1e-14);
    assert_true(fabs(t.nv - 1) < 1e-15);
    assert_int_equal(t.face, 4);
    assert_true(fabs(t.s - 0.5) < 1e-15 && fabs(t.t - 0.5) < 1e-15);
    for (int k = 0; k < 3; k++) {
        double want = 0.5 * 0.1 * (k + 1) + sc.light.color[k] * (0.3 * nl + 0.4 * spec) + 0.2 * (0.4 + 0.01 * k);
        assert_true(fabs(t.rgb[k] - want) < 1e-14);
    }
    /* N tilted 30 degrees about y toward -x: N.L = cos 75, R from 2(N.V)N - V */
    double a = M_PI / 6, M[3] = {-sin(a), 0, cos(a)};
    shade_eval(&c, M, &t);
    assert_true(fabs(t.nl - cos(75 * M_PI / 180)) < 1e-15);
    assert_true(fabs(t.nh - cos((22.5 + 30) * M_PI / 180)) < 1e-15);
    /* R is V mirrored about N: 60 degrees from +z toward -x */
    assert_true(fabs(t.R[0] + sin(2 * a)) < 1e-15 && fabs(t.R[1]) < 1e-15 && fabs(t.R[2] - cos(2 * a)) < 1e-15);
    assert_int_equal(t.face, 1); /* |Rx| = 0.866 > Rz = 0.5: -X face */
    /* -X: sc = +Rz, tc = -Ry, ma = |Rx| */
    assert_true(fabs(t.s - 0.5 * (0.5 / sin(2 * a) + 1)) < 1e-15 && fabs(t.t - 0.5) < 1e-15);
    /* back-facing: diffuse and specular clamp to 0, ambient + reflection stay */
    double B[3] = {0, 0, -1};
    shade_eval(&c, B, &t);
    assert_true(t.diff == 0 && t.spec == 0);
    assert_true(fabs(t.nv + 1) < 1e-15);
    assert_int_equal(t.face, 4); /* R = 2(-1)(0,0,-1) - (0,0,1) = +z */
    shade_free(&c);
    /* light exactly away from the viewer cannot make H */
    sc.light.dir[0] = 0; sc.light.dir[2] = -1;
    assert_int_equal(shade_init(&c, &sc, V), 2);
    /* clamping: bright light saturates to 1 */
    sc.light.dir[2] = 1;
    sc.light.color[0] = 10;
    assert_int_equal(shade_init(&c, &sc, V), 0);
    double rgb[3];
    shade_pixel(&c, N, rgb);
    assert_true(rgb[0] == 1.0);
    shade_free(&c);
}

static void test_cube_table(void **st)
{
    (void)st;
    static const struct { double R[3]; int face; double s, t; } cases[] = {
        {{1, 0, 0}, 0, 0.5, 0.5},        {{-1, 0, 0}, 1, 0.5, 0.5},
        {{0, 1, 0}, 2, 0.5, 0.5},        {{0, -1, 0}, 3, 0.5, 0.5},
        {{0, 0, 1}, 4, 0.5, 0.5},        {{0, 0, -1}, 5, 0.5, 0.5},
        {{1, -0.5, 0.25}, 0, 0.375, 0.75},  /* +X: sc=-Rz, tc=-Ry */
        {{-1, -0.5, 0.25}, 1, 0.625, 0.75}, /* -X: sc=+Rz, tc=-Ry */
        {{0.25, 1, -0.5}, 2, 0.625, 0.25},  /* +Y: sc=+Rx, tc=+Rz */
        {{0.25, -1, -0.5}, 3, 0.625, 0.75}, /* -Y: sc=+Rx, tc=-Rz */
        {{0.25, -0.5, 1}, 4, 0.625, 0.75},  /* +Z: sc=+Rx, tc=-Ry */
        {{0.25, -0.5, -1}, 5, 0.375, 0.75}, /* -Z: sc=-Rx, tc=-Ry */
        {{1, 1, 0}, 0, 0.5, 0.0},           /* tie x/y: x wins */
        {{0, -1, 1}, 3, 0.5, 0.0},          /* tie y/z: y wins */
        {{1, 1, 1}, 0, 0.0, 0.0},           /* corner */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double s, t;
        int f = shade_cube(cases[i].R, &s, &t);
        if (f != cases[i].face || fabs(s - cases[i].s) > 1e-15 || fabs(t - cases[i].t) > 1e-15)
            fail_msg("case %zu: face %d s %g t %g", i, f, s, t);
    }
}

static void test_to8(void **st)
{
    (void)st;
    assert_int_equal(shade_to8(0), 0);
    assert_int_equal(shade_to8(1), 255);
    assert_int_equal(shade_to8(-3), 0);
    assert_int_equal(shade_to8(7), 255);
    assert_int_equal(shade_to8(NAN), 0);
    assert_int_equal(shade_to8(0.5), 128); /* 127.5 + 0.5 = 128 */
    assert_int_equal(shade_to8(nextafter(127.5 / 255, 0) - 1e-12), 127);
    for (int i = 0; i <= 255; i++) assert_int_equal(shade_to8(i / 255.0), i);
}

/* Six 4x4 faces, texel (col,row) of face f = (f, col, row) / 10: the
 * lookup must pick column min(floor(4s),3) and row min(floor(4t),3). */
static void test_env_images(void **st)
{
    (void)st;
    char dir[] = "/tmp/pnsim_envXXXXXX";
    assert_non_null(mkdtemp(dir));
    scene sc;
    base_scene(&sc, NULL, 0);
    sc.env.enabled = 1;
    char names[6][128];
    for (int f = 0; f < 6; f++) {
        unsigned char px[4 * 4 * 3];
        for (int row = 0; row < 4; row++)
            for (int col = 0; col < 4; col++) {
                px[3 * (row * 4 + col)] = (unsigned char)(10 * f);
                px[3 * (row * 4 + col) + 1] = (unsigned char)(10 * col);
                px[3 * (row * 4 + col) + 2] = (unsigned char)(10 * row);
            }
        snprintf(names[f], sizeof names[f], "%s/f%d.png", dir, f);
        assert_int_equal(image_write_png8(names[f], 4, 4, px), 0);
        sc.env.image[f] = names[f];
    }
    double V[3] = {0, 0, 1};
    shade_ctx c;
    assert_int_equal(shade_init(&c, &sc, V), 0);
    static const struct { double R[3]; int f, col, row; } cases[] = {
        {{1, 0, 0}, 0, 2, 2},            /* s = t = 0.5 -> texel 2 */
        {{1, -0.5, 0.25}, 0, 1, 3},      /* s .375 -> 1, t .75 -> 3 */
        {{1, 1, 1}, 0, 0, 0},            /* s = t = 0 */
        {{-1, -1, -1}, 1, 0, 3},         /* -X: s = (-1+1)/2 = 0, t = 1 -> clamped to 3 */
        {{0.25, -0.5, -1}, 5, 1, 3},
        {{0.999, 0, 1}, 4, 3, 2},        /* s = 0.9995 -> 3 */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double rgb[3];
        shade_env(&c, cases[i].R, rgb);
        double want[3] = {10 * cases[i].f / 255.0, 10 * cases[i].col / 255.0, 10 * cases[i].row / 255.0};
        for (int k = 0; k < 3; k++)
            if (fabs(rgb[k] - want[k]) > 1e-6) fail_msg("case %zu channel %d: %g want %g", i, k, rgb[k], want[k]);
    }
    shade_free(&c);
    /* a missing face image is an error */
    sc.env.image[3] = "/nonexistent/face.png";
    assert_int_equal(shade_init(&c, &sc, V), 2);
    for (int f = 0; f < 6; f++) remove(names[f]);
    rmdir(dir);
}

/* ---- whole renders of analytic surfaces ------------------------------------ */

static void test_render_plane(void **st)
{
    (void)st;
    surface s;
    make_surface(&s, 7, &PLANE);
    scene sc;
    base_scene(&sc, &s, 1);
    rng r;
    rng_seed(&r, 1);
    mesh m;
    grid_mesh(&m, &s, 1, 8, &r); /* vertices every 10 pixels: no snapping error */
    ref_opts o = opts(100, 100, REF_EXACT);
    ref_image im;
    assert_int_equal(ref_render_mesh(&sc, &m, &o, &im), 0);
    assert_int_equal(im.st.tris, 128);
    assert_int_equal(im.st.drawn, 128);
    /* square [-1,1]^2 -> screen [10,90]^2: pixels 10..89 each covered once */
    long n = 0;
    for (int Y = 0; Y < 100; Y++)
        for (int X = 0; X < 100; X++) {
            size_t p = (size_t)Y * 100 + X;
            int in = X >= 10 && X < 90 && Y >= 10 && Y < 90;
            assert_int_equal(im.cover[p], in);
            assert_int_equal(im.alpha[p], in);
            if (!in) {
                assert_int_equal(im.patch[p], -1);
                assert_int_equal(im.tri[p], -1);
                assert_int_equal(im.rgb8[3 * p + 2], 64); /* background 0.25 */
                continue;
            }
            n++;
            assert_int_equal(im.patch[p], 7);
            double x = (X + 0.5 - 50) / 40, y = -(Y + 0.5 - 50) / 40;
            assert_true(fabs(im.uv[2 * p] - (x + 1) / 2) < 1e-12);
            assert_true(fabs(im.uv[2 * p + 1] - (y + 1) / 2) < 1e-12);
            assert_true(fabs(im.n[3 * p + 2] - 1) < 1e-15);
            assert_true(fabs(im.depth[p] - 5) < 1e-12);
            /* N.L = 1: diffuse 0.8, plus (N.H)^10 = 1 specular of 0 */
            assert_int_equal(im.rgb8[3 * p], 204);
        }
    assert_int_equal(n, 6400);
    assert_int_equal(im.st.covered, 6400);
    assert_int_equal(im.st.frags, 6400);
    ref_image_free(&im);
    free_mesh(&m);
}

/* A perspective view of a curved height field, random diagonals: no pixel
 * covered twice, none uncovered inside the projected outline. */
static void test_render_watertight_persp(void **st)
{
    (void)st;
    static const hpar bump = {0.3, -0.2, 0};
    surface s;
    make_surface(&s, 0, &bump);
    scene sc;
    base_scene(&sc, &s, 1);
    sc.cam = (camera){.ortho = 0, .eye = {0.3, -0.4, 6}, .at = {0, 0, 0}, .up = {0, 1, 0}, .fovy_deg = 30};
    rng r;
    rng_seed(&r, 2);
    for (int rep = 0; rep < 4; rep++) {
        mesh m;
        int n = 5 + 7 * rep;
        grid_mesh(&m, &s, 1, n, &r);
        ref_opts o = opts(160, 120, REF_LINEAR);
        ref_image im;
        assert_int_equal(ref_render_mesh(&sc, &m, &o, &im), 0);
        camera_view cv;
        assert_int_equal(camera_setup(&cv, &sc.cam, 160, 120), 0);
        /* the outline: boundary vertices in order around the grid */
        int nb = 4 * n;
        double (*poly)[2] = malloc(nb * sizeof *poly);
        int k = 0;
        for (int i = 0; i < n; i++) poly[k][0] = i, poly[k++][1] = 0;
        for (int j = 0; j < n; j++) poly[k][0] = n, poly[k++][1] = j;
        for (int i = n; i > 0; i--) poly[k][0] = i, poly[k++][1] = n;
        for (int j = n; j > 0; j--) poly[k][0] = 0, poly[k++][1] = j;
        for (int q = 0; q < nb; q++) {
            const mesh_vert *v = &m.v[(int)poly[q][1] * (n + 1) + (int)poly[q][0]];
            camera_pt cp;
            camera_project(&cv, v->p, &cp);
            poly[q][0] = cp.x; poly[q][1] = cp.y;
        }
        long inside = 0;
        for (int Y = 0; Y < 120; Y++)
            for (int X = 0; X < 160; X++) {
                size_t p = (size_t)Y * 160 + X;
                assert_true(im.cover[p] <= 1);
                double px = X + 0.5, py = Y + 0.5, dmin = 1e30;
                int wn = 0;
                for (int q = 0; q < nb; q++) {
                    const double *a = poly[q], *b = poly[(q + 1) % nb];
                    if ((a[1] <= py) != (b[1] <= py)) {
                        double xc = a[0] + (py - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
                        if (xc > px) wn ^= 1;
                    }
                    double ex = b[0] - a[0], ey = b[1] - a[1];
                    double t = ((px - a[0]) * ex + (py - a[1]) * ey) / (ex * ex + ey * ey);
                    t = t < 0 ? 0 : t > 1 ? 1 : t;
                    double dx = a[0] + t * ex - px, dy = a[1] + t * ey - py;
                    double d = sqrt(dx * dx + dy * dy);
                    if (d < dmin) dmin = d;
                }
                if (dmin < 0.01) continue; /* on the outline: either is right */
                if (im.cover[p] != wn)
                    fail_msg("n=%d pixel (%d,%d): covered %d, inside %d", n, X, Y, im.cover[p], wn);
                inside += wn;
            }
        assert_true(inside > 3000);
        free(poly);
        ref_image_free(&im);
        free_mesh(&m);
    }
}

static void test_depth_order(void **st)
{
    (void)st;
    surface s[2];
    make_surface(&s[0], 10, &PLANE);
    make_surface(&s[1], 11, &PLANE_UP);
    scene sc;
    base_scene(&sc, s, 2);
    for (int persp = 0; persp < 2; persp++) {
        if (persp) sc.cam = (camera){.eye = {0.2, 0.1, 5}, .at = {0, 0, 0}, .up = {0, 1, 0}, .fovy_deg = 40};
        for (int order = 0; order < 2; order++) {
            mesh m;
            grid_mesh(&m, s, 2, 3, NULL); /* the far surface's triangles first */
            if (order) /* reversed: the near one first */
                for (int a = 0, b = m.nt - 1; a < b; a++, b--) {
                    mesh_tri t = m.t[a]; m.t[a] = m.t[b]; m.t[b] = t;
                }
            ref_opts o = opts(100, 100, REF_LINEAR);
            ref_image im;
            assert_int_equal(ref_render_mesh(&sc, &m, &o, &im), 0);
            long both = 0;
            for (size_t p = 0; p < 10000; p++) {
                if (im.cover[p] == 2) { both++; assert_int_equal(im.patch[p], 11); }
            }
            assert_true(both > 1000);
            ref_image_free(&im);
            free_mesh(&m);
        }
    }
    /* coplanar duplicates: the first triangle in mesh order keeps the pixel */
    make_surface(&s[1], 12, &PLANE);
    sc.cam = (camera){.ortho = 1, .eye = {0, 0, 5}, .at = {0, 0, 0}, .up = {0, 1, 0}, .ortho_h = 2.5};
    mesh m;
    grid_mesh(&m, s, 2, 4, NULL);
    ref_opts o = opts(100, 100, REF_LINEAR);
    ref_image im;
    assert_int_equal(ref_render_mesh(&sc, &m, &o, &im), 0);
    for (size_t p = 0; p < 10000; p++)
        if (im.cover[p]) { assert_int_equal(im.cover[p], 2); assert_int_equal(im.patch[p], 10); }
    ref_image_free(&im);
    free_mesh(&m);
}

/* Orthographic from above, u and v are affine in screen x, y: the
 * interpolated (u,v) is exact up to vertex snapping, so the parametric
 * normal is the analytic one; the linear one is not. */
static void test_parametric_vs_linear(void **st)
{
    (void)st;
    surface s;
    make_surface(&s, 0, &BOWL);
    scene sc;
    base_scene(&sc, &s, 1);
    mesh m;
    grid_mesh(&m, &s, 1, 4, NULL);
    double emax[2] = {0, 0};
    for (int mode = 0; mode < 2; mode++) {
        ref_opts o = opts(100, 100, mode ? REF_EXACT : REF_LINEAR);
        ref_image im;
        assert_int_equal(ref_render_mesh(&sc, &m, &o, &im), 0);
        for (int Y = 0; Y < 100; Y++)
            for (int X = 0; X < 100; X++) {
                size_t p = (size_t)Y * 100 + X;
                if (!im.alpha[p]) continue;
                double x = (X + 0.5 - 50) / 40, y = -(Y + 0.5 - 50) / 40;
                double n[3] = {-x, -y, 1};
                double e = angle_deg(n, &im.n[3 * p]);
                if (e > emax[mode]) emax[mode] = e;
                assert_true(fabs(sqrt(tu_dot3(&im.n[3 * p], &im.n[3 * p])) - 1) < 1e-12);
            }
        ref_image_free(&im);
    }
    assert_true(emax[1] < 0.01); /* snapping moves vertices by <= 1/512 pixel */
    assert_true(emax[0] > 1.0);
    free_mesh(&m);
}

/* Linear normals where the interpolated sum vanishes: the normal of the
 * vertex with the largest weight.  One triangle with vertices on pixel
 * centres (10,10), (74,10), (10,74) seen straight from above: legs of 64
 * pixels make area2 = 2^28, so every weight is an exact dyadic and the
 * sum of +z at vertex d and -z at the others is exactly 0 on the line
 * lambda_d = 1/2, which passes through pixel centres.  Each choice of d,
 * in each rotation of the vertex order, must give +z there. */
static void test_linear_fallback(void **st)
{
    (void)st;
    surface s;
    make_surface(&s, 0, &PLANE);
    scene sc;
    base_scene(&sc, &s, 1);
    static const double px[3][2] = {{10.5, 10.5}, {74.5, 10.5}, {10.5, 74.5}};
    mesh_vert v[3];
    mesh_tri t = {{0, 1, 2}, 0};
    mesh m = {v, 3, &t, 1};
    for (int d = 0; d < 3; d++)
        for (int rot = 0; rot < 3; rot++) {
            memset(v, 0, sizeof v);
            for (int k = 0; k < 3; k++) {
                v[k].p[0] = (px[k][0] - 50) / 40;
                v[k].p[1] = (50 - px[k][1]) / 40;
                v[k].n[2] = k == d ? 1 : -1;
                t.v[k] = (k + rot) % 3;
            }
            ref_opts o = opts(100, 100, REF_LINEAR);
            ref_image im;
            assert_int_equal(ref_render_mesh(&sc, &m, &o, &im), 0);
            int cancel = 0, covered = 0;
            for (int Y = 0; Y < 100; Y++)
                for (int X = 0; X < 100; X++) {
                    size_t p = (size_t)Y * 100 + X;
                    if (!im.alpha[p]) continue;
                    covered++;
                    /* 64 lambda_k, exactly; the sum's sign is that of
                     * lambda_d - 1/2 */
                    double x = X + 0.5 - 10.5, y = Y + 0.5 - 10.5;
                    double l[3] = {64 - x - y, x, y};
                    int ties = (l[0] == 32) + (l[1] == 32) + (l[2] == 32);
                    if (l[d] == 32 && ties > 1) continue; /* largest weight shared */
                    cancel += l[d] == 32;
                    double want = l[d] >= 32 ? 1 : -1;
                    TU_CHECK(im.n[3 * p] == 0 && im.n[3 * p + 1] == 0 && im.n[3 * p + 2] == want,
                             "d %d rot %d pixel (%d,%d): n = (%g, %g, %g), want z %g", d, rot, X, Y,
                             im.n[3 * p], im.n[3 * p + 1], im.n[3 * p + 2], want);
                }
            assert_true(covered > 1900);
            assert_true(cancel >= 30); /* the fallback was exercised */
            ref_image_free(&im);
        }
}

/* A tilted plane in perspective: perspective-correct (u,v) matches the
 * ray-plane intersection; screen-affine (u,v) does not. */
static void test_persp_uv(void **st)
{
    (void)st;
    surface s;
    make_surface(&s, 0, &PLANE);
    scene sc;
    base_scene(&sc, &s, 1);
    sc.cam = (camera){.eye = {0, -2.5, 1.5}, .at = {0, 0, 0}, .up = {0, 0, 1}, .fovy_deg = 60};
    mesh m;
    grid_mesh(&m, &s, 1, 1, NULL);
    camera_view cv;
    assert_int_equal(camera_setup(&cv, &sc.cam, 128, 128), 0);
    double emax[2] = {0, 0};
    for (int pc = 0; pc < 2; pc++) {
        ref_opts o = opts(128, 128, REF_EXACT);
        o.persp_uv = pc;
        ref_image im;
        assert_int_equal(ref_render_mesh(&sc, &m, &o, &im), 0);
        for (int Y = 0; Y < 128; Y++)
            for (int X = 0; X < 128; X++) {
                size_t p = (size_t)Y * 128 + X;
                if (!im.alpha[p]) continue;
                double dir[3];
                for (int k = 0; k < 3; k++)
                    dir[k] = cv.f[k] + (X + 0.5 - 64) / cv.k * cv.r[k] + (Y + 0.5 - 64) / cv.k * cv.d[k];
                double t = -cv.eye[2] / dir[2];
                double u = (cv.eye[0] + t * dir[0] + 1) / 2, v = (cv.eye[1] + t * dir[1] + 1) / 2;
                double e = fmax(fabs(u - im.uv[2 * p]), fabs(v - im.uv[2 * p + 1]));
                if (e > emax[pc]) emax[pc] = e;
            }
        ref_image_free(&im);
    }
    assert_true(emax[1] < 1e-4);
    assert_true(emax[0] > 1e-2);
    free_mesh(&m);
}

static void test_curvature(void **st)
{
    (void)st;
    /* renders: bowl elliptic everywhere, saddle hyperbolic, plane zero */
    const hpar *hs[3] = {&BOWL, &SADDLE, &PLANE};
    const int want[3] = {1, -1, 0};
    for (int i = 0; i < 3; i++) {
        surface s;
        make_surface(&s, 0, hs[i]);
        scene sc;
        base_scene(&sc, &s, 1);
        mesh m;
        grid_mesh(&m, &s, 1, 3, NULL);
        ref_opts o = opts(64, 64, REF_LINEAR);
        o.curvature = 1;
        ref_image im;
        assert_int_equal(ref_render_mesh(&sc, &m, &o, &im), 0);
        assert_non_null(im.ksign);
        long n = 0;
        for (size_t p2 = 0; p2 < 64 * 64; p2++) {
            if (!im.alpha[p2]) { assert_int_equal(im.ksign[p2], 0); continue; }
            assert_int_equal(im.ksign[p2], want[i]);
            n++;
        }
        assert_true(n > 500);
        ref_image_free(&im);
        free_mesh(&m);
    }
}

static void test_culling(void **st)
{
    (void)st;
    surface s;
    make_surface(&s, 0, &PLANE);
    scene sc;
    base_scene(&sc, &s, 1);
    sc.cam = (camera){.eye = {0, 0, 0.5}, .at = {0, 0, -1}, .up = {0, 1, 0}, .fovy_deg = 60};
    mesh m;
    grid_mesh(&m, &s, 1, 2, NULL);
    /* lift one vertex in front of the camera, one behind the near plane */
    m.v[0].p[2] = -5;                 /* far in front: fine */
    m.v[8].p[2] = 0.5 - 0.005;       /* z = 0.005 < zn = 0.015: behind */
    ref_opts o = opts(32, 32, REF_LINEAR);
    ref_image im;
    assert_int_equal(ref_render_mesh(&sc, &m, &o, &im), 0);
    /* vertex 8 is the corner (2,2): in one or two triangles */
    long with8 = 0;
    for (int t = 0; t < m.nt; t++)
        with8 += m.t[t].v[0] == 8 || m.t[t].v[1] == 8 || m.t[t].v[2] == 8;
    assert_int_equal(im.st.culled_near, with8);
    assert_int_equal(im.st.drawn + im.st.empty + im.st.culled_near + im.st.culled_range, m.nt);
    ref_image_free(&im);
    free_mesh(&m);
}

static int same_image(const ref_image *a, const ref_image *b)
{
    size_t n = (size_t)a->w * a->h;
    return !memcmp(a->rgb, b->rgb, 3 * n * sizeof(double)) && !memcmp(a->rgb8, b->rgb8, 3 * n) &&
           !memcmp(a->n, b->n, 3 * n * sizeof(double)) && !memcmp(a->uv, b->uv, 2 * n * sizeof(double)) &&
           !memcmp(a->patch, b->patch, n * sizeof(int)) && !memcmp(a->tri, b->tri, n * sizeof(int)) &&
           !memcmp(a->depth, b->depth, n * sizeof(double)) && !memcmp(a->cover, b->cover, n * sizeof(int)) &&
           !memcmp(a->alpha, b->alpha, n);
}

/* ---- built-in scenes -------------------------------------------------------- */

/* The square's true displaced geometry straight from above: a height field,
 * so no pixel is covered twice and nothing inside the outline is missed. */
static void test_square_height_field(void **st)
{
    (void)st;
    scene sc;
    assert_int_equal(scene_load(&sc, "square", NULL, "true"), 0);
    mesh m;
    assert_int_equal(mesh_tessellate(&sc, 24, &m), 0);
    /* the flat axis is the one the positions vary least along */
    double lo[3] = {1e30, 1e30, 1e30}, hi[3] = {-1e30, -1e30, -1e30};
    for (int i = 0; i < m.nv; i++)
        for (int k = 0; k < 3; k++) { lo[k] = fmin(lo[k], m.v[i].p[k]); hi[k] = fmax(hi[k], m.v[i].p[k]); }
    int ax = 0;
    for (int k = 1; k < 3; k++) if (hi[k] - lo[k] < hi[ax] - lo[ax]) ax = k;
    double c[3], size = 0;
    for (int k = 0; k < 3; k++) { c[k] = 0.5 * (lo[k] + hi[k]); if (k != ax) size = fmax(size, hi[k] - lo[k]); }
    camera cam = {.ortho = 1, .ortho_h = 1.25 * size};
    memcpy(cam.eye, c, sizeof c);
    memcpy(cam.at, c, sizeof c);
    cam.eye[ax] = hi[ax] + 2 * size;
    cam.up[(ax + 1) % 3] = 1;
    sc.cam = cam;
    ref_opts o = opts(96, 96, REF_EXACT);
    ref_image im;
    assert_int_equal(ref_render_mesh(&sc, &m, &o, &im), 0);
    /* outline: the axis-aligned square's footprint on screen */
    int xmin = 96, xmax = -1, ymin = 96, ymax = -1;
    for (int Y = 0; Y < 96; Y++)
        for (int X = 0; X < 96; X++) {
            size_t p = (size_t)Y * 96 + X;
            assert_true(im.cover[p] <= 1);
            if (im.cover[p]) {
                if (X < xmin) xmin = X;
                if (X > xmax) xmax = X;
                if (Y < ymin) ymin = Y;
                if (Y > ymax) ymax = Y;
            }
        }
    assert_true(xmax - xmin > 50 && ymax - ymin > 50);
    for (int Y = ymin + 1; Y < ymax; Y++)
        for (int X = xmin + 1; X < xmax; X++)
            if (im.cover[(size_t)Y * 96 + X] != 1) fail_msg("hole at (%d,%d)", X, Y);
    ref_image_free(&im);
    mesh_free(&m);
    scene_free(&sc);
}

static void test_threads_identical(void **st)
{
    (void)st;
    scene sc;
    assert_int_equal(scene_load(&sc, "teapot", NULL, NULL), 0);
    ref_image a, b;
    ref_opts o = opts(96, 80, REF_EXACT);
    o.curvature = 1;
    assert_int_equal(ref_render(&sc, 3, &o, &a), 0);
    assert_true(a.st.covered > 1000);
    for (int th = 2; th <= 5; th += 3) {
        o.threads = th;
        assert_int_equal(ref_render(&sc, 3, &o, &b), 0);
        assert_true(same_image(&a, &b));
        assert_memory_equal(a.ksign, b.ksign, 96 * 80);
        ref_image_free(&b);
    }
    ref_image_free(&a);
    scene_free(&sc);
}

/* ---- flat and true -------------------------------------------------------- */

/* flat: every pixel of a triangle carries its facet's plane normal, the
 * same whichever pixel, on a curved bowl seen in perspective. */
static void test_flat(void **st)
{
    (void)st;
    surface s;
    make_surface(&s, 0, &BOWL);
    scene sc;
    base_scene(&sc, &s, 1);
    sc.cam = (camera){.ortho = 0, .eye = {1.5, -2, 3}, .at = {0, 0, 0}, .up = {0, 0, 1}, .fovy_deg = 50};
    mesh m;
    grid_mesh(&m, &s, 1, 5, NULL);
    ref_opts o = opts(90, 90, REF_FLAT);
    ref_image im;
    assert_int_equal(ref_render_mesh(&sc, &m, &o, &im), 0);
    long n = 0;
    for (size_t p = 0; p < 90 * 90; p++) {
        if (!im.alpha[p]) continue;
        const mesh_tri *t = &m.t[im.tri[p]];
        const double *a = m.v[t->v[0]].p, *b = m.v[t->v[1]].p, *c = m.v[t->v[2]].p;
        double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        double f[3];
        tu_cross3(e1, e2, f);
        tu_unit3(f, f);
        TU_CHECK(angle_deg(f, &im.n[3 * p]) < 1e-12, "pixel %zu: flat normal off the facet's", p);
        n++;
    }
    assert_true(n > 2000);
    ref_image_free(&im);
    free_mesh(&m);
}

/* The saddle z = c x y as a bilinear Bezier patch, x = 2u-1, y = 2v-1:
 * the ray o + t d meets it where c (ox + t dx)(oy + t dy) = oz + t dz,
 * a quadratic in t.  Every ray cast pixel matches that hit and the
 * normal (-4cy, -4cx, 4) to 1e-9, from a coarse start (g = 3). */
static void test_true_closed_form(void **st)
{
    (void)st;
    const double c = 0.6;
    bezier_patch bp;
    memset(&bp, 0, sizeof bp);
    bp.du = bp.dv = 1;
    const double P[4][3] = {{-1, -1, c}, {-1, 1, -c}, {1, -1, -c}, {1, 1, c}}; /* cp[i*2 + j] */
    memcpy(bp.cp, P, sizeof P);
    surface s;
    bezier_surface(&s, &bp, 0);
    scene sc;
    base_scene(&sc, &s, 1);
    sc.cam = (camera){.ortho = 0, .eye = {1.4, -1.9, 2.0}, .at = {0, 0, 0}, .up = {0, 0, 1}, .fovy_deg = 50};
    int W = 120, H = 100;
    ref_opts o = opts(W, H, REF_TRUE);
    ref_image im;
    assert_int_equal(ref_render(&sc, 3, &o, &im), 0);
    camera_view cv;
    assert_int_equal(camera_setup(&cv, &sc.cam, W, H), 0);
    long n = 0, missed = 0;
    double worst_uv = 0, worst_n = 0;
    for (int Y = 0; Y < H; Y++)
        for (int X = 0; X < W; X++) {
            size_t p = (size_t)Y * W + X;
            double org[3], d[3];
            camera_ray(&cv, X + 0.5, Y + 0.5, org, d);
            long double A = (long double)c * d[0] * d[1], B = (long double)c * (org[0] * d[1] + org[1] * d[0]) - d[2];
            long double C = (long double)c * org[0] * org[1] - org[2], disc = B * B - 4 * A * C, t = -1;
            if (disc >= 0) {
                long double q = -0.5L * (B + (B >= 0 ? sqrtl(disc) : -sqrtl(disc)));
                long double r[2] = {q / A, C / q};
                for (int k = 0; k < 2; k++) {
                    long double x = org[0] + r[k] * d[0], y = org[1] + r[k] * d[1];
                    if (r[k] > 0 && fabsl(x) <= 1 && fabsl(y) <= 1 && (t < 0 || r[k] < t)) t = r[k];
                }
            }
            if (im.hit[p] != REF_HIT_NEWTON && im.hit[p] != REF_HIT_ADDED) { missed += t > 0; continue; }
            TU_CHECK(t > 0, "pixel (%d,%d) ray cast but the ray misses the saddle", X, Y);
            double x = (double)(org[0] + t * d[0]), y = (double)(org[1] + t * d[1]);
            double du = fabs(im.uv[2 * p] - (x + 1) / 2), dv = fabs(im.uv[2 * p + 1] - (y + 1) / 2);
            double nn[3] = {-4 * c * y, -4 * c * x, 4};
            tu_unit3(nn, nn);
            double dn = tu_dist3(nn, &im.n[3 * p]);
            worst_uv = fmax(worst_uv, fmax(du, dv));
            worst_n = fmax(worst_n, dn);
            n++;
        }
    print_message("saddle: %ld pixels ray cast, |uv - exact| <= %.2e, |N - exact| <= %.2e; %ld fallbacks, "
                  "%ld hits not ray cast\n", n, worst_uv, worst_n, im.st.true_fallback, missed);
    assert_true(n > W * H / 4);
    assert_true(missed * 100 < n); /* straight borders: only centres on an edge */
    assert_true(worst_uv < 1e-9 && worst_n < 1e-9);
    assert_true(im.st.true_fallback * 100 < n);
    ref_image_free(&im);
}

/* The ray cast teapot does not depend on the starting tessellation: over
 * the pixels ray cast in both, g = 32 and g = 64 agree to the tolerance;
 * fallbacks are rare. */
static void test_true_independent_of_g(void **st)
{
    (void)st;
    scene sc;
    assert_int_equal(scene_load(&sc, "teapot", NULL, NULL), 0);
    int sz = tu_iters(160, 96);
    ref_opts o = opts(sz, sz, REF_TRUE);
    o.threads = 2;
    ref_image a, b;
    o.true_tess = 32;
    assert_int_equal(ref_render(&sc, 3, &o, &a), 0);
    o.true_tess = 64;
    assert_int_equal(ref_render(&sc, 3, &o, &b), 0);
    long n = 0;
    double worst_uv = 0, worst_deg = 0;
    for (size_t p = 0; p < (size_t)sz * sz; p++) {
        int ha = a.hit[p] == REF_HIT_NEWTON || a.hit[p] == REF_HIT_ADDED;
        int hb = b.hit[p] == REF_HIT_NEWTON || b.hit[p] == REF_HIT_ADDED;
        if (!ha || !hb) continue;
        n++;
        TU_CHECK(a.patch[p] == b.patch[p], "pixel %zu: patch %d at g=32, %d at g=64", p, a.patch[p], b.patch[p]);
        worst_uv = fmax(worst_uv, fmax(fabs(a.uv[2 * p] - b.uv[2 * p]), fabs(a.uv[2 * p + 1] - b.uv[2 * p + 1])));
        worst_deg = fmax(worst_deg, angle_deg(&a.n[3 * p], &b.n[3 * p]));
    }
    print_message("teapot %dx%d true, g=32 vs 64: %ld pixels, |duv| <= %.2e, angle <= %.2e deg; fallbacks %ld, %ld\n",
                  sz, sz, n, worst_uv, worst_deg, a.st.true_fallback, b.st.true_fallback);
    assert_true(n > sz * sz / 5);
    assert_true(worst_uv < 1e-8 && worst_deg < 1e-5);
    assert_true(a.st.true_fallback * 500 < n && b.st.true_fallback * 500 < n);
    ref_image_free(&a);
    ref_image_free(&b);
    scene_free(&sc);
}

/* The refinement check: linear's error against the true surface falls as
 * g grows, and at g = 3 (504 triangles) parametric is far better. */
static void test_refinement(void **st)
{
    (void)st;
    scene sc;
    assert_int_equal(scene_load(&sc, "teapot", NULL, NULL), 0);
    int sz = tu_iters(128, 96);
    ref_opts o = opts(sz, sz, REF_TRUE);
    o.threads = 2;
    ref_image tru;
    assert_int_equal(ref_render(&sc, 3, &o, &tru), 0);
    static const int gs[4] = {2, 3, 4, 8};
    double lin_mean[4], lin_max[4], par_mean = 0, par_max = 0;
    for (int i = 0; i < 4; i++) {
        ref_image im;
        o.normals = REF_LINEAR;
        assert_int_equal(ref_render(&sc, gs[i], &o, &im), 0);
        if (gs[i] == 3) assert_int_equal(im.st.tris, 504);
        long n = ref_normal_error(&im, &tru, &lin_mean[i], &lin_max[i]);
        assert_true(n > sz * sz / 8);
        ref_image_free(&im);
        if (gs[i] == 3) {
            o.normals = REF_EXACT;
            assert_int_equal(ref_render(&sc, 3, &o, &im), 0);
            ref_normal_error(&im, &tru, &par_mean, &par_max);
            ref_image_free(&im);
        }
        print_message("teapot %dx%d g=%d: linear mean %.4f max %.3f deg\n", sz, sz, gs[i], lin_mean[i], lin_max[i]);
    }
    print_message("teapot %dx%d g=3: parametric mean %.4f max %.3f deg\n", sz, sz, par_mean, par_max);
    for (int i = 1; i < 4; i++) assert_true(lin_mean[i] < lin_mean[i - 1]);
    assert_true(lin_mean[3] < 0.25 * lin_mean[0]);
    /* Against the true surface both modes share the coarse mesh's
     * geometric error (silhouettes, the (u,v) of a flat facet is not that
     * of the surface point seen); parametric removes only the normal
     * interpolation error, about a fifth of the total here
     * (docs/reference.md). */
    assert_true(par_mean < 0.85 * lin_mean[1]);
    ref_image_free(&tru);
    scene_free(&sc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_camera_known),
        cmocka_unit_test(test_camera_bad),
        cmocka_unit_test(test_shade_formulas),
        cmocka_unit_test(test_cube_table),
        cmocka_unit_test(test_to8),
        cmocka_unit_test(test_env_images),
        cmocka_unit_test(test_render_plane),
        cmocka_unit_test(test_render_watertight_persp),
        cmocka_unit_test(test_depth_order),
        cmocka_unit_test(test_parametric_vs_linear),
        cmocka_unit_test(test_linear_fallback),
        cmocka_unit_test(test_persp_uv),
        cmocka_unit_test(test_curvature),
        cmocka_unit_test(test_culling),
        cmocka_unit_test(test_square_height_field),
        cmocka_unit_test(test_threads_identical),
        cmocka_unit_test(test_flat),
        cmocka_unit_test(test_true_closed_form),
        cmocka_unit_test(test_true_independent_of_g),
        cmocka_unit_test(test_refinement),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
