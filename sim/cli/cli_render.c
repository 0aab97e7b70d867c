/* pnsim render — a frame drawn by the modelled machine. */
#include "cli/cli.h"
#include "config/autokey.h"
#include "util/err.h"
#include "report/image.h"
#include "util/opt.h"
#include "util/outset.h"
#include "util/par.h"
#include "ref/ref.h"
#include "render/render.h"
#include "cli/sceneopt.h"
#include "util/version.h"
#include <stdio.h>
#include <stdlib.h>


static const char help[] =
    "usage: pnsim render --scene NAME -o FILE.png [options]\n"
    "\n"
    "Draws NAME (teapot, teapot32, blob, square, bpt:FILE) on the modelled\n"
    "machine: setup writes the command stream, the machine runs it\n"
    "(docs/machine.md).  Same camera and pixel grid as pnsim ref.\n"
    "\n"
    "  --scene NAME        scene to draw (required)\n"
    "  -o FILE.png         8-bit RGB frame (required)\n"
    "  --exr FILE.exr      float channels R G B A N.X N.Y N.Z patch\n"
    "  --stats FILE        stats.txt lines and resolved configuration; FILE.json too\n"
    "  --normals MODE      exact | linear | poly:D (default exact for Bezier\n"
    "                      scenes, else poly:4); exact (alias parametric) is\n"
    "                      the surface's own normal, as pnsim ref --normals exact\n"
    "  --tess G            tessellation (scene default)\n"
    "  --view NAME         named camera view (teapot: spout)\n"
    "  --variant V         square: true | displace | bump | both\n"
    "  --size WxH          image size (scene default)\n"
    "  --config FILE       machine configuration (INI; see pnsim config --defaults)\n"
    "  --set S.K=V         override one configuration key (repeatable; applied\n"
    "                      after every --config file, wherever it stands)\n"
    "  --clocked           run every unit cycle by cycle (same bits and cycles,\n"
    "                      much slower) instead of the functional twins\n"
    "  --ref               also render the reference in the matching mode and\n"
    "                      print the comparison\n"
    "  --diff FILE.png     with --ref: normal-angle error heat map (0.05 deg = white)\n"
    "  --max-angle DEG     with --ref: exit 1 if the max normal angle exceeds DEG\n"
    "  --max-color STEPS   with --ref: exit 1 if a colour differs by more\n"
    "  --envmap F,F,F,F,F,F  six cube-map face images (+X,-X,+Y,-Y,+Z,-Z); the\n"
    "                      machine's cube-map memory samples them (shade.env_size)\n"
    "  --threads N         host threads (default: the CPUs, at most 8); the\n"
    "                      frame and the stats are the same for any N\n"
    "\n"
    "exit status: 0 written, 1 a --max-* limit exceeded, 2 bad usage or input\n";

static float *exr_pixels(const render_result *r)
{
    size_t np = (size_t)r->f.w * r->f.h;
    float *px = malloc(np * 8 * sizeof *px);
    if (!px) return NULL;
    for (size_t p = 0; p < np; p++) {
        float *o = px + 8 * p;
        for (int c = 0; c < 3; c++) { o[c] = r->f.rgb[3 * p + c] / 255.0f; o[4 + c] = r->f.n[3 * p + c]; }
        o[3] = r->f.surf[p] >= 0;
        o[7] = (float)r->f.surf[p];
    }
    return px;
}

/* The command's output files: user paths and their claimed temporaries
 * (outset.h), in the order they are renamed. */
enum { OUT_PNG, OUT_EXR, OUT_DIFF, OUT_STATS, OUT_JSON, OUT_N };
typedef struct outputs {
    const char *path[OUT_N], *tmp[OUT_N];
    char json[AFILE_PATH_MAX + 8];
    outset os;
} outputs;

/* Claims every output before any work, so an unwritable one is refused
 * at once.  0, or 2 after one message (nothing left behind). */
static int claim_outputs(outputs *o)
{
    if (o->path[OUT_STATS]) {
        snprintf(o->json, sizeof o->json, "%s.json", o->path[OUT_STATS]);
        o->path[OUT_JSON] = o->json;
    }
    for (int k = 0; k < OUT_N; k++)
        if (o->path[k] && !(o->tmp[k] = outset_add(&o->os, o->path[k]))) return outset_finish(&o->os, PN_EXIT_USAGE);
    return 0;
}

/* stats.txt: what produced the frame, its statistics, its accuracy
 * against the reference (with --ref), then the cycles per region. */
static void all_stats(stats *st, const render_result *r, const pn_config *cfg, const setup_opts *so,
                      const render_id *id, const render_cmp *cmp, const char *cmdline)
{
    stats_text(st, "version", PNSIM_VERSION, "pnsim version");
    st->command = cmdline; /* JSON only: stats.txt stays comparable between runs */
    render_stats_id(st, id, so);
    render_stats(r, cfg, so, st);
    if (cmp) render_stats_cmp(st, cmp);
    render_stats_regions(r, st);
}

