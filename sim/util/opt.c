#include "util/opt.h"
#include "util/err.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

void opt_init(optp *p, const char *cmd, int argc, char **argv)
{
    p->cmd = cmd; p->argc = argc; p->argv = argv; p->i = 0;
    p->val = NULL; p->name = NULL;
}

int opt_next(optp *p, const opt_def *defs)
{
    static char namebuf[128];
    if (p->i >= p->argc) return OPT_END;
    const char *a = p->argv[p->i++];
    if (a[0] != '-' || a[1] == 0) { p->val = a; p->name = NULL; return OPT_POS; }
    const char *n = a + 1 + (a[1] == '-');
    const char *eq = strchr(n, '=');
    size_t len = eq ? (size_t)(eq - n) : strlen(n);
    if (len >= sizeof namebuf) len = sizeof namebuf - 1;
    memcpy(namebuf, n, len); namebuf[len] = 0;
    p->name = namebuf;
    if (!strcmp(namebuf, "help") || !strcmp(namebuf, "h")) return OPT_HELP;
    for (int k = 0; defs[k].name; k++) {
        if (strcmp(defs[k].name, namebuf)) continue;
        if (!defs[k].has_arg) {
            if (eq) { err_msg("%s: option --%s takes no value", p->cmd, namebuf); return OPT_ERR; }
            p->val = NULL;
        } else if (eq) {
            p->val = eq + 1;
        } else if (p->i < p->argc) {
            p->val = p->argv[p->i++];
        } else {
            err_msg("%s: option %s needs a value", p->cmd, a);
            return OPT_ERR;
        }
        return k;
    }
    err_msg("%s: unknown option %s (see --help)", p->cmd, a);
    return OPT_ERR;
}

int opt_parse_long(const char *s, long *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 0);
    if (!*s || *end || errno) return -1;
    *out = v;
    return 0;
}

int opt_long(const optp *p, long lo, long hi, long *out)
{
    long v;
    if (opt_parse_long(p->val, &v) || v < lo || v > hi) {
        err_msg("%s: --%s: '%s' is not an integer in %ld..%ld", p->cmd, p->name, p->val, lo, hi);
        return -1;
    }
    *out = v;
    return 0;
}

int opt_u64(const optp *p, unsigned long long *out)
{
    char *end;
    errno = 0;
    unsigned long long v = strtoull(p->val, &end, 0);
    if (!*p->val || *end || errno || p->val[0] == '-') {
        err_msg("%s: --%s: '%s' is not an unsigned 64-bit integer", p->cmd, p->name, p->val);
        return -1;
    }
    *out = v;
    return 0;
}

int opt_double(const optp *p, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(p->val, &end);
    if (!*p->val || *end || errno || !isfinite(v) || v < lo || v > hi) {
        err_msg("%s: --%s: '%s' is not a number in %g..%g", p->cmd, p->name, p->val, lo, hi);
        return -1;
    }
    *out = v;
    return 0;
}

int opt_size(const optp *p, int maxdim, int *w, int *h)
{
    int a, b, n = 0;
    if (sscanf(p->val, "%dx%d%n", &a, &b, &n) != 2 || p->val[n] || a < 1 || b < 1 ||
        a > maxdim || b > maxdim) {
        err_msg("%s: --%s: '%s' is not a size WxH with 1 <= W,H <= %d", p->cmd, p->name, p->val, maxdim);
        return -1;
    }
    *w = a; *h = b;
    return 0;
}

int opt_has_suffix(const char *s, const char *suf)
{
    size_t n = strlen(s), m = strlen(suf);
    return n > m && !strcasecmp(s + n - m, suf);
}

char *opt_cmdline(const char *cmd, int argc, char **argv)
{
    size_t n = strlen(cmd) + 8;
    for (int i = 0; i < argc; i++) n += 4 * strlen(argv[i]) + 3;
    char *s = malloc(n), *o = s;
    if (!s) return NULL;
    o += sprintf(o, "pnsim %s", cmd);
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        int plain = *a != 0;
        for (const char *c = a; *c; c++)
            plain &= (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') ||
                     strchr("-_.,:/=+@%", *c) != NULL;
        *o++ = ' ';
        if (plain) { o += sprintf(o, "%s", a); continue; }
        /* single quotes; a quote inside becomes '\'' */
        *o++ = '\'';
        for (const char *c = a; *c; c++) {
            if (*c == '\'') { memcpy(o, "'\\''", 4); o += 4; }
            else *o++ = *c;
        }
        *o++ = '\'';
        *o = 0;
    }
    return s;
}
