/* Command-stream files and the machine's observers: a file gives back the
 * configuration, host statistics, stream and side band it was written
 * with; its checksum is CRC-32 (an independent implementation here);
 * every damaged file is refused naming the word at fault; one region cut
 * out of a stream draws that region's tile; observers see every step and
 * change nothing. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "mprog.h"
#include "render/render.h"
#include "renorm.h"
#include "stream/pnc.h"
#include "tu.h"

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
    if (tu_scratch_make()) return -1;
    fixture *f = calloc(1, sizeof *f);
    if (scene_load(&f->s, "teapot", NULL, NULL) || mesh_tessellate(&f->s, 2, &f->m)) return -1;
    config_defaults(&f->c);
    if (config_set(&f->c, "machine.region=16")) return -1;
    f->o.mode = SETUP_EXACT;
    f->o.w = 40;
    f->o.h = 36;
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
    tu_scratch_remove();
    return 0;
}

static void write_file(const fixture *f, const char *path)
{
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    pnc_host h;
    pnc_host_set(&h, &f->r.ss, &f->o, &(render_id){"teapot", NULL, NULL, 2});
    assert_int_equal(pnc_write(fp, &f->c, &h, &f->cb), 0);
    assert_int_equal(fclose(fp), 0);
}

/* The file as words (little-endian) and back. */
static uint64_t *load_words(const char *path, size_t *n)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    fseek(fp, 0, SEEK_END);
    long len = ftell(fp);
    rewind(fp);
    unsigned char *b = malloc((size_t)len);
    assert_int_equal(fread(b, 1, (size_t)len, fp), (size_t)len);
    fclose(fp);
    *n = (size_t)len / 8;
    uint64_t *w = malloc(*n * 8);
    for (size_t i = 0; i < *n; i++) {
        w[i] = 0;
        for (int q = 7; q >= 0; q--) w[i] = w[i] << 8 | b[8 * i + (size_t)q];
    }
    free(b);
    return w;
}

static void save_words(const char *path, const uint64_t *w, size_t n, size_t extra_bytes)
{
    FILE *fp = fopen(path, "wb");
    for (size_t i = 0; i < n; i++)
        for (int q = 0; q < 8; q++) fputc((int)(w[i] >> (8 * q)) & 0xff, fp);
    for (size_t i = 0; i < extra_bytes; i++) fputc(0, fp);
    assert_int_equal(fclose(fp), 0);
}

/* Bitwise CRC-32 (IEEE, reflected), independent of pnc.c's table. */
static uint32_t crc32_bytes(const unsigned char *p, size_t n)
{
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; i++) {
        c ^= p[i];
        for (int k = 0; k < 8; k++) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1)));
    }
    return ~c;
}

static uint32_t crc32_words(const uint64_t *w, size_t n)
{
    unsigned char *b = malloc(8 * n + 1);
    for (size_t i = 0; i < n; i++)
        for (int q = 0; q < 8; q++) b[8 * i + (size_t)q] = (unsigned char)(w[i] >> (8 * q));
    uint32_t c = crc32_bytes(b, 8 * n);
    free(b);
    return c;
}

/* Word index of section tag (8 ASCII bytes, space padded), or n. */
static size_t find_section(const uint64_t *w, size_t n, const char *tag)
{
    char t[9];
    snprintf(t, sizeof t, "%-8s", tag);
    uint64_t want = 0;
    for (int i = 7; i >= 0; i--) want = want << 8 | (unsigned char)t[i];
    for (size_t i = 2; i < n; i += 2 + (size_t)w[i + 1])
        if (w[i] == want) return i;
    return n;
}

/* Recomputes the CHECK section after an edit (a forged but sealed file). */
static void reseal(uint64_t *w, size_t n)
{
    size_t c = find_section(w, n, "CHECK");
    assert_true(c < n);
    for (size_t k = 0; k * PNC_BLOCK < c; k++) {
        size_t b0 = k * PNC_BLOCK, len = c - b0 < PNC_BLOCK ? c - b0 : PNC_BLOCK;
        uint64_t *cw = &w[c + 2 + k / 2];
        int sh = 32 * (int)(k & 1);
        *cw = (*cw & ~((uint64_t)0xffffffffu << sh)) | (uint64_t)crc32_words(w + b0, len) << sh;
    }
}

