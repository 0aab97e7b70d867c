/* fuzz.c — the shared part of the fuzz targets (fuzz.h). */
#define _GNU_SOURCE
#include "fuzz.h"
#include "util/err.h"
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

static int memfd = -1;
static char fdpath[64];

const char *fz_path(const uint8_t *data, size_t size)
{
    if (memfd < 0) {
        memfd = memfd_create("pnsim-fuzz", 0);
        if (memfd < 0) fz_fail("memfd_create failed");
        snprintf(fdpath, sizeof fdpath, "/proc/self/fd/%d", memfd);
    }
    if (ftruncate(memfd, 0) || (size && pwrite(memfd, data, size, 0) != (ssize_t)size)) fz_fail("cannot write the input");
    return fdpath;
}

FILE *fz_file(const uint8_t *data, size_t size)
{
    FILE *f = fopen(fz_path(data, size), "r");
    if (!f) fz_fail("cannot open the input");
    return f;
}

const char *fz_str(const uint8_t *data, size_t size)
{
    static char *s;
    static size_t cap;
    if (size + 1 > cap) {
        free(s);
        cap = size + 1;
        if (!(s = malloc(cap))) fz_fail("out of memory");
    }
    memcpy(s, data, size);
    s[size] = 0;
    return s;
}

/* stderr is swapped for a memory stream; the sanitizers' reports go to
 * file descriptor 2 directly and are not caught. */
static FILE *saved, *mem;
static char *membuf;
static size_t memlen;

void fz_begin(void)
{
    if (!saved) saved = stderr;
    free(membuf);
    membuf = NULL;
    if (!(mem = open_memstream(&membuf, &memlen))) fz_fail("open_memstream failed");
    stderr = mem;
}

const char *fz_end(void)
{
    stderr = saved;
    fclose(mem);
    return membuf ? membuf : "";
}

void fz_fail(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("fuzz: ", saved ? saved : stderr);
    vfprintf(saved ? saved : stderr, fmt, ap);
    fputc('\n', saved ? saved : stderr);
    va_end(ap);
    abort();
}

void fz_contract(int rc, const char *msg, const char *what)
{
    size_t n = strlen(msg);
    if (rc == 0) {
        if (n) fz_fail("%s: accepted, yet a message: %s", what, msg);
        return;
    }
    if (rc != 2) fz_fail("%s: status %d (wanted 0 or 2)", what, rc);
    if (strncmp(msg, "pnsim: ", 7) || n < 9 || msg[n - 1] != '\n' || memchr(msg, '\n', n - 1))
        fz_fail("%s: refused, but not with one 'pnsim: ' line: [%s]", what, msg);
    char esc[64];
    if (err_escape(esc, sizeof esc, msg, n - 1) != n - 1) /* escaping lengthens it */
        fz_fail("%s: the message holds a raw byte a terminal acts on: [%s]", what, msg);
}
