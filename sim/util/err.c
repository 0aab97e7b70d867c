#include "util/err.h"
#include <stdarg.h>
#include <stdio.h>

/* A thread's capture buffer (err_capture), or NULL: stderr. */
static _Thread_local char *cap;
static _Thread_local size_t capn;

void err_capture(char *buf, size_t n)
{
    cap = buf;
    capn = n;
    if (buf && n) buf[0] = 0;
}

static void vmsg(const char *fmt, va_list ap)
{
    if (cap) { /* the first message is the cause; later ones are consequences */
        if (!cap[0]) vsnprintf(cap, capn, fmt, ap);
        return;
    }
    fputs("pnsim: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

int err_usage(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vmsg(fmt, ap);
    va_end(ap);
    return PN_EXIT_USAGE;
}

void err_msg(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vmsg(fmt, ap);
    va_end(ap);
}
