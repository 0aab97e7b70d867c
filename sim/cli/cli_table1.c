/* pnsim table1 — the paper's Table 1 (degree of the normal functions)
 * beside the degrees verified with exact arithmetic (setup/nrmdeg.h on
 * random control points), as formulas in n and m fitted to the measured
 * degrees and checked at every measured n, m. */
#include "cli/cli.h"
#include "geom/bezier.h"
#include "setup/nrmdeg.h"
#include "setup/nrmpoly.h"
#include "util/err.h"
#include "util/opt.h"
#include "util/rng.h"
#include <stdio.h>
#include <string.h>

static const char help[] =
    "usage: pnsim table1 [--max-n N] [--trials T] [--seed S]\n"
    "\n"
    "Prints the paper's Table 1 (degree of the normal functions) beside the\n"
    "degrees this program verifies: for each surface type and n, m = 1..N\n"
    "(default 4; rational patches while n + m <= 6, the exact polynomials'\n"
    "degree limit), T (default 2) surfaces with random rational control\n"
    "points and weights from seed S; their unnormalized normals built exactly\n"
    "(GMP) from the Bernstein form, the degrees read off the coefficients\n"
    "(the largest over the trials), and a formula a n + b fitted and checked\n"
    "at every n (for patches, u's degree must not depend on m, nor v's on n).\n"
    "Polynomial patches are also built through bezier.c's normal net\n"
    "(nrmpoly_patch, the machine's exact mode) and must be equal, and\n"
    "composed with an affine (u,v)(x,y) as triangle setup does, which gives\n"
    "the total degree the machine's evaluator sees. Rows where the paper's\n"
    "formula differs are marked WRONG. docs/geometry.md section 5.\n"
    "\n"
    "exit status: 0 verified, 1 a degree fits no formula or the two\n"
    "constructions disagree, 2 bad usage\n";

/* The paper's printed rows: surface degree, normal degree a n + b (x (a m + b)). */
static const struct row {
    const char *name, *surf;
    nrmdeg_kind kind;
    int a, b;
} paper[NRMDEG_NKIND] = {
    {"Bezier triangles", "n", NRMDEG_TRI, 2, -2},
    {"Rational Bezier triangle", "n", NRMDEG_RTRI, 2, -1},
    {"Bezier patch", "n x m", NRMDEG_PATCH, 3, -2},
    {"Rational Bezier patch", "n x m", NRMDEG_RPATCH, 3, -1},
};

#define MAXN 7

/* "2n - 2", "n", "3m + 1" into buf. */
static void fmt_lin(char *buf, size_t n, int a, int b, char var)
{
    char t[16];
    if (a == 0) { snprintf(buf, n, "%d", b); return; }
    if (a == 1) snprintf(t, sizeof t, "%c", var);
    else snprintf(t, sizeof t, "%d%c", a, var);
    if (b == 0) snprintf(buf, n, "%s", t);
    else snprintf(buf, n, "%s %c %d", t, b < 0 ? '-' : '+', b < 0 ? -b : b);
}

static void fmt_deg(char *buf, size_t n, int patch, int a, int b)
{
    char u[40], v[40];
    fmt_lin(u, sizeof u, a, b, 'n');
    if (!patch) { snprintf(buf, n, "%s", u); return; }
    fmt_lin(v, sizeof v, a, b, 'm');
    snprintf(buf, n, "(%s) x (%s)", u, v);
}

/* a n + b through every d[n] (n = 1..N, d < -1 meaning not measured);
 * 0, or -1 if no line fits. */
static int fit(const int *d, int N, int *a, int *b)
{
    int n0 = 0, n1 = 0;
    for (int n = 1; n <= N; n++) {
        if (d[n] < -1) continue;
        if (!n0) n0 = n;
        else if (!n1) n1 = n;
    }
    if (!n1) return -1;
    int da = d[n1] - d[n0], dn = n1 - n0;
    if (da % dn) return -1;
    *a = da / dn;
    *b = d[n0] - *a * n0;
    for (int n = 1; n <= N; n++)
        if (d[n] >= -1 && d[n] != *a * n + *b) return -1;
    return 0;
}

/* A small dyadic rational (so doubles hold it exactly): -8..8 / 1..8. */
static void rand_coord(rng *r, mpq_t x)
{
    mpq_set_si(x, (long)rng_below(r, 17) - 8, 1ul << rng_below(r, 4));
    mpq_canonicalize(x);
}

/* The normal of a random net; degrees into du, dv, dt, and for
 * polynomial patches the screen-space total degree into *ds and whether
 * nrmpoly_patch agrees into *same.  0, or -1 past the polynomial limit. */
