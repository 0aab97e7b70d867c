/* tu.h — test utilities shared by tests/test_*.c.  Header-only; each test
 * binary includes it once.
 *
 *   iteration counts   tu_iters: smaller under the sanitizers (PNSIM_SAN)
 *   checks             TU_CHECK: fail with a printf-style message
 *   3-vectors          tu_dot3, tu_len3, tu_cross3, tu_dist3, tu_unit3,
 *                      tu_angle3
 *   scratch folder     a test's own folder under /tmp, made by the group
 *                      setup and removed (with its files) by the teardown
 *   messages           stdout/stderr capture and the one-line error rule
 *   arithmetic units   operands, pn_u128 <-> GMP, the clocked driver and
 *                      the protocol every unit shares
 *   scenes             a scene from a scene file and command-line keys
 */
#ifndef TU_H
#define TU_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <dirent.h>
#include <gmp.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "pn_types.h"
#include "util/rng.h"
#include "vectors/vec.h"
#include "geom/scene.h"
#include "geom/scenefile.h"

/* ---- iteration counts ------------------------------------------------- */

/* 1 when run under ASan+UBSan (make santest sets PNSIM_SAN). */
static inline int tu_san(void) { return getenv("PNSIM_SAN") != NULL; }

/* full, or the smaller san count under the sanitizers, which run random
 * sets ~10x slower (exhaustive sets are never shrunk). */
static inline long tu_iters(long full, long san) { return tu_san() ? san : full; }

/* ---- checks ------------------------------------------------------------- */

#define TU_CHECK(c, ...) \
    do { if (!(c)) { print_error(__VA_ARGS__); print_error("\n"); fail(); } } while (0)

/* ---- 3-vectors ---------------------------------------------------------- */

static inline double tu_dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static inline double tu_len3(const double a[3]) { return sqrt(tu_dot3(a, a)); }
static inline void tu_cross3(const double a[3], const double b[3], double o[3])
{
    double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
    o[0] = x; o[1] = y; o[2] = z;
}
static inline double tu_dist3(const double a[3], const double b[3])
{
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return tu_len3(d);
}
/* o = a / |a| (o may be a). */
static inline void tu_unit3(const double a[3], double o[3])
{
    double l = tu_len3(a);
    for (int k = 0; k < 3; k++) o[k] = a[k] / l;
}
/* Angle between two directions in radians, accurate near 0 and pi. */
static inline double tu_angle3(const double a[3], const double b[3])
{
    double c[3];
    tu_cross3(a, b, c);
    return atan2(tu_len3(c), tu_dot3(a, b));
}

/* ---- scratch folder ------------------------------------------------------ */

static inline char *tu_scratch_dir(void)
{
    static char dir[256];
    return dir;
}

/* 0, or -1 if the folder cannot be made. */
static inline int tu_scratch_make(void)
{
    snprintf(tu_scratch_dir(), 256, "/tmp/pnsim_test_XXXXXX");
    return mkdtemp(tu_scratch_dir()) ? 0 : -1;
}

/* Removes the folder and everything in it (one level of sub-folders). */
static inline void tu_scratch_remove(void)
{
    DIR *d = opendir(tu_scratch_dir());
    if (d) {
        struct dirent *e;
        char p[512];
        while ((e = readdir(d)))
            if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
                snprintf(p, sizeof p, "%s/%s", tu_scratch_dir(), e->d_name);
                if (rmdir(p)) remove(p);
            }
        closedir(d);
    }
    rmdir(tu_scratch_dir());
}

/* cmocka group setup and teardown around the scratch folder. */
static inline int tu_scratch_setup(void **st) { (void)st; return tu_scratch_make(); }
static inline int tu_scratch_teardown(void **st) { (void)st; tu_scratch_remove(); return 0; }

/* name inside the scratch folder; the last 8 results stay valid. */
static inline const char *tu_path(const char *name)
{
    static char p[8][512];
    static int k;
    k = (k + 1) % 8;
    snprintf(p[k], sizeof p[k], "%s/%s", tu_scratch_dir(), name);
    return p[k];
}

