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
    "usage: pnsim render --scene NAME|--scene-file F.ini -o FILE.png [options]\n"
    "\n"
    "Draws the scene on the modelled machine: setup writes the command\n"
    "stream, the machine runs it (docs/machine.md).  Same camera and pixel\n"
    "grid as pnsim ref.  The images and stats record the command line, the\n"
    "resolved scene and configuration (docs/geometry.md: provenance).\n"
    "\n"
    "  -o FILE.png         8-bit RGB frame (required)\n"
    "  --exr FILE.exr      float channels R G B A N.X N.Y N.Z patch\n"
    "  --stats FILE        stats.txt lines, the resolved scene and configuration\n"
    "                      (a scene file that redraws the frame); FILE.json too\n"
    "  --normals MODE      exact | exact-persp | linear | poly:D | flat (default\n"
    "                      exact for Bezier scenes, else poly:4); exact (alias\n"
    "                      parametric) is the surface's own normal, as pnsim\n"
    "                      ref --normals exact; exact-persp the same at the\n"
    "                      perspective-correct (u,v) (same degree and cycles,\n"
    "                      other coefficients), as ref --normals exact\n"
    "                      --persp-uv; flat the facet's plane normal (degree 0)\n"
    "  --config FILE       machine configuration (INI; see pnsim config --defaults)\n"
    "  --set S.K=V         override one configuration key (repeatable; applied\n"
    "                      after the scene file's and every --config file's\n"
    "                      keys, wherever it stands)\n"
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
    "  --threads N         host threads (default: the CPUs, at most 8); the\n"
    "                      frame and the stats are the same for any N\n"
    "  --dump-stream F.pnc the command stream the machine consumed, with its\n"
    "                      configuration (pnsim machine F.pnc replays it;\n"
    "                      docs/stream.md)\n"
    "  --vcd F.vcd         with --vcd-region: one region on the clocked machine,\n"
    "                      every evaluator row's output, the phase and the\n"
    "                      chosen processors' enable and decision bits per clock\n"
    "                      (about 1 GB for a 128 x 128 region: use a small\n"
    "                      machine.region)\n"
    "  --vcd-region RX,RY  the region (column, row from 0)\n"
    "  --vcd-pe X,Y        a processor of that region to show (repeatable)\n"
    "\n"
    "what is drawn and how it is seen (the machine's cube-map memory samples\n"
    "the environment at shade.env_size):\n";
static const char help_tail[] = "\nexit status: 0 written, 1 a --max-* limit exceeded, 2 bad usage or input\n";

/* What the options asked for, beyond the scene and the configuration. */
typedef struct render_args {
    const char *mode; /* --normals, or NULL */
    int clocked, ref, dscale_set;
    long maxc, threads;
    double maxa;
    heatmap_scale dscale;
    int vreg[2], vpe[VEC_RVCD_MAXPE][2], nvpe; /* --vcd-region, --vcd-pe */
} render_args;

/* The region waveform at o->tmp[FO_VCD]; 0 or 2. */
static int write_vcd(const frameout *o, const render_result *r, const pn_config *cfg, const cmdbuf *stream,
                     const render_args *ra)
{
    const int *reg = ra->vreg;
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
    int rc = fp ? vec_rvcd_write(cfg, &one, (const int(*)[2])ra->vpe, ra->nvpe, fp, msg, sizeof msg) : -1;
    if (fp && fclose(fp) && !rc) snprintf(msg, sizeof msg, "%s", strerror(errno)), rc = -1;
    cmdbuf_free(&one);
    if (rc) return err_usage("cannot write %s: %s", o->path[FO_VCD], fp ? msg : strerror(errno));
    return 0;
}