static int one(nrmdeg_kind k, int n, int m, rng *r, int *du, int *dv, int *dt, int *ds, int *same)
{
    nrmdeg_net b;
    nrmdeg_net_init(&b, k, n, m);
    for (int i = 0; i < b.npts; i++) {
        for (int c = 0; c < 3; c++) rand_coord(r, b.p[i][c]);
        mpq_set_ui(b.w[i], 1 + rng_below(r, 4), 1 + rng_below(r, 5));
        mpq_canonicalize(b.w[i]);
    }
    poly H[4], N[3];
    for (int c = 0; c < 4; c++) poly_init(&H[c]);
    for (int c = 0; c < 3; c++) poly_init(&N[c]);
    int rat = k == NRMDEG_RTRI || k == NRMDEG_RPATCH;
    int rc = nrmdeg_homog(&b, H) || nrmdeg_normal(H, rat, N) ? -1 : 0;
    if (!rc) nrmdeg_degrees(N, du, dv, dt);
    if (!rc && k == NRMDEG_PATCH) {
        bezier_patch bp;
        memset(&bp, 0, sizeof bp);
        bp.du = n;
        bp.dv = m;
        for (int i = 0; i < b.npts; i++)
            for (int c = 0; c < 3; c++) bp.cp[i][c] = mpq_get_d(b.p[i][c]);
        poly B[3], X[3], uv[2];
        for (int c = 0; c < 3; c++) { poly_init(&B[c]); poly_init(&X[c]); }
        for (int c = 0; c < 2; c++) poly_init(&uv[c]);
        *same = !nrmpoly_patch(&bp, B);
        for (int c = 0; c < 3 && *same; c++) *same = poly_equal(&B[c], &N[c]);
        /* (u,v) affine in (x,y), small dyadic entries */
        for (int c = 0; c < 2; c++)
            for (int t = 0; t < 3; t++)
                poly_set_coef_si(&uv[c], t == 1, t == 2, (long)rng_below(r, 13) - 6 + (t == c + 1 ? 9 : 0));
        nrmpoly_compose(B, &uv[0], &uv[1], X);
        *ds = -1;
        for (int c = 0; c < 3; c++) *ds = poly_degree(&X[c]) > *ds ? poly_degree(&X[c]) : *ds;
        for (int c = 0; c < 3; c++) { poly_clear(&B[c]); poly_clear(&X[c]); }
        for (int c = 0; c < 2; c++) poly_clear(&uv[c]);
    }
    for (int c = 0; c < 4; c++) poly_clear(&H[c]);
    for (int c = 0; c < 3; c++) poly_clear(&N[c]);
    nrmdeg_net_clear(&b);
    return rc;
}

/* "1, 2" of the n where a n + b and c n + d agree, or "none". */
static void agree_list(char *buf, size_t len, int a, int b, int c, int d, int N)
{
    buf[0] = 0;
    for (int n = 1; n <= N; n++)
        if (a * n + b == c * n + d) snprintf(buf + strlen(buf), len - strlen(buf), "%s%d", buf[0] ? ", " : "", n);
    if (!buf[0]) snprintf(buf, len, "none");
}

