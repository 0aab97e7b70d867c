/* pnsim paper — the tools make paper (docs/paper/paper.sh) draws the
 * paper's figures and numbers with, beside pnsim ref, render, compare and
 * table1: the curve of Figures 1-2, error near parabolic curves,
 * highlight components, labelled panels, the unfolded cube map. */
#include "cli/cli.h"
#include "cli/sceneopt.h"
#include "geom/camera.h"
#include "paper/curve.h"
#include "paper/envcross.h"
#include "paper/highlight.h"
#include "paper/nearcurve.h"
#include "paper/panels.h"
#include "ref/ref.h"
#include "ref/shade.h"
#include "report/compare.h"
#include "report/heatmap.h"
#include "report/image.h"
#include "util/err.h"
#include "util/opt.h"
#include "util/outset.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char help[] =
    "usage: pnsim paper curve --outdir DIR [--samples N]\n"
    "       pnsim paper nearcurve ERR.exr TRUE.exr [--k K1,K2,...] [--map F.png] [--diff-scale S]\n"
    "       pnsim paper highlight --scene NAME [--view V] [--variant V] IMG.exr ...\n"
    "                             [--threshold T] [--min-size N] [--reflect]\n"
    "       pnsim paper errtable --scene NAME [--view V] --truth T.exr --tess G1,G2,...\n"
    "                            [--normals M1,M2,...] [--size WxH] [--threads N]\n"
    "       pnsim paper panels -o F.png [--small F.png --shrink F] [--title T] [--cols N]\n"
    "                          [--label L] IMG.png ...\n"
    "       pnsim paper cubemap --scene NAME [--envmap F,...] [--face-size S] [--labels L1,...,L6] -o F.png\n"
    "\n"
    "The tools behind make paper (docs/paper/, docs/RESULTS.md):\n"
    "  curve      the 2-D curve of Figures 1-2 (y = 0.6x + x^3/12, a parabolic\n"
    "             point at x = 0) and its polygonalization: data files for gnuplot\n"
    "             in DIR (curve, gauss, poly, fig2, events .dat), events a and b\n"
    "  nearcurve  the fraction of ERR's normal-error mass (angle to TRUE's\n"
    "             normals, degrees) within k pixels of a parabolic curve of TRUE\n"
    "             (its K channel: pnsim ref --aov curvature) against the fraction\n"
    "             of the area there; --map: the error heat map with the curves\n"
    "             drawn in cyan\n"
    "  errtable   the reference at each tessellation in each normal mode (default\n"
    "             flat,linear,exact) against the true surface T.exr (pnsim ref\n"
    "             --normals true): one line of pnsim compare's angle statistics each\n"
    "  highlight  connected components (8-connected) of the specular highlight,\n"
    "             pixels with max(N.H,0)^e >= T (default 0.5) from each IMG's\n"
    "             normals and the scene's light, viewer and shininess; components\n"
    "             of fewer than --min-size pixels (default 4) count as specks; one\n"
    "             line per image; --reflect: also, per cube face, the components\n"
    "             of the pixels whose mirror direction falls on that face\n"
    "  panels     images side by side with labels (each --label names the next\n"
    "             image), --cols per row (default all); --small: a copy shrunk by\n"
    "             --shrink (default 2)\n"
    "  cubemap    the scene's environment unfolded as a cross, S texels a face\n"
    "\n"
    "exit status: 0 done, 2 bad usage or input\n";

/* ---- curve ---------------------------------------------------------------- */

static int do_curve(int argc, char **argv)
{
    static const opt_def defs[] = {{"outdir", 1}, {"samples", 1}, {0, 0}};
    const char *dir = NULL;
    long samples = 801;
    optp p;
    opt_init(&p, "paper curve", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        if (k == OPT_HELP) { fputs(help, stdout); return 0; }
        if (k == OPT_ERR) return PN_EXIT_USAGE;
        if (k == OPT_POS) return err_usage("paper curve: unexpected argument '%s'", p.val);
        if (k == 0) dir = p.val;
        if (k == 1 && opt_long(&p, 10, 100000, &samples)) return PN_EXIT_USAGE;
    }
    if (!dir) return err_usage("paper curve: --outdir DIR is required");
    int rc = curve_write(dir, (int)samples);
    if (rc) return rc;
    double a = curve_event_a(), b = curve_event_b(), n[2], m[2];
    curve_normal(a, n);
    curve_linear_normal(b, m);
    printf("curve: y = 0.6 x + x^3/12 on [%g, %g], parabolic point (inflection) at x = %g\n", CURVE_X0, CURVE_X1, a);
    printf("curve: %d vertices; event a (exact fold) at x = %g, n_y = %.6f; event b (linear fold) at x = %g, "
           "n_y = %.6f\n", CURVE_NVERT, a, n[1], b, m[1]);
    printf("wrote %s/curve.dat gauss.dat poly.dat fig2.dat events.dat\n", dir);
    return 0;
}

