/* pnsim ref — the double-precision reference render of a scene: PNG, and
 * optionally a float EXR with the measuring channels and a curvature map. */
#include "cli/cli.h"
#include "util/err.h"
#include "report/heatmap.h"
#include "report/image.h"
#include "util/opt.h"
#include "util/outset.h"
#include "ref/ref.h"
#include "geom/scene.h"
#include "cli/sceneopt.h"
#include "config/config.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>


static const char help[] =
    "usage: pnsim ref --scene NAME|--scene-file F.ini -o FILE.png [options]\n"
    "\n"
    "Renders the scene with the double-precision reference renderer\n"
    "(docs/reference.md).  The images carry the command line and the\n"
    "resolved scene as metadata (docs/geometry.md: provenance).\n"
    "\n"
    "  -o FILE.png         8-bit RGB image (required)\n"
    "  --exr FILE.exr      float channels R G B A N.X N.Y N.Z u v patch (and K;\n"
    "                      with --normals true, hit: 1 ray cast, 2 ray cast\n"
    "                      past the tessellation, 3 fallback)\n"
    "  --normals MODE      flat | linear | exact | true (default exact): the\n"
    "                      facet's plane normal; interpolated vertex normals;\n"
    "                      the surface's own normal at the interpolated (u,v)\n"
    "                      (alias parametric); the true surface, each pixel's\n"
    "                      ray cast to it by Newton's method\n"
    "  --true-tess G       tessellation Newton starts from (default 64)\n"
    "  --persp-uv          perspective-correct (u,v) instead of screen-affine\n"
    "  --aov curvature     add channel K (sign of Gaussian curvature) to the\n"
    "                      EXR and write FILE.curv.png (with its legend)\n"
    "                      beside FILE.png\n"
    "  --threads N         worker threads (the image is the same for any N)\n"
    "  --box S             draw the environment as its box, walls at |x|,|y|,|z| = S\n"
    "                      (each showing the cube map's colour in its direction),\n"
    "                      without the wall facing the camera\n"
    "  --time              print the wall time of each phase\n"
    "\n"
    "what is drawn and how it is seen:\n";
static const char help_tail[] = "\nexit status: 0 written, 2 bad usage or input (nothing written)\n";

/* Elliptic warm, hyperbolic cool, K = 0 white, shaded by facing ratio;
 * sign changes within a patch (the parabolic curves) drawn dark. */
static void curv_rgb8(const ref_image *im, unsigned char *out)
{
    static const unsigned char col[3][3] = {{60, 120, 235}, {245, 245, 245}, {235, 130, 40}};
    int w = im->w, h = im->h;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t p = (size_t)y * w + x;
            unsigned char *o = out + 3 * p;
            if (!im->alpha[p]) { o[0] = o[1] = o[2] = 0; continue; }
            int k = im->ksign[p];
            int edge = 0;
            if (x + 1 < w && im->alpha[p + 1] && im->patch[p + 1] == im->patch[p] && im->ksign[p + 1] != k) edge = 1;
            if (y + 1 < h && im->alpha[p + w] && im->patch[p + w] == im->patch[p] && im->ksign[p + w] != k) edge = 1;
            if (edge) { o[0] = o[1] = o[2] = 20; continue; }
            const double *n = &im->n[3 * p];
            double f = n[0] * im->view[0] + n[1] * im->view[1] + n[2] * im->view[2];
            double s = 0.4 + 0.6 * (f < 0 ? -f : f);
            for (int c = 0; c < 3; c++) o[c] = (unsigned char)(col[k + 1][c] * s + 0.5);
        }
}

static float *exr_pixels(const ref_image *im, int nch, int khit)
{
    size_t np = (size_t)im->w * im->h;
    float *px = malloc(np * nch * sizeof *px);
    if (!px) return NULL;
    for (size_t p = 0; p < np; p++) {
        float *o = px + p * nch;
        for (int c = 0; c < 3; c++) { o[c] = (float)im->rgb[3 * p + c]; o[4 + c] = (float)im->n[3 * p + c]; }
        o[3] = im->alpha[p];
        o[7] = (float)im->uv[2 * p];
        o[8] = (float)im->uv[2 * p + 1];
        o[9] = (float)im->patch[p];
        if (im->ksign) o[10] = im->ksign[p];
        if (im->hit) o[khit] = im->hit[p];
    }
    return px;
}

/* PNG, curvature PNG and EXR into their claimed temporaries (outset.h;
 * curv and exr may be NULL).  0 or 2. */
