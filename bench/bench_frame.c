/* bench_frame.c — one frame, in process: triangle setup (the fast path,
 * and GMP alone for comparison), the machine, and the reference renderer
 * on the same mesh and frame at the same thread count; their ratio
 * (setup + machine) / reference.  The teapot with exact normals at
 * tessellations 2..8 and 256^2..2048^2, 1 and 2 threads, then linear
 * normals at 512^2.  Best of a few runs (wall clock; the machine may be
 * shared, so the best is the figure).  PNSIM_BENCH_QUICK=1: 512^2 only. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "config/config.h"
#include "geom/scene.h"
#include "ref/ref.h"
#include "render/render.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double min_d(double a, double b) { return a < b ? a : b; }

typedef struct row { double setup, setup_gmp, machine, ref; long tris, pairs; } row;

static int measure(const scene *s, const mesh *m, const char *mode, int size, int threads, int reps, row *r)
{
    pn_config cfg;
    config_defaults(&cfg);
    setup_opts o = {0};
    if (setup_parse_mode(mode, &o)) return -1;
    o.w = o.h = size;
    o.threads = threads;
    r->setup = r->setup_gmp = r->machine = r->ref = 1e30;
    for (int k = 0; k < reps; k++) {
        render_result rr;
        if (render_run(s, m, &cfg, &o, 0, threads, &rr)) return -1;
        r->setup = min_d(r->setup, rr.t_setup);
        r->machine = min_d(r->machine, rr.t_machine);
        r->tris = rr.ss.tris;
        r->pairs = rr.ss.tri_regions;
        render_result_free(&rr);
        ref_opts ro = {.w = size, .h = size, .normals = o.mode == SETUP_LINEAR ? REF_LINEAR : REF_EXACT,
                       .threads = threads};
        ref_image im;
        double t0 = now();
        if (ref_render_mesh(s, m, &ro, &im)) return -1;
        r->ref = min_d(r->ref, now() - t0);
        ref_image_free(&im);
    }
    /* GMP alone: once (it is the slow one) */
    setup_opts og = o;
    og.gmp = 1;
    cmdbuf cb;
    setup_stats st;
    double t0 = now();
    if (setup_frame(s, m, &cfg, &og, &cb, &st)) return -1;
    r->setup_gmp = now() - t0;
    cmdbuf_free(&cb);
    return 0;
}

static void header(void)
{
    printf("%-6s %4s %5s %6s %4s %3s %9s %9s %9s %9s %7s %7s\n", "mode", "tess", "tris", "pairs", "size", "thr",
           "setup_s", "gmp_s", "mach_s", "ref_s", "ratio", "gmp/fast");
}

static int line(const scene *s, const char *mode, int tess, int size, int threads)
{
    mesh m;
    if (mesh_tessellate(s, tess, &m)) return -1;
    row r;
    int reps = size >= 2048 ? 2 : 3;
    int rc = measure(s, &m, mode, size, threads, reps, &r);
    mesh_free(&m);
    if (rc) return rc;
    printf("%-6s %4d %5ld %6ld %4d %3d %9.4f %9.4f %9.4f %9.4f %6.1fx %6.1fx\n", mode, tess, r.tris, r.pairs, size,
           threads, r.setup, r.setup_gmp, r.machine, r.ref, (r.setup + r.machine) / r.ref, r.setup_gmp / r.setup);
    fflush(stdout);
    return 0;
}

int main(void)
{
    static const int tess[] = {2, 3, 4, 6, 8}, sizes[] = {256, 512, 1024, 2048};
    int quick = getenv("PNSIM_BENCH_QUICK") != NULL;
    scene s;
    if (scene_load(&s, "teapot", NULL, NULL)) return 2;
    printf("# bench_frame: setup (fast path; gmp = GMP alone), machine and reference on the same frame, best of 2-3\n");
    printf("# ratio = (setup + machine) / reference; teapot, default configuration\n");
    header();
    for (int th = 1; th <= 2; th++)
        for (size_t si = 0; si < sizeof sizes / sizeof sizes[0]; si++) {
            if (quick && sizes[si] != 512) continue;
            for (size_t ti = 0; ti < sizeof tess / sizeof tess[0]; ti++)
                if (line(&s, "exact", tess[ti], sizes[si], th)) return 1;
        }
    for (int th = 1; th <= 2; th++)
        for (size_t ti = 0; ti < sizeof tess / sizeof tess[0]; ti++)
            if (line(&s, "linear", tess[ti], 512, th)) return 1;
    scene_free(&s);
    return 0;
}
