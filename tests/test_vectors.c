/* Test-vector files: hex text, header, layout, the sets, determinism, and
 * the verifier's verdicts on good, corrupted and malformed files. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "util/rng.h"
#include "vectors/vec.h"
#include "tu.h"

/* ---- helpers ---- */

/* The whole file for a set in a format, in memory (caller frees). */
static char *gen_fmt(vec_params p, vec_set set, uint64_t count, uint64_t seed, vec_format fmt, size_t *len)
{
    static vec_gen g;
    char msg[256];
    char *buf = NULL;
    FILE *fp = open_memstream(&buf, len);
    assert_non_null(fp);
    assert_int_equal(vec_gen_init(&g, &p, set, count, seed, msg, sizeof msg), 0);
    assert_int_equal(vec_gen_write(&g, fmt, fp), 0);
    vec_gen_free(&g);
    assert_int_equal(fclose(fp), 0);
    return buf;
}

/* Version 1: the format the format-independent tests below use. */
static char *gen_mem(vec_params p, vec_set set, uint64_t count, uint64_t seed, size_t *len)
{
    return gen_fmt(p, set, count, seed, VEC_FMT_V1, len);
}

static FILE *mem_file(const char *buf, size_t len)
{
    FILE *fp = tmpfile();
    assert_non_null(fp);
    assert_int_equal(fwrite(buf, 1, len, fp), len);
    rewind(fp);
    return fp;
}

static int verify_opts(const char *buf, size_t len, const vec_verify_opts *o, vec_verify_result *r)
{
    FILE *fp = mem_file(buf, len);
    int rc = vec_verify(fp, "mem.vec", o, r);
    fclose(fp);
    return rc;
}

static int verify_mem(const char *buf, size_t len, uint64_t maxerr, vec_verify_result *r)
{
    vec_verify_opts o = {maxerr, NULL, NULL};
    return verify_opts(buf, len, &o, r);
}

static int popcount(pn_u128 x) { return __builtin_popcountll((uint64_t)x) + __builtin_popcountll((uint64_t)(x >> 64)); }

/* ---- hex text ---- */

static void test_put_hex(void **st)
{
    (void)st;
    char b[40] = {0};
    vec_put_hex(b, 0xabc, 5);
    assert_string_equal(b, "00abc");
    memset(b, 0, sizeof b);
    vec_put_hex(b, 0, 1);
    assert_string_equal(b, "0");
    memset(b, 0, sizeof b);
    pn_u128 v = ((pn_u128)0x0123456789abcdefull << 64) | 0xfedcba9876543210ull;
    vec_put_hex(b, v, 32);
    assert_string_equal(b, "0123456789abcdeffedcba9876543210");
    memset(b, 0, sizeof b);
    vec_put_hex(b, v >> 4, 31);
    assert_string_equal(b, "0123456789abcdeffedcba987654321");
    memset(b, 0, sizeof b);
    vec_put_hex(b, (pn_u128)1 << 64, 17);
    assert_string_equal(b, "10000000000000000");
}

static void test_hex_roundtrip(void **st)
{
    (void)st;
    rng r;
    rng_seed(&r, 7);
    for (int bits = 1; bits <= 128; bits++) {
        int nd = (bits + 3) / 4;
        for (int k = 0; k < 200; k++) {
            pn_u128 v = k == 0 ? 0 : k == 1 ? pn_mask(bits) : rng_bits(&r, bits), back;
            char b[40];
            vec_put_hex(b, v, nd);
            for (int i = 0; i < nd; i++) assert_true((b[i] >= '0' && b[i] <= '9') || (b[i] >= 'a' && b[i] <= 'f'));
            assert_int_equal(vec_parse_hex(b, (size_t)nd, &back, NULL), 0);
            assert_true(back == v);
        }
    }
}

static void test_parse_hex_rejects(void **st)
{
    (void)st;
    pn_u128 v;
    size_t bad = 99;
    assert_int_equal(vec_parse_hex("12g4", 4, &v, &bad), -1);
    assert_int_equal(bad, 2);
    assert_int_equal(vec_parse_hex("00A0", 4, &v, &bad), -1); /* lowercase only */
    assert_int_equal(bad, 2);
    assert_int_equal(vec_parse_hex(" 1", 2, &v, &bad), -1);
    assert_int_equal(bad, 0);
    assert_int_equal(vec_parse_hex("1\0" "2", 3, &v, &bad), -1);
    assert_int_equal(bad, 1);
    assert_int_equal(vec_parse_hex("ff", 2, &v, NULL), 0);
    assert_true(v == 255);
}

/* ---- layout, header, parameters ---- */

static void expect_fields(vec_params p, const char *want, int nin)
{
    vec_layout l;
    char got[200];
    size_t o = 0;
    int len = 0;
    vec_layout_of(&p, &l);
    for (int i = 0; i < l.nf; i++) {
        o += (size_t)snprintf(got + o, sizeof got - o, "%s%s:%d", i ? " " : "", l.f[i].name, l.f[i].bits);
        assert_int_equal(l.f[i].digits, (l.f[i].bits + 3) / 4);
        len += l.f[i].digits + 1;
    }
    assert_string_equal(got, want);
    assert_int_equal(l.nin, nin);
    assert_int_equal(l.line_len, len);
}

