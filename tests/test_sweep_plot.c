/* pnsim plot: a small real sweep drawn by gnuplot; the PNGs are read back
 * through OpenImageIO and must be images of the asked size with a plot
 * on them (not one flat colour). */
#include "tu.h"
#include "report/image.h"
#include "sweep/grid.h"
#include "sweep/plot.h"
#include "sweep/runner.h"
#include "util/err.h"

static void check_png(const char *path, int w, int h)
{
    int iw, ih;
    float *rgb = NULL;
    TU_CHECK(image_read_rgb_float(path, &iw, &ih, &rgb) == 0, "%s: not readable as an image", path);
    assert_int_equal(iw, w);
    assert_int_equal(ih, h);
    /* white background with dark axes and coloured curves: many levels */
    long dark = 0, light = 0, colour = 0;
    for (long i = 0; i < (long)iw * ih; i++) {
        float r = rgb[3 * i], g = rgb[3 * i + 1], b = rgb[3 * i + 2];
        dark += r + g + b < 1.0f;
        light += r + g + b > 2.9f;
        colour += fabsf(r - g) > 0.2f || fabsf(g - b) > 0.2f;
    }
    free(rgb);
    TU_CHECK(light > (long)iw * ih / 2, "%s: not mostly background (%ld light pixels)", path, light);
    TU_CHECK(dark > 200, "%s: no axes or text (%ld dark pixels)", path, dark);
    TU_CHECK(colour > 50, "%s: no coloured curve (%ld pixels)", path, colour);
}

static void test_plot(void **st)
{
    (void)st;
    grid g;
    grid_init(&g);
    assert_int_equal(grid_add(&g, "scene", "teapot"), 0);
    assert_int_equal(grid_add(&g, "size", "32x32"), 0);
    assert_int_equal(grid_add(&g, "normals", "exact,linear"), 0);
    assert_int_equal(grid_add(&g, "normal.bits", "12..24:4"), 0);
    assert_int_equal(grid_finish(&g), 0);
    pn_config base;
    config_defaults(&base);
    config_set(&base, "machine.region=16");
    config_set(&base, "renorm.frac=auto");
    config_set(&base, "shade.frac=auto");
    config_set(&base, "machine.pe_memory_bits=auto");
    char csv[512];
    snprintf(csv, sizeof csv, "%s", tu_path("s.csv"));
    runner_spec rs = {.g = &g, .base = &base, .shard_n = 1, .threads = 2, .out = csv, .command = "test",
                      .quiet = 1, .best = "angle.max"};
    tu_capture_begin();
    int rc = runner_sweep(&rs);
    tu_capture_end();
    assert_int_equal(rc, 0);
    plot_spec ps = {.csv = csv, .dir = tu_path("plots"), .cost = OBJECTIVE_MEMORY, .width = 640, .height = 480,
                    .hline = 0.01};
    tu_capture_begin();
    rc = plot_run(&ps);
    tu_capture_end();
    assert_int_equal(rc, 0);
    check_png(tu_path("plots/angle.max_vs_normal.bits.png"), 640, 480);
    check_png(tu_path("plots/pareto.png"), 640, 480);
    /* the swept knob only: derived auto keys are not plotted as knobs */
    assert_int_equal(access(tu_path("plots/angle.max_vs_renorm.frac.png"), F_OK), -1);
    /* another metric and an explicit axis */
    plot_spec p2 = ps;
    p2.y = "color.mean";
    p2.x = "normal.bits";
    p2.width = 500;
    p2.height = 300;
    tu_capture_begin();
    rc = plot_run(&p2);
    tu_capture_end();
    assert_int_equal(rc, 0);
    check_png(tu_path("plots/color.mean_vs_normal.bits.png"), 500, 300);
    /* an unknown metric: one line, exit 2 */
    p2.y = "angle.nosuch";
    tu_capture_begin();
    rc = plot_run(&p2);
    tu_one_line(tu_capture_end(), "angle.nosuch");
    assert_int_equal(rc, PN_EXIT_USAGE);
    grid_free(&g);
    /* the scratch folder has one level of sub-folders: empty plots/ first */
    static const char *const pngs[] = {"angle.max_vs_normal.bits.png", "pareto.png", "color.mean_vs_normal.bits.png"};
    for (int i = 0; i < 3; i++) {
        char p[64];
        snprintf(p, sizeof p, "plots/%s", pngs[i]);
        remove(tu_path(p));
    }
}

int main(void)
{
    const struct CMUnitTest t[] = {cmocka_unit_test(test_plot)};
    return cmocka_run_group_tests(t, tu_scratch_setup, tu_scratch_teardown);
}
