/* pnsim sweep — accuracy against bit widths: a grid of configurations run
 * in-process (sweep/runner.h), shards merged (sweep/merge.h), and the
 * word-length optimizer (sweep/optimizer.h). */
#include "cli/cli.h"
#include "cli/sceneopt.h"
#include "config/config.h"
#include "sweep/grid.h"
#include "sweep/merge.h"
#include "sweep/optimizer.h"
#include "sweep/rows.h"
#include "sweep/runner.h"
#include "util/err.h"
#include "util/opt.h"
#include "util/par.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The scene options a sweep shares with ref and render, every one but its
 * axes (scene, view, variant, tess, size): the same keys over every scene
 * context.  Listed last in a command's opt_def table from index first;
 * option k is sceneopt's 5 + (k - first) (SCENEOPT_DEFS order). */
#define SWEEP_SCENE_DEFS                                                                                     \
    {"envmap", 1}, {"scene-file", 1}, {"up", 1}, {"camera", 1}, {"eye", 1}, {"at", 1}, {"fov", 1}, {"ortho", 0}, \
        {"fit", 0}, {"light", 1}, {"light-dir", 1}, {"material", 1}
enum { SWEEP_SCENE_N = 12 };

static const char scene_help[] =
    "  --scene-file F.ini  the scene's keys (and configuration keys) under every\n"
    "                      context; the axes and options below override them\n"
    "  --up, --camera, --eye, --at, --fov, --ortho, --fit, --light, --light-dir,\n"
    "  --material, --envmap   as pnsim render, for every scene context\n";

/* Reads the shared scene keys: sp_keys and sp_text get the scenefile and
 * its text (free it) for the identity; ca gets the scene file's
 * configuration keys.  0 or 2. */
static int scene_keys(scene_args *sa, const char *cmd, config_args *ca, const scenefile **keys, char **text)
{
    if (sceneopt_keys(sa, cmd)) return PN_EXIT_USAGE;
    if (scenefile_check(&sa->sf, SCENEFILE_FILE) || scenefile_check(&sa->sf, SCENEFILE_CLI)) return PN_EXIT_USAGE;
    ca->scene_file = sa->file;
    *keys = &sa->sf;
    if (!(*text = scenefile_given(&sa->sf))) return err_usage("%s: out of memory", cmd);
    return 0;
}

static const char help[] =
    "usage: pnsim sweep --scene S [--view V,...] [--normals M,...] [--tess G,...] [--size WxH,...]\n"
    "                   [--grid KEY=SPEC]... [--set K=V]... [--config F]... -o SWEEP.csv [options]\n"
    "       pnsim sweep merge A.csv B.csv ... -o ALL.csv\n"
    "       pnsim sweep optimize --scene S [--view V,...] --knobs K1,K2,... --target 'M<=X,...'\n"
    "                   [--cost memory_bits|adder_bits|weighted|area_cells] -o OPT.csv   (see sweep optimize --help)\n"
    "\n"
    "Runs every configuration of a grid on the modelled machine, in this\n"
    "process on all cores, against the reference, one CSV row each\n"
    "(docs/sweeps.md).  The reference image and the exact setup of each\n"
    "scene context are computed once; rows are the same bits as pnsim render.\n"
    "\n"
    "  --scene S[,S...]    scene(s) (required); like --view, --variant, --tess,\n"
    "                      --size and --normals, a comma list is a grid axis\n"
    "  --grid KEY=SPEC     an axis: any configuration key (pnsim config --defaults)\n"
    "                      or scene, view, variant, tess, size, normals; SPEC is\n"
    "                      a..b, a..b:step or v1,v2,...  (repeatable)\n"
    "  --set S.K=V         base configuration (V may be auto for normal.width,\n"
    "                      renorm.frac, shade.frac, machine.pe_memory_bits:\n"
    "                      derived per row, docs/sweeps.md)\n"
    "  --config FILE       base configuration file (applied before every --set)\n"
    "  -o SWEEP.csv        the CSV (and SWEEP.csv.json, the sidecar)\n"
    "  --shard I/N         run shard I (0-based) of N: the rows r with r mod N = I\n"
    "  --threads N         host threads (default: the CPUs, at most 8)\n"
    "  --restart           discard an earlier run's journal and output\n"
    "  --quiet             no progress line on a terminal\n"
    "  --best METRIC       progress shows the row with the lowest METRIC (angle.max)\n"
    "\n"
    "Rows: cross product, scene axes outermost (scene, view, variant, tess,\n"
    "size, normals), then the --grid keys in order, the last one fastest.\n"
    "Rerunning the same command resumes; kill -9 loses no finished row.\n"
    "\n"
    "exit status: 0 done, 2 bad usage or input (nothing run, no file written)\n"
    "\n"
    "what every row's frame is of, besides the axes:\n";