/* An unnamed temporary file holding size bytes of data, rewound (bytes
 * fputs cannot write, NUL included). */
static inline FILE *tu_bytes_file(const void *data, size_t size)
{
    FILE *f = tmpfile();
    assert_non_null(f);
    assert_int_equal(fwrite(data, 1, size, f), size);
    rewind(f);
    return f;
}
static inline FILE *tu_text_file(const char *text) { return tu_bytes_file(text, strlen(text)); }

/* Entries in the scratch folder other than . and .. */
static inline int tu_scratch_entries(void)
{
    DIR *d = opendir(tu_scratch_dir());
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d))) n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
    if (d) closedir(d);
    return n;
}

/* ---- messages ------------------------------------------------------------ */

typedef struct tu_capture {
    int saved[2];
    FILE *tmp[2];
    char out[1 << 14], err[4096];
} tu_capture;

static inline tu_capture *tu_cap(void)
{
    static tu_capture c;
    return &c;
}

/* Sends stdout and stderr to temporary files until tu_capture_end. */
static inline void tu_capture_begin(void)
{
    tu_capture *c = tu_cap();
    fflush(stdout);
    fflush(stderr);
    for (int i = 0; i < 2; i++) {
        c->saved[i] = dup(1 + i);
        c->tmp[i] = tmpfile();
        assert_non_null(c->tmp[i]);
        dup2(fileno(c->tmp[i]), 1 + i);
    }
}

/* Restores them; returns what went to stderr (stdout: tu_cap()->out). */
static inline const char *tu_capture_end(void)
{
    tu_capture *c = tu_cap();
    fflush(stdout);
    fflush(stderr);
    for (int i = 0; i < 2; i++) {
        dup2(c->saved[i], 1 + i);
        close(c->saved[i]);
        rewind(c->tmp[i]);
        char *buf = i ? c->err : c->out;
        size_t cap = i ? sizeof c->err : sizeof c->out;
        buf[fread(buf, 1, cap - 1, c->tmp[i])] = 0;
        fclose(c->tmp[i]);
    }
    return c->err;
}

/* The error rule of every command: msg is exactly one line, starting
 * "pnsim: ", that contains want. */
static inline void tu_one_line(const char *msg, const char *want)
{
    const char *nl = strchr(msg, '\n');
    if (strncmp(msg, "pnsim: ", 7) || !nl || nl[1] || !strstr(msg, want))
        fail_msg("stderr [%s] is not one pnsim: line containing [%s]", msg, want);
}

/* ---- arithmetic units ---------------------------------------------------- */

static const int tu_radices[2] = {2, 4};

/* A random w-bit operand: uniform over the width (full), or of a random
 * bit length 1..w so that small values are common too. */
static inline pn_u128 tu_operand(rng *g, int w, int full)
{
    return rng_bits(g, full ? w : 1 + (int)rng_below(g, (uint64_t)w));
}

/* Corner operands: vec_corner_patterns (vectors/vec.h), the TestFloat-style
 * set the vector files use, into VEC_MAX_PATTERNS slots. */

static inline void tu_mpz_set_u128(mpz_t z, pn_u128 v)
{
    uint64_t w[2] = {(uint64_t)v, (uint64_t)(v >> 64)}; /* least first */
    mpz_import(z, 2, -1, sizeof w[0], 0, 0, w);
}

static inline void tu_mpz_set_i128(mpz_t z, pn_i128 v)
{
    tu_mpz_set_u128(z, v < 0 ? -(pn_u128)v : (pn_u128)v);
    if (v < 0) mpz_neg(z, z);
}

/* z (0 <= z < 2^128) as pn_u128; aborts if it does not fit. */
static inline pn_u128 tu_mpz_get_u128(const mpz_t z)
{
    if (mpz_sgn(z) < 0 || mpz_sizeinbase(z, 2) > 128) abort();
    uint64_t w[2] = {0, 0};
    mpz_export(w, NULL, -1, sizeof w[0], 0, 0, z);
    return ((pn_u128)w[1] << 64) | w[0];
}

