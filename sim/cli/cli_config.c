/* pnsim config — print the machine configuration (defaults, or resolved
 * from --config and --set), refusing exactly what render refuses. */
#include "cli/cli.h"
#include "config/autokey.h"
#include "config/config.h"
#include "render/render.h"
#include "util/err.h"
#include "util/opt.h"
#include <stdio.h>

static const char usage[] =
    "usage: pnsim config [--defaults] [--config FILE] [--set section.key=value]... [--json]\n"
    "  Prints the machine configuration as INI (with each key's meaning and\n"
    "  range, and the constraints between keys); --defaults ignores\n"
    "  --config/--set; --json prints JSON instead.  Files apply first, in\n"
    "  order, then every --set; a configuration render would refuse is\n"
    "  refused here with the same message (exit 2).\n";

int cli_config(int argc, char **argv)
{
    static const opt_def defs[] = {{"defaults", 0}, {"config", 1}, {"set", 1}, {"json", 0}, {0}};
    pn_config c;
    config_args ca = {0};
    int defaults = 0, json = 0;
    optp p;
    opt_init(&p, "config", argc, argv);
    for (int k; (k = opt_next(&p, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(usage, stdout); return 0;
        case OPT_ERR: return PN_EXIT_USAGE;
        case OPT_POS: return err_usage("config: unexpected argument '%s'", p.val);
        case 0: defaults = 1; break;
        case 1: case 2:
            if (config_arg(&ca, &p, k == 1)) return PN_EXIT_USAGE;
            break;
        case 3: json = 1; break;
        }
    }
    char msg[1100];
    if (defaults) config_defaults(&c);
    else if (config_resolve(&c, &ca) || autokey_resolve(&c)) return PN_EXIT_USAGE;
    else if (render_check(&c, msg, sizeof msg)) return err_usage("%s", msg);
    if (json) {
        config_write_json(stdout, &c, "");
        putchar('\n');
    } else {
        printf("# pnsim machine configuration%s\n", defaults ? " (built-in defaults)" : "");
        config_write_ini(stdout, &c, 1);
    }
    return 0;
}