/* ---- nearcurve ------------------------------------------------------------- */

static int read_exr(const char *path, image_f *img, int need_k, int ch[8])
{
    static const char *const names[8] = {"N.X", "N.Y", "N.Z", "A", "patch", "K", "R", "G"};
    if (image_read_exr(path, img)) return PN_EXIT_USAGE;
    for (int k = 0; k < 6; k++) {
        ch[k] = image_channel(img, names[k]);
        if (ch[k] < 0 && (k < 3 || (need_k && k >= 4)))
            return err_usage("paper: %s has no channel %s%s", path, names[k],
                             k == 5 ? " (pnsim ref --aov curvature)" : "");
    }
    return 0;
}

static int covered(const image_f *im, const int ch[8], size_t p)
{
    const float *v = im->px + p * im->nch;
    if (ch[3] >= 0) return v[ch[3]] > 0.5f;
    return v[ch[0]] != 0 || v[ch[1]] != 0 || v[ch[2]] != 0;
}

static int parse_list(const char *s, double *k, int max)
{
    int n = 0;
    for (const char *q = s; *q && n < max;) {
        char *end;
        double v = strtod(q, &end);
        if (end == q || !(v >= 0) || !isfinite(v)) return -1;
        k[n++] = v;
        if (*end == ',') end++;
        else if (*end) return -1;
        q = end;
    }
    return n;
}