/* Writes the claimed temporaries; 0 or 2. */
static int write_outputs(const frameout *o, const render_result *r, const pn_config *cfg, const setup_opts *so,
                         const unsigned char *diff, int dw, int dh, const cmdbuf *stream, const render_id *id,
                         const render_cmp *cmp, const scene_prov *pv)
{
    if (frameout_images(o, r, &pv->meta)) return PN_EXIT_USAGE;
    if (o->tmp[FO_DIFF] && image_write_png8_meta(o->tmp[FO_DIFF], dw, dh, diff, &pv->meta)) return PN_EXIT_USAGE;
    if (o->tmp[FO_STATS]) {
        stats st = {0};
        frameout_stats(&st, r, cfg, so, id, cmp, pv->command);
        st.scene = pv->scene_ini;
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

static int render_main(scene_args *sa, frameout *out, const pn_config *cfg, const render_args *ra, int argc,
                       char **argv);

/* Option checks that need no scene: 0, or 2 after one message. */
static int check_args(const scene_args *sa, const frameout *out, const render_args *ra)
{
    const char *png = out->path[FO_PNG], *exr = out->path[FO_EXR], *diffpng = out->path[FO_DIFF];
    const char *dump = out->path[FO_STREAM], *vcd = out->path[FO_VCD];
    if (!sa->given) return err_usage("render: --scene or --scene-file is required (see --help)");
    if (!png) return err_usage("render: -o FILE.png is required (see --help)");
    if (!opt_has_suffix(png, ".png")) return err_usage("render: -o: '%s' does not end in .png", png);
    if (exr && !opt_has_suffix(exr, ".exr")) return err_usage("render: --exr: '%s' does not end in .exr", exr);
    if (diffpng && !opt_has_suffix(diffpng, ".png")) return err_usage("render: --diff: '%s' does not end in .png", diffpng);
    if ((diffpng || ra->maxa >= 0 || ra->maxc >= 0) && !ra->ref) return err_usage("render: --diff and --max-* need --ref");
    if (ra->dscale_set && !diffpng) return err_usage("render: --diff-scale needs --diff");
    if (dump && !opt_has_suffix(dump, ".pnc")) return err_usage("render: --dump-stream: '%s' does not end in .pnc", dump);
    if (vcd && !opt_has_suffix(vcd, ".vcd")) return err_usage("render: --vcd: '%s' does not end in .vcd", vcd);
    if (!vcd != (ra->vreg[0] < 0)) return err_usage("render: --vcd and --vcd-region go together");
    if (ra->nvpe && !vcd) return err_usage("render: --vcd-pe needs --vcd and --vcd-region");
    return 0;
}

/* --vcd-region and --vcd-pe: 0, or 2 after one message. */
static int take_vcd(render_args *ra, int pe, const char *val)
{
    int nc = 0;
    if (!pe) {
        if (sscanf(val, "%d,%d%n", &ra->vreg[0], &ra->vreg[1], &nc) != 2 || val[nc] || ra->vreg[0] < 0 ||
            ra->vreg[1] < 0)
            return err_usage("render: --vcd-region '%s': expected RX,RY (the region's column and row)", val);
        return 0;
    }
    if (ra->nvpe == VEC_RVCD_MAXPE) return err_usage("render: --vcd-pe: at most %d processors", VEC_RVCD_MAXPE);
    int *q = ra->vpe[ra->nvpe];
    if (sscanf(val, "%d,%d%n", &q[0], &q[1], &nc) != 2 || val[nc] || q[0] < 0 || q[1] < 0)
        return err_usage("render: --vcd-pe '%s': expected X,Y (a processor of the region)", val);
    ra->nvpe++;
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
    frameout out = {0};
    scene_args sa = {0};
    render_args ra = {.maxc = -1, .maxa = -1, .vreg = {-1, -1}};
    heatmap_scale_parse(HEATMAP_SCALE_DEFAULT, &ra.dscale);
    pn_config cfg;
    config_args ca = {0};
    optp p;
    opt_init(&p, "render", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); fputs(sceneopt_help, stdout); fputs(help_tail, stdout); sceneopt_free(&sa); return 0;
        case OPT_ERR: goto bad;
        case OPT_POS: err_usage("render: unexpected argument '%s' (see --help)", p.val); goto bad;
        case O_O: out.path[FO_PNG] = p.val; break;
        case O_EXR: out.path[FO_EXR] = p.val; break;
        case O_STATS: out.path[FO_STATS] = p.val; break;
        case O_NORMALS: ra.mode = p.val; break;
        case O_CONFIG: case O_SET: if (config_arg(&ca, &p, k == O_CONFIG)) goto bad; break;
        case O_CLOCKED: ra.clocked = 1; break;
        case O_REF: ra.ref = 1; break;
        case O_DIFF: out.path[FO_DIFF] = p.val; break;
        case O_MAXA: if (opt_double(&p, 0, 180, &ra.maxa)) goto bad; break;
        case O_MAXC: if (opt_long(&p, 0, 255, &ra.maxc)) goto bad; break;
        case O_THREADS: if (opt_long(&p, 1, 64, &ra.threads)) goto bad; break;
        case O_DSCALE:
            if (heatmap_scale_parse(p.val, &ra.dscale)) {
                err_usage("render: --diff-scale: '%s' is not log, log:LO:HI or a positive number of degrees", p.val);
                goto bad;
            }
            ra.dscale_set = 1;
            break;
        case O_DUMP: out.path[FO_STREAM] = p.val; break;
        case O_VCD: out.path[FO_VCD] = p.val; break;
        case O_VCDREG: case O_VCDPE: if (take_vcd(&ra, k == O_VCDPE, p.val)) goto bad; break;
        default:
            if (sceneopt_take(&sa, k, &p)) goto bad;
        }
    }
    char msg[1100];
    ca.scene_file = sa.file; /* its machine keys come before every --config file */
    if (check_args(&sa, &out, &ra)) goto bad;
    if (config_resolve(&cfg, &ca) || autokey_resolve(&cfg)) goto bad;
    if (render_check(&cfg, msg, sizeof msg)) { err_usage("%s", msg); goto bad; }
    for (int k = 0; k < ra.nvpe; k++)
        if (ra.vpe[k][0] >= cfg.region || ra.vpe[k][1] >= cfg.region) {
            err_usage("render: --vcd-pe %d,%d is outside the %dx%d region", ra.vpe[k][0], ra.vpe[k][1], cfg.region,
                      cfg.region);
            goto bad;
        }
    if (frameout_claim(&out)) goto bad;
    int rc = render_main(&sa, &out, &cfg, &ra, argc, argv);
    sceneopt_free(&sa);
    return rc;
bad:
    sceneopt_free(&sa);
    return PN_EXIT_USAGE;
}