static int write_all(const ref_image *im, const char *png, const char *curv, const char *exr, const image_meta *meta)
{
    if (image_write_png8_meta(png, im->w, im->h, im->rgb8, meta)) return PN_EXIT_USAGE;
    if (curv) {
        unsigned char *rgb = malloc((size_t)im->w * im->h * 3), *out = NULL;
        if (!rgb) return err_usage("ref: out of memory");
        curv_rgb8(im, rgb);
        heatmap_legend lg = {.title = "sign of the Gaussian curvature K, shaded by N.V",
                             .nkeys = 4,
                             .key = {"K > 0 elliptic", "K < 0 hyperbolic", "K = 0", "sign change: parabolic curve"},
                             .keyrgb = {{235, 130, 40}, {60, 120, 235}, {245, 245, 245}, {20, 20, 20}}};
        int ow, oh, rc = heatmap_legend_draw(rgb, im->w, im->h, &lg, &out, &ow, &oh);
        if (!rc) rc = image_write_png8_meta(curv, ow, oh, out, meta);
        free(rgb);
        free(out);
        if (rc) return PN_EXIT_USAGE;
    }
    if (exr) {
        const char *names[12] = {"R", "G", "B", "A", "N.X", "N.Y", "N.Z", "u", "v", "patch", "K", "hit"};
        int nch = im->ksign ? 11 : 10;
        if (im->hit) names[nch++] = "hit";
        float *px = exr_pixels(im, nch, nch - 1);
        if (!px) return err_usage("ref: out of memory");
        int rc = image_write_exr_meta(exr, im->w, im->h, nch, names, px, meta);
        free(px);
        if (rc) return PN_EXIT_USAGE;
    }
    return 0;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int ref_args(const scene_args *sa, const char *png, const char *exr);
static int ref_main(scene_args *sa, ref_opts *ro, const char *png, const char *exr, long ttess, long threads,
                    int timing, int argc, char **argv);

int cli_ref(int argc, char **argv)
{
    enum { O_O = SCENEOPT_N, O_EXR, O_NORMALS, O_TRUETESS, O_PERSP, O_AOV, O_THREADS, O_TIME, O_BOX };
    static const opt_def defs[] = {SCENEOPT_DEFS, {"o", 1},      {"exr", 1},     {"normals", 1},
                                   {"true-tess", 1}, {"persp-uv", 0}, {"aov", 1}, {"threads", 1},
                                   {"time", 0},   {"box", 1},    {0, 0}};
    const char *png = NULL, *exr = NULL;
    scene_args sa = {0};
    long ttess = 0, threads = 0;
    int timing = 0;
    ref_opts ro = {.normals = REF_EXACT};
    optp p;
    opt_init(&p, "ref", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); fputs(sceneopt_help, stdout); fputs(help_tail, stdout); sceneopt_free(&sa); return 0;
        case OPT_ERR: goto bad;
        case OPT_POS: err_usage("ref: unexpected argument '%s' (see --help)", p.val); goto bad;
        case O_O: png = p.val; break;
        case O_EXR: exr = p.val; break;
        case O_TRUETESS: if (opt_long(&p, 1, SCENE_MAX_TESS, &ttess)) goto bad; break;
        case O_THREADS: if (opt_long(&p, 1, REF_MAX_THREADS, &threads)) goto bad; break;
        case O_PERSP: ro.persp_uv = 1; break;
        case O_TIME: timing = 1; break;
        case O_BOX: if (opt_double(&p, 1e-6, 1e6, &ro.box)) goto bad; break;
        case O_NORMALS:
            if (ref_parse_mode(p.val, &ro.normals))
                { err_usage("ref: --normals: '%s' is not flat, linear, exact or true", p.val); goto bad; }
            break;
        case O_AOV:
            if (strcmp(p.val, "curvature")) { err_usage("ref: --aov: '%s' is not curvature", p.val); goto bad; }
            ro.curvature = 1;
            break;
        default:
            if (sceneopt_take(&sa, k, &p)) goto bad;
        }
    }
    int rc = ref_args(&sa, png, exr);
    if (rc) { sceneopt_free(&sa); return rc; }
    rc = ref_main(&sa, &ro, png, exr, ttess, threads, timing, argc, argv);
    sceneopt_free(&sa);
    return rc;
bad:
    sceneopt_free(&sa);
    return PN_EXIT_USAGE;
}

/* The checks that need no scene, and the scene file's machine keys
 * (checked, unused by the reference): 0 or 2. */