static void test_layout(void **st)
{
    (void)st;
    expect_fields((vec_params){VEC_SQRT, {32, 0, 2, 0}}, "x:32 q:16 r:17 cycles:16", 1);
    expect_fields((vec_params){VEC_SQRT, {7, 0, 4, 0}}, "x:7 q:4 r:5 cycles:16", 1);
    expect_fields((vec_params){VEC_SQRT, {128, 0, 2, 0}}, "x:128 q:64 r:65 cycles:16", 1);
    expect_fields((vec_params){VEC_DIV, {16, 8, 2, 0}}, "a:16 b:16 q:24 r:16 dz:1 cycles:16", 2);
    expect_fields((vec_params){VEC_DIV, {64, 64, 4, 0}}, "a:64 b:64 q:128 r:64 dz:1 cycles:16", 2);
    expect_fields((vec_params){VEC_MUL, {13, 0, 2, 1}}, "a:13 b:13 p:26 cycles:16", 2);
}

static void test_header(void **st)
{
    (void)st;
    char b[1024];
    vec_params p = {VEC_DIV, {16, 8, 4, 0}};
    vec_header_info h = {VEC_FMT_V1, p, VEC_CORNER, 0, 3600, ""};
    size_t n = vec_header(&h, b, sizeof b);
    assert_string_equal(b, "# pnsim-vectors 1\n# unit: div\n# params: width=16 frac=8 radix=4 signed=0\n"
                           "# set: corner\n# seed: 0\n# count: 3600\n# inputs: a:16 b:16\n"
                           "# outputs: q:24 r:16 dz:1 cycles:16\n");
    assert_int_equal(n, strlen(b));
    assert_int_equal(vec_header(&h, b, 20), 0); /* too small */
    h.format = VEC_FMT_V2;
    vec_header(&h, b, sizeof b);
    assert_string_equal(b, "// pnsim-vectors 2\n// unit: div\n// params: width=16 frac=8 radix=4 signed=0\n"
                           "// set: corner\n// seed: 0\n// count: 3600\n// inputs: a:16 b:16\n"
                           "// outputs: q:24 r:16 dz:1 cycles:16\n");
    h.format = VEC_FMT_READMEMH;
    vec_header(&h, b, sizeof b);
    assert_non_null(strstr(b, "// pnsim-vectors 2\n// format: readmemh\n// unit: div\n"));
    vec_params m = {VEC_MUL, {64, 0, 2, 1}};
    vec_header_info hm = {VEC_FMT_V1, m, VEC_RANDOM, 18446744073709551615ull, 5, ""};
    vec_header(&hm, b, sizeof b);
    assert_non_null(strstr(b, "# unit: mul\n# params: width=64 frac=0 radix=2 signed=1\n# set: random\n"
                              "# seed: 18446744073709551615\n"));
    assert_non_null(strstr(b, "# inputs: a:64 b:64\n# outputs: p:128 cycles:16\n"));
}

static int chk(vec_params p, int cli, char *msg)
{
    return vec_params_check(&p, cli, msg, 256);
}

static void test_params_check(void **st)
{
    (void)st;
    char m[256];
    assert_int_equal(chk((vec_params){VEC_SQRT, {2, 0, 2, 0}}, 1, m), 0);
    assert_int_equal(chk((vec_params){VEC_SQRT, {128, 0, 4, 0}}, 1, m), 0);
    assert_int_equal(chk((vec_params){VEC_SQRT, {1, 0, 2, 0}}, 1, m), -1);
    assert_string_equal(m, "--width 1 is out of range for sqrt (2..128)");
    assert_int_equal(chk((vec_params){VEC_SQRT, {129, 0, 2, 0}}, 0, m), -1);
    assert_string_equal(m, "width=129 is out of range for sqrt (2..128)");
    assert_int_equal(chk((vec_params){VEC_DIV, {1, 0, 2, 0}}, 1, m), 0);
    assert_int_equal(chk((vec_params){VEC_DIV, {64, 64, 4, 0}}, 1, m), 0);
    assert_int_equal(chk((vec_params){VEC_DIV, {0, 0, 2, 0}}, 1, m), -1);
    assert_int_equal(chk((vec_params){VEC_DIV, {65, 0, 2, 0}}, 1, m), -1);
    assert_int_equal(chk((vec_params){VEC_DIV, {8, 65, 2, 0}}, 1, m), -1);
    assert_non_null(strstr(m, "--frac 65"));
    assert_int_equal(chk((vec_params){VEC_DIV, {8, -1, 2, 0}}, 1, m), -1);
    assert_int_equal(chk((vec_params){VEC_DIV, {8, 0, 2, 1}}, 1, m), -1);
    assert_non_null(strstr(m, "--signed"));
    assert_int_equal(chk((vec_params){VEC_MUL, {64, 0, 4, 1}}, 1, m), 0);
    assert_int_equal(chk((vec_params){VEC_MUL, {65, 0, 2, 0}}, 1, m), -1);
    assert_int_equal(chk((vec_params){VEC_MUL, {8, 3, 2, 0}}, 1, m), -1);
    assert_non_null(strstr(m, "only for div"));
    assert_int_equal(chk((vec_params){VEC_SQRT, {8, 0, 2, 1}}, 0, m), -1);
    assert_int_equal(chk((vec_params){VEC_MUL, {8, 0, 2, 2}}, 0, m), -1);
    assert_int_equal(chk((vec_params){VEC_MUL, {8, 0, 3, 0}}, 1, m), -1);
    assert_non_null(strstr(m, "--radix 3"));
    assert_int_equal(chk((vec_params){VEC_SQRT, {8, 0, 8, 0}}, 0, m), -1);
    vec_unit u;
    vec_set s;
    assert_int_equal(vec_unit_parse("div", &u), 0);
    assert_int_equal(u, VEC_DIV);
    assert_int_equal(vec_unit_parse("Div", &u), -1);
    assert_int_equal(vec_set_parse("exhaustive", &s), 0);
    assert_int_equal(s, VEC_EXHAUSTIVE);
    assert_int_equal(vec_set_parse("all", &s), -1);
}

