/* pnsim machine — the machine alone on a command-stream file. */
#include "cli/cli.h"
#include "cli/frameout.h"
#include "render/render.h"
#include "stream/pnc.h"
#include "util/err.h"
#include "util/opt.h"
#include "util/par.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char help[] =
    "usage: pnsim machine FILE.pnc -o FILE.png [--exr F.exr] [--stats F.txt] [--clocked] [--threads N]\n"
    "\n"
    "Runs the modelled machine on a command-stream file that pnsim render\n"
    "--dump-stream wrote (docs/stream.md) and nothing else: no scene, no\n"
    "setup.  The file carries the machine configuration the stream was made\n"
    "for (its register widths shape every command), so there is no --config\n"
    "or --set; the images, EXR channels and stats lines are those of the\n"
    "render that wrote the file.\n"
    "\n"
    "  -o FILE.png         8-bit RGB frame (required)\n"
    "  --exr FILE.exr      float channels R G B A N.X N.Y N.Z patch\n"
    "  --stats FILE        stats.txt lines and the configuration; FILE.json too\n"
    "  --clocked           every unit cycle by cycle (same bits and cycles)\n"
    "  --threads N         host threads (the outputs do not depend on N)\n"
    "\n"
    "exit status: 0 written, 2 bad usage or a file the machine refuses (the\n"
    "file word at fault is named)\n";

static void mode_label(const setup_opts *so, char *b, size_t n)
{
    if (so->mode == SETUP_POLY) snprintf(b, n, "poly:%d", so->degree);
    else snprintf(b, n, "%s", so->mode == SETUP_EXACT ? "exact" : "linear");
}

int cli_machine(int argc, char **argv)
{
    enum { O_O, O_EXR, O_STATS, O_CLOCKED, O_THREADS };
    static const opt_def defs[] = {{"o", 1}, {"exr", 1}, {"stats", 1}, {"clocked", 0}, {"threads", 1}, {0, 0}};
    frameout out = {0};
    const char *path = NULL;
    long threads = 0;
    int clocked = 0;
    optp p;
    opt_init(&p, "machine", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(help, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS:
            if (path) return err_usage("machine: one FILE.pnc only ('%s' is extra)", p.val);
            path = p.val;
            break;
        case O_O: out.path[FO_PNG] = p.val; break;
        case O_EXR: out.path[FO_EXR] = p.val; break;
        case O_STATS: out.path[FO_STATS] = p.val; break;
        case O_CLOCKED: clocked = 1; break;
        case O_THREADS: if (opt_long(&p, 1, 64, &threads)) return PN_EXIT_USAGE; break;
        }
    }
    if (!path) return err_usage("machine: missing FILE.pnc (see --help)");
    if (!out.path[FO_PNG]) return err_usage("machine: -o FILE.png is required (see --help)");
    if (!opt_has_suffix(out.path[FO_PNG], ".png")) return err_usage("machine: -o: '%s' does not end in .png", out.path[FO_PNG]);
    if (out.path[FO_EXR] && !opt_has_suffix(out.path[FO_EXR], ".exr"))
        return err_usage("machine: --exr: '%s' does not end in .exr", out.path[FO_EXR]);
    pnc_file f;
    if (pnc_read(path, &f)) return PN_EXIT_USAGE;
    char msg[1200], where[1400];
    if (render_check(&f.cfg, msg, sizeof msg)) {
        pnc_free(&f);
        return err_usage("%s: CONFIG section: %s", path, msg);
    }
    if (frameout_claim(&out)) { pnc_free(&f); return PN_EXIT_USAGE; }
    render_result r = {0};
    if (!threads) threads = par_default_threads();
    int rc = 0;
    if (render_machine(&f.cfg, &f.cb, clocked, (int)threads, NULL, &r, msg, sizeof msg)) {
        pnc_where(&f, msg, where, sizeof where);
        rc = err_usage("%s: %s", path, where);
    }
    if (!rc) {
        char label[16];
        r.ss = f.host.ss;
        mode_label(&f.host.so, label, sizeof label);
        frameout_summary(&r, &f.cfg, label);
        rc = frameout_images(&out, &r, NULL);
    }
    if (!rc && out.tmp[FO_STATS]) {
        stats st = {0};
        render_id id = pnc_host_id(&f.host);
        char *cmdline = opt_cmdline("machine", argc, argv);
        frameout_stats(&st, &r, &f.cfg, &f.host.so, &id, NULL, cmdline);
        rc = stats_write(out.tmp[FO_STATS], out.tmp[FO_JSON], &st, &f.cfg);
        stats_free(&st);
        free(cmdline);
    }
    rc = outset_finish(&out.os, rc);
    if (!rc) frameout_wrote(&out);
    render_result_free(&r);
    pnc_free(&f);
    return rc;
}