static int parse_shard(const char *v, int *i, int *n)
{
    int a, b, k = 0;
    if (sscanf(v, "%d/%d%n", &a, &b, &k) != 2 || v[k] || b < 1 || b > 100000 || a < 0 || a >= b)
        return err_usage("sweep: --shard: '%s' is not I/N with 0 <= I < N", v);
    *i = a;
    *n = b;
    return 0;
}

/* The command line minus the options that do not change the rows. */
static char *sweep_command(int argc, char **argv)
{
    static const char *const drop1[] = {"-o", "--shard", "--threads", "--best", NULL};
    static const char *const drop0[] = {"--restart", "--quiet", NULL};
    char **keep = malloc(sizeof *keep * (size_t)(argc ? argc : 1));
    int n = 0;
    if (!keep) return NULL;
    for (int i = 0; i < argc; i++) {
        int skip = 0;
        for (int k = 0; drop1[k]; k++) {
            size_t l = strlen(drop1[k]);
            if (!strcmp(argv[i], drop1[k])) skip = 2;
            else if (!strncmp(argv[i], drop1[k], l) && argv[i][l] == '=') skip = 1;
        }
        for (int k = 0; drop0[k]; k++)
            if (!strcmp(argv[i], drop0[k])) skip = 1;
        if (skip == 2) i++;
        else if (!skip) keep[n++] = argv[i];
    }
    char *s = opt_cmdline("sweep", n, keep);
    free(keep);
    return s;
}

