/* pnsim compare A.exr B.exr — the statistics of compare.h, a heat-map
 * difference image, and thresholds for exit status 1. */
#include "cli/cli.h"
#include "report/compare.h"
#include "util/err.h"
#include "report/image.h"
#include "util/opt.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char help[] =
    "usage: pnsim compare A.exr B.exr [--diff FILE.png] [--diff-scale S]\n"
    "                     [--max-angle DEG] [--max-color STEPS] [--max-mismatch N]\n"
    "       pnsim compare --exact A B\n"
    "\n"
    "Compares two float EXRs pixel by pixel over the pixels covered in both\n"
    "(A > 0.5, or N nonzero when an image has no A channel). Both need the\n"
    "channels R G B N.X N.Y N.Z. Prints 'name value # description' lines:\n"
    "normal angle (max, mean, RMS, P99, P99.9, counts over thresholds),\n"
    "colour difference in 8-bit steps (max, mean, PSNR, pixels over 1 step)\n"
    "and coverage mismatches. See docs/compare.md.\n"
    "\n"
    "  --diff FILE.png     write the normal-angle error as a heat map with its\n"
    "                      legend below it: black, blue, green, yellow, red,\n"
    "                      white; magenta coverage mismatch; dark grey neither\n"
    "  --diff-scale S      the heat map's scale, as pnsim render's: log (the\n"
    "                      default: 0.0001 deg black to 10 deg white, a decade\n"
    "                      per colour), log:LO:HI, or DEG (linear, DEG white)\n"
    "  --max-angle DEG     exit 1 if angle.max exceeds DEG\n"
    "  --max-color STEPS   exit 1 if color.max exceeds STEPS\n"
    "  --max-mismatch N    exit 1 if coverage.mismatch exceeds N\n"
    "  --exact             instead: are the two images (any format OpenImageIO\n"
    "                      reads, PNG or EXR) the same pixels, every channel bit\n"
    "                      for bit, whatever their metadata; exit 1 if not\n"
    "\n"
    "exit status: 0 compared and within limits, 1 a limit exceeded,\n"
    "2 bad usage or input (unreadable file, sizes differ, channel missing)\n";

static int load(const char *path, image_f *img, compare_img *c)
{
    if (image_read_exr(path, img)) return PN_EXIT_USAGE;
    const char *missing = compare_from_image(img, c);
    if (missing) return err_usage("compare: %s has no channel %s", path, missing);
    return 0;
}

static int run(const char *pa, const char *pb, const char *diff, const heatmap_scale *scale,
               const compare_limits *lim)
{
    image_f ia, ib;
    compare_img ca, cb;
    compare_stats st;
    unsigned char *rgb = NULL;
    memset(&ia, 0, sizeof ia);
    memset(&ib, 0, sizeof ib);
    int rc = load(pa, &ia, &ca);
    if (!rc) rc = load(pb, &ib, &cb);
    if (!rc && (ia.w != ib.w || ia.h != ib.h))
        rc = err_usage("compare: %s is %dx%d but %s is %dx%d", pa, ia.w, ia.h, pb, ib.w, ib.h);
    if (!rc && compare_images(&ca, &cb, NULL, &st)) rc = err_usage("compare: out of memory");
    if (!rc && diff) {
        rgb = malloc((size_t)ia.w * (size_t)ia.h * 3);
        unsigned char *img = NULL;
        int ow, oh;
        heatmap_legend lg;
        char title[128];
        compare_diff_legend(scale, 0, &lg, title, sizeof title);
        if (!rgb) rc = err_usage("compare: out of memory");
        else if (compare_diff_image(&ca, &cb, NULL, scale, rgb)) rc = err_usage("compare: diff image failed");
        else if (!(rc = heatmap_legend_draw(rgb, ia.w, ia.h, &lg, &img, &ow, &oh)))
            rc = image_write_png8(diff, ow, oh, img);
        free(img);
    }
    if (!rc) {
        compare_print(stdout, &st, "");
        if (fflush(stdout)) rc = err_usage("compare: cannot write standard output");
        else rc = compare_check(&st, lim, stderr);
    }
    free(rgb);
    image_free(&ia);
    image_free(&ib);
    return rc;
}