static int do_nearcurve(int argc, char **argv)
{
    static const opt_def defs[] = {{"k", 1}, {"map", 1}, {"diff-scale", 1}, {0, 0}};
    const char *pos[2], *map = NULL;
    int npos = 0, nk = 4;
    double ks[NEARCURVE_MAXK] = {1, 2, 4, 8};
    heatmap_scale sc;
    heatmap_scale_parse(HEATMAP_SCALE_DEFAULT, &sc);
    optp p;
    opt_init(&p, "paper nearcurve", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        if (k == OPT_HELP) { fputs(help, stdout); return 0; }
        if (k == OPT_ERR) return PN_EXIT_USAGE;
        if (k == OPT_POS) {
            if (npos == 2) return err_usage("paper nearcurve: too many arguments ('%s')", p.val);
            pos[npos++] = p.val;
        }
        if (k == 0 && (nk = parse_list(p.val, ks, NEARCURVE_MAXK)) < 1)
            return err_usage("paper nearcurve: --k: '%s' is not a list of radii in pixels", p.val);
        if (k == 1) map = p.val;
        if (k == 2 && heatmap_scale_parse(p.val, &sc))
            return err_usage("paper nearcurve: --diff-scale: '%s' is not log, log:LO:HI or DEG", p.val);
    }
    if (npos != 2) return err_usage("paper nearcurve: needs ERR.exr TRUE.exr");
    if (map && !opt_has_suffix(map, ".png")) return err_usage("paper nearcurve: --map: '%s' does not end in .png", map);
    image_f a = {0}, t = {0};
    int ca[8], ct[8], rc = read_exr(pos[0], &a, 0, ca);
    if (!rc) rc = read_exr(pos[1], &t, 1, ct);
    if (!rc && (a.w != t.w || a.h != t.h))
        rc = err_usage("paper nearcurve: %s is %dx%d but %s is %dx%d", pos[0], a.w, a.h, pos[1], t.w, t.h);
    size_t np = rc ? 0 : (size_t)a.w * a.h;
    double *e = rc ? NULL : malloc(np * sizeof *e);
    signed char *ksg = rc ? NULL : malloc(np);
    int *patch = rc ? NULL : malloc(np * sizeof *patch);
    if (!rc && (!e || !ksg || !patch)) rc = err_usage("paper nearcurve: out of memory");
    for (size_t i = 0; !rc && i < np; i++) {
        const float *x = a.px + i * a.nch, *y = t.px + i * t.nch;
        ksg[i] = (signed char)lrintf(y[ct[5]]);
        patch[i] = covered(&t, ct, i) ? (int)lrintf(y[ct[4]]) : -1;
        e[i] = -1;
        if (!covered(&a, ca, i) || !covered(&t, ct, i)) continue;
        double u[3] = {x[ca[0]], x[ca[1]], x[ca[2]]}, v[3] = {y[ct[0]], y[ct[1]], y[ct[2]]};
        double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        e[i] = atan2(sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) * 180 / M_PI;
    }
    nearcurve_result r;
    if (!rc && nearcurve_measure(a.w, a.h, e, ksg, patch, nk, ks, &r)) rc = err_usage("paper nearcurve: out of memory");
    if (!rc && map) {
        unsigned char *rgb = malloc(np * 3), *on = malloc(np), *out = NULL;
        if (!rgb || !on) rc = err_usage("paper nearcurve: out of memory");
        if (!rc) {
            nearcurve_mark(a.w, a.h, e, ksg, patch, on);
            for (size_t i = 0; i < np; i++) {
                static const unsigned char bg[3] = {HEATMAP_BACKGROUND}, cyan[3] = {0, 230, 255};
                if (on[i]) memcpy(rgb + 3 * i, cyan, 3);
                else if (e[i] < 0) memcpy(rgb + 3 * i, bg, 3);
                else heatmap_heat(heatmap_scale_t(&sc, e[i]), rgb + 3 * i);
            }
            char range[64], title[160];
            heatmap_scale_text(&sc, range, sizeof range);
            snprintf(title, sizeof title, "normal error, degrees (%s); parabolic curves of the true surface", range);
            heatmap_legend lg = {.title = title, .bar = &sc, .nkeys = 2, .key = {"parabolic curve (K = 0)", "not compared"},
                                 .keyrgb = {{0, 230, 255}, {HEATMAP_BACKGROUND}}};
            int ow, oh;
            rc = heatmap_legend_draw(rgb, a.w, a.h, &lg, &out, &ow, &oh);
            if (!rc) rc = image_write_png8(map, ow, oh, out);
        }
        free(rgb); free(on); free(out);
    }
    if (!rc) {
        printf("nearcurve.compared %ld  # pixels covered in both\n", r.compared);
        printf("nearcurve.curve_pixels %ld  # of them on a parabolic curve of the true surface\n", r.curve);
        printf("nearcurve.error_mean %.6g  # mean normal error, degrees\n", r.compared ? r.total / r.compared : 0);
        for (int i = 0; i < r.nk; i++)
            printf("nearcurve.k%g mass %.4f area %.4f ratio %.3f  # within %g px of a curve: share of the error, "
                   "of the area, their ratio\n", r.k[i], r.mass[i], r.area[i],
                   r.area[i] > 0 ? r.mass[i] / r.area[i] : 0, r.k[i]);
        if (map) printf("wrote %s\n", map);
    }
    free(e); free(ksg); free(patch);
    image_free(&a);
    image_free(&t);
    return rc;
}

/* ---- errtable ---------------------------------------------------------- */