static int run(int argc, char **argv)
{
    enum { O_SCENE, O_VIEW, O_VARIANT, O_TESS, O_SIZE, O_NORMALS, O_GRID, O_SET, O_CONFIG, O_O,
           O_SHARD, O_THREADS, O_RESTART, O_QUIET, O_BEST, O_SCN };
    static const opt_def defs[] = {{"scene", 1}, {"view", 1},    {"variant", 1}, {"tess", 1},   {"size", 1},
                                   {"normals", 1}, {"grid", 1},  {"set", 1},     {"config", 1},
                                   {"o", 1},     {"shard", 1},   {"threads", 1}, {"restart", 0}, {"quiet", 0},
                                   {"best", 1},  SWEEP_SCENE_DEFS, {0, 0}};
    scene_args sa = {0};
    char *keys_text = NULL;
    grid g;
    grid_init(&g);
    config_args ca = {0};
    int rc = 0;
    runner_spec sp = {.g = &g, .shard_n = 1, .best = "angle.max"};
    long threads = 0;
    optp p;
    opt_init(&p, "sweep", argc, argv);
    for (int k; !rc && (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); fputs(scene_help, stdout); grid_free(&g); return 0;
        case OPT_ERR: rc = PN_EXIT_USAGE; break;
        case OPT_POS: rc = err_usage("sweep: unexpected argument '%s' (see --help)", p.val); break;
        case O_SCENE: case O_VIEW: case O_VARIANT: case O_TESS: case O_SIZE: case O_NORMALS:
            rc = grid_add(&g, grid_scene_name(k), p.val);
            break;
        case O_GRID: {
            const char *eq = strchr(p.val, '=');
            if (!eq) { rc = err_usage("sweep: --grid: '%s' is not KEY=SPEC", p.val); break; }
            char name[64];
            snprintf(name, sizeof name, "%.*s", (int)(eq - p.val), p.val);
            rc = grid_add(&g, name, eq + 1);
            break;
        }
        case O_SET: case O_CONFIG: rc = config_arg(&ca, &p, k == O_CONFIG); break;
        case O_O: sp.out = p.val; break;
        case O_SHARD: rc = parse_shard(p.val, &sp.shard_i, &sp.shard_n); break;
        case O_THREADS: if (opt_long(&p, 1, 64, &threads)) rc = PN_EXIT_USAGE; break;
        case O_RESTART: sp.restart = 1; break;
        case O_QUIET: sp.quiet = 1; break;
        case O_BEST: sp.best = p.val; break;
        default: rc = sceneopt_take(&sa, 5 + (k - O_SCN), &p); break;
        }
    }
    pn_config base;
    config_defaults(&base);
    if (!rc && !g.scene[GRID_SCENE].n && !sa.file)
        rc = err_usage("sweep: --scene or --scene-file is required (see --help)");
    if (!rc) rc = scene_keys(&sa, "sweep", &ca, &sp.keys, &keys_text);
    sp.keys_text = keys_text;
    if (!rc && !sp.out) rc = err_usage("sweep: -o SWEEP.csv is required (see --help)");
    if (!rc && !opt_has_suffix(sp.out, ".csv")) rc = err_usage("sweep: -o: '%s' does not end in .csv", sp.out);
    if (!rc) rc = config_resolve(&base, &ca); /* auto keys are derived per row */
    if (!rc) rc = grid_finish(&g);
    if (!rc) {
        rows_cols cols;
        if (!(rc = rows_columns(&cols))) {
            if (rows_find(&cols, sp.best) < cols.first_stat)
                rc = err_usage("sweep: --best: unknown metric '%s' (a column of the CSV: angle.max, color.max, ...)",
                               sp.best);
            rows_cols_free(&cols);
        }
    }
    char *cmd = rc ? NULL : sweep_command(argc, argv);
    if (!rc) {
        sp.base = &base;
        sp.threads = threads ? (int)threads : par_default_threads();
        sp.command = cmd;
        rc = runner_sweep(&sp);
    }
    free(cmd);
    free(keys_text);
    sceneopt_free(&sa);
    grid_free(&g);
    return rc;
}

static const char merge_help[] =
    "usage: pnsim sweep merge A.csv B.csv ... -o ALL.csv\n"
    "\n"
    "Joins the shards of one sweep (each run with --shard I/N, each with its\n"
    "sidecar A.csv.json) into the whole: byte-identical to the unsharded\n"
    "sweep.  Refuses shards of different sweeps, a shard given twice, a\n"
    "missing or incomplete shard.\n"
    "\n"
    "exit status: 0 written, 2 bad usage or input (nothing written)\n";

static int merge(int argc, char **argv)
{
    static const opt_def defs[] = {{"o", 1}, {0, 0}};
    char **in = calloc((size_t)argc + 1, sizeof *in);
    const char *out = NULL;
    int n = 0, rc = in ? 0 : err_usage("out of memory");
    optp p;
    opt_init(&p, "sweep merge", argc, argv);
    for (int k; !rc && (k = opt_next(&p, defs)) != OPT_END;) {
        if (k == OPT_HELP) { fputs(merge_help, stdout); free(in); return 0; }
        if (k == OPT_ERR) rc = PN_EXIT_USAGE;
        else if (k == OPT_POS) in[n++] = (char *)p.val;
        else out = p.val;
    }
    if (!rc && !out) rc = err_usage("sweep merge: -o ALL.csv is required (see --help)");
    if (!rc && !opt_has_suffix(out, ".csv")) rc = err_usage("sweep merge: -o: '%s' does not end in .csv", out);
    if (!rc) rc = merge_run(in, n, out);
    free(in);
    return rc;
}

