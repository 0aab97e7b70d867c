/* pnsim plot — a sweep's CSV as PNGs (sweep/plot.h). */
#include "cli/cli.h"
#include "sweep/plot.h"
#include "util/err.h"
#include "util/opt.h"
#include <math.h>
#include <stdio.h>

static const char help[] =
    "usage: pnsim plot SWEEP.csv -o DIR [--x KEY] [--y METRIC] [--by KEY] [--cost C] [--size WxH]\n"
    "\n"
    "Draws a sweep (pnsim sweep, pnsim sweep optimize) with gnuplot:\n"
    "  DIR/METRIC_vs_KEY.png  METRIC against each swept knob (or --x KEY), one\n"
    "                         curve per --by value (default: normals, else\n"
    "                         view, where they vary; --by '' for one curve);\n"
    "                         with other knobs swept too, the best METRIC at\n"
    "                         each KEY\n"
    "  DIR/pareto.png         METRIC against the cost, with the Pareto front\n"
    "Axes carry units; METRIC is on a log scale when it spans decades.\n"
    "\n"
    "  --y METRIC   a statistics column (default angle.max)\n"
    "  --cost C     memory_bits (default) | adder_bits | weighted | area_cells\n"
    "  --size WxH   image size in pixels (default 900x600)\n"
    "  --hline Y    a dashed reference line at Y (a target)\n"
    "\n"
    "exit status: 0 written, 2 bad usage or input\n";

int cli_plot(int argc, char **argv)
{
    static const opt_def defs[] = {{"o", 1}, {"x", 1}, {"y", 1}, {"by", 1}, {"cost", 1}, {"size", 1}, {"hline", 1}, {0, 0}};
    plot_spec sp = {.cost = OBJECTIVE_MEMORY, .width = 900, .height = 600, .hline = NAN};
    optp p;
    opt_init(&p, "plot", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS:
            if (sp.csv) return err_usage("plot: unexpected argument '%s' (one CSV; see --help)", p.val);
            sp.csv = p.val;
            break;
        case 0: sp.dir = p.val; break;
        case 1: sp.x = p.val; break;
        case 2: sp.y = p.val; break;
        case 3: sp.by = p.val; break;
        case 4: if (objective_parse_cost(p.val, &sp.cost)) return PN_EXIT_USAGE; break;
        case 5: if (opt_size(&p, 4096, &sp.width, &sp.height)) return PN_EXIT_USAGE; break;
        case 6: if (opt_double(&p, -1e300, 1e300, &sp.hline)) return PN_EXIT_USAGE; break;
        }
    }
    if (!sp.csv) return err_usage("plot: a sweep CSV is required (see --help)");
    if (!sp.dir) return err_usage("plot: -o DIR is required (see --help)");
    return plot_run(&sp);
}