/* The comparison with the reference, its heat map (with its legend, into
 * *diff, *dw x *dh) and its lines; *lim: a --max-* limit exceeded.  0 or 2. */
static int compare_ref(const scene *s, const mesh *m, const setup_opts *so, const render_result *r,
                       const render_args *ra, const char *label, long tess, int want_diff, render_cmp *c,
                       unsigned char **diff, int *dw, int *dh, int *lim)
{
    int rc = 0;
    if (want_diff && !(*diff = malloc((size_t)so->w * so->h * 3))) return err_usage("render: out of memory");
    rc = render_compare(s, m, so, r, c, &ra->dscale, *diff);
    if (!rc && *diff) {
        heatmap_legend lg;
        char title[128];
        compare_diff_legend(&ra->dscale, 1, &lg, title, sizeof title);
        unsigned char *heat = *diff;
        rc = heatmap_legend_draw(heat, so->w, so->h, &lg, diff, dw, dh);
        free(heat);
        if (rc) *diff = NULL;
    }
    if (rc) return rc;
    printf("compare: %s, view %s, %dx%d, tess %ld, %s normals against the reference (%s), pnsim %s\n", s->name,
           s->view, so->w, so->h, tess, label, render_ref_mode(so), PNSIM_VERSION);
    printf("compare: against the reference (%s), %ld pixels excluded near degenerate points, "
           "%ld where the depth tests chose different surfaces; reference %.3f s\n",
           render_ref_mode(so), c->excl_degenerate, c->excl_depth, c->t_ref);
    compare_print(stdout, &c->cs, "compare.");
    compare_limits L = {ra->maxa, (int)ra->maxc, -1};
    *lim = compare_check(&c->cs, &L, stderr);
    return 0;
}

/* From the claimed outputs on: the scene, the frame, the comparison, the
 * files.  0, 1 (a --max-* limit) or 2. */
static int render_main(scene_args *sa, frameout *out, const pn_config *cfg, const render_args *ra, int argc,
                       char **argv)
{
    scene s;
    int rc = sceneopt_load(sa, "render", &s);
    if (rc) return outset_finish(&out->os, rc);
    const char *mode = ra->mode ? ra->mode : sceneopt_default_mode(&s);
    setup_opts so = {0};
    if (setup_parse_mode(mode, &so)) { scene_free(&s); return outset_finish(&out->os, PN_EXIT_USAGE); }
    so.w = sa->w;
    so.h = sa->h;
    /* stats.txt and the stream file's HOST lines carry the measured drift */
    so.measure = out->path[FO_STATS] || out->path[FO_STREAM];
    char label[16]; /* the mode's one name, whichever spelling was given */
    setup_mode_name(&so, label, sizeof label);
    mesh m = {0};
    rc = mesh_tessellate(&s, (int)sa->tess, &m);
    render_result r = {0};
    int threads = ra->threads ? (int)ra->threads : par_default_threads();
    cmdbuf stream = {0};
    if (!rc)
        rc = render_run_ext(&s, &m, cfg, &so, ra->clocked, threads, NULL,
                            out->path[FO_STREAM] || out->path[FO_VCD] ? &stream : NULL, &r);
    unsigned char *diff = NULL;
    int lim = 0, dw = 0, dh = 0;
    render_cmp c;
    render_id id = {s.name, s.view, s.variant[0] ? s.variant : NULL, (int)sa->tess};
    if (!rc) {
        frameout_summary(&r, cfg, label);
        if (ra->ref)
            rc = compare_ref(&s, &m, &so, &r, ra, label, sa->tess, out->path[FO_DIFF] != NULL, &c, &diff, &dw, &dh,
                             &lim);
    }
    char what[64];
    snprintf(what, sizeof what, "machine, %s normals", label);
    scene_prov pv = {0};
    if (!rc) rc = sceneopt_prov(&pv, sa, &s, "render", argc, argv, what, cfg);
    if (!rc) rc = write_outputs(out, &r, cfg, &so, diff, dw, dh, &stream, &id, ra->ref ? &c : NULL, &pv);
    sceneopt_prov_free(&pv);
    if (!rc && out->tmp[FO_VCD]) rc = write_vcd(out, &r, cfg, &stream, ra);
    rc = outset_finish(&out->os, rc);
    if (!rc) frameout_wrote(out);
    cmdbuf_free(&stream);
    free(diff);
    render_result_free(&r);
    mesh_free(&m);
    scene_free(&s);
    return rc ? rc : lim ? PN_EXIT_FAIL : 0;
}