/* pnc_read must refuse path with one line containing want. */
static void refused(const char *path, const char *want)
{
    pnc_file pf;
    tu_capture_begin();
    int rc = pnc_read(path, &pf);
    const char *err = tu_capture_end();
    assert_int_equal(rc, 2);
    tu_one_line(err, want);
}

static void test_roundtrip(void **st)
{
    fixture *f = *st;
    const char *p = tu_path("a.pnc");
    write_file(f, p);
    pnc_file pf;
    assert_int_equal(pnc_read(p, &pf), 0);
    assert_memory_equal(&pf.cfg, &f->c, sizeof f->c);
    assert_true(pf.cb.n == f->cb.n && pf.cb.nexact == f->cb.nexact && pf.has_exact);
    assert_memory_equal(pf.cb.w, f->cb.w, f->cb.n * 8);
    assert_memory_equal(pf.cb.exact, f->cb.exact, f->cb.nexact * sizeof *f->cb.exact);
    const setup_stats *a = &pf.host.ss, *b = &f->r.ss;
    assert_true(a->tris == b->tris && a->empty == b->empty && a->culled_near == b->culled_near &&
                a->tri_regions == b->tri_regions && a->regions_x == b->regions_x && a->normal_degree == b->normal_degree);
    assert_memory_equal(&a->depth_min, &b->depth_min, sizeof(double)); /* bit for bit */
    assert_memory_equal(&a->drift_max_lsb, &b->drift_max_lsb, sizeof(double));
    assert_true(pf.host.so.w == 40 && pf.host.so.h == 36 && pf.host.so.mode == SETUP_EXACT);
    /* the machine on the file alone: the same frame and statistics */
    render_result r = {0};
    char msg[300];
    assert_int_equal(render_machine(&pf.cfg, &pf.cb, 0, 1, NULL, &r, msg, sizeof msg), 0);
    assert_memory_equal(r.f.rgb, f->r.f.rgb, 40 * 36 * 3);
    assert_memory_equal(r.f.n, f->r.f.n, 40 * 36 * 3 * sizeof(float));
    assert_memory_equal(r.f.surf, f->r.f.surf, 40 * 36 * sizeof(int));
    assert_memory_equal(r.ms.cycles, f->r.ms.cycles, sizeof r.ms.cycles);
    assert_true(r.ms.overflow_normal == f->r.ms.overflow_normal && r.stream_words == f->r.stream_words);
    render_result_free(&r);
    /* a non-integral clock survives the file exactly (stats: frame.time_s) */
    pn_config c2 = f->c;
    c2.clock_mhz = 33.333333333333336;
    FILE *fp = fopen(p, "wb");
    pnc_host h;
    pnc_host_set(&h, &f->r.ss, &f->o, &(render_id){"teapot", NULL, NULL, 2});
    assert_int_equal(pnc_write(fp, &c2, &h, &f->cb), 0);
    fclose(fp);
    pnc_free(&pf);
    assert_int_equal(pnc_read(p, &pf), 0);
    assert_true(pf.cfg.clock_mhz == c2.clock_mhz);
    pnc_free(&pf);
}