/* The units' clocked interface (docs/units.md): a unit with prefix P has
 * P##_state (cfg, cycles, busy_cycles), P##_out, P##_start(s, operands),
 * P##_clock, P##_done, P##_result and P##_latency(&cfg). */
#define TU_LIST(...) __VA_ARGS__

/* Defines "static P##_out clocked(P##_state *s, PARAMS)": start on ARGS,
 * clock until done (asserting that takes the latency), the result.
 *   TU_CLOCKED(idiv, (pn_u128 a, pn_u128 b), (a, b)) */
#define TU_CLOCKED(P, PARAMS, ARGS)                                          \
    static P##_out clocked(P##_state *s, TU_LIST PARAMS)                     \
    {                                                                        \
        P##_start(s, TU_LIST ARGS);                                          \
        unsigned k_ = 0;                                                     \
        for (; !P##_done(s); k_++) P##_clock(s);                             \
        assert_int_equal(k_, P##_latency(&s->cfg));                          \
        return P##_result(s);                                                \
    }

/* The protocol every unit shares, on a freshly reset state s of latency
 * L: idle clocks before a start count cycles but not busy ones; done
 * rises exactly L clocks after start; idle clocks after done keep the
 * result; a start abandons an operation in flight.  X and Y are start
 * argument lists, "(s, a, b)"; want is X's result and SAME(got, want)
 * asserts two results equal. */
#define TU_PROTOCOL(P, s, L, X, Y, want, SAME)                               \
    do {                                                                     \
        for (int i_ = 0; i_ < 3; i_++) P##_clock(s);                         \
        assert_false(P##_done(s));                                           \
        assert_true((s)->cycles == 3 && (s)->busy_cycles == 0);              \
        P##_start X;                                                         \
        for (unsigned k_ = 1; k_ <= (L); k_++) {                             \
            assert_false(P##_done(s));                                       \
            P##_clock(s);                                                    \
            assert_int_equal(P##_done(s), k_ == (L));                        \
        }                                                                    \
        SAME(P##_result(s), want);                                           \
        for (int i_ = 0; i_ < 7; i_++) P##_clock(s);                         \
        assert_true(P##_done(s));                                            \
        SAME(P##_result(s), want);                                           \
        assert_true((s)->cycles == 10 + (uint64_t)(L) && (s)->busy_cycles == (L)); \
        P##_start Y;                                                         \
        P##_clock(s);                                                        \
        P##_start X;                                                         \
        while (!P##_done(s)) P##_clock(s);                                   \
        SAME(P##_result(s), want);                                           \
        assert_true((s)->busy_cycles == 2 * (uint64_t)(L) + 1);              \
    } while (0)

/* ---- scenes ------------------------------------------------------------ */

/* Builds *s from a scene file (or NULL) and command-line keys
 * "section.name=value" (NULL-terminated, or NULL): scene_build's status
 * (its message on stderr); *s is zeroed on failure. */
static inline int tu_scene(scene *s, const char *file, const char *const *kv)
{
    scenefile sf;
    scenefile_init(&sf);
    int rc = file ? scenefile_read(&sf, file) : 0;
    for (int i = 0; kv && kv[i] && !rc; i++) {
        char sec[32], name[32];
        const char *eq = strchr(kv[i], '='), *dot = strchr(kv[i], '.');
        assert_true(eq && dot && dot < eq);
        snprintf(sec, sizeof sec, "%.*s", (int)(dot - kv[i]), kv[i]);
        snprintf(name, sizeof name, "%.*s", (int)(eq - dot - 1), dot + 1);
        int k = scenefile_key(sec, name);
        if (k < 0) fail_msg("no scene key %s", kv[i]);
        rc = scenefile_set(&sf, SCENEFILE_CLI, k, eq + 1, kv[i], NULL);
    }
    if (!rc) rc = scene_build(s, &sf);
    else memset(s, 0, sizeof *s);
    scenefile_free(&sf);
    return rc;
}

#endif
