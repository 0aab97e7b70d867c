/* vgpio — creates and inspects the virtual GPIO chip of the tests
 * (vgpio.h).  The device on it is wired by its own pin map, so a test
 * can miswire it, and can break it with the fault options. */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "util/opt.h"
#include "vgpio.h"
#include "vgpio_bridge.h"

static const char usage[] =
    "usage: vgpio init STATE --like FILE.vec --pins MAP [--lines N] [--chip N] [--label L]\n"
    "                  [--stuck0 OFF] [--stuck1 OFF] [--slow N] [--never-done] [--bridge BASE]\n"
    "       vgpio stats STATE\n"
    "init writes a virtual chip gpiochipN (default 0, 64 lines, label pnsim-vgpio)\n"
    "with the unit of FILE.vec (its header: unit and parameters) behind the\n"
    "protocol adapter, wired as MAP; run programs with\n"
    "LD_PRELOAD=libvgpio.so PNSIM_VGPIO=STATE to see it.  Faults: a line stuck at\n"
    "0 or 1 (repeatable), DONE N clocks late, DONE never.  --bridge BASE: the\n"
    "device is Verilog in Icarus instead (tests/hdl/tb_hil.v), through the pipes\n"
    "BASE.in and BASE.out; BASE.vh gets the testbench's parameters.\n"
    "stats prints the request, release and reclaim counts and the lines in use.\n";

static int die(const char *fmt, const char *a)
{
    fprintf(stderr, "vgpio: ");
    fprintf(stderr, fmt, a);
    fputc('\n', stderr);
    return 2;
}