/* The CHECK words are CRC-32 of the file's 64-word blocks. */
static void test_checksum_is_crc32(void **st)
{
    fixture *f = *st;
    assert_true(crc32_bytes((const unsigned char *)"123456789", 9) == 0xcbf43926u); /* the standard check value */
    const char *p = tu_path("c.pnc");
    write_file(f, p);
    size_t n;
    uint64_t *w = load_words(p, &n);
    size_t c = find_section(w, n, "CHECK");
    assert_true(c < n && c > 2 * PNC_BLOCK);
    assert_true((uint32_t)w[c + 2] == crc32_words(w, PNC_BLOCK));
    assert_true((uint32_t)(w[c + 2] >> 32) == crc32_words(w + PNC_BLOCK, PNC_BLOCK));
    size_t last = (c - 1) / PNC_BLOCK;
    assert_true((uint32_t)(w[c + 2 + last / 2] >> (32 * (last & 1))) ==
                crc32_words(w + last * PNC_BLOCK, c - last * PNC_BLOCK));
    free(w);
}

static void test_refusals(void **st)
{
    fixture *f = *st;
    const char *p = tu_path("r.pnc"), *q = tu_path("q.pnc");
    char want[200];
    write_file(f, p);
    size_t n;
    uint64_t *w = load_words(p, &n), *x = malloc(n * 8);
    char msg[300];
    size_t at_s = find_section(w, n, "STREAM"), at_x = find_section(w, n, "SIDEBAND"),
           at_c = find_section(w, n, "CHECK"), at_h = find_section(w, n, "HOST");
    assert_true(at_s < at_x && at_x < at_c && at_c < n);
    refused(tu_path("none.pnc"), "cannot read");
    /* not a stream file; another version */
    memcpy(x, w, n * 8);
    x[0] ^= 1;
    save_words(q, x, n, 0);
    refused(q, "word 0: not a pnsim command-stream file");
    memcpy(x, w, n * 8);
    x[1] = 2;
    save_words(q, x, n, 0);
    refused(q, "word 1: file version 2; this pnsim reads version 1");
    /* truncated anywhere: inside a word, inside each section, before CHECK */
    save_words(q, w, n - 1, 3);
    snprintf(want, sizeof want, "word %zu: the file ends inside a word", n - 1);
    refused(q, want);
    size_t cuts[] = {1, 3, at_h + 1, at_s + 5, at_x + 2, at_c, at_c + 1, n - 1};
    for (size_t k = 0; k < sizeof cuts / sizeof *cuts; k++) {
        save_words(q, w, cuts[k], 0);
        refused(q, cuts[k] < 2 ? "word 0: not a pnsim" : "truncated");
    }
    save_words(q, w, at_s + 5, 0);
    snprintf(want, sizeof want, "word %zu: section STREAM of %zu words runs past the end", at_s, f->cb.n);
    refused(q, want);
    /* one flipped bit anywhere: its block fails the checksum */
    size_t flips[] = {5, at_h + 3, at_s + 2 + 100, at_x + 2 + 7, at_c - 1};
    for (size_t k = 0; k < sizeof flips / sizeof *flips; k++) {
        memcpy(x, w, n * 8);
        x[flips[k]] ^= (uint64_t)1 << (k * 13 % 64);
        save_words(q, x, n, 0);
        size_t b0 = flips[k] / PNC_BLOCK * PNC_BLOCK;
        snprintf(want, sizeof want, "word %zu: the block of words %zu..", b0, b0);
        refused(q, want);
    }
    memcpy(x, w, n * 8);
    x[at_c + 2] ^= 1; /* the checksum itself */
    save_words(q, x, n, 0);
    refused(q, "word 0: the block of words 0..63 fails its checksum");
    /* sealed forgeries: what the checksum cannot see is still refused */
    memcpy(x, w, n * 8);
    x[at_x] = x[at_s]; /* SIDEBAND relabelled STREAM */
    reseal(x, n);
    save_words(q, x, n, 0);
    snprintf(want, sizeof want, "word %zu: section STREAM out of order", at_x);
    refused(q, want);
    memcpy(x, w, n * 8);
    x[at_h + 3] = (x[at_h + 3] & ~(uint64_t)0xff) | 'Q'; /* "scene" -> "Qcene" */
    reseal(x, n);
    save_words(q, x, n, 0);
    refused(q, "HOST section line 1: unknown key 'Qcene'");
    memcpy(x, w, n * 8);
    x[5] = (x[5] & ~(uint64_t)0xff) | 'X'; /* "[machine]" -> "Xmachine]" */
    reseal(x, n);
    save_words(q, x, n, 0);
    refused(q, ": CONFIG section:1:");
    /* a bad command: read, then refused by the machine at its word */
    memcpy(x, w, n * 8);
    cmd_tri_fmt fmt = {f->c.edge_width, f->c.depth_width, f->c.normal_width};
    cmd_view v = {0};
    for (size_t i = 0; v.h.op != CMD_TRI;) assert_int_equal(cmd_next(f->cb.w, f->cb.n, &i, &fmt, &v, msg, sizeof msg), 0);
    size_t tri = at_s + 2 + v.at; /* the first TRI's header */
    x[tri] = (x[tri] & ~((uint64_t)0xff << 56)) | (uint64_t)0x3f << 56;
    reseal(x, n);
    save_words(q, x, n, 0);
    pnc_file pf;
    assert_int_equal(pnc_read(q, &pf), 0);
    render_result r = {0};
    char where[400];
    assert_int_equal(render_machine(&pf.cfg, &pf.cb, 0, 2, NULL, &r, msg, sizeof msg), -1);
    pnc_where(&pf, msg, where, sizeof where);
    snprintf(want, sizeof want, "word %zu (stream word %zu): unknown opcode 0x3f", tri, tri - at_s - 2);
    if (strcmp(where, want)) fail_msg("[%s], expected [%s]", where, want);
    pnc_free(&pf);
    free(x);
    free(w);
}

