/* cli_vectors.c — "pnsim vectors gen" and "pnsim vectors verify". */
#include "cli/cli.h"
#include "cli/unitopt.h"
#include "cli/vframe.h"
#include "util/err.h"
#include "util/opt.h"
#include "util/outset.h"
#include "vectors/vec.h"
#include "vectors/vec_region.h"
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char gen_help[] =
    "usage: pnsim vectors gen --unit U [unit parameters] --set corner|random|exhaustive\n"
    "                         [--count N] [--seed S] [--format v2|v1|readmemh]\n"
    "                         [--config FILE] [--set S.K=V ...] -o FILE\n"
    "       pnsim vectors gen --unit renorm|light|envmap|pee --set frame FRAME [--format F] -o FILE\n"
    "       pnsim vectors gen --unit region --region RX,RY FRAME -o PREFIX\n"
    "  FRAME: --from-scene NAME [--view V] [--tess G] [--size WxH] [--normals M]\n"
    "         [--variant V] [--envmap F1,...,F6] [--config FILE] [--set S.K=V ...]\n"
    "         or --stream F.pnc (pnsim render --dump-stream; its own configuration)\n"
    "Writes a test-vector file whose outputs the units' fast twins computed.\n"
    "  --unit     %s, or region\n"
    "  --set      corner: TestFloat-style patterns (pairs of them for div, mul)\n"
    "             random: --count N seeded cases (default 10000, --seed 1)\n"
    "             exhaustive: every input (at most 2^32 vectors)\n"
    "             frame: the operands the machine met rendering FRAME,\n"
    "             deduplicated, each line's comment naming its pixel or TRI;\n"
    "             the parameters are the configuration's\n"
    "  --unit region: the one-region stream PREFIX.pnc, the expected memory\n"
    "             image of every processor after each step as $readmemh files\n"
    "             PREFIX.FIELD.hex, PREFIX.map and PREFIX.svh (verify PREFIX.map)\n"
    "  --format   v2 (default; $readmemh reads it), v1 (\"# \" header lines), or\n"
    "             readmemh: FILE.hex of packed words and FILE.svh of localparams\n"
    "  --config FILE, --set S.K=V (a --set with '=' is a configuration key)\n"
    "             the machine configuration the parameters default to\n"
    "Unit parameters (each unit takes its own; the defaults come from the\n"
    "configuration where the machine has the unit):\n"
    "%s"
    "The formats and every unit's fields are in docs/vectors.md.\n";

static const char verify_help[] =
    "usage: pnsim vectors verify FILE [--errors N] [--ignore F[,F...]] [--skip FLAG]\n"
    "Recomputes every vector of FILE (version 1, version 2 or readmemh .hex)\n"
    "with the clocked models; FILE may be a region map (PREFIX.map): its\n"
    "stream runs on the clocked machine and every defined word of every field\n"
    "file is compared (--ignore names fields).  Exit 0 when all match; 1 on a mismatch,\n"
    "printing the first N (default 20) as 'line L: inputs => got G expected E'\n"
    "(G the file's, E the model's); 2 when the file is malformed (the line and\n"
    "what is wrong on stderr).\n"
    "  --ignore F   output fields not compared (e.g. cycles); repeatable\n"
    "  --skip FLAG  a 1-bit output (e.g. dz): lines where the model sets it are\n"
    "               skipped, for devices with another convention; counted\n";

typedef struct gen_ctx { vec_gen *g; vec_format fmt; } gen_ctx;
static int gen_write(void *ctx, FILE *fp)
{
    gen_ctx *c = ctx;
    return vec_gen_write(c->g, c->fmt, fp);
}