static int do_errtable(int argc, char **argv)
{
    enum { O_TRUTH = SCENEOPT_N, O_NORMALS, O_THREADS };
    static const opt_def defs[] = {SCENEOPT_DEFS, {"truth", 1}, {"normals", 1}, {"threads", 1}, {0, 0}};
    long threads = 1;
    scene_args sa = {0};
    const char *truth = NULL, *modes = "flat,linear,exact", *tess = NULL;
    int o_tess = 0; /* --tess takes a list here */
    while (strcmp(defs[o_tess].name, "tess")) o_tess++;
    optp p;
    opt_init(&p, "paper errtable", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        if (k == o_tess) { tess = p.val; continue; }
        switch (k) {
        case OPT_HELP: fputs(help, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS: return err_usage("paper errtable: unexpected argument '%s'", p.val);
        case O_TRUTH: truth = p.val; break;
        case O_NORMALS: modes = p.val; break;
        case O_THREADS: if (opt_long(&p, 1, REF_MAX_THREADS, &threads)) return PN_EXIT_USAGE; break;
        default: if (sceneopt_take(&sa, k, &p)) return PN_EXIT_USAGE;
        }
    }
    if (!sa.given || !truth || !tess) return err_usage("paper errtable: needs --scene NAME, --truth T.exr and --tess G1,...");
    double g[32];
    int ng = parse_list(tess, g, 32);
    for (int i = 0; i < ng; i++)
        if (g[i] != floor(g[i]) || g[i] < 1 || g[i] > SCENE_MAX_TESS) ng = -1;
    if (ng < 1) return err_usage("paper errtable: --tess: '%s' is not a list of tessellations 1..%d", tess, SCENE_MAX_TESS);
    ref_mode mode[8];
    int nm = 0;
    char mbuf[128];
    snprintf(mbuf, sizeof mbuf, "%s", modes);
    for (char *q = strtok(mbuf, ","); q; q = strtok(NULL, ",")) {
        if (nm == 8 || ref_parse_mode(q, &mode[nm]) || mode[nm] == REF_TRUE)
            return err_usage("paper errtable: --normals: '%s' is not a list of flat, linear, exact", modes);
        nm++;
    }
    image_f t = {0};
    compare_img ct;
    if (image_read_exr(truth, &t)) return PN_EXIT_USAGE;
    const char *miss = compare_from_image(&t, &ct);
    if (miss) { image_free(&t); return err_usage("paper errtable: %s has no channel %s", truth, miss); }
    scene s;
    int rc = sceneopt_load(&sa, "paper errtable", &s), loaded = !rc;
    if (!rc && (sa.w != t.w || sa.h != t.h))
        rc = err_usage("paper errtable: --size %dx%d but %s is %dx%d", sa.w, sa.h, truth, t.w, t.h);
    float *px = rc ? NULL : malloc((size_t)t.w * t.h * 7 * sizeof *px);
    if (!rc && !px) rc = err_usage("paper errtable: out of memory");
    for (int i = 0; i < ng && !rc; i++)
        for (int k = 0; k < nm && !rc; k++) {
            ref_opts ro = {.w = t.w, .h = t.h, .normals = mode[k], .threads = (int)threads};
            ref_image im;
            if ((rc = ref_render(&s, (int)g[i], &ro, &im))) break;
            ref_image_channels(&im, px);
            compare_img ca = {t.w, t.h, {{0}}};
            for (int c = 0; c < COMPARE_NCH; c++) ca.ch[c] = (compare_chan){px + c, 7};
            compare_stats st;
            if (compare_images(&ca, &ct, NULL, &st)) rc = err_usage("paper errtable: out of memory");
            else
                printf("errtable tess %d triangles %ld mode %s mean %.6g p99 %.6g max %.6g rms %.6g compared %lld "
                       "mismatch %lld\n", (int)g[i], im.st.tris, ref_mode_name(mode[k]), st.angle_mean, st.angle_p99,
                       st.angle_max, st.angle_rms, st.compared, st.mismatch);
            ref_image_free(&im);
        }
    free(px);
    if (loaded) scene_free(&s);
    image_free(&t);
    return rc;
}

/* ---- highlight ------------------------------------------------------------- */

static void print_components(const char *path, const char *what, const highlight_result *r)
{
    printf("%s%s components %d specks %d pixels %ld sizes", path, what, r->components, r->specks, r->pixels);
    for (int i = 0; i < r->components && i < HIGHLIGHT_MAXCOMP; i++) printf("%s%ld", i ? "," : " ", r->size[i]);
    printf("%s\n", r->components ? "" : " -");
}

static int one_highlight(const char *path, const scene *s, double thr, int minsz, int reflect)
{
    image_f im = {0};
    int ch[8], rc = read_exr(path, &im, 0, ch);
    camera_view cv;
    shade_ctx sh;
    memset(&sh, 0, sizeof sh);
    if (!rc) rc = camera_setup(&cv, &s->cam, im.w, im.h);
    if (!rc) rc = shade_init(&sh, s, cv.V);
    size_t np = rc ? 0 : (size_t)im.w * im.h;
    float *n = rc ? NULL : malloc(np * 3 * sizeof *n);
    unsigned char *cov = rc ? NULL : malloc(np);
    if (!rc && (!n || !cov)) rc = err_usage("paper highlight: out of memory");
    for (size_t i = 0; !rc && i < np; i++) {
        for (int c = 0; c < 3; c++) n[3 * i + c] = im.px[i * im.nch + ch[c]];
        cov[i] = (unsigned char)covered(&im, ch, i);
    }
    highlight_result r;
    if (!rc && highlight_components(im.w, im.h, n, 3, cov, sh.H, sh.shininess, thr, minsz, &r))
        rc = err_usage("paper highlight: out of memory");
    if (!rc) {
        print_components(path, "", &r);
    }
    static const char *const face[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    for (int f = 0; f < 6 && reflect && !rc; f++) {
        if (highlight_reflect_components(im.w, im.h, n, 3, cov, sh.V, f, minsz, &r)) {
            rc = err_usage("paper highlight: out of memory");
            break;
        }
        char what[16];
        snprintf(what, sizeof what, " reflect %s", face[f]);
        print_components(path, what, &r);
    }
    free(n); free(cov);
    shade_free(&sh);
    image_free(&im);
    return rc;
}

static int do_highlight(int argc, char **argv)
{
    enum { O_THR = SCENEOPT_N, O_MIN, O_REFLECT };
    static const opt_def defs[] = {SCENEOPT_DEFS, {"threshold", 1}, {"min-size", 1}, {"reflect", 0}, {0, 0}};
    int reflect = 0;
    scene_args sa = {0};
    const char *img[64];
    int nimg = 0;
    double thr = HIGHLIGHT_THRESHOLD;
    long minsz = 4;
    optp p;
    opt_init(&p, "paper highlight", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS:
            if (nimg == 64) return err_usage("paper highlight: more than 64 images");
            img[nimg++] = p.val;
            break;
        case O_THR: if (opt_double(&p, 1e-9, 1, &thr)) return PN_EXIT_USAGE; break;
        case O_MIN: if (opt_long(&p, 1, 1000000, &minsz)) return PN_EXIT_USAGE; break;
        case O_REFLECT: reflect = 1; break;
        default: if (sceneopt_take(&sa, k, &p)) return PN_EXIT_USAGE;
        }
    }
    if (!sa.given || !nimg) return err_usage("paper highlight: needs --scene NAME and IMG.exr");
    scene s;
    int rc = sceneopt_load(&sa, "paper highlight", &s);
    if (rc) return rc;
    printf("# IMG components N specks N pixels N sizes N,... : pixels with max(N.H,0)^%g >= %g, "
           "8-connected, components of at least %ld pixels\n", s.mat.shininess, thr, minsz);
    if (reflect)
        printf("# IMG reflect FACE components N ...: the same for the pixels whose mirror direction "
               "2(N.V)N - V falls on cube face FACE\n");
    for (int i = 0; i < nimg && !rc; i++) rc = one_highlight(img[i], &s, thr, (int)minsz, reflect);
    scene_free(&s);
    return rc;
}

/* ---- panels ---------------------------------------------------------------- */

static int do_panels(int argc, char **argv)
{
    static const opt_def defs[] = {{"o", 1}, {"title", 1}, {"cols", 1}, {"shrink", 1}, {"label", 1}, {"small", 1}, {0, 0}};
    const char *out = NULL, *small = NULL, *title = NULL, *label = NULL, *path[PANELS_MAX], *lab[PANELS_MAX];
    long cols = 0, shrink = 2;
    int n = 0;
    optp p;
    opt_init(&p, "paper panels", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS:
            if (n == PANELS_MAX) return err_usage("paper panels: more than %d images", PANELS_MAX);
            path[n] = p.val;
            lab[n++] = label;
            label = NULL;
            break;
        case 0: out = p.val; break;
        case 1: title = p.val; break;
        case 2: if (opt_long(&p, 1, PANELS_MAX, &cols)) return PN_EXIT_USAGE; break;
        case 3: if (opt_long(&p, 1, 16, &shrink)) return PN_EXIT_USAGE; break;
        case 4: label = p.val; break;
        case 5: small = p.val; break;
        }
    }
    if (!out || !n) return err_usage("paper panels: needs -o F.png and at least one image");
    if (!opt_has_suffix(out, ".png")) return err_usage("paper panels: -o: '%s' does not end in .png", out);
    if (small && !opt_has_suffix(small, ".png")) return err_usage("paper panels: --small: '%s' does not end in .png", small);
    outset os = {0};
    const char *tmp = outset_add(&os, out), *tsmall = NULL;
    if (!tmp || (small && !(tsmall = outset_add(&os, small)))) return outset_finish(&os, PN_EXIT_USAGE);
    panels_img im[PANELS_MAX];
    int rc = 0, got = 0;
    for (; got < n && !rc; got++) {
        float *rgb;
        if (image_read_rgb_float(path[got], &im[got].w, &im[got].h, &rgb)) { rc = PN_EXIT_USAGE; break; }
        size_t np = (size_t)im[got].w * im[got].h * 3;
        im[got].rgb = malloc(np);
        im[got].label = lab[got];
        if (!im[got].rgb) rc = err_usage("paper panels: out of memory");
        for (size_t i = 0; !rc && i < np; i++) im[got].rgb[i] = shade_to8(rgb[i]);
        free(rgb);
    }
    unsigned char *o = NULL;
    int w, h, cn = cols ? (int)cols : n;
    if (!rc) rc = panels_compose(im, n, cn, 1, title, &o, &w, &h);
    if (!rc) rc = image_write_png8(tmp, w, h, o);
    free(o);
    o = NULL;
    int sw = 0, sh = 0;
    if (!rc && small) rc = panels_compose(im, n, cn, (int)shrink, title, &o, &sw, &sh);
    if (!rc && small) rc = image_write_png8(tsmall, sw, sh, o);
    free(o);
    for (int i = 0; i < got && i < n; i++) free(im[i].rgb);
    rc = outset_finish(&os, rc);
    if (!rc) printf("wrote %s (%dx%d, %d panels)\n", out, w, h, n);
    if (!rc && small) printf("wrote %s (%dx%d)\n", small, sw, sh);
    return rc;
}