/* --exact: the same size and channel names (in any order) and every
 * value bit for bit.  0, 1 (with the first difference on stdout) or 2. */
static int exact(const char *pa, const char *pb)
{
    image_f a, b;
    memset(&b, 0, sizeof b);
    if (image_read_exr(pa, &a) || image_read_exr(pb, &b)) { image_free(&a); return PN_EXIT_USAGE; }
    int rc = 0;
    if (a.w != b.w || a.h != b.h || a.nch != b.nch) {
        printf("compare: %s is %dx%d with %d channels, %s %dx%d with %d\n", pa, a.w, a.h, a.nch, pb, b.w, b.h, b.nch);
        rc = PN_EXIT_FAIL;
    }
    for (int c = 0; c < a.nch && !rc; c++) {
        int d = image_channel(&b, a.names[c]);
        if (d < 0) { printf("compare: %s has no channel %s\n", pb, a.names[c]); rc = PN_EXIT_FAIL; }
        for (size_t p = 0; p < (size_t)a.w * a.h && !rc; p++)
            if (memcmp(&a.px[p * a.nch + c], &b.px[p * b.nch + d], sizeof(float))) {
                printf("compare: pixel (%zu, %zu) channel %s differs: %.9g, %.9g\n", p % a.w, p / a.w, a.names[c],
                       a.px[p * a.nch + c], b.px[p * b.nch + d]);
                rc = PN_EXIT_FAIL;
            }
    }
    if (!rc) printf("compare: the same %dx%d pixels (%d channels)\n", a.w, a.h, a.nch);
    image_free(&a);
    image_free(&b);
    return fflush(stdout) ? err_usage("compare: cannot write standard output") : rc;
}

int cli_compare(int argc, char **argv)
{
    enum { O_DIFF, O_SCALE, O_ANGLE, O_COLOR, O_MISMATCH, O_EXACT };
    static const opt_def defs[] = {{"diff", 1},      {"diff-scale", 1},   {"max-angle", 1},
                                   {"max-color", 1}, {"max-mismatch", 1}, {"exact", 0}, {0, 0}};
    int is_exact = 0;
    const char *pos[2], *diff = NULL;
    int npos = 0;
    heatmap_scale scale;
    heatmap_scale_parse(HEATMAP_SCALE_DEFAULT, &scale);
    compare_limits lim = COMPARE_NO_LIMITS;
    long v;
    optp p;
    opt_init(&p, "compare", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS:
            if (npos == 2) return err_usage("compare: too many arguments ('%s'); see --help", p.val);
            pos[npos++] = p.val;
            break;
        case O_DIFF: diff = p.val; break;
        case O_SCALE:
            if (heatmap_scale_parse(p.val, &scale))
                return err_usage("compare: --diff-scale: '%s' is not log, log:LO:HI or a positive number of degrees",
                                 p.val);
            break;
        case O_ANGLE: if (opt_double(&p, 0, 180, &lim.max_angle)) return PN_EXIT_USAGE; break;
        case O_COLOR:
            if (opt_long(&p, 0, 255, &v)) return PN_EXIT_USAGE;
            lim.max_color = (int)v;
            break;
        case O_MISMATCH:
            if (opt_long(&p, 0, 1L << 40, &v)) return PN_EXIT_USAGE;
            lim.max_mismatch = v;
            break;
        case O_EXACT: is_exact = 1; break;
        }
    }
    if (npos != 2) return err_usage("compare: needs two images A.exr B.exr; see --help");
    if (is_exact && (diff || lim.max_angle >= 0 || lim.max_color >= 0 || lim.max_mismatch >= 0))
        return err_usage("compare: --exact takes no --diff or --max-* (it is a yes or no)");
    if (is_exact) return exact(pos[0], pos[1]);
    return run(pos[0], pos[1], diff, &scale, &lim);
}