static int gen(int argc, char **argv)
{
    static const opt_def fixed[] = {{"unit", 1},   {"set", 1},        {"count", 1},  {"seed", 1},
                                    {"o", 1},      {"format", 1},     {"config", 1}, {"stream", 1},
                                    {"from-scene", 1}, {"region", 1}, {"normals", 1}, {"tess", 1},
                                    {"view", 1},   {"variant", 1},    {"size", 1},   {"envmap", 1},
                                    {"scene-file", 1}, {"up", 1},     {"camera", 1}, {"eye", 1},
                                    {"at", 1},     {"fov", 1},        {"ortho", 0},  {"fit", 0},
                                    {"light", 1},  {"light-dir", 1},  {"material", 1}, {0}};
    enum { O_UNIT, O_SET, O_COUNT, O_SEED, O_OUT, O_FORMAT, O_CONFIG, O_STREAM, O_SCENE, O_REGION, O_NORMALS,
           O_TESS, O_VIEW, O_VARIANT, O_SIZE, O_ENVMAP, O_SFILE, O_UP, O_CAMERA, O_EYE, O_AT, O_FOV, O_ORTHO,
           O_FIT, O_LIGHT, O_LDIR, O_MATERIAL, O_NFIXED };
    /* sceneopt.h's indices (SCENEOPT_DEFS order) of the scene options */
    static const int scene_k[] = {[O_SCENE] = 0, [O_TESS] = 1, [O_VIEW] = 2, [O_VARIANT] = 3, [O_SIZE] = 4,
                                  [O_ENVMAP] = 5, [O_SFILE] = 6, [O_UP] = 7, [O_CAMERA] = 8, [O_EYE] = 9,
                                  [O_AT] = 10, [O_FOV] = 11, [O_ORTHO] = 12, [O_FIT] = 13, [O_LIGHT] = 14,
                                  [O_LDIR] = 15, [O_MATERIAL] = 16};
    vframe_args va = {0};
    int framed = 0;
    const char *set = NULL, *out = NULL, *fmts = NULL;
    unsigned long long count = 10000, seed = 1;
    int have_count = 0, have_seed = 0;
    unitopt uo;
    unitopt_init(&uo, "vectors gen");
    opt_def *defs = unitopt_defs(&uo, fixed);
    optp p;
    opt_init(&p, "vectors gen", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: {
            char plist[8192];
            unitopt_help(plist, sizeof plist);
            printf(gen_help, vec_unit_list(), plist);
            return 0;
        }
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS: return err_usage("vectors gen: unexpected argument '%s' (see --help)", p.val);
        case O_UNIT: uo.unit = p.val; break;
        case O_SET: /* a set name, or a configuration key=value */
            if (strchr(p.val, '=')) { if (unitopt_config(&uo, &p, 0)) return PN_EXIT_USAGE; }
            else set = p.val;
            break;
        case O_COUNT: if (opt_u64(&p, &count)) return PN_EXIT_USAGE; have_count = 1; break;
        case O_SEED: if (opt_u64(&p, &seed)) return PN_EXIT_USAGE; have_seed = 1; break;
        case O_OUT: out = p.val; break;
        case O_FORMAT: fmts = p.val; break;
        case O_CONFIG: if (unitopt_config(&uo, &p, 1)) return PN_EXIT_USAGE; break;
        case O_STREAM: va.stream = p.val; framed = 1; break;
        case O_REGION: va.region = p.val; break;
        case O_NORMALS: va.normals = p.val; framed = 1; break;
        case O_SCENE: case O_TESS: case O_VIEW: case O_VARIANT: case O_SIZE: case O_ENVMAP: case O_SFILE:
        case O_UP: case O_CAMERA: case O_EYE: case O_AT: case O_FOV: case O_ORTHO: case O_FIT: case O_LIGHT:
        case O_LDIR: case O_MATERIAL:
            if (sceneopt_take(&va.sa, scene_k[k], &p)) return PN_EXIT_USAGE;
            framed = 1;
            break;
        default: if (unitopt_take(&uo, &p, k - O_NFIXED)) return PN_EXIT_USAGE; break;
        }
    }
    int region = uo.unit && !strcmp(uo.unit, "region"), frame = set && !strcmp(set, "frame");
    if (region || frame) {
        if (uo.n) return err_usage("vectors gen: %s: the parameters are the configuration's (--set KEY=V, e.g. "
                                   "--set normal.bits=18), not unit options", region ? "--unit region" : "--set frame");
        if (have_count || have_seed) return err_usage("vectors gen: %s is only for --set random", have_count ? "--count" : "--seed");
        if (!out) return err_usage("vectors gen: missing -o %s", region ? "PREFIX" : "FILE");
    }
    if (region) {
        if (set) return err_usage("vectors gen: --unit region takes no --set %s (its vectors are one region's)", set);
        if (fmts) return err_usage("vectors gen: --unit region takes no --format (its files are $readmemh)");
        return vframe_region(&va, &uo.ca, out);
    }
    if (frame) {
        vec_unit fu;
        if (!uo.unit) return err_usage("vectors gen: missing --unit (%s)", vec_unit_list());
        if (vec_unit_parse(uo.unit, &fu))
            return err_usage("vectors gen: unknown unit '%s' (%s, or region)", uo.unit, vec_unit_list());
        vec_format ff = VEC_FMT_V2;
        if (fmts && vec_format_parse(fmts, &ff))
            return err_usage("vectors gen: unknown --format '%s' (v2, v1 or readmemh)", fmts);
        size_t ol = strlen(out);
        if (ff == VEC_FMT_READMEMH && (ol < 5 || strcmp(out + ol - 4, ".hex")))
            return err_usage("vectors gen: --format readmemh needs -o FILE.hex (FILE.svh is written beside it)");
        return vframe_capture(&va, &uo.ca, fu, ff, out);
    }
    if (framed || va.region)
        return err_usage("vectors gen: --from-scene, --stream, --region and the scene options are for --set frame "
                         "or --unit region");
    vec_params prm;
    if (unitopt_resolve(&uo, &prm)) return PN_EXIT_USAGE;
    vec_set vs;
    vec_format fmt = VEC_FMT_V2;
    char msg[256];
    if (!set) return err_usage("vectors gen: missing --set (corner, random, exhaustive or frame)");
    if (vec_set_parse(set, &vs))
        return err_usage("vectors gen: unknown set '%s' (corner, random, exhaustive or frame)", set);
    if (vs != VEC_RANDOM && (have_count || have_seed))
        return err_usage("vectors gen: %s is only for --set random", have_count ? "--count" : "--seed");
    if (fmts && vec_format_parse(fmts, &fmt))
        return err_usage("vectors gen: unknown --format '%s' (v2, v1 or readmemh)", fmts);
    if (!out) return err_usage("vectors gen: missing -o FILE");
    size_t olen = strlen(out);
    if (fmt == VEC_FMT_READMEMH && (olen < 5 || strcmp(out + olen - 4, ".hex")))
        return err_usage("vectors gen: --format readmemh needs -o FILE.hex (FILE.svh is written beside it)");
    vec_gen *g = malloc(sizeof *g);
    if (!g) return err_usage("vectors gen: out of memory");
    if (vec_gen_init(g, &prm, vs, count, seed, msg, sizeof msg)) {
        free(g);
        return err_usage("vectors gen: %s", msg);
    }
    if (fmt == VEC_FMT_READMEMH && g->count > 0x7fffffff) {
        unsigned long long c = g->count;
        vec_gen_free(g);
        free(g);
        return err_usage("vectors gen: %llu vectors do not fit VEC_COUNT, a Verilog integer", c);
    }
    vec_header_info h = {fmt, prm, vs, g->seed, g->count, ""};
    gen_ctx gc = {g, fmt};
    char svh[AFILE_PATH_MAX + 8];
    int rc = vframe_write(out, &h, gen_write, &gc, svh, sizeof svh);
    uint64_t n = g->count;
    vec_gen_free(g);
    free(g);
    if (rc) return rc;
    vec_params_str(&prm, msg, sizeof msg);
    printf("wrote %s%s%s: %llu %s vectors (%s, set %s)\n", out, svh[0] ? " and " : "", svh, (unsigned long long)n,
           vec_unit_name(prm.unit), msg, vec_set_name(vs));
    return 0;
}