int cli_table1(int argc, char **argv)
{
    enum { O_MAXN, O_TRIALS, O_SEED };
    static const opt_def defs[] = {{"max-n", 1}, {"trials", 1}, {"seed", 1}, {0, 0}};
    long N = 4, trials = 2;
    unsigned long long seed = 1;
    optp p;
    opt_init(&p, "table1", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS: return err_usage("table1: unexpected argument '%s' (see --help)", p.val);
        case O_MAXN: if (opt_long(&p, 2, MAXN, &N)) return PN_EXIT_USAGE; break;
        case O_TRIALS: if (opt_long(&p, 1, 100, &trials)) return PN_EXIT_USAGE; break;
        case O_SEED: if (opt_u64(&p, &seed)) return PN_EXIT_USAGE; break;
        }
    }
    rng r;
    rng_seed(&r, seed);
    int fail = 0;
    char got[NRMDEG_NKIND][96], meas[NRMDEG_NKIND][256], verdict[NRMDEG_NKIND][96];
    int screen[MAXN + 1][MAXN + 1];
    memset(screen, 0xff, sizeof screen);
    for (int k = 0; k < NRMDEG_NKIND; k++) {
        const struct row *rw = &paper[k];
        int patch = k == NRMDEG_PATCH || k == NRMDEG_RPATCH;
        int du[MAXN + 1], dv[MAXN + 1], a = 0, b = 0, c = 0, d = 0, ok = 1;
        for (int i = 0; i <= MAXN; i++) du[i] = dv[i] = -2;
        meas[k][0] = 0;
        for (int n = 1; n <= N; n++)
            for (int m = 1; m <= (patch ? N : 1); m++) {
                int mm = patch ? m : n, best_u = -1, best_v = -1, best_t = -1, ds = -1, got_any = 0;
                for (int t = 0; t < trials; t++) {
                    int eu, ev, et, es = -1, same = 1;
                    if (one(rw->kind, n, mm, &r, &eu, &ev, &et, &es, &same)) break;
                    got_any = 1;
                    if (!same) {
                        err_msg("table1: %dx%d patch: nrmpoly_patch differs from the Bernstein construction", n, mm);
                        fail = 1;
                    }
                    best_u = eu > best_u ? eu : best_u;
                    best_v = ev > best_v ? ev : best_v;
                    best_t = et > best_t ? et : best_t;
                    ds = es > ds ? es : ds;
                }
                if (!got_any) continue; /* past the polynomials' degree limit */
                if (k == NRMDEG_PATCH) screen[n][mm] = ds;
                int *cu = &du[n], *cv = &dv[mm], vu = patch ? best_u : best_t;
                if (*cu != -2 && *cu != vu) ok = 0; /* u's degree depends on m */
                if (patch && *cv != -2 && *cv != best_v) ok = 0;
                *cu = vu;
                if (patch) *cv = best_v;
                size_t l = strlen(meas[k]);
                if (patch) snprintf(meas[k] + l, sizeof meas[k] - l, "%s%dx%d:%dx%d", l ? " " : "", n, mm, best_u, best_v);
                else snprintf(meas[k] + l, sizeof meas[k] - l, "%sn=%d:%d", l ? " " : "", n, best_t);
            }
        ok = ok && !fit(du, (int)N, &a, &b) && (!patch || (!fit(dv, (int)N, &c, &d) && c == a && d == b));
        if (!ok) {
            snprintf(got[k], sizeof got[k], "(no formula)");
            snprintf(verdict[k], sizeof verdict[k], "FAILED: no formula a n + b fits");
            fail = 1;
            continue;
        }
        fmt_deg(got[k], sizeof got[k], patch, a, b);
        if (a == rw->a && b == rw->b) {
            snprintf(verdict[k], sizeof verdict[k], "right");
        } else {
            char at[64];
            agree_list(at, sizeof at, a, b, rw->a, rw->b, (int)N);
            if (!strcmp(at, "none")) snprintf(verdict[k], sizeof verdict[k], "WRONG (agrees at no n)");
            else snprintf(verdict[k], sizeof verdict[k], "WRONG (agrees at %s = %s only)", patch ? "n = m" : "n", at);
        }
    }
    printf("Table 1 of Olano & Yoo, degree of the normal functions, beside the degrees verified\n"
           "with exact arithmetic (n, m = 1..%ld, %ld random surfaces each, seed %llu):\n\n", N, trials, seed);
    printf("%-26s %-8s %-20s %-20s %s\n", "surface type", "surface", "normals (paper)", "normals (verified)", "paper");
    for (int k = 0; k < NRMDEG_NKIND; k++) {
        char pr[96];
        fmt_deg(pr, sizeof pr, k >= NRMDEG_PATCH, paper[k].a, paper[k].b);
        printf("%-26s %-8s %-20s %-20s %s\n", paper[k].name, paper[k].surf, pr, got[k], verdict[k]);
    }
    printf("\nmeasured (u x v degree for patches, total degree for triangles):\n");
    for (int k = 0; k < NRMDEG_NKIND; k++) printf("  %-24s %s\n", paper[k].name, meas[k]);
    /* the machine's view: a polynomial patch in screen space, a n + c m + e */
    int a = screen[2][1] - screen[1][1], c = screen[1][2] - screen[1][1], e = screen[1][1] - a - c, ok = 1;
    for (int n = 1; n <= N; n++)
        for (int m = 1; m <= N; m++) ok &= screen[n][m] == a * n + c * m + e;
    if (ok) {
        char fa[40], fc[40];
        fmt_lin(fa, sizeof fa, a, 0, 'n');
        fmt_lin(fc, sizeof fc, c, 0, 'm');
        printf("\nBezier patch normal with (u,v) affine in screen (x,y), as the machine's exact mode\n"
               "evaluates it: total degree %s + %s %c %d (bicubic: %d; the degree-(2n+2m-2) term is\n"
               "c_nm x c_nm = 0), verified through nrmpoly_patch and nrmpoly_compose.\n",
               fa, fc, e < 0 ? '-' : '+', e < 0 ? -e : e, a * 3 + c * 3 + e);
    } else {
        printf("\nBezier patch in screen space: no formula a n + c m + e fits the total degrees\n");
        fail = 1;
    }
    printf("\nRational rows: the normal is w^3 (Pu x Pv), the least power of w that clears the\n"
           "denominators (docs/geometry.md section 5); patches checked while n + m <= 6.\n");
    if (fflush(stdout)) return err_usage("table1: cannot write standard output");
    return fail ? PN_EXIT_FAIL : 0;
}