static int ref_args(const scene_args *sa, const char *png, const char *exr)
{
    if (!sa->given) return err_usage("ref: --scene or --scene-file is required (see --help)");
    if (!png) return err_usage("ref: -o FILE.png is required (see --help)");
    if (!opt_has_suffix(png, ".png")) return err_usage("ref: -o: '%s' does not end in .png", png);
    if (exr && !opt_has_suffix(exr, ".exr")) return err_usage("ref: --exr: '%s' does not end in .exr", exr);
    if (exr && !strcmp(exr, png)) return err_usage("ref: -o and --exr name the same file");
    config_args ca = {.scene_file = sa->file};
    pn_config cfg;
    return sa->file ? config_resolve(&cfg, &ca) : 0;
}

static int ref_main(scene_args *sa, ref_opts *ro, const char *png, const char *exr, long ttess, long threads,
                    int timing, int argc, char **argv)
{
    char *curv = NULL;
    if (ro->curvature) {
        size_t n = strlen(png) - 4;
        curv = malloc(n + sizeof ".curv.png");
        if (!curv) return err_usage("ref: out of memory");
        memcpy(curv, png, n);
        strcpy(curv + n, ".curv.png");
    }
    /* every output claimed before any work: an unwritable one is refused now */
    outset os = {0};
    const char *tpng = outset_add(&os, png), *tcurv = NULL, *texr = NULL;
    if (!tpng || (curv && !(tcurv = outset_add(&os, curv))) || (exr && !(texr = outset_add(&os, exr)))) {
        free(curv);
        return outset_finish(&os, PN_EXIT_USAGE);
    }

    double t0 = now();
    scene s;
    int rc = sceneopt_load(sa, "ref", &s);
    if (rc) { free(curv); return outset_finish(&os, rc); }
    ro->w = sa->w;
    ro->h = sa->h;
    ro->true_tess = (int)ttess;
    if (threads) ro->threads = (int)threads;
    else {
        long nc = sysconf(_SC_NPROCESSORS_ONLN);
        ro->threads = nc < 1 ? 1 : nc > 8 ? 8 : (int)nc;
    }
    int g = (int)sa->tess;
    ref_image im;
    double t1 = now();
    rc = ref_render(&s, g, ro, &im);
    double t2 = now();
    if (!rc) {
        const ref_stats *st = &im.st;
        printf("ref: scene %s, %s normals, %s%dx%d, tessellation %d\n", s.name, ref_mode_name(ro->normals),
               ro->persp_uv ? "perspective-correct uv, " : "", ro->w, ro->h,
               ro->normals == REF_TRUE ? (ttess ? (int)ttess : REF_TRUE_TESS) : g);
        printf("ref: %ld triangles: %ld drawn, %ld empty, %ld culled (near plane), %ld culled (range)\n",
               st->tris, st->drawn, st->empty, st->culled_near, st->culled_range);
        printf("ref: %ld pixels covered, %ld fragments\n", st->covered, st->frags);
        if (ro->normals == REF_TRUE)
            printf("ref: true surface: %ld pixels ray cast, %ld more past the tessellation's silhouette, "
                   "%ld fallbacks to the tessellation (%ld roots facing the wrong way); %ld Newton steps, "
                   "at most %d in one search\n",
                   st->true_hit, st->true_added, st->true_fallback, st->true_flip, st->true_iters, st->true_iter_max);
        char mode[64];
        snprintf(mode, sizeof mode, "reference, %s normals%s", ref_mode_name(ro->normals),
                 ro->persp_uv ? ", perspective-correct uv" : "");
        scene_prov pv;
        rc = sceneopt_prov(&pv, sa, &s, "ref", argc, argv, mode, NULL);
        if (!rc) rc = write_all(&im, tpng, tcurv, texr, &pv.meta);
        sceneopt_prov_free(&pv);
        rc = outset_finish(&os, rc);
        if (timing)
            printf("ref: time: scene %.6f s, tessellate+render %.4f s (%d threads), write %.4f s\n", t1 - t0,
                   t2 - t1, ro->threads, now() - t2);
        if (!rc) {
            printf("wrote %s\n", png);
            if (curv) printf("wrote %s\n", curv);
            if (exr) printf("wrote %s\n", exr);
        }
        if (fflush(stdout)) rc = err_usage("ref: cannot write standard output");
    }
    rc = outset_finish(&os, rc); /* after a failed render: removes the temporaries */
    ref_image_free(&im);
    scene_free(&s);
    free(curv);
    return rc;
}