/* ---- sets ---- */

static void test_corner_small_exact(void **st)
{
    (void)st;
    pn_u128 p[VEC_MAX_PATTERNS];
    static const unsigned w4[] = {0, 1, 15, 2, 4, 8, 12, 14, 3, 7, 13, 11};
    assert_int_equal(vec_corner_patterns(4, p), 12);
    for (int i = 0; i < 12; i++) assert_true(p[i] == w4[i]);
    assert_int_equal(vec_corner_patterns(1, p), 2);
    assert_true(p[0] == 0 && p[1] == 1);
    assert_int_equal(vec_corner_patterns(2, p), 4);
    assert_true(p[0] == 0 && p[1] == 1 && p[2] == 3 && p[3] == 2);
}

/* Membership oracle: is x one of the pattern families of width w? */
static int is_corner(pn_u128 x, int w)
{
    pn_u128 all = pn_mask(w);
    if (x == 0 || x == 1 || x == all) return 1;
    if (popcount(x) == 1 || popcount(x) == w - 1) return 1;
    if (((x + 1) & x) == 0) return 1;                    /* trailing-ones mask */
    pn_u128 inv = all ^ x;
    return ((inv + 1) & inv) == 0;                       /* leading-ones run */
}

static void test_corner_families(void **st)
{
    (void)st;
    pn_u128 p[VEC_MAX_PATTERNS];
    for (int w = 1; w <= 12; w++) { /* exactly the family members, each once */
        size_t n = vec_corner_patterns(w, p), members = 0;
        for (pn_u128 x = 0; x <= pn_mask(w); x++) members += (size_t)is_corner(x, w);
        assert_int_equal(n, members);
        for (size_t i = 0; i < n; i++) assert_true(is_corner(p[i], w));
    }
    for (int w = 1; w <= 128; w++) {
        size_t n = vec_corner_patterns(w, p);
        assert_int_equal(n, w == 1 ? 2 : 4 * (size_t)w - 4);
        assert_true(p[0] == 0 && p[1] == 1);
        if (w > 1) assert_true(p[2] == pn_mask(w));
        for (size_t i = 0; i < n; i++) {
            assert_true(p[i] <= pn_mask(w));
            assert_true(is_corner(p[i], w));
            for (size_t j = 0; j < i; j++) assert_false(p[i] == p[j]);
        }
        for (int k = 0; k < w; k++) { /* every family member present */
            pn_u128 want[4] = {(pn_u128)1 << k, pn_mask(k + 1), pn_mask(w) ^ pn_mask(k),
                               pn_mask(w) ^ ((pn_u128)1 << k)};
            for (int f = 0; f < 4; f++) {
                size_t i = 0;
                while (i < n && p[i] != want[f]) i++;
                assert_true(i < n);
            }
        }
    }
}

static void test_corner_set_pairs(void **st)
{
    (void)st;
    static vec_gen g;
    char msg[256];
    pn_u128 pat[VEC_MAX_PATTERNS], v[VEC_MAXF];
    vec_params p = {VEC_DIV, {10, 3, 2, 0}};
    size_t n = vec_corner_patterns(10, pat);
    assert_int_equal(vec_gen_init(&g, &p, VEC_CORNER, 5, 99, msg, sizeof msg), 0);
    assert_int_equal(g.count, n * n);
    assert_int_equal(g.seed, 0); /* no random numbers: seed 0 */
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            assert_int_equal(vec_gen_next(&g, v), 1);
            assert_true(v[0] == pat[i] && v[1] == pat[j]);
        }
    assert_int_equal(vec_gen_next(&g, v), 0);
    vec_gen_free(&g);
    vec_params s = {VEC_SQRT, {33, 0, 4, 0}};
    n = vec_corner_patterns(33, pat);
    assert_int_equal(vec_gen_init(&g, &s, VEC_CORNER, 0, 0, msg, sizeof msg), 0);
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(vec_gen_next(&g, v), 1);
        assert_true(v[0] == pat[i]);
    }
    assert_int_equal(vec_gen_next(&g, v), 0);
    vec_gen_free(&g);
}