static int init(int argc, char **argv)
{
    static const opt_def defs[] = {{"like", 1}, {"pins", 1}, {"lines", 1}, {"chip", 1}, {"label", 1},
                                   {"stuck0", 1}, {"stuck1", 1}, {"slow", 1}, {"never-done", 0}, {"bridge", 1}, {0}};
    enum { O_LIKE, O_PINS, O_LINES, O_CHIP, O_LABEL, O_STUCK0, O_STUCK1, O_SLOW, O_NEVER, O_BRIDGE };
    const char *state = NULL, *pins = NULL, *like = NULL, *label = "pnsim-vgpio", *bridge = NULL;
    long lines = 64, chip = 0, slow = 0, v;
    int never = 0, nstuck = 0, stuck_off[16], stuck_val[16];
    optp o;
    opt_init(&o, "vgpio init", argc, argv);
    for (int k; (k = opt_next(&o, defs)) != OPT_END;) {
        switch (k) {
        case OPT_HELP: fputs(usage, stdout); return 0;
        case OPT_ERR: return 2;
        case OPT_POS: state = o.val; break;
        case O_LIKE: like = o.val; break;
        case O_PINS: pins = o.val; break;
        case O_LINES: if (opt_long(&o, 1, VGPIO_MAX_LINES, &lines)) return 2; break;
        case O_CHIP: if (opt_long(&o, 0, 999, &chip)) return 2; break;
        case O_LABEL: label = o.val; break;
        case O_STUCK0: case O_STUCK1:
            if (nstuck == 16 || opt_long(&o, 0, VGPIO_MAX_LINES - 1, &v)) return 2;
            stuck_off[nstuck] = (int)v;
            stuck_val[nstuck++] = k == O_STUCK1;
            break;
        case O_SLOW: if (opt_long(&o, 0, 1000, &slow)) return 2; break;
        case O_NEVER: never = 1; break;
        case O_BRIDGE: bridge = o.val; break;
        }
    }
    if (!state || !pins || !like) return die("%s", "init needs STATE, --like and --pins");
    char msg[512];
    FILE *vf = fopen(like, "rb");
    if (!vf) return die("cannot read %s", like);
    vec_reader *rd = vec_reader_open(vf, like, msg, sizeof msg);
    if (!rd) { fclose(vf); return die("%s", msg); }
    vec_params p = vec_reader_header(rd, NULL)->p;
    static vec_layout vl;
    vl = *vec_reader_layout(rd);
    vec_reader_close(rd);
    fclose(vf);
    hil_pins m;
    if (hil_pins_load(&m, pins, msg, sizeof msg)) return die("%s", msg);
    if (hil_pins_check_chip(&m, "the virtual chip", (int)lines, msg, sizeof msg)) return die("%s", msg);
    hil_fieldset fin, fout;
    if (hil_fields_of(&vl, &fin, &fout, msg, sizeof msg) ||
        hil_pins_check_fields(&m, &fin, &fout, vec_unit_name(p.unit), msg, sizeof msg))
        return die("%s", msg);
    vgpio_state *s = calloc(1, sizeof *s);
    if (!s) return die("%s", "out of memory");
    s->magic = VGPIO_MAGIC;
    s->version = VGPIO_VERSION;
    s->size = sizeof *s;
    s->chip_num = (int)chip;
    s->nlines = (int)lines;
    snprintf(s->label, sizeof s->label, "%s", label);
    memset(s->stuck, -1, sizeof s->stuck);
    for (int i = 0; i < nstuck; i++) s->stuck[stuck_off[i]] = (int8_t)stuck_val[i];
    if (hil_dev_init(&s->dev, &p, &vl, &m, (int)slow, never, msg, sizeof msg)) { free(s); return die("%s", msg); }
    if (bridge) {
        if (strlen(bridge) + 5 > sizeof s->bridge) { free(s); return die("--bridge %s: path too long", bridge); }
        if (slow || never) { free(s); return die("%s", "--bridge: the Verilog device has no --slow or --never-done"); }
        if (vgpio_bridge_init(bridge, &s->dev, vec_unit_name(p.unit), msg, sizeof msg)) { free(s); return die("%s", msg); }
        snprintf(s->bridge, sizeof s->bridge, "%s", bridge);
    }
    for (int i = 0; i < m.npin; i++) {
        const hil_pin *pn = &m.pin[i];
        hil_pin_sig(&m, pn, s->line[pn->off].name, sizeof s->line[0].name);
    }
    hil_dev_drive(&s->dev, s->lv, s->nlines);
    for (int i = 0; i < s->nlines; i++)
        if (s->stuck[i] >= 0) s->lv[i] = (uint8_t)s->stuck[i];
    char tmp[4200], logp[4200];
    snprintf(tmp, sizeof tmp, "%s.tmp", state);
    snprintf(logp, sizeof logp, "%s.log", state);
    FILE *f = fopen(tmp, "wb");
    int bad = !f || fwrite(s, sizeof *s, 1, f) != 1;
    if (f && fclose(f)) bad = 1;
    free(s);
    if (bad || rename(tmp, state)) { unlink(tmp); return die("cannot write %s", state); }
    unlink(logp);
    return 0;
}

static int stats(const char *state)
{
    FILE *f = fopen(state, "rb");
    if (!f) return die("cannot read %s", state);
    vgpio_state *s = malloc(sizeof *s);
    int ok = s && fread(s, sizeof *s, 1, f) == 1 && s->magic == VGPIO_MAGIC && s->size == sizeof *s;
    fclose(f);
    if (!ok) { free(s); return die("%s is not a vgpio state file", state); }
    int used = 0;
    for (int i = 0; i < s->nlines; i++) used += s->line[i].used && (kill(s->line[i].pid, 0) == 0 || errno == EPERM);
    printf("requests %llu\nreleases %llu\nreclaims %llu\nsets %llu\ngets %llu\nedges %llu\nused %d\n",
           (unsigned long long)s->requests, (unsigned long long)s->releases, (unsigned long long)s->reclaims,
           (unsigned long long)s->sets, (unsigned long long)s->gets, (unsigned long long)s->dev.edges, used);
    free(s);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "init")) return init(argc - 2, argv + 2);
    if (argc == 3 && !strcmp(argv[1], "stats")) return stats(argv[2]);
    fputs(usage, argc >= 2 && !strcmp(argv[1], "--help") ? stdout : stderr);
    return argc >= 2 && !strcmp(argv[1], "--help") ? 0 : 2;
}