static const char opt_help[] =
    "usage: pnsim sweep optimize --scene S [--view V,...] [--normals M,...] [--tess G] [--size WxH]\n"
    "                   --knobs K1[=lo..hi],K2,... --target 'METRIC<=X,...' [--cost C] -o OPT.csv [options]\n"
    "\n"
    "The cheapest configuration that meets every target on every scene\n"
    "context, searched from the theory's prediction one knob at a time, with\n"
    "bisection (docs/sweeps.md).  Every evaluated configuration is a row of\n"
    "OPT.csv (one per context), so it is also a sweep; the Pareto front of the\n"
    "first target's metric against the cost is printed.\n"
    "\n"
    "  --knobs LIST        integer configuration keys to size, each with an\n"
    "                      optional range (default: the key's whole range)\n"
    "  --target LIST       METRIC OP NUMBER, comma separated; OP <= < >= > =\n"
    "                      (e.g. 'angle.max<=0.01,color.over_1=0')\n"
    "  --cost C            memory_bits (default) | adder_bits | weighted | area_cells\n"
    "  --method M          pnsim (default) | fxpopt (a greedy descent in the\n"
    "                      manner of MATLAB's fxpopt, for comparison)\n"
    "  --patience N        trades (or fxpopt steps) in a row without a gain\n"
    "                      before stopping (default 10)\n"
    "  --max-evals N       fxpopt: its MaxIterations (default 50)\n"
    "  --set, --config, --threads, --restart, --quiet   as pnsim sweep\n"
    "  (hint: --set machine.pe_memory_bits=auto lets the memory map grow, as a cost)\n"
    "\n"
    "exit status: 0 found, 1 nothing in the ranges meets the targets, 2 bad usage or input\n"
    "\n"
    "what every context's frame is of, besides the axes:\n";

