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
#include "cli/frameout.h"
#include "stream/pnc.h"
#include "util/version.h"
#include "vectors/vec_rvcd.h"
#include <errno.h>
#include <stdio.h>
#include <string.h>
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
    "  --normals MODE      exact | exact-persp | linear | poly:D | flat (default\n"
    "                      exact for Bezier scenes, else poly:4); exact (alias\n"
    "                      parametric) is the surface's own normal, as pnsim\n"
    "                      ref --normals exact; exact-persp the same at the\n"
    "                      perspective-correct (u,v) (same degree and cycles,\n"
    "                      other coefficients), as ref --normals exact\n"
    "                      --persp-uv; flat the facet's plane normal (degree 0)\n"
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
    "  --diff FILE.png     with --ref: normal-angle error heat map, with its legend\n"
    "  --diff-scale S      its scale, as pnsim compare's: log (the default: 0.0001\n"
    "                      deg black to 10 deg white, a decade per colour),\n"
    "                      log:LO:HI, or DEG (linear, DEG white)\n"
    "  --max-angle DEG     with --ref: exit 1 if the max normal angle exceeds DEG\n"
    "  --max-color STEPS   with --ref: exit 1 if a colour differs by more\n"
    "  --envmap F,F,F,F,F,F  six cube-map face images (+X,-X,+Y,-Y,+Z,-Z); the\n"
    "                      machine's cube-map memory samples them (shade.env_size)\n"
    "  --threads N         host threads (default: the CPUs, at most 8); the\n"
    "                      frame and the stats are the same for any N\n"
    "  --dump-stream F.pnc the command stream the machine consumed, with its\n"
    "                      configuration (pnsim machine F.pnc replays it;\n"
    "                      docs/stream.md)\n"
    "  --vcd F.vcd         with --vcd-region: one region on the clocked machine,\n"
    "                      every evaluator row's output, the phase and the\n"
    "                      chosen processors' enable and decision bits per clock\n"
    "  --vcd-region RX,RY  the region (column, row from 0)\n"
    "  --vcd-pe X,Y        a processor of that region to show (repeatable)\n"
    "\n"
    "exit status: 0 written, 1 a --max-* limit exceeded, 2 bad usage or input\n";

/* Writes the claimed temporaries; 0 or 2. */
/* The region waveform at o->tmp[FO_VCD]; 0 or 2. */
static int write_vcd(const frameout *o, const render_result *r, const pn_config *cfg, const cmdbuf *stream,
                     const int reg[2], const int (*pe)[2], int npe)
{
    if (reg[0] >= r->ss.regions_x || reg[1] >= r->ss.regions_y)
        return err_usage("render: --vcd-region %d,%d is outside the frame (%dx%d regions of %d)", reg[0], reg[1],
                         r->ss.regions_x, r->ss.regions_y, cfg->region);
    cmd_tri_fmt fmt = {cfg->edge_width, cfg->depth_width, cfg->normal_width};
    mach_exact ex = {stream->exact, stream->nexact};
    cmdbuf one;
    char msg[400];
    if (pnc_cut_region(stream->w, stream->n, stream->nexact ? &ex : NULL, &fmt,
                       (unsigned)(reg[1] * r->ss.regions_x + reg[0]), &one, msg, sizeof msg))
        return err_usage("render: --vcd-region: %s", msg);
    FILE *fp = fopen(o->tmp[FO_VCD], "wb");
    int rc = fp ? vec_rvcd_write(cfg, &one, pe, npe, fp, msg, sizeof msg) : -1;
    if (fp && fclose(fp) && !rc) snprintf(msg, sizeof msg, "%s", strerror(errno)), rc = -1;
    cmdbuf_free(&one);
    if (rc) return err_usage("cannot write %s: %s", o->path[FO_VCD], fp ? msg : strerror(errno));
    return 0;
}

/* Writes the claimed temporaries; 0 or 2. */
static int write_outputs(const frameout *o, const render_result *r, const pn_config *cfg, const setup_opts *so,
                         const unsigned char *diff, int dw, int dh, const cmdbuf *stream, const render_id *id,
                         const render_cmp *cmp, const char *cmdline)
{
    if (frameout_images(o, r)) return PN_EXIT_USAGE;
    if (o->tmp[FO_DIFF] && image_write_png8(o->tmp[FO_DIFF], dw, dh, diff)) return PN_EXIT_USAGE;
    if (o->tmp[FO_STATS]) {
        stats st = {0};
        frameout_stats(&st, r, cfg, so, id, cmp, cmdline);
        int rc = stats_write(o->tmp[FO_STATS], o->tmp[FO_JSON], &st, cfg);
        stats_free(&st);
        if (rc) return PN_EXIT_USAGE;
    }
    if (o->tmp[FO_STREAM]) {
        pnc_host h;
        pnc_host_set(&h, &r->ss, so, id);
        FILE *fp = fopen(o->tmp[FO_STREAM], "wb");
        int bad = !fp || pnc_write(fp, cfg, &h, stream);
        if (fp && fclose(fp)) bad = 1;
        if (bad) return err_usage("cannot write %s: %s", o->path[FO_STREAM], strerror(errno));
    }
    return 0;
}