static void test_exhaustive(void **st)
{
    (void)st;
    static vec_gen g;
    char msg[256];
    pn_u128 v[VEC_MAXF];
    vec_params s = {VEC_SQRT, {5, 0, 2, 0}};
    assert_int_equal(vec_gen_init(&g, &s, VEC_EXHAUSTIVE, 0, 0, msg, sizeof msg), 0);
    for (unsigned x = 0; x < 32; x++) {
        assert_int_equal(vec_gen_next(&g, v), 1);
        assert_true(v[0] == x);
    }
    assert_int_equal(vec_gen_next(&g, v), 0);
    vec_params m = {VEC_MUL, {3, 0, 2, 1}};
    assert_int_equal(vec_gen_init(&g, &m, VEC_EXHAUSTIVE, 0, 0, msg, sizeof msg), 0);
    for (unsigned a = 0; a < 8; a++)
        for (unsigned b = 0; b < 8; b++) {
            assert_int_equal(vec_gen_next(&g, v), 1);
            assert_true(v[0] == a && v[1] == b);
        }
    assert_int_equal(vec_gen_next(&g, v), 0);
    /* the 2^32 limit: allowed at the limit, refused above it */
    s.v[VEC_P_WIDTH] = 32;
    assert_int_equal(vec_gen_init(&g, &s, VEC_EXHAUSTIVE, 0, 0, msg, sizeof msg), 0);
    assert_true(g.count == (uint64_t)1 << 32);
    s.v[VEC_P_WIDTH] = 33;
    assert_int_equal(vec_gen_init(&g, &s, VEC_EXHAUSTIVE, 0, 0, msg, sizeof msg), -1);
    assert_non_null(strstr(msg, "2^33"));
    vec_params d = {VEC_DIV, {16, 64, 4, 0}};
    assert_int_equal(vec_gen_init(&g, &d, VEC_EXHAUSTIVE, 0, 0, msg, sizeof msg), 0);
    d.v[VEC_P_WIDTH] = 17;
    assert_int_equal(vec_gen_init(&g, &d, VEC_EXHAUSTIVE, 0, 0, msg, sizeof msg), -1);
    assert_non_null(strstr(msg, "2^34"));
}

static void test_random_set(void **st)
{
    (void)st;
    static vec_gen g;
    char msg[256];
    pn_u128 v[VEC_MAXF];
    vec_params m = {VEC_MUL, {20, 0, 2, 1}};
    assert_int_equal(vec_gen_init(&g, &m, VEC_RANDOM, 0, 1, msg, sizeof msg), -1);
    assert_int_equal(vec_gen_init(&g, &m, VEC_RANDOM, 20000, 5, msg, sizeof msg), 0);
    assert_int_equal(g.seed, 5);
    int small = 0, negsmall = 0, top = 0, zero = 0, n = 0;
    while (vec_gen_next(&g, v)) {
        n++;
        for (int i = 0; i < 2; i++) {
            assert_true(v[i] <= pn_mask(20));
            pn_i128 s = pn_sext(v[i], 20);
            small += s >= 0 && s < 256;
            negsmall += s < 0 && s >= -256;
            top += (int)(v[i] >> 19);
            zero += v[i] == 0;
        }
    }
    assert_int_equal(n, 20000);
    /* a mix: small, small negative, large and corner operands all appear */
    assert_true(small > 1000 && negsmall > 1000 && top > 10000 && zero > 20);
}

static void test_determinism(void **st)
{
    (void)st;
    static const vec_params ps[] = {{VEC_SQRT, {32, 0, 2, 0}}, {VEC_DIV, {24, 12, 4, 0}}, {VEC_MUL, {64, 0, 4, 1}}};
    for (int k = 0; k < 3; k++) {
        size_t l1, l2, l3;
        char *a = gen_mem(ps[k], VEC_RANDOM, 3000, 42, &l1);
        char *b = gen_mem(ps[k], VEC_RANDOM, 3000, 42, &l2);
        char *c = gen_mem(ps[k], VEC_RANDOM, 3000, 43, &l3);
        assert_int_equal(l1, l2);
        assert_memory_equal(a, b, l1);
        assert_true(l1 == l3); /* same shape */
        assert_memory_not_equal(a, c, l1);
        assert_non_null(strstr(a, "# seed: 42\n"));
        free(a); free(b); free(c);
        a = gen_mem(ps[k], VEC_CORNER, 0, 0, &l1);
        b = gen_mem(ps[k], VEC_CORNER, 0, 0, &l2);
        assert_int_equal(l1, l2);
        assert_memory_equal(a, b, l1);
        free(a); free(b);
    }
}

/* A known line, computed by hand: sqrt 32 of 0xffffffff, radix 2. */
static void test_known_lines(void **st)
{
    (void)st;
    size_t len;
    char *f = gen_mem((vec_params){VEC_SQRT, {32, 0, 2, 0}}, VEC_CORNER, 0, 0, &len);
    assert_non_null(strstr(f, "\n00000000 0000 00000 0010\n00000001 0001 00000 0010\n"
                              "ffffffff ffff 1fffe 0010\n00000002 0001 00001 0010\n"));
    free(f);
    f = gen_mem((vec_params){VEC_DIV, {8, 4, 4, 0}}, VEC_CORNER, 0, 0, &len);
    /* 1/0: q all ones (12 bits), r = a, dz = 1; 6 cycles at radix 4 */
    assert_non_null(strstr(f, "\n01 00 fff 01 1 0006\n"));
    assert_non_null(strstr(f, "\nff 01 ff0 00 0 0006\n")); /* 255*16/1 */
    free(f);
    f = gen_mem((vec_params){VEC_MUL, {8, 0, 2, 1}}, VEC_CORNER, 0, 0, &len);
    assert_non_null(strstr(f, "\n80 80 4000 0008\n"));     /* -128 * -128 */
    assert_non_null(strstr(f, "\nff 01 ffff 0008\n"));     /* -1 * 1 */
    free(f);
}

/* ---- verification ---- */

