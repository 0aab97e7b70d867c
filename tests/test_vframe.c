/* Vectors from a frame: the frame set's operands are the machine's (each
 * renorm vector's answer is the unit normal the machine stored at the
 * pixel its comment names, each light vector's colour is the frame's
 * pixel, each pee vector's row is the values the normal
 * evaluator delivered to that TRI's last row), are deduplicated, and do
 * not depend on the thread count; region vectors' images hold what the
 * program wrote and nothing it did not. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "mprog.h"
#include "render/render.h"
#include "stream/pnc.h"
#include "tu.h"
#include "vectors/vec_capture.h"
#include "vectors/vec_region.h"
#include "vectors/vec_rvcd.h"
#include "vcdparse.h"

enum { W = 40, H = 36, R = 16, NREG = 9 };

typedef struct fixture {
    scene s;
    mesh m;
    pn_config c;
    setup_opts o;
    render_result r;
    cmdbuf cb;
} fixture;

static int setup(void **st)
{
    fixture *f = calloc(1, sizeof *f);
    if (!f || scene_load(&f->s, "teapot", NULL, NULL) || mesh_tessellate(&f->s, 2, &f->m)) return -1;
    config_defaults(&f->c);
    if (config_set(&f->c, "machine.region=16") || config_set(&f->c, "normal.width=64")) return -1;
    f->o.mode = SETUP_EXACT;
    f->o.w = W;
    f->o.h = H;
    if (render_run_ext(&f->s, &f->m, &f->c, &f->o, 0, 2, NULL, &f->cb, &f->r)) return -1;
    *st = f;
    return 0;
}

static int teardown(void **st)
{
    fixture *f = *st;
    cmdbuf_free(&f->cb);
    render_result_free(&f->r);
    mesh_free(&f->m);
    scene_free(&f->s);
    free(f);
    return 0;
}

/* light's frame: the FRAME's lighting words and the ENVMAP of f's stream */
static void light_frame(const fixture *f, vec_capture *c)
{
    size_t i = 0;
    cmd_tri_fmt fmt = {f->c.edge_width, f->c.depth_width, f->c.normal_width};
    const uint64_t *env = NULL;
    int64_t w[CMD_LIGHT_WORDS] = {0};
    cmd_view v;
    char msg[200];
    while (!cmd_next(f->cb.w, f->cb.n, &i, &fmt, &v, msg, sizeof msg) && v.h.op != CMD_REGION) {
        if (v.h.op == CMD_FRAME) memcpy(w, cmd_frame_of(v.p).light, sizeof w);
        if (v.h.op == CMD_ENVMAP) env = v.p;
    }
    assert_true(!w[CMD_LIGHT_ENV] || env);
    vec_capture_frame(c, w, env);
}

/* The capture of unit u with `threads` workers, written to a string; the
 * parameters it was written with in *q (may be NULL). */
static char *capture(const fixture *f, vec_unit u, int threads, size_t *len, uint64_t *seen, int64_t *count,
                     render_result *out, vec_params *q)
{
    vec_params p;
    vec_params_from_config(&p, u, &f->c);
    vec_capture *c = vec_capture_new(&p, &(cmd_tri_fmt){f->c.edge_width, f->c.depth_width, f->c.normal_width},
                                     NREG, R);
    assert_non_null(c);
    render_result r = {0};
    char msg[300];
    assert_int_equal(render_machine(&f->c, &f->cb, 0, threads, vec_capture_obs(c), &r, msg, sizeof msg), 0);
    if (out) *out = r;
    else render_result_free(&r);
    if (u == VEC_LIGHT) light_frame(f, c);
    *count = vec_capture_finish(c);
    *seen = vec_capture_seen(c);
    assert_true(*count > 0);
    p = *vec_capture_params(c);
    if (q) *q = p;
    char *buf = NULL;
    FILE *fp = open_memstream(&buf, len);
    vec_header_info h = {VEC_FMT_V2, p, VEC_FRAME, 0, (uint64_t)*count, "test"};
    assert_int_equal(vec_capture_write(c, fp, &h), 0);
    fclose(fp);
    vec_capture_free(c);
    return buf;
}

/* What the machine did, recorded by an observer of the test's own. */
typedef struct seen_t {
    pn_i128 unit[W * H][3];
    uint8_t shaded[W * H];
    pn_u128 last_row[NREG][256][3][R]; /* [region][tri][expr][x] */
    uint8_t last_ok[NREG][256][3][R];
    int ntri[NREG];
} seen_t;

