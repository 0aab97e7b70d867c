/* vgpio_bridge.c — the virtual chip's device in Icarus (vgpio_bridge.h). */
#include "vgpio_bridge.h"
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int vgpio_bridge_init(const char *base, const hil_dev *d, const char *unit, char *msg, size_t n)
{
    const hil_pins *m = &d->pins;
    const vec_params *p = &d->p;
    if (m->nflag > 1 || (m->nflag == 1 && (p->unit != VEC_DIV || strcmp(m->flag_name[0], "dz")))) {
        snprintf(msg, n, "the Verilog top has one flag line, div's dz");
        return -1;
    }
    char path[4200];
    for (int k = 0; k < 2; k++) {
        snprintf(path, sizeof path, "%s.%s", base, k ? "out" : "in");
        unlink(path);
        if (mkfifo(path, 0600)) { snprintf(msg, n, "cannot make %s: %s", path, strerror(errno)); return -1; }
    }
    snprintf(path, sizeof path, "%s.vh", base);
    FILE *f = fopen(path, "w");
    if (!f) { snprintf(msg, n, "cannot write %s: %s", path, strerror(errno)); return -1; }
    fprintf(f, "// written by vgpio init --bridge: the device behind the virtual chip\n"
               "localparam BR_UNIT = \"%s\";\n"
               "localparam integer BR_WIDTH = %d, BR_FRAC = %d, BR_RADIX = %d, BR_SIGNED = %d;\n"
               "localparam integer BR_DIN_SERIAL = %d, BR_DOUT_SERIAL = %d, BR_DZ_LINE = %d;\n"
               "localparam integer BR_DIN_W = %d, BR_DOUT_W = %d;\n",
            unit, p->v[VEC_P_WIDTH], p->unit == VEC_DIV ? p->v[VEC_P_FRAC] : 0,
            p->v[VEC_P_RADIX], p->unit == VEC_MUL ? p->v[VEC_P_SIGNED] : 0, m->din_serial, m->dout_serial,
            m->nflag, m->ndin, m->ndout);
    if (fclose(f)) { snprintf(msg, n, "cannot write %s", path); return -1; }
    return 0;
}

static int in_fd = -1;
static FILE *out_fp;

static void fail(const char *what)
{
    fprintf(stderr, "vgpio: bridge: %s\n", what);
    _exit(3);
}

/* A signal's level as the device sees it, and back. */
static int sig(const hil_dev *d, int s, int off, const uint8_t *lv, int nl)
{
    if (off < 0 || off >= nl) return 0;
    return lv[off] ^ (int)((d->pins.active_low >> s) & 1);
}

static void put(const hil_dev *d, int s, int off, char c, uint8_t *lv, int nl)
{
    if (off >= 0 && off < nl) lv[off] = (uint8_t)(((c == '1') ^ (int)((d->pins.active_low >> s) & 1)) & 1);
}

void vgpio_bridge_update(vgpio_state *s)
{
    hil_dev *d = &s->dev;
    const hil_pins *m = &d->pins;
    if (in_fd < 0) {
        char path[300];
        snprintf(path, sizeof path, "%s.in", s->bridge);
        if ((in_fd = open(path, O_WRONLY | O_CLOEXEC)) < 0) fail("cannot open the pipe to the simulator");
        snprintf(path, sizeof path, "%s.out", s->bridge);
        int fd = open(path, O_RDONLY | O_CLOEXEC);
        if (fd < 0 || !(out_fp = fdopen(fd, "r"))) fail("cannot open the pipe from the simulator");
    }
    char buf[2 * HIL_MAX_BUS + 16];
    int k = 0;
    int clk = sig(d, HIL_CLK, m->line[HIL_CLK], s->lv, s->nlines);
    static const int ctl[] = {HIL_CLK, HIL_RST, HIL_START, HIL_LOAD};
    for (int i = 0; i < 4; i++) buf[k++] = (char)('0' + sig(d, ctl[i], m->line[ctl[i]], s->lv, s->nlines));
    buf[k++] = ' ';
    for (int i = m->ndin - 1; i >= 0; i--) buf[k++] = (char)('0' + sig(d, HIL_DIN, m->din[i], s->lv, s->nlines));
    buf[k++] = '\n';
    for (int off = 0; off < k;) {
        ssize_t w = write(in_fd, buf + off, (size_t)(k - off));
        if (w <= 0) fail("the simulator closed its pipe");
        off += (int)w;
    }
    int rose = clk && !d->clk_prev;
    d->clk_prev = clk;
    if (!rose) return;   /* the device's outputs are registers: they change only at an edge */
    d->edges++;
    if (!fgets(buf, sizeof buf, out_fp)) fail("the simulator closed its pipe");
    /* "D DOUT F" */
    if ((int)strlen(buf) < m->ndout + 5 || buf[1] != ' ' || buf[2 + m->ndout] != ' ')
        fail("a reply that is not \"DONE DOUT FLAG\"");
    put(d, HIL_DONE, m->line[HIL_DONE], buf[0], s->lv, s->nlines);
    for (int i = 0; i < m->ndout; i++) put(d, HIL_DOUT, m->dout[i], buf[2 + m->ndout - 1 - i], s->lv, s->nlines);
    if (m->nflag) put(d, HIL_FLAG0, m->flag[0], buf[3 + m->ndout], s->lv, s->nlines);
}