static void test_roundtrip_all_units(void **st)
{
    (void)st;
    static const vec_params ps[] = {
        {VEC_SQRT, {2, 0, 2, 0}},   {VEC_SQRT, {33, 0, 4, 0}}, {VEC_SQRT, {128, 0, 2, 0}}, {VEC_SQRT, {127, 0, 4, 0}},
        {VEC_DIV, {1, 0, 2, 0}},    {VEC_DIV, {16, 8, 4, 0}},  {VEC_DIV, {64, 64, 2, 0}},  {VEC_DIV, {63, 1, 4, 0}},
        {VEC_MUL, {1, 0, 2, 1}},    {VEC_MUL, {16, 0, 4, 0}},  {VEC_MUL, {64, 0, 2, 1}},   {VEC_MUL, {64, 0, 4, 0}},
    };
    for (size_t k = 0; k < sizeof ps / sizeof ps[0]; k++) {
        for (int set = VEC_CORNER; set <= VEC_RANDOM; set++) {
            if (set == VEC_CORNER && ps[k].unit != VEC_SQRT && ps[k].v[VEC_P_WIDTH] > 33) continue; /* 64k lines */
            size_t len;
            char *f = gen_mem(ps[k], (vec_set)set, tu_iters(2000, 300), 9, &len);
            vec_verify_result r;
            assert_int_equal(verify_mem(f, len, 20, &r), 0);
            assert_true(r.mismatches == 0 && r.checked > 0);
            assert_int_equal(r.h.p.unit, ps[k].unit);
            assert_memory_equal(r.h.p.v, ps[k].v, sizeof ps[k].v);
            assert_int_equal(r.h.set, set);
            vec_result_free(&r);
            free(f);
        }
    }
    size_t len;
    char *f = gen_mem((vec_params){VEC_DIV, {4, 2, 2, 0}}, VEC_EXHAUSTIVE, 0, 0, &len);
    vec_verify_result r;
    assert_int_equal(verify_mem(f, len, 20, &r), 0);
    assert_int_equal(r.checked, 256);
    free(f);
}

/* Offset of the start of 1-based line ln. */
static size_t line_at(const char *f, int ln)
{
    size_t o = 0;
    while (--ln > 0) o = (size_t)(strchr(f + o, '\n') - f) + 1;
    return o;
}

static void test_mismatch(void **st)
{
    (void)st;
    size_t len;
    char *f = gen_mem((vec_params){VEC_SQRT, {8, 0, 2, 0}}, VEC_CORNER, 0, 0, &len);
    /* header is 8 lines; line 12 is x=0x02: "02 1 01 0004" */
    size_t o = line_at(f, 12);
    assert_memory_equal(f + o, "02 1 01 0004\n", 13);
    f[o + 3] = '2';
    vec_verify_result r;
    assert_int_equal(verify_mem(f, len, 20, &r), 1);
    assert_int_equal(r.mismatches, 1);
    assert_string_equal(r.report, "line 12: 02 => got 2 01 0004 expected 1 01 0004\n");
    vec_result_free(&r);
    /* cycles count too */
    f[o + 3] = '1';
    f[o + 11] = '5';
    assert_int_equal(verify_mem(f, len, 20, &r), 1);
    assert_string_equal(r.report, "line 12: 02 => got 1 01 0005 expected 1 01 0004\n");
    vec_result_free(&r);
    /* three mismatches, two reported, all counted; none reported with 0 */
    f[line_at(f, 9) + 6] = '1';
    f[line_at(f, 20) + 6] = '9';
    assert_int_equal(verify_mem(f, len, 2, &r), 1);
    assert_int_equal(r.mismatches, 3);
    assert_non_null(strstr(r.report, "line 9: "));
    assert_non_null(strstr(r.report, "line 12: "));
    assert_null(strstr(r.report, "line 20: "));
    vec_result_free(&r);
    assert_int_equal(verify_mem(f, len, 0, &r), 1);
    assert_int_equal(r.mismatches, 3);
    assert_null(r.report);
    free(f);
}

/* Replace 1-based line ln of f (ln 0: append) with text (NULL: delete). */
static char *edit(const char *f, int ln, const char *text, size_t *len)
{
    size_t n = strlen(f), a = ln ? line_at(f, ln) : n;
    size_t b = ln ? (size_t)(strchr(f + a, '\n') - f) + 1 : n;
    char *out = malloc(n + (text ? strlen(text) : 0) + 2);
    memcpy(out, f, a);
    size_t o = a;
    if (text) { strcpy(out + o, text); o += strlen(text); }
    strcpy(out + o, f + b);
    *len = strlen(out);
    return out;
}

static void expect_bad(const char *f, size_t len, uint64_t line, const char *what)
{
    vec_verify_result r;
    int rc = verify_mem(f, len, 20, &r);
    if (rc != 2 || r.err_line != line || !strstr(r.err, what))
        fail_msg("wanted line %llu '%s'; got rc %d line %llu '%s'", (unsigned long long)line, what, rc,
                 (unsigned long long)r.err_line, r.err);
    vec_result_free(&r);
}