static void s_pe(void *ctx, const mach_obs_view *v, int pe, int step)
{
    seen_t *s = ctx;
    if (step != MPROG_S_RENORM) return;
    int x = v->x0 + pe % v->R, y = v->y0 + pe / v->R, bits = v->mem->map->f[MPROG_F_NX].bits;
    s->shaded[y * W + x] = 1;
    for (int i = 0; i < 3; i++) s->unit[y * W + x][i] = pn_sext(pemem_get(v->mem, pe, MPROG_F_NX + i), bits);
}

static void s_tri(void *ctx, const mach_obs_view *v, const cmd_view *c)
{
    (void)c;
    seen_t *s = ctx;
    int k = s->ntri[v->region]++;
    if (k >= 256) return;
    for (int e = 0; e < 3; e++)
        for (int x = 0; x < R; x++) {
            int pe = (R - 1) * R + x;
            s->last_ok[v->region][k][e][x] = v->pass[pe];
            s->last_row[v->region][k][e][x] = v->val[CMD_TRI_NX + e][pe];
        }
}

static void read_all(const char *buf, size_t len, void (*each)(void *, const pn_u128 *, const char *), void *ctx)
{
    FILE *fp = fmemopen((void *)buf, len, "rb");
    char err[300];
    vec_reader *rd = vec_reader_open(fp, "cap", err, sizeof err);
    assert_non_null(rd);
    pn_u128 v[VEC_MAXF];
    uint64_t line;
    int k;
    while ((k = vec_reader_next(rd, v, &line)) == 1) each(ctx, v, vec_reader_comment(rd));
    assert_int_equal(k, 0);
    vec_reader_close(rd);
    fclose(fp);
}

typedef struct chk { const seen_t *s; long n, bad; uint8_t hit[W * H]; } chk;

static void rn_each(void *ctx, const pn_u128 *v, const char *comment)
{
    chk *c = ctx;
    int x, y;
    assert_int_equal(sscanf(comment, "px %d,%d", &x, &y), 2);
    assert_true(x >= 0 && x < W && y >= 0 && y < H && c->s->shaded[y * W + x]);
    c->hit[y * W + x] = 1;
    for (int i = 0; i < 3; i++) c->bad += pn_sext(v[3 + i], 18) != c->s->unit[y * W + x][i];
    c->n++;
}

static void test_frame_renorm(void **st)
{
    fixture *f = *st;
    seen_t *s = calloc(1, sizeof *s);
    mach_obs ob = {.ctx = s, .pe = s_pe};
    render_result r = {0};
    char msg[300];
    assert_int_equal(render_machine(&f->c, &f->cb, 0, 2, &ob, &r, msg, sizeof msg), 0);
    size_t l1, l3;
    uint64_t seen1, seen3;
    int64_t n1, n3;
    char *a = capture(f, VEC_RENORM, 1, &l1, &seen1, &n1, NULL, NULL);
    char *b = capture(f, VEC_RENORM, 3, &l3, &seen3, &n3, NULL, NULL);
    /* any thread count: the same bytes */
    assert_true(l1 == l3 && !memcmp(a, b, l1) && n1 == n3);
    /* every shaded processor seen once, duplicates dropped */
    assert_true(seen1 == r.ms.pe_shaded && n1 <= (int64_t)seen1);
    chk *c = calloc(1, sizeof *c);
    c->s = s;
    read_all(a, l1, rn_each, c);
    assert_true(c->n == n1 && c->bad == 0);
    assert_non_null(strstr(a, "// from: test\n"));
    render_result_free(&r);
    free(a);
    free(b);
    free(c);
    free(s);
}

typedef struct pchk { const seen_t *s; int deg; long n, compared, bad; } pchk;

static void pe_each(void *ctx, const pn_u128 *v, const char *comment)
{
    pchk *c = ctx;
    int reg, k;
    char ex[8];
    assert_int_equal(sscanf(comment, "region %d tri %d n.%1s", &reg, &k, ex), 3);
    assert_true(reg >= 0 && reg < NREG && k < c->s->ntri[reg] && k < 256);
    int e = ex[0] - 'x', nin = PEE_NREG(c->deg) + 1;
    assert_true(v[nin - 1] == R - 1); /* the row with the most steps */
    for (int x = 0; x < R; x++)
        if (c->s->last_ok[reg][k][e][x]) {
            c->compared++;
            c->bad += v[nin + x] != c->s->last_row[reg][k][e][x];
        }
    c->n++;
}

static void test_frame_pee(void **st)
{
    fixture *f = *st;
    seen_t *s = calloc(1, sizeof *s);
    mach_obs ob = {.ctx = s, .tri = s_tri};
    render_result r = {0};
    char msg[300];
    assert_int_equal(render_machine(&f->c, &f->cb, 0, 2, &ob, &r, msg, sizeof msg), 0);
    size_t len;
    uint64_t seen;
    int64_t n;
    char *a = capture(f, VEC_PEE, 2, &len, &seen, &n, NULL, NULL);
    assert_true(seen == 3 * r.ms.tris);
    pchk c = {s, f->c.max_degree, 0, 0, 0};
    read_all(a, len, pe_each, &c);
    /* the evaluator's row on the captured image is the machine's row */
    assert_true(c.n == n && c.compared > 50 && c.bad == 0);
    render_result_free(&r);
    free(a);
    free(s);
}