static int verify(int argc, char **argv)
{
    static const opt_def defs[] = {{"errors", 1}, {"ignore", 1}, {"skip", 1}, {0}};
    const char *path = NULL;
    char ignore[1024] = "";
    unsigned long long maxerr = 20;
    vec_verify_opts vo = {20, NULL, NULL};
    optp p;
    opt_init(&p, "vectors verify", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(verify_help, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS:
            if (path) return err_usage("vectors verify: one FILE only ('%s' is extra)", p.val);
            path = p.val;
            break;
        case 0: if (opt_u64(&p, &maxerr)) return PN_EXIT_USAGE; break;
        case 1:
            if (strlen(ignore) + strlen(p.val) + 2 > sizeof ignore)
                return err_usage("vectors verify: --ignore: too many fields");
            snprintf(ignore + strlen(ignore), sizeof ignore - strlen(ignore), "%s%s", ignore[0] ? "," : "", p.val);
            break;
        case 2:
            if (vo.skip) return err_usage("vectors verify: --skip given twice");
            vo.skip = p.val;
            break;
        }
    }
    if (!path) return err_usage("vectors verify: missing FILE (see --help)");
    vo.max_errors = maxerr;
    vo.ignore = ignore[0] ? ignore : NULL;
    if (vec_region_is_map(path)) {
        if (vo.skip) return err_usage("vectors verify: --skip is for unit vectors (a region map has no flags)");
        uint64_t checked, bad;
        int rc = vec_region_verify(path, vo.ignore, maxerr, &checked, &bad);
        if (rc == 2) return rc;
        printf("%s: %llu of %llu defined memory words %s the clocked machine%s%s\n", path,
               (unsigned long long)(rc ? bad : checked), (unsigned long long)checked,
               rc ? "mismatch" : "match", vo.ignore ? ", ignoring " : "", vo.ignore ? vo.ignore : "");
        return rc;
    }
    FILE *fp = fopen(path, "rb");
    if (!fp) return err_usage("cannot read %s: %s", path, strerror(errno));
    vec_verify_result r;
    int rc = vec_verify(fp, path, &vo, &r);
    fclose(fp);
    if (rc == 2) {
        vec_result_free(&r);
        if (r.err_line) return err_usage("%s:%llu: %s", path, (unsigned long long)r.err_line, r.err);
        if (!strncmp(r.err, "--", 2)) return err_usage("vectors verify: %s", r.err);
        return err_usage("%s: %s", path, r.err);
    }
    char ps[400], extra[1200] = "";
    vec_params_str(&r.h.p, ps, sizeof ps);
    if (vo.skip)
        snprintf(extra, sizeof extra, ", %llu skipped (%s = 1)", (unsigned long long)r.skipped, vo.skip);
    if (vo.ignore)
        snprintf(extra + strlen(extra), sizeof extra - strlen(extra), ", ignoring %s", vo.ignore);
    if (r.report) fwrite(r.report, 1, r.report_len, stdout);
    vec_result_free(&r);
    if (rc == 1)
        printf("%s: %llu of %llu vectors mismatch the clocked model (unit %s, %s, set %s%s)\n", path,
               (unsigned long long)r.mismatches, (unsigned long long)r.checked,
               vec_unit_name(r.h.p.unit), ps, vec_set_name(r.h.set), extra);
    else
        printf("%s: %llu vectors match the clocked model (unit %s, %s, set %s%s)\n", path,
               (unsigned long long)r.checked, vec_unit_name(r.h.p.unit), ps, vec_set_name(r.h.set), extra);
    return rc;
}

int cli_vectors(int argc, char **argv)
{
    if (argc < 1) return err_usage("vectors: missing subcommand (gen or verify; see --help)");
    if (!strcmp(argv[0], "gen")) return gen(argc - 1, argv + 1);
    if (!strcmp(argv[0], "verify")) return verify(argc - 1, argv + 1);
    if (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h")) {
        char *a[] = {"--help"};
        gen(1, a);
        fputc('\n', stdout);
        fputs(verify_help, stdout);
        return 0;
    }
    return err_usage("vectors: unknown subcommand '%s' (gen or verify)", argv[0]);
}