static void test_malformed(void **st)
{
    (void)st;
    size_t len, n;
    char *f = gen_mem((vec_params){VEC_SQRT, {8, 0, 2, 0}}, VEC_CORNER, 0, 0, &len);
    static const struct { int line; const char *text; uint64_t at; const char *what; } cases[] = {
        {1, "# pnsim-vectors 2\n", 1, "not a pnsim vector file"},
        {1, "hello\n", 1, "not a pnsim vector file"},
        {2, "# unti: sqrt\n", 2, "unknown header 'unti'"},
        {2, NULL, 8, "missing header line '# unit"},
        {2, "# unit: cbrt\n", 2, "unknown unit 'cbrt'"},
        {2, "# unit sqrt\n", 2, "needs '# unit: VALUE'"},
        {2, "#unit: sqrt\n", 2, "start with '# '"},
        {3, "# params: width=200 frac=0 radix=2 signed=0\n", 3, "width=200 is out of range for sqrt"},
        {3, "# params: width=8 frac=0 radix=2\n", 3, "'signed' is missing"},
        {3, "# params: width=8 frac=0 radix=2 signed=0 depth=3\n", 3, "unknown parameter 'depth'"},
        {3, "# params: width=8 frac=0 radix=2 signed=0 width=8\n", 3, "given twice"},
        {3, "# params: width=x frac=0 radix=2 signed=0\n", 3, "not a small unsigned integer"},
        {3, "# params: width=8 frac=2 radix=2 signed=0\n", 3, "only for div"},
        {4, "# set: some\n", 4, "unknown set 'some'"},
        {5, "# seed: -1\n", 5, "seed '-1'"},
        {5, "# unit: sqrt\n", 5, "given twice (first on line 2)"},
        {6, "# count: 12\n", 6, "count says 12 vectors but the file holds 28"},
        {7, "# inputs: x:9\n", 7, "inputs 'x:9' do not match"},
        {8, "# outputs: q:4 r:5\n", 8, "outputs 'q:4 r:5' do not match"},
        {9, "00 0 00\n", 9, "3 fields, expected 4 (x q r cycles)"},
        {9, "00 0 00 0004 1\n", 9, "5 fields, expected 4"},
        {10, "\n", 10, "0 fields, expected 4"},
        {10, "01  1 00 0004\n", 10, "5 fields"},
        {11, "ff 0f 1e 0004\n", 11, "field q has 2 hex digits, expected 1"},
        {11, "ff f 1e 004\n", 11, "field cycles has 3 hex digits, expected 4"},
        {12, "02 1 0g 0004\n", 12, "field r: 'g' is not a lowercase hex digit"},
        {12, "02 1 01 000A\n", 12, "field cycles: 'A' is not a lowercase hex digit"},
        {12, "02 1 01 0004\r\n", 12, "carriage return"},
        {12, "02 1 01\t0004\n", 12, "3 fields"},
        {13, "04 2 20 0004\n", 13, "field r: 20 is wider than 5 bits"},
        {13, "# set: random\n", 13, "header line after the vectors"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char *g = edit(f, cases[k].line, cases[k].text, &n);
        expect_bad(g, n, cases[k].at, cases[k].what);
        free(g);
    }
    expect_bad(f, len - 1, 36, "no newline");              /* truncated last line */
    char *g = edit(f, 36, NULL, &n);
    expect_bad(g, n, 6, "count says 28 vectors but the file holds 27");
    free(g);
    expect_bad(f, line_at(f, 9), 9, "no vectors after the header");
    expect_bad(f, 0, 0, "empty file");
    /* a line too long to be anything */
    char *lng = malloc(len + 9000);
    memcpy(lng, f, line_at(f, 10));
    memset(lng + line_at(f, 10), '0', 8000);
    expect_bad(lng, line_at(f, 10) + 8000, 10, "longer than");
    free(lng);
    free(f);
    /* count is optional: a file without it verifies */
    f = gen_mem((vec_params){VEC_SQRT, {8, 0, 2, 0}}, VEC_CORNER, 0, 0, &len);
    g = edit(f, 6, NULL, &n);
    vec_verify_result r;
    assert_int_equal(verify_mem(g, n, 20, &r), 0);
    assert_int_equal(r.checked, 28);
    free(g);
    free(f);
}

static void test_nul_byte(void **st)
{
    (void)st;
    size_t len;
    char *f = gen_mem((vec_params){VEC_SQRT, {8, 0, 2, 0}}, VEC_CORNER, 0, 0, &len);
    f[line_at(f, 14) + 1] = 0;
    expect_bad(f, len, 14, "byte 0x00 is not a lowercase hex digit");
    f[line_at(f, 14) + 1] = '5';
    f[line_at(f, 3) + 4] = 0;
    expect_bad(f, len, 3, "NUL byte");
    free(f);
}

/* ---- the line reader and the formats ---- */

/* Every vector of a file through the reader API, fields concatenated. */
static pn_u128 *read_all(const char *buf, size_t len, uint64_t *n, vec_header_info *h, vec_layout *l)
{
    FILE *fp = mem_file(buf, len);
    char err[512];
    vec_reader *r = vec_reader_open(fp, "mem.vec", err, sizeof err);
    if (!r) fail_msg("%s", err);
    *h = *vec_reader_header(r, NULL);
    *l = *vec_reader_layout(r);
    pn_u128 *all = NULL, v[VEC_MAXF];
    uint64_t line, k = 0;
    int rc;
    while ((rc = vec_reader_next(r, v, &line)) == 1) {
        all = realloc(all, (size_t)(k + 1) * (size_t)l->nf * sizeof *all);
        memcpy(all + (size_t)k * (size_t)l->nf, v, sizeof *v * (size_t)l->nf);
        k++;
        /* the header is 8 lines (9 with readmemh's format line) */
        assert_int_equal(line, k + (h->format == VEC_FMT_READMEMH ? 9 : 8));
    }
    assert_int_equal(rc, 0);
    assert_int_equal(vec_reader_next(r, v, &line), 0); /* stays at the end */
    assert_string_equal(vec_reader_error(r), "");
    vec_reader_close(r);
    fclose(fp);
    *n = k;
    return all;
}

static void test_reader_formats(void **st)
{
    (void)st;
    static const vec_params ps[] = {{VEC_DIV, {16, 8, 4, 0}}, {VEC_SQRT, {128, 0, 2, 0}}, {VEC_MUL, {7, 0, 4, 1}}};
    for (size_t k = 0; k < 3; k++) {
        pn_u128 *got[3];
        uint64_t n[3];
        for (int f = 0; f < 3; f++) {
            size_t len;
            char *b = gen_fmt(ps[k], VEC_RANDOM, 500, 3, (vec_format)f, &len);
            vec_header_info h;
            vec_layout l;
            got[f] = read_all(b, len, &n[f], &h, &l);
            assert_int_equal(h.format, f);
            assert_int_equal(h.p.unit, ps[k].unit);
            assert_memory_equal(h.p.v, ps[k].v, sizeof h.p.v);
            assert_int_equal(h.set, VEC_RANDOM);
            assert_int_equal(h.seed, 3);
            assert_int_equal(h.count, 500);
            assert_int_equal(n[f], 500);
            if (f) assert_memory_equal(got[f], got[0], (size_t)n[0] * (size_t)l.nf * sizeof *got[0]);
            free(b);
        }
        for (int f = 0; f < 3; f++) free(got[f]);
    }
}

/* The packed word holds the fields in order, the first one on top. */
static void test_word_packing(void **st)
{
    (void)st;
    vec_layout l;
    vec_params p = {VEC_DIV, {5, 3, 2, 0}};
    vec_layout_of(&p, &l);  /* a:5 b:5 q:8 r:5 dz:1 cycles:16 = 40 bits */
    assert_int_equal(l.bits, 40);
    static const int off[] = {35, 30, 22, 17, 16, 0};
    for (int i = 0; i < 6; i++) assert_int_equal(l.f[i].off, off[i]);
    pn_u128 v[6] = {0x15, 0x0a, 0xc3, 0x11, 1, 0x0008}, back[6];
    char w[64];
    assert_int_equal(vec_format_word(&l, v, w), 11);
    uint64_t want = (0x15ull << 35) | (0x0aull << 30) | (0xc3ull << 22) | (0x11ull << 17) | (1ull << 16) | 8;
    char exp[16];
    snprintf(exp, sizeof exp, "%010llx\n", (unsigned long long)want);
    assert_memory_equal(w, exp, 11);
    vec_unpack_word(&l, w, back);
    assert_memory_equal(back, v, sizeof v);
    /* a field wider than 64 bits straddling digits, at every alignment */
    rng r;
    rng_seed(&r, 11);
    for (int w0 = 1; w0 <= 64; w0++) {
        vec_params m = {VEC_MUL, {w0, 0, 2, 0}};
        vec_layout_of(&m, &l);
        for (int t = 0; t < 50; t++) {
            pn_u128 a[4] = {rng_bits(&r, w0), rng_bits(&r, w0), rng_bits(&r, 2 * w0), rng_bits(&r, 16)}, b[4];
            char word[128];
            vec_format_word(&l, a, word);
            vec_unpack_word(&l, word, b);
            assert_memory_equal(a, b, sizeof a);
        }
    }
}

static void expect_open_fail(const char *f, size_t len, const char *what)
{
    FILE *fp = mem_file(f, len);
    char err[512];
    vec_reader *r = vec_reader_open(fp, "t.vec", err, sizeof err);
    fclose(fp);
    if (r || !strstr(err, what)) fail_msg("wanted '%s', got '%s'", what, r ? "(opened)" : err);
}

static void test_reader_errors(void **st)
{
    (void)st;
    size_t len, n;
    /* version 2: the same checks as version 1, with "// " */
    char *f = gen_fmt((vec_params){VEC_SQRT, {8, 0, 2, 0}}, VEC_CORNER, 0, 0, VEC_FMT_V2, &len);
    char *g = edit(f, 2, "# unit: sqrt\n", &n);
    expect_open_fail(g, n, "t.vec:2: header lines start with '// '");
    free(g);
    g = edit(f, 4, "// format: readmemh\n", &n); /* replaces the set line */
    expect_open_fail(g, n, "t.vec:9: missing header line '// set: ...'");
    free(g);
    g = edit(f, 4, "// format: binary\n", &n);
    g = realloc(g, n + 32);
    expect_open_fail(g, n, "t.vec:");
    free(g);
    expect_open_fail("", 0, "t.vec: empty file");
    free(f);
    /* a version-1 file may not name a format */
    f = gen_fmt((vec_params){VEC_SQRT, {8, 0, 2, 0}}, VEC_CORNER, 0, 0, VEC_FMT_V1, &len);
    g = edit(f, 2, "# format: readmemh\n# unit: sqrt\n", &n);
    expect_open_fail(g, n, "t.vec:2: header 'format' is for version 2 files");
    free(g);
    free(f);
    /* readmemh words: length, digits, width */
    f = gen_fmt((vec_params){VEC_SQRT, {8, 0, 2, 0}}, VEC_CORNER, 0, 0, VEC_FMT_READMEMH, &len);
    /* sqrt 8: x:8 q:4 r:5 cycles:16 = 33 bits, 9 digits, the first at most 1 */
    static const struct { const char *text; const char *what; } cases[] = {
        {"00000000\n", "word has 8 characters, expected 9 hex digits"},
        {"0000000004 \n", "word has 11 characters"},
        {"00 000004\n", "word: a space"},
        {"00000g004\n", "word: 'g' is not a lowercase hex digit"},
        {"200000004\n", "word is wider than 33 bits (the first digit is at most 1)"},
        {"// set: corner\n", "header line after the vectors"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        g = edit(f, 12, cases[k].text, &n);
        vec_verify_result r;
        int rc = verify_mem(g, n, 20, &r);
        if (rc != 2 || r.err_line != 12 || !strstr(r.err, cases[k].what))
            fail_msg("case %zu: rc %d line %llu '%s'", k, rc, (unsigned long long)r.err_line, r.err);
        free(g);
    }
    free(f);
}

/* An input field wider than its width is refused like an output field:
 * sqrt W = 5 has x:5, and 0x20 needs 6 bits. */
static void test_input_width(void **st)
{
    (void)st;
    size_t len, n;
    for (int fmt = VEC_FMT_V1; fmt <= VEC_FMT_V2; fmt++) {
        char *f = gen_fmt((vec_params){VEC_SQRT, {5, 0, 2, 0}}, VEC_EXHAUSTIVE, 0, 0, (vec_format)fmt, &len);
        assert_non_null(strstr(f, "\n1f 5 6 0003\n"));
        char *g = edit(f, 9, "20 0 0 0003\n", &n);
        expect_bad(g, n, 9, "field x: 20 is wider than 5 bits");
        free(g);
        free(f);
    }
}

static void test_verify_options(void **st)
{
    (void)st;
    size_t len;
    char *f = gen_mem((vec_params){VEC_DIV, {4, 2, 2, 0}}, VEC_EXHAUSTIVE, 0, 0, &len);
    /* a device with another divide-by-zero rule: q = 0 for b = 0 */
    for (int ln = 9; ln <= 8 + 256; ln++) { /* "a b qq r dz cccc" */
        char *l = f + line_at(f, ln);
        if (l[2] == '0') memcpy(l + 4, "00", 2);
    }
    vec_verify_result r;
    assert_int_equal(verify_mem(f, len, 0, &r), 1);
    assert_int_equal(r.mismatches, 16); /* a = 0..15 with b = 0 */
    vec_verify_opts o = {0, NULL, "dz"};
    assert_int_equal(verify_opts(f, len, &o, &r), 0);
    assert_int_equal(r.skipped, 16);
    assert_int_equal(r.checked, 240);
    free(f);
    /* a device two clocks slower: --ignore cycles */
    f = gen_mem((vec_params){VEC_SQRT, {8, 0, 2, 0}}, VEC_CORNER, 0, 0, &len);
    for (char *l = strstr(f, " 0004\n"); l; l = strstr(l, " 0004\n")) l[4] = '6';
    assert_int_equal(verify_mem(f, len, 0, &r), 1);
    assert_int_equal(r.mismatches, 28);
    vec_verify_opts ic = {0, "cycles", NULL};
    assert_int_equal(verify_opts(f, len, &ic, &r), 0);
    assert_int_equal(r.checked, 28);
    vec_verify_opts iq = {0, "q,cycles", NULL};
    assert_int_equal(verify_opts(f, len, &iq, &r), 0);
    /* an ignored field still counts when another one is wrong */
    f[line_at(f, 12) + 3] = '2';
    assert_int_equal(verify_opts(f, len, &ic, &r), 1);
    assert_int_equal(r.mismatches, 1);
    /* bad names */
    vec_verify_opts bad[] = {{0, "x", NULL}, {0, "depth", NULL}, {0, NULL, "q"}, {0, NULL, "dz"}};
    static const char *const why[] = {"no output named 'x'", "no output named 'depth'",
                                      "no 1-bit output named 'q'", "no 1-bit output named 'dz'"};
    for (int k = 0; k < 4; k++) {
        assert_int_equal(verify_opts(f, len, &bad[k], &r), 2);
        assert_non_null(strstr(r.err, why[k]));
    }
    free(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_put_hex),
        cmocka_unit_test(test_hex_roundtrip),
        cmocka_unit_test(test_parse_hex_rejects),
        cmocka_unit_test(test_layout),
        cmocka_unit_test(test_header),
        cmocka_unit_test(test_params_check),
        cmocka_unit_test(test_corner_small_exact),
        cmocka_unit_test(test_corner_families),
        cmocka_unit_test(test_corner_set_pairs),
        cmocka_unit_test(test_exhaustive),
        cmocka_unit_test(test_random_set),
        cmocka_unit_test(test_determinism),
        cmocka_unit_test(test_known_lines),
        cmocka_unit_test(test_roundtrip_all_units),
        cmocka_unit_test(test_mismatch),
        cmocka_unit_test(test_malformed),
        cmocka_unit_test(test_nul_byte),
        cmocka_unit_test(test_reader_formats),
        cmocka_unit_test(test_word_packing),
        cmocka_unit_test(test_reader_errors),
        cmocka_unit_test(test_input_width),
        cmocka_unit_test(test_verify_options),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