typedef struct lchk { const uint8_t *rgb; int nin; long n, bad; } lchk;

static void li_each(void *ctx, const pn_u128 *v, const char *comment)
{
    lchk *c = ctx;
    int x, y;
    assert_int_equal(sscanf(comment, "px %d,%d", &x, &y), 2);
    for (int i = 0; i < 3; i++) c->bad += v[c->nin + i] != c->rgb[3 * (y * W + x) + i];
    c->n++;
}

/* The light vectors' colours are the frame's pixels, with and without
 * the environment (the blob's mirror term reads the cube map). */
static void test_frame_light(void **st)
{
    fixture *f = *st;
    for (int sc = 0; sc < 2; sc++) {
        fixture b = {0}, *g = f;
        if (sc) {
            g = &b;
            assert_int_equal(scene_load(&b.s, "blob", NULL, NULL), 0);
            assert_int_equal(mesh_tessellate(&b.s, 6, &b.m), 0);
            b.c = f->c;
            b.o = (setup_opts){.mode = SETUP_POLY, .degree = 4, .w = W, .h = H};
            assert_int_equal(render_run_ext(&b.s, &b.m, &b.c, &b.o, 0, 2, NULL, &b.cb, &b.r), 0);
        }
        render_result r;
        vec_params q;
        size_t len;
        uint64_t seen;
        int64_t n;
        char *buf = capture(g, VEC_LIGHT, 2, &len, &seen, &n, &r, &q);
        assert_true(n > 100);
        assert_int_equal(q.v[vec_param_index(VEC_LIGHT, "env")], sc);
        vec_layout l;
        vec_layout_of(&q, &l);
        lchk k = {r.f.rgb, l.nin, 0, 0};
        read_all(buf, len, li_each, &k);
        assert_true(k.n == n && k.bad == 0);
        free(buf);
        render_result_free(&r);
        if (sc) {
            cmdbuf_free(&b.cb);
            render_result_free(&b.r);
            mesh_free(&b.m);
            scene_free(&b.s);
        }
    }
}

static void test_capture_refuses(void **st)
{
    (void)st;
    char msg[300];
    vec_params p;
    vec_params_default(&p, VEC_LIGHT);
    assert_int_equal(vec_capture_check(&p, 0, msg, sizeof msg), 0);
    vec_params_default(&p, VEC_SQRT);
    assert_int_equal(vec_capture_check(&p, 1, msg, sizeof msg), -1);
    vec_params_default(&p, VEC_ENVMAP);
    assert_int_equal(vec_capture_check(&p, 0, msg, sizeof msg), -1);
    assert_int_equal(vec_capture_check(&p, 1, msg, sizeof msg), 0);
}

/* Region images: what REGION clears is defined, what nothing wrote is not;
 * the fbwrite tile is the frame's. */
static void test_region(void **st)
{
    fixture *f = *st;
    cmd_tri_fmt fmt = {f->c.edge_width, f->c.depth_width, f->c.normal_width};
    mach_exact ex = {f->cb.exact, f->cb.nexact};
    cmdbuf one;
    char msg[300];
    assert_int_equal(pnc_cut_region(f->cb.w, f->cb.n, &ex, &fmt, 4, &one, msg, sizeof msg), 0);
    vec_region v;
    assert_int_equal(vec_region_run(&f->c, &one, 0, &v, msg, sizeof msg), 0);
    assert_true(v.region == 4 && v.x0 == R && v.y0 == R && v.npe == R * R && v.nimg >= 5);
    int fd = -1, fn = -1, frgb = -1;
    for (int i = 0; i < v.nf; i++) {
        if (!strcmp(v.f[i].name, "depth")) fd = i;
        if (!strcmp(v.f[i].name, "n.x")) fn = i;
        if (!strcmp(v.f[i].name, "rgb")) frgb = i;
    }
    assert_true(fd >= 0 && fn >= 0 && frgb >= 0);
    long def_n = 0;
    for (int p = 0; p < v.npe; p++) {
        pn_u128 x;
        assert_int_equal(vec_region_word(&v, fd, 0, p, &x), 1); /* cleared to all ones */
        assert_true(x == pn_mask(v.f[fd].bits));
        assert_int_equal(vec_region_word(&v, fn, 0, p, &x), 0); /* never written yet */
        def_n += vec_region_word(&v, fn, v.nimg - 3, p, &x);  /* renorm: the shaded ones */
        int px = v.x0 + p % R, py = v.y0 + p / R;
        if (px < W && py < H) {
            assert_int_equal(vec_region_word(&v, frgb, v.nimg - 1, p, &x), 1);
            const uint8_t *c = f->r.f.rgb + 3 * ((size_t)py * W + (size_t)px);
            assert_true(x == ((pn_u128)c[0] << 16 | (pn_u128)c[1] << 8 | c[2]));
        } else {
            assert_int_equal(vec_region_word(&v, frgb, v.nimg - 1, p, &x), 0);
        }
    }
    assert_true(def_n > 0 && def_n < v.npe);
    vec_region_free(&v);
    cmdbuf_free(&one);
}