/* One region alone: the region's tile and cycles, nothing else drawn. */
static void test_cut_region(void **st)
{
    fixture *f = *st;
    cmd_tri_fmt fmt = {f->c.edge_width, f->c.depth_width, f->c.normal_width};
    mach_exact ex = {f->cb.exact, f->cb.nexact};
    int R = 16, rx = 3;
    for (unsigned reg = 0; reg < 9; reg++) {
        cmdbuf one;
        char msg[200];
        assert_int_equal(pnc_cut_region(f->cb.w, f->cb.n, &ex, &fmt, reg, &one, msg, sizeof msg), 0);
        render_result r = {0};
        assert_int_equal(render_machine(&f->c, &one, 0, 1, NULL, &r, msg, sizeof msg), 0);
        assert_true(r.ms.regions == 1);
        assert_true(r.ms.region_cycles[reg] == f->r.ms.region_cycles[reg] && r.ms.total_cycles == f->r.ms.region_cycles[reg]);
        for (int y = 0; y < 36; y++)
            for (int x = 0; x < 40; x++) {
                size_t i = (size_t)y * 40 + (size_t)x;
                int mine = x / R + rx * (y / R) == (int)reg;
                assert_int_equal(r.f.surf[i], mine ? f->r.f.surf[i] : -1);
                if (mine) assert_memory_equal(r.f.rgb + 3 * i, f->r.f.rgb + 3 * i, 3);
            }
        render_result_free(&r);
        cmdbuf_free(&one);
    }
    cmdbuf none;
    char msg[200];
    assert_int_equal(pnc_cut_region(f->cb.w, f->cb.n, &ex, &fmt, 9, &none, msg, sizeof msg), -1);
    assert_string_equal(msg, "the stream has no REGION 9");
}

/* ---- observers ---- */

/* Per region: the hooks of different regions may run at once. */
typedef struct counts {
    long region, tri, clock, pe[MPROG_NSTEP], shade, covered, renorm_bad;
    pn_i128 n[3];
} counts;
typedef struct obsctx { counts k[9]; const pn_config *c; } obsctx;