/* Writes the claimed temporaries; 0 or 2. */
static int write_outputs(const outputs *o, const render_result *r, const pn_config *cfg, const setup_opts *so,
                         const unsigned char *diff, const render_id *id, const render_cmp *cmp, const char *cmdline)
{
    if (image_write_png8(o->tmp[OUT_PNG], r->f.w, r->f.h, r->f.rgb)) return PN_EXIT_USAGE;
    if (o->tmp[OUT_EXR]) {
        static const char *names[] = {"R", "G", "B", "A", "N.X", "N.Y", "N.Z", "patch"};
        float *px = exr_pixels(r);
        int rc = !px ? err_usage("render: out of memory")
                     : image_write_exr(o->tmp[OUT_EXR], r->f.w, r->f.h, 8, names, px);
        free(px);
        if (rc) return PN_EXIT_USAGE;
    }
    if (o->tmp[OUT_DIFF] && image_write_png8(o->tmp[OUT_DIFF], r->f.w, r->f.h, diff)) return PN_EXIT_USAGE;
    if (o->tmp[OUT_STATS]) {
        stats st = {0};
        all_stats(&st, r, cfg, so, id, cmp, cmdline);
        int rc = stats_write(o->tmp[OUT_STATS], o->tmp[OUT_JSON], &st, cfg);
        stats_free(&st);
        if (rc) return PN_EXIT_USAGE;
    }
    return 0;
}

static void print_summary(const render_result *r, const pn_config *cfg, const char *mode)
{
    const mach_stats *m = &r->ms;
    double secs = (double)m->total_cycles / (cfg->clock_mhz * 1e6);
    long drawn = r->ss.tris - r->ss.culled_near - r->ss.culled_range - r->ss.empty;
    printf("render: %s normals (degree %d), %ld triangles drawn, %llu TRI commands in %llu region%s\n", mode,
           r->ss.normal_degree, drawn, (unsigned long long)m->tris, (unsigned long long)m->regions,
           m->regions == 1 ? "" : "s");
    printf("render: %llu cycles: coverage %llu, depth %llu, normals %llu, renorm %llu, lighting %llu, fb %llu\n",
           (unsigned long long)m->total_cycles, (unsigned long long)m->cycles[MACH_PH_COVERAGE],
           (unsigned long long)m->cycles[MACH_PH_DEPTH], (unsigned long long)m->cycles[MACH_PH_NORMALS],
           (unsigned long long)m->cycles[MACH_PH_RENORM], (unsigned long long)m->cycles[MACH_PH_LIGHTING],
           (unsigned long long)m->cycles[MACH_PH_FBWRITE]);
    printf("render: at %g MHz: %.3f ms/frame, %.1f frames/s, %.0f triangles/s\n", cfg->clock_mhz, secs * 1e3,
           secs > 0 ? 1 / secs : 0, secs > 0 ? drawn / secs : 0);
    printf("render: overflow: evaluator %llu edge, %llu depth, %llu normal; stores %llu depth, %llu normal; "
           "shading %llu; zero normals %llu\n",
           (unsigned long long)m->overflow_edge, (unsigned long long)m->overflow_depth,
           (unsigned long long)m->overflow_normal, (unsigned long long)m->store_depth.overflow,
           (unsigned long long)m->store_normal.overflow, (unsigned long long)m->shade_ctr.overflow,
           (unsigned long long)m->zero_normals);
    printf("render: wall time: setup %.3f s, machine %.3f s\n", r->t_setup, r->t_machine);
}