/* ---- cubemap --------------------------------------------------------------- */

static int do_cubemap(int argc, char **argv)
{
    enum { O_O = SCENEOPT_N, O_FACE, O_LABELS };
    static const opt_def defs[] = {SCENEOPT_DEFS, {"o", 1}, {"face-size", 1}, {"labels", 1}, {0, 0}};
    scene_args sa = {0};
    const char *out = NULL, *labels = NULL;
    long S = 128;
    optp p;
    opt_init(&p, "paper cubemap", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS: return err_usage("paper cubemap: unexpected argument '%s'", p.val);
        case O_O: out = p.val; break;
        case O_FACE: if (opt_long(&p, 8, 2048, &S)) return PN_EXIT_USAGE; break;
        case O_LABELS: labels = p.val; break;
        default: if (sceneopt_take(&sa, k, &p)) return PN_EXIT_USAGE;
        }
    }
    if (!sa.given || !out) return err_usage("paper cubemap: needs --scene NAME and -o F.png");
    if (!opt_has_suffix(out, ".png")) return err_usage("paper cubemap: -o: '%s' does not end in .png", out);
    char buf[512], *names[6] = {0};
    if (labels) {
        snprintf(buf, sizeof buf, "%s", labels);
        int n = 0;
        for (char *q = buf, *e; n < 6; q = e + 1) {
            names[n++] = q;
            if (!(e = strchr(q, ','))) break;
            *e = 0;
        }
        if (n != 6 || strchr(names[5], ','))
            return err_usage("paper cubemap: --labels: '%s' is not six comma-separated labels", labels);
    }
    outset os = {0};
    const char *tmp = outset_add(&os, out);
    if (!tmp) return outset_finish(&os, PN_EXIT_USAGE);
    scene s;
    int rc = sceneopt_load(&sa, "paper cubemap", &s);
    if (rc) return outset_finish(&os, rc);
    camera_view cv;
    shade_ctx sh;
    memset(&sh, 0, sizeof sh);
    unsigned char *o = NULL;
    int w, h;
    rc = camera_setup(&cv, &s.cam, 16, 16);
    if (!rc) rc = shade_init(&sh, &s, cv.V);
    if (!rc && !sh.env_on) rc = err_usage("paper cubemap: scene %s has no environment map (use --envmap)", s.name);
    if (!rc) rc = envcross_draw(&sh, (int)S, labels ? (const char *const *)names : NULL, &o, &w, &h);
    if (!rc) rc = image_write_png8(tmp, w, h, o);
    free(o);
    shade_free(&sh);
    scene_free(&s);
    rc = outset_finish(&os, rc);
    if (!rc) printf("wrote %s (%dx%d)\n", out, w, h);
    return rc;
}

int cli_paper(int argc, char **argv)
{
    if (argc < 1)
        return err_usage("paper: needs a tool: curve, nearcurve, errtable, highlight, panels or cubemap (see --help)");
    if (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h")) { fputs(help, stdout); return 0; }
    if (!strcmp(argv[0], "curve")) return do_curve(argc - 1, argv + 1);
    if (!strcmp(argv[0], "nearcurve")) return do_nearcurve(argc - 1, argv + 1);
    if (!strcmp(argv[0], "highlight")) return do_highlight(argc - 1, argv + 1);
    if (!strcmp(argv[0], "errtable")) return do_errtable(argc - 1, argv + 1);
    if (!strcmp(argv[0], "panels")) return do_panels(argc - 1, argv + 1);
    if (!strcmp(argv[0], "cubemap")) return do_cubemap(argc - 1, argv + 1);
    return err_usage("paper: unknown tool '%s' (curve, nearcurve, errtable, highlight, panels, cubemap)", argv[0]);
}
