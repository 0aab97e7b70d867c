/* pnsim — command dispatch. */
#include "cli/cli.h"
#include "util/afile.h"
#include "util/err.h"
#include "util/version.h"
#include <gmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const struct {
    const char *name;
    int (*fn)(int, char **);
    const char *what;
} cmds[] = {
    {"vectors", cli_vectors, "generate and verify unit test vectors (gen, verify)"},
    {"trace", cli_trace, "one unit operation, every register per clock, as a VCD waveform"},
    {"render", cli_render, "draw a frame on the modelled machine (PNG, EXR, stats)"},
    {"machine", cli_machine, "run the machine alone on a command-stream file (render --dump-stream)"},
    {"config", cli_config, "print the machine configuration (defaults, resolved)"},
    {"compare", cli_compare, "compare two EXR renders: normal angle, colour, coverage"},
    {"ref", cli_ref, "double-precision reference render of a scene (PNG, EXR)"},
    {"sweep", cli_sweep, "accuracy against bit widths: grids, shards, the optimizer (CSV)"},
    {"plot", cli_plot, "a sweep's CSV as PNG plots (gnuplot): error against width, Pareto front"},
    {"demo", cli_demo, "demonstrate the arithmetic units and their test vectors (make demo)"},
    {"hil", cli_hil, "play test vectors to a device over GPIO (libgpiod), or --emulate"},
    {"table1", cli_table1, "the paper's Table 1 beside the normal degrees verified exactly"},
    {"paper", cli_paper, "the tools of make paper: curve, nearcurve, highlight, panels, cubemap"},
};

static void usage(FILE *f)
{
    fprintf(f, "usage: pnsim <command> [options]   (pnsim <command> --help)\n\ncommands:\n");
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++)
        fprintf(f, "  %-10s %s\n", cmds[i].name, cmds[i].what);
    fprintf(f, "\n  --version  print the version\n");
}

/* GMP aborts when an allocation fails (a core dump, temporaries left
 * behind); pnsim ends as on any other lack of memory: one line, status 2,
 * no file.  From any thread, so write and _exit only. */
static _Noreturn void gmp_oom(void)
{
    static const char m[] = "pnsim: exact arithmetic (GMP): out of memory\n";
    afile_remove_all();
    if (write(STDERR_FILENO, m, sizeof m - 1) < 0) _exit(PN_EXIT_USAGE);
    _exit(PN_EXIT_USAGE);
}
static void *gmp_alloc(size_t n)
{
    void *p = malloc(n);
    if (!p) gmp_oom();
    return p;
}
static void *gmp_realloc(void *p, size_t old, size_t n)
{
    (void)old;
    void *q = realloc(p, n);
    if (!q) gmp_oom();
    return q;
}
static void gmp_free(void *p, size_t n)
{
    (void)n;
    free(p);
}

int main(int argc, char **argv)
{
    mp_set_memory_functions(gmp_alloc, gmp_realloc, gmp_free);
    if (argc < 2) {
        char list[128] = "";
        for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++)
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "", cmds[i].name);
        return err_usage("no command given: one of %s (see pnsim --help)", list);
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) { usage(stdout); return 0; }
    if (!strcmp(argv[1], "--version")) { printf("pnsim %s\n", PNSIM_VERSION); return 0; }
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++)
        if (!strcmp(argv[1], cmds[i].name)) return cmds[i].fn(argc - 2, argv + 2);
    return err_usage("unknown command '%s' (see pnsim --help)", argv[1]);
}