int cli_render(int argc, char **argv)
{
    enum { O_O = SCENEOPT_N, O_EXR, O_STATS, O_NORMALS, O_CONFIG, O_SET, O_CLOCKED, O_REF, O_DIFF, O_MAXA,
           O_MAXC, O_THREADS };
    static const opt_def defs[] = {SCENEOPT_DEFS, {"o", 1},      {"exr", 1},     {"stats", 1},
                                   {"normals", 1}, {"config", 1}, {"set", 1},    {"clocked", 0},
                                   {"ref", 0},    {"diff", 1},   {"max-angle", 1}, {"max-color", 1},
                                   {"threads", 1}, {0, 0}};
    const char *mode = NULL;
    outputs out = {0};
    scene_args sa = {0};
    long maxc = -1, threads = 0;
    double maxa = -1;
    int clocked = 0, ref = 0;
    pn_config cfg;
    config_args ca = {0};
    optp p;
    opt_init(&p, "render", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS: return err_usage("render: unexpected argument '%s' (see --help)", p.val);
        case O_O: out.path[OUT_PNG] = p.val; break;
        case O_EXR: out.path[OUT_EXR] = p.val; break;
        case O_STATS: out.path[OUT_STATS] = p.val; break;
        case O_NORMALS: mode = p.val; break;
        case O_CONFIG: case O_SET: if (config_arg(&ca, &p, k == O_CONFIG)) return PN_EXIT_USAGE; break;
        case O_CLOCKED: clocked = 1; break;
        case O_REF: ref = 1; break;
        case O_DIFF: out.path[OUT_DIFF] = p.val; break;
        case O_MAXA: if (opt_double(&p, 0, 180, &maxa)) return PN_EXIT_USAGE; break;
        case O_MAXC: if (opt_long(&p, 0, 255, &maxc)) return PN_EXIT_USAGE; break;
        case O_THREADS: if (opt_long(&p, 1, 64, &threads)) return PN_EXIT_USAGE; break;
        default:
            if (sceneopt_take(&sa, k, &p)) return PN_EXIT_USAGE;
        }
    }
    const char *png = out.path[OUT_PNG], *exr = out.path[OUT_EXR], *diffpng = out.path[OUT_DIFF];
    if (!sa.scene) return err_usage("render: --scene is required (see --help)");
    if (!png) return err_usage("render: -o FILE.png is required (see --help)");
    if (!opt_has_suffix(png, ".png")) return err_usage("render: -o: '%s' does not end in .png", png);
    if (exr && !opt_has_suffix(exr, ".exr")) return err_usage("render: --exr: '%s' does not end in .exr", exr);
    if (diffpng && !opt_has_suffix(diffpng, ".png")) return err_usage("render: --diff: '%s' does not end in .png", diffpng);
    if ((diffpng || maxa >= 0 || maxc >= 0) && !ref) return err_usage("render: --diff and --max-* need --ref");
    char msg[1100];
    if (config_resolve(&cfg, &ca) || autokey_resolve(&cfg)) return PN_EXIT_USAGE;
    if (render_check(&cfg, msg, sizeof msg)) return err_usage("%s", msg);
    if (claim_outputs(&out)) return PN_EXIT_USAGE;

    scene s;
    int rc = sceneopt_load(&sa, "render", &s);
    if (rc) return outset_finish(&out.os, rc);
    int all_bez = s.nsurf > 0;
    for (int i = 0; i < s.nsurf; i++) all_bez &= s.surf[i].kind == SURFACE_BEZIER;
    if (!mode) mode = all_bez ? "exact" : "poly:4";
    setup_opts so = {0};
    if (setup_parse_mode(mode, &so)) { scene_free(&s); return outset_finish(&out.os, PN_EXIT_USAGE); }
    so.w = sa.w;
    so.h = sa.h;
    char label[16]; /* the mode's one name, whichever spelling was given */
    if (so.mode == SETUP_POLY) snprintf(label, sizeof label, "poly:%d", so.degree);
    else snprintf(label, sizeof label, "%s", so.mode == SETUP_EXACT ? "exact" : "linear");
    mesh m = {0};
    rc = mesh_tessellate(&s, (int)sa.tess, &m);
    render_result r = {0};
    if (!threads) threads = par_default_threads();
    if (!rc) rc = render_run(&s, &m, &cfg, &so, clocked, (int)threads, &r);
    unsigned char *diff = NULL;
    int lim = 0;
    render_cmp c;
    render_id id = {sa.scene, sa.view, sa.variant, (int)sa.tess};
    if (!rc) {
        print_summary(&r, &cfg, label);
        if (ref) {
            if (diffpng && !(diff = malloc((size_t)so.w * so.h * 3))) rc = err_usage("render: out of memory");
            if (!rc) rc = render_compare(&s, &m, &so, &r, &c, diff);
            if (!rc) {
                printf("compare: %s, view %s, %dx%d, tess %ld, %s normals against the reference (%s), pnsim %s\n",
                       sa.scene, sa.view ? sa.view : "default", so.w, so.h, sa.tess, label, render_ref_mode(&so),
                       PNSIM_VERSION);
                printf("compare: against the reference (%s), %ld pixels excluded near degenerate points, "
                       "%ld where the depth tests chose different surfaces; reference %.3f s\n",
                       render_ref_mode(&so), c.excl_degenerate, c.excl_depth, c.t_ref);
                compare_print(stdout, &c.cs, "compare.");
                compare_limits L = {maxa, (int)maxc, -1};
                lim = compare_check(&c.cs, &L, stderr);
            }
        }
    }
    char *cmdline = opt_cmdline("render", argc, argv);
    if (!rc) rc = write_outputs(&out, &r, &cfg, &so, diff, &id, ref ? &c : NULL, cmdline);
    free(cmdline);
    rc = outset_finish(&out.os, rc);
    if (!rc) {
        printf("wrote %s\n", png);
        if (exr) printf("wrote %s\n", exr);
        if (diff) printf("wrote %s\n", diffpng);
        if (out.path[OUT_STATS]) printf("wrote %s and %s\n", out.path[OUT_STATS], out.json);
    }
    free(diff);
    render_result_free(&r);
    mesh_free(&m);
    scene_free(&s);
    return rc ? rc : lim ? PN_EXIT_FAIL : 0;
}