static void o_region(void *ctx, const mach_obs_view *v) { ((obsctx *)ctx)->k[v->region].region++; }
static void o_tri(void *ctx, const mach_obs_view *v, const cmd_view *c)
{
    counts *k = &((obsctx *)ctx)->k[v->region];
    assert_true(c->h.op == CMD_TRI);
    k->tri++;
    for (int i = 0; i < v->R * v->R; i++) k->covered += v->covered[i];
}
static void o_clock(void *ctx, const mach_obs_view *v, uint64_t t)
{
    assert_true(t >= 1 && t <= mprog_tri_cycles(v->R));
    ((obsctx *)ctx)->k[v->region].clock++;
}
/* Before renorm the stored normal; after it the unit normal renorm.h gives. */
static void o_pe(void *ctx, const mach_obs_view *v, int pe, int step)
{
    obsctx *o = ctx;
    counts *k = &o->k[v->region];
    k->pe[step]++;
    const pemem_field *fd = &v->mem->map->f[MPROG_F_NX];
    if (step == MPROG_S_TRIANGLES)
        for (int i = 0; i < 3; i++) k->n[i] = pn_sext(pemem_get(v->mem, pe, MPROG_F_NX + i), fd->bits);
    if (step == MPROG_S_RENORM) {
        renorm_cfg rc = {o->c->normal_bits, o->c->unit_frac, RENORM_DIVIDE, 2, 2, 2};
        renorm_out u = renorm_eval(&rc, k->n);
        for (int i = 0; i < 3; i++)
            k->renorm_bad += pn_sext(pemem_get(v->mem, pe, MPROG_F_NX + i), fd->bits) != u.u[i];
    }
}
static void o_shade(void *ctx, const mach_obs_view *v, const mach_frame *f, uint64_t rn, uint64_t li)
{
    (void)f;
    assert_true(rn > 0 && li > 0);
    ((obsctx *)ctx)->k[v->region].shade++;
}

static void test_observer(void **st)
{
    fixture *f = *st;
    for (int clocked = 0; clocked < 2; clocked++) {
        obsctx *o = calloc(1, sizeof *o);
        o->c = &f->c;
        mach_obs ob = {o, o_region, o_tri, o_clock, o_pe, o_shade, 0};
        render_result r = {0};
        char msg[200];
        assert_int_equal(render_machine(&f->c, &f->cb, clocked, 3, &ob, &r, msg, sizeof msg), 0);
        counts k = {0};
        for (int g = 0; g < 9; g++) {
            const counts *c = &o->k[g];
            assert_true(c->region == 1 && c->shade == 1);
            k.tri += c->tri; k.clock += c->clock; k.covered += c->covered; k.renorm_bad += c->renorm_bad;
            for (int s = 0; s < MPROG_NSTEP; s++) k.pe[s] += c->pe[s];
        }
        free(o);
        assert_true(k.tri == (long)r.ms.tris && k.covered == (long)r.ms.pe_covered);
        if (k.clock != (clocked ? k.tri * (long)mprog_tri_cycles(16) : 0))
            fail_msg("%ld clock calls for %ld TRIs", k.clock, k.tri);
        for (int s = MPROG_S_TRIANGLES; s <= MPROG_S_LIGHTING; s++) assert_true(k.pe[s] == (long)r.ms.pe_shaded);
        assert_true(k.renorm_bad == 0 && r.ms.pe_shaded > 300);
        /* observed, and with memory that powers up all ones: the same frame */
        assert_memory_equal(r.f.rgb, f->r.f.rgb, 40 * 36 * 3);
        assert_memory_equal(r.ms.cycles, f->r.ms.cycles, sizeof r.ms.cycles);
        render_result_free(&r);
        mach_obs fill = {.mem_fill = ~(uint64_t)0};
        assert_int_equal(render_machine(&f->c, &f->cb, clocked, 3, &fill, &r, msg, sizeof msg), 0);
        assert_memory_equal(r.f.rgb, f->r.f.rgb, 40 * 36 * 3);
        assert_memory_equal(r.f.n, f->r.f.n, 40 * 36 * 3 * sizeof(float));
        render_result_free(&r);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_roundtrip),
        cmocka_unit_test(test_checksum_is_crc32),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_cut_region),
        cmocka_unit_test(test_observer),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
