/* bpt.c — BPT reader (format in bpt.h). */
#include "geom/bpt.h"
#include "util/err.h"
#include "geom/bezier.h"
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct rd {
    FILE *f;
    const char *name;
    char buf[BPT_MAX_LINE + 1];
    long line;        /* number of the line in buf */
    int err;          /* errno of a read error, else 0 */
    int why;          /* a line no field is read from: LONG_LINE, NUL_BYTE, else 0 */
} rd;

enum { LONG_LINE = 1, NUL_BYTE };

/* Next non-blank line (CR and LF stripped) or NULL at end of file, or
 * NULL with r->why set: a line longer than BPT_MAX_LINE (read no
 * further, so a line cannot ask for memory) or holding a NUL byte. */
static char *next_line(rd *r)
{
    for (;;) {
        size_t len = 0;
        int c, nul = 0;
        errno = 0;
        r->line++;
        while ((c = getc(r->f)) != EOF && c != '\n') {
            if (len == BPT_MAX_LINE) { r->why = LONG_LINE; return NULL; }
            nul |= c == 0;
            r->buf[len++] = (char)c;
        }
        if (c == EOF && ferror(r->f)) { r->err = errno ? errno : EIO; return NULL; }
        if (c == EOF && len == 0) return NULL;
        if (nul) { r->why = NUL_BYTE; return NULL; }
        while (len > 0 && r->buf[len - 1] == '\r') len--;
        r->buf[len] = 0;
        char *s = r->buf;
        while (*s == ' ' || *s == '\t') s++;
        if (*s) return s;
    }
}

/* The offending text for a message, shortened. */
static const char *shown(const char *s, char *tmp, size_t n)
{
    size_t l = strlen(s);
    if (l < n) return s;
    memcpy(tmp, s, n - 4);
    strcpy(tmp + n - 4, "...");
    return tmp;
}

static int bad(rd *r, const char *what, const char *got)
{
    char tmp[48];
    if (r->err) return err_usage("cannot read %s: %s", r->name, strerror(r->err));
    if (r->why == LONG_LINE) return err_usage("%s:%ld: line longer than %d bytes", r->name, r->line, BPT_MAX_LINE);
    if (r->why) return err_usage("%s:%ld: NUL byte in the line", r->name, r->line);
    if (!got) return err_usage("%s:%ld: expected %s, got end of file", r->name, r->line, what);
    return err_usage("%s:%ld: expected %s, got '%s'", r->name, r->line, what, shown(got, tmp, sizeof tmp));
}

/* Parse exactly cnt whitespace-separated tokens of s. */
static int parse_longs(const char *s, int cnt, long *out)
{
    for (int i = 0; i < cnt; i++) {
        while (*s == ' ' || *s == '\t') s++;
        if (!(*s == '-' || *s == '+' || (*s >= '0' && *s <= '9'))) return -1;
        char *e;
        errno = 0;
        long x = strtol(s, &e, 10);
        if (e == s || errno || (*e && *e != ' ' && *e != '\t')) return -1;
        out[i] = x;
        s = e;
    }
    while (*s == ' ' || *s == '\t') s++;
    return *s ? -1 : 0;
}

static int parse_doubles(const char *s, int cnt, double *out)
{
    for (int i = 0; i < cnt; i++) {
        while (*s == ' ' || *s == '\t') s++;
        char *e;
        errno = 0;
        double x = strtod(s, &e);
        if (e == s || (*e && *e != ' ' && *e != '\t') || !isfinite(x) || (errno == ERANGE && fabs(x) > 1)) return -1;
        out[i] = x;
        s = e;
    }
    while (*s == ' ' || *s == '\t') s++;
    return *s ? -1 : 0;
}

void bpt_patch_from_pts(int du, int dv, const double (*pts)[3], bezier_patch *out)
{
    memset(out, 0, sizeof *out);
    out->du = du;
    out->dv = dv;
    for (int k = 0; k < (du + 1) * (dv + 1); k++) {
        int i = k % (du + 1), j = k / (du + 1);
        memcpy(out->cp[i * (dv + 1) + j], pts[k], sizeof(double[3]));
    }
}

int bpt_read_stream(FILE *f, const char *name, bezier_patch **out, int *n)
{
    rd r = {.f = f, .name = name};
    bezier_patch *pp = NULL;
    int rc = 0;
    char what[128];
    *out = NULL;
    *n = 0;
    char *s = next_line(&r);
    long cnt;
    if (!s || parse_longs(s, 1, &cnt) || cnt < 1 || cnt > BPT_MAX_PATCHES) {
        snprintf(what, sizeof what, "the patch count (an integer 1..%d)", BPT_MAX_PATCHES);
        rc = bad(&r, what, s);
        goto done;
    }
    /* Grow as patches arrive: the count alone must not allocate much. */
    long cap = 0;
    for (long p = 0; p < cnt; p++) {
        if (p == cap) {
            long nc = cap ? 2 * cap : 64;
            if (nc > cnt) nc = cnt;
            bezier_patch *np = realloc(pp, (size_t)nc * sizeof *pp);
            if (!np) { rc = err_usage("%s: out of memory for %ld patches", name, nc); goto done; }
            pp = np;
            cap = nc;
        }
        long d[2];
        s = next_line(&r);
        if (!s || parse_longs(s, 2, d) || d[0] < 1 || d[0] > BEZIER_MAXDEG || d[1] < 1 || d[1] > BEZIER_MAXDEG) {
            snprintf(what, sizeof what, "the degrees 'du dv' of patch %ld of %ld (integers 1..%d)", p + 1, cnt,
                     BEZIER_MAXDEG);
            rc = bad(&r, what, s);
            goto done;
        }
        int np = (int)((d[0] + 1) * (d[1] + 1));
        double pts[64][3];
        for (int k = 0; k < np; k++) {
            s = next_line(&r);
            if (!s || parse_doubles(s, 3, pts[k])) {
                snprintf(what, sizeof what, "control point %d of %d of patch %ld ('x y z', finite numbers)", k + 1,
                         np, p + 1);
                rc = bad(&r, what, s);
                goto done;
            }
        }
        bpt_patch_from_pts((int)d[0], (int)d[1], (const double (*)[3])pts, &pp[p]);
    }
    s = next_line(&r);
    if (s || r.why) {
        snprintf(what, sizeof what, "end of file after %ld patches", cnt);
        rc = bad(&r, what, s);
        goto done;
    }
    if (r.err) { rc = err_usage("cannot read %s: %s", name, strerror(r.err)); goto done; }
    *out = pp;
    *n = (int)cnt;
    pp = NULL;
done:
    free(pp);
    return rc;
}

int bpt_read(const char *path, bezier_patch **out, int *n)
{
    *out = NULL;
    *n = 0;
    FILE *f = fopen(path, "r");
    if (!f) return err_usage("cannot read %s: %s", path, strerror(errno));
    int rc = bpt_read_stream(f, path, out, n);
    fclose(f);
    return rc;
}