/* The region waveform: valid VCD (the strict reader), the chosen
 * processors' decisions at the end of every TRI are the region vectors'
 * cov and pass images, their colours the frame's, and each TRI's clocks
 * are booked to the phases as mprog.h says (3R, R, 4R - 1). */
static void test_region_vcd(void **st)
{
    fixture *f = *st;
    cmd_tri_fmt fmt = {f->c.edge_width, f->c.depth_width, f->c.normal_width};
    mach_exact ex = {f->cb.exact, f->cb.nexact};
    cmdbuf one;
    char msg[300];
    assert_int_equal(pnc_cut_region(f->cb.w, f->cb.n, &ex, &fmt, 4, &one, msg, sizeof msg), 0);
    int pe[R][2];
    for (int k = 0; k < R; k++) pe[k][0] = pe[k][1] = k;
    char *buf = NULL;
    size_t len;
    FILE *fp = open_memstream(&buf, &len);
    assert_int_equal(vec_rvcd_write(&f->c, &one, (const int(*)[2])pe, R, fp, msg, sizeof msg), 0);
    fclose(fp);
    vcdp_file *vf = calloc(1, sizeof *vf);
    char err[300];
    if (vcdp_parse(buf, vf, err, sizeof err)) fail_msg("%s", err);
    vec_region v;
    assert_int_equal(vec_region_run(&f->c, &one, 1, &v, msg, sizeof msg), 0);
    int ntri = v.nimg - 4, fcov = v.nf - 3, fpass = v.nf - 2;
    assert_true(ntri > 3);
    uint64_t C = mprog_tri_cycles(R);
    int ph = vcdp_find(vf, "region.phase"), tri = vcdp_find(vf, "region.tri");
    assert_true(ph >= 0 && tri >= 0);
    long booked[3] = {0, 0, 0};
    for (uint64_t c = 1; c <= C; c++) {
        int p = (int)vcdp_at(vf, ph, 10 * c);
        assert_true(p >= 0 && p < 3);
        booked[p]++;
    }
    assert_true(booked[0] == 3 * R && booked[1] == R && booked[2] == 4 * R - 1);
    long ones = 0;
    for (int k = 0; k < R; k++) {
        char name[64];
        snprintf(name, sizeof name, "pe_%d_%d.cov", k, k);
        int sc = vcdp_find(vf, name);
        snprintf(name, sizeof name, "pe_%d_%d.pass", k, k);
        int sp = vcdp_find(vf, name);
        snprintf(name, sizeof name, "pe_%d_%d.rgb", k, k);
        int sr = vcdp_find(vf, name);
        assert_true(sc >= 0 && sp >= 0 && sr >= 0);
        int p = k * R + k;
        for (int t = 0; t < ntri; t++) {
            pn_u128 want;
            uint64_t at = 10 * ((uint64_t)(t + 1) * C);
            assert_true(vcdp_at(vf, tri, at) == (pn_u128)t);
            assert_int_equal(vec_region_word(&v, fcov, 1 + t, p, &want), 1);
            assert_true(vcdp_at(vf, sc, at) == want);
            ones += (long)want;
            assert_int_equal(vec_region_word(&v, fpass, 1 + t, p, &want), 1);
            assert_true(vcdp_at(vf, sp, at) == want);
        }
        int px = R + k, py = R + k;
        if (px < W && py < H) {
            const uint8_t *c = f->r.f.rgb + 3 * ((size_t)py * W + (size_t)px);
            assert_true(vcdp_at(vf, sr, vf->last_t) == ((pn_u128)c[0] << 16 | (pn_u128)c[1] << 8 | c[2]));
        }
    }
    assert_true(ones > 0);
    vec_region_free(&v);
    free(vf->chg);
    free(vf);
    free(buf);
    cmdbuf_free(&one);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_frame_renorm),
        cmocka_unit_test(test_frame_pee),
        cmocka_unit_test(test_frame_light),
        cmocka_unit_test(test_capture_refuses),
        cmocka_unit_test(test_region),
        cmocka_unit_test(test_region_vcd),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