int cli_render(int argc, char **argv)
{
    enum { O_O = SCENEOPT_N, O_EXR, O_STATS, O_NORMALS, O_CONFIG, O_SET, O_CLOCKED, O_REF, O_DIFF, O_MAXA,
           O_MAXC, O_THREADS, O_DUMP, O_VCD, O_VCDREG, O_VCDPE, O_DSCALE };
    static const opt_def defs[] = {SCENEOPT_DEFS, {"o", 1},      {"exr", 1},     {"stats", 1},
                                   {"normals", 1}, {"config", 1}, {"set", 1},    {"clocked", 0},
                                   {"ref", 0},    {"diff", 1},   {"max-angle", 1}, {"max-color", 1},
                                   {"threads", 1}, {"dump-stream", 1}, {"vcd", 1},
                                   {"vcd-region", 1}, {"vcd-pe", 1}, {"diff-scale", 1}, {0, 0}};
    int vreg[2] = {-1, -1}, vpe[VEC_RVCD_MAXPE][2], nvpe = 0, nc = 0;
    const char *mode = NULL;
    frameout out = {0};
    scene_args sa = {0};
    long maxc = -1, threads = 0;
    double maxa = -1;
    int clocked = 0, ref = 0, dscale_set = 0;
    heatmap_scale dscale;
    heatmap_scale_parse(HEATMAP_SCALE_DEFAULT, &dscale);
    pn_config cfg;
    config_args ca = {0};
    optp p;
    opt_init(&p, "render", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS: return err_usage("render: unexpected argument '%s' (see --help)", p.val);
        case O_O: out.path[FO_PNG] = p.val; break;
        case O_EXR: out.path[FO_EXR] = p.val; break;
        case O_STATS: out.path[FO_STATS] = p.val; break;
        case O_NORMALS: mode = p.val; break;
        case O_CONFIG: case O_SET: if (config_arg(&ca, &p, k == O_CONFIG)) return PN_EXIT_USAGE; break;
        case O_CLOCKED: clocked = 1; break;
        case O_REF: ref = 1; break;
        case O_DIFF: out.path[FO_DIFF] = p.val; break;
        case O_MAXA: if (opt_double(&p, 0, 180, &maxa)) return PN_EXIT_USAGE; break;
        case O_MAXC: if (opt_long(&p, 0, 255, &maxc)) return PN_EXIT_USAGE; break;
        case O_THREADS: if (opt_long(&p, 1, 64, &threads)) return PN_EXIT_USAGE; break;
        case O_DSCALE:
            if (heatmap_scale_parse(p.val, &dscale))
                return err_usage("render: --diff-scale: '%s' is not log, log:LO:HI or a positive number of degrees",
                                 p.val);
            dscale_set = 1;
            break;
        case O_DUMP: out.path[FO_STREAM] = p.val; break;
        case O_VCD: out.path[FO_VCD] = p.val; break;
        case O_VCDREG:
            if (sscanf(p.val, "%d,%d%n", &vreg[0], &vreg[1], &nc) != 2 || p.val[nc] || vreg[0] < 0 || vreg[1] < 0)
                return err_usage("render: --vcd-region '%s': expected RX,RY (the region's column and row)", p.val);
            break;
        case O_VCDPE:
            if (nvpe == VEC_RVCD_MAXPE) return err_usage("render: --vcd-pe: at most %d processors", VEC_RVCD_MAXPE);
            if (sscanf(p.val, "%d,%d%n", &vpe[nvpe][0], &vpe[nvpe][1], &nc) != 2 || p.val[nc] || vpe[nvpe][0] < 0 ||
                vpe[nvpe][1] < 0)
                return err_usage("render: --vcd-pe '%s': expected X,Y (a processor of the region)", p.val);
            nvpe++;
            break;
        default:
            if (sceneopt_take(&sa, k, &p)) return PN_EXIT_USAGE;
        }
    }
    const char *png = out.path[FO_PNG], *exr = out.path[FO_EXR], *diffpng = out.path[FO_DIFF];
    if (!sa.scene) return err_usage("render: --scene is required (see --help)");
    if (!png) return err_usage("render: -o FILE.png is required (see --help)");
    if (!opt_has_suffix(png, ".png")) return err_usage("render: -o: '%s' does not end in .png", png);
    if (exr && !opt_has_suffix(exr, ".exr")) return err_usage("render: --exr: '%s' does not end in .exr", exr);
    if (diffpng && !opt_has_suffix(diffpng, ".png")) return err_usage("render: --diff: '%s' does not end in .png", diffpng);
    if ((diffpng || maxa >= 0 || maxc >= 0) && !ref) return err_usage("render: --diff and --max-* need --ref");
    if (dscale_set && !diffpng) return err_usage("render: --diff-scale needs --diff");
    if (out.path[FO_STREAM] && !opt_has_suffix(out.path[FO_STREAM], ".pnc"))
        return err_usage("render: --dump-stream: '%s' does not end in .pnc", out.path[FO_STREAM]);
    if (out.path[FO_VCD] && !opt_has_suffix(out.path[FO_VCD], ".vcd"))
        return err_usage("render: --vcd: '%s' does not end in .vcd", out.path[FO_VCD]);
    if (!out.path[FO_VCD] != (vreg[0] < 0)) return err_usage("render: --vcd and --vcd-region go together");
    if (nvpe && !out.path[FO_VCD]) return err_usage("render: --vcd-pe needs --vcd and --vcd-region");
    char msg[1100];
    if (config_resolve(&cfg, &ca) || autokey_resolve(&cfg)) return PN_EXIT_USAGE;
    if (render_check(&cfg, msg, sizeof msg)) return err_usage("%s", msg);
    for (int k = 0; k < nvpe; k++)
        if (vpe[k][0] >= cfg.region || vpe[k][1] >= cfg.region)
            return err_usage("render: --vcd-pe %d,%d is outside the %dx%d region", vpe[k][0], vpe[k][1], cfg.region,
                             cfg.region);
    if (frameout_claim(&out)) return PN_EXIT_USAGE;

    scene s;
    int rc = sceneopt_load(&sa, "render", &s);
    if (rc) return outset_finish(&out.os, rc);
    if (!mode) mode = sceneopt_default_mode(&s);
    setup_opts so = {0};
    if (setup_parse_mode(mode, &so)) { scene_free(&s); return outset_finish(&out.os, PN_EXIT_USAGE); }
    so.w = sa.w;
    so.h = sa.h;
    /* stats.txt and the stream file's HOST lines carry the measured drift */
    so.measure = out.path[FO_STATS] || out.path[FO_STREAM];
    char label[16]; /* the mode's one name, whichever spelling was given */
    setup_mode_name(&so, label, sizeof label);
    mesh m = {0};
    rc = mesh_tessellate(&s, (int)sa.tess, &m);
    render_result r = {0};
    if (!threads) threads = par_default_threads();
    cmdbuf stream = {0};
    if (!rc)
        rc = render_run_ext(&s, &m, &cfg, &so, clocked, (int)threads, NULL,
                            out.path[FO_STREAM] || out.path[FO_VCD] ? &stream : NULL, &r);
    unsigned char *diff = NULL;
    int lim = 0, dw = 0, dh = 0;
    render_cmp c;
    render_id id = {sa.scene, sa.view, sa.variant, (int)sa.tess};
    if (!rc) {
        frameout_summary(&r, &cfg, label);
        if (ref) {
            if (diffpng && !(diff = malloc((size_t)so.w * so.h * 3))) rc = err_usage("render: out of memory");
            if (!rc) rc = render_compare(&s, &m, &so, &r, &c, &dscale, diff);
            if (!rc && diff) {
                heatmap_legend lg;
                char title[128];
                compare_diff_legend(&dscale, 1, &lg, title, sizeof title);
                unsigned char *heat = diff;
                rc = heatmap_legend_draw(heat, so.w, so.h, &lg, &diff, &dw, &dh);
                free(heat);
                if (rc) diff = NULL;
            }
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
    if (!rc) rc = write_outputs(&out, &r, &cfg, &so, diff, dw, dh, &stream, &id, ref ? &c : NULL, cmdline);
    free(cmdline);
    if (!rc && out.tmp[FO_VCD]) rc = write_vcd(&out, &r, &cfg, &stream, vreg, (const int(*)[2])vpe, nvpe);
    rc = outset_finish(&out.os, rc);
    if (!rc) frameout_wrote(&out);
    cmdbuf_free(&stream);
    free(diff);
    render_result_free(&r);
    mesh_free(&m);
    scene_free(&s);
    return rc ? rc : lim ? PN_EXIT_FAIL : 0;
}