static int optimize(int argc, char **argv)
{
    enum { O_SCENE, O_VIEW, O_VARIANT, O_TESS, O_SIZE, O_NORMALS, O_KNOBS, O_TARGET, O_COST, O_SET, O_CONFIG,
           O_O, O_THREADS, O_METHOD, O_PATIENCE, O_RESTART, O_QUIET, O_MAXEV, O_SCN };
    static const opt_def defs[] = {{"scene", 1},  {"view", 1},   {"variant", 1}, {"tess", 1},     {"size", 1},
                                   {"normals", 1}, {"knobs", 1}, {"target", 1},  {"cost", 1},     {"set", 1},
                                   {"config", 1}, {"o", 1},       {"threads", 1},  {"method", 1},
                                   {"patience", 1}, {"restart", 0}, {"quiet", 0}, {"max-evals", 1}, SWEEP_SCENE_DEFS,
                                   {0, 0}};
    scene_args sa = {0};
    char *keys_text = NULL;
    grid g;
    grid_init(&g);
    config_args ca = {0};
    optimizer_spec sp = {.g = &g, .cost = OBJECTIVE_MEMORY, .patience = 10};
    const char *knobs = NULL, *target = NULL;
    long threads = 0, patience = 10, maxev = 0;
    int rc = 0;
    optp p;
    opt_init(&p, "sweep optimize", argc, argv);
    for (int k; !rc && (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(opt_help, stdout); fputs(scene_help, stdout); grid_free(&g); return 0;
        case OPT_ERR: rc = PN_EXIT_USAGE; break;
        case OPT_POS: rc = err_usage("sweep optimize: unexpected argument '%s' (see --help)", p.val); break;
        case O_SCENE: case O_VIEW: case O_VARIANT: case O_TESS: case O_SIZE: case O_NORMALS:
            rc = grid_add(&g, grid_scene_name(k), p.val);
            break;
        case O_KNOBS: knobs = p.val; break;
        case O_TARGET: target = p.val; break;
        case O_COST: rc = objective_parse_cost(p.val, &sp.cost); break;
        case O_SET: case O_CONFIG: rc = config_arg(&ca, &p, k == O_CONFIG); break;
        case O_O: sp.out = p.val; break;
        case O_THREADS: if (opt_long(&p, 1, 64, &threads)) rc = PN_EXIT_USAGE; break;
        case O_METHOD:
            if (!strcmp(p.val, "fxpopt")) sp.fxpopt = 1;
            else if (strcmp(p.val, "pnsim")) rc = err_usage("sweep optimize: --method: '%s' is not pnsim or fxpopt", p.val);
            break;
        case O_PATIENCE: if (opt_long(&p, 1, 1000, &patience)) rc = PN_EXIT_USAGE; break;
        case O_RESTART: sp.restart = 1; break;
        case O_QUIET: sp.quiet = 1; break;
        case O_MAXEV: if (opt_long(&p, 1, 100000, &maxev)) rc = PN_EXIT_USAGE; break;
        default: rc = sceneopt_take(&sa, 5 + (k - O_SCN), &p); break;
        }
    }
    pn_config base;
    config_defaults(&base);
    rows_cols cols = {0};
    if (!rc && !g.scene[GRID_SCENE].n && !sa.file)
        rc = err_usage("sweep optimize: --scene or --scene-file is required (see --help)");
    if (!rc) rc = scene_keys(&sa, "sweep optimize", &ca, &sp.keys, &keys_text);
    sp.keys_text = keys_text;
    if (!rc && !knobs) rc = err_usage("sweep optimize: --knobs is required (see --help)");
    if (!rc && !target) rc = err_usage("sweep optimize: --target is required (see --help)");
    if (!rc && !sp.out) rc = err_usage("sweep optimize: -o OPT.csv is required (see --help)");
    if (!rc && !opt_has_suffix(sp.out, ".csv")) rc = err_usage("sweep optimize: -o: '%s' does not end in .csv", sp.out);
    for (const char *q = knobs; !rc && q;) {
        const char *c = strchr(q, ',');
        char one[128];
        snprintf(one, sizeof one, "%.*s", (int)(c ? c - q : (long)strlen(q)), q);
        if (sp.nknob == OPTIMIZER_MAX_KNOBS) rc = err_usage("--knobs: more than %d", OPTIMIZER_MAX_KNOBS);
        else rc = optimizer_parse_knob(one, &sp.knob[sp.nknob++]);
        for (int i = 0; !rc && i < sp.nknob - 1; i++)
            if (sp.knob[i].key == sp.knob[sp.nknob - 1].key) rc = err_usage("--knobs: %s given twice", one);
        q = c ? c + 1 : NULL;
    }
    if (!rc) rc = rows_columns(&cols);
    if (!rc) rc = objective_parse_targets(target, &cols, sp.tgt, &sp.ntgt);
    if (!rc) rc = config_resolve(&base, &ca);
    if (!rc) rc = grid_finish(&g);
    char *cmd = rc ? NULL : opt_cmdline("sweep optimize", argc, argv);
    if (!rc) {
        sp.base = &base;
        sp.threads = threads ? (int)threads : par_default_threads();
        sp.patience = (int)patience;
        sp.max_evals = (int)maxev;
        sp.command = cmd;
        rc = optimizer_run(&sp);
    }
    free(cmd);
    free(keys_text);
    sceneopt_free(&sa);
    rows_cols_free(&cols);
    grid_free(&g);
    return rc;
}

int cli_sweep(int argc, char **argv)
{
    if (argc > 0 && !strcmp(argv[0], "merge")) return merge(argc - 1, argv + 1);
    if (argc > 0 && !strcmp(argv[0], "optimize")) return optimize(argc - 1, argv + 1);
    return run(argc, argv);
}
