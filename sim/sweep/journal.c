#include "sweep/journal.h"
#include "sweep/rows.h"
#include "util/err.h"
#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#define MAGIC "# pnsim sweep journal 1 "

static uint32_t fnv32(const char *s, size_t n)
{
    uint32_t h = 2166136261u;
    for (size_t i = 0; i < n; i++) h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h;
}

static int keep(journal *j, long long row, const char *line, size_t len)
{
    char **nl = realloc(j->line, sizeof *nl * (size_t)(j->n + 1));
    long long *nr = nl ? realloc(j->row, sizeof *nr * (size_t)(j->n + 1)) : NULL;
    if (nl) j->line = nl;
    if (nr) j->row = nr;
    if (!nl || !nr || !(j->line[j->n] = strndup(line, len))) return err_usage("out of memory");
    j->row[j->n++] = row;
    return 0;
}

void journal_init(journal *j)
{
    memset(j, 0, sizeof *j);
    j->fd = -1;
}

static int hexval(char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1; }

long long journal_parse(journal *j, const char *buf, size_t len, const char *id)
{
    size_t m = strlen(MAGIC), il = strlen(id), p = m + il + 1;
    if (len == 0) return 0;
    const char *nl = memchr(buf, '\n', len);
    if (!nl) return 0; /* a header cut short: start again */
    if ((size_t)(nl - buf) != m + il || memcmp(buf, MAGIC, m) || memcmp(buf + m, id, il)) {
        err_msg("%s belongs to a different sweep (another grid, configuration, scene or "
                "version); remove it or run with --restart", j->path[0] ? j->path : "the journal");
        return -1;
    }
    while (p + 9 < len) {
        uint32_t check = 0;
        int k = 0;
        for (; k < 8; k++) {
            int h = hexval(buf[p + (size_t)k]);
            if (h < 0) break;
            check = check << 4 | (uint32_t)h;
        }
        if (k < 8 || buf[p + 8] != ' ') break;
        const char *csv = buf + p + 9;
        long long clen = rows_record_len(csv, len - p - 9);
        if (clen <= 0 || fnv32(csv, (size_t)clen) != check) break; /* cut short or torn */
        long long row = 0;
        size_t d = 0;
        for (; d < (size_t)clen && csv[d] >= '0' && csv[d] <= '9' && d < 18; d++) row = row * 10 + (csv[d] - '0');
        if (d == 0 || csv[d] != ',') break;
        if (keep(j, row, csv, (size_t)clen)) return -1;
        p += 9 + (size_t)clen;
    }
    return (long long)p;
}

int journal_open(journal *j, const char *path, const char *id)
{
    journal_init(j);
    snprintf(j->path, sizeof j->path, "%s", path);
    j->fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (j->fd < 0) return err_usage("cannot write %s: %s", path, strerror(errno));
    if (flock(j->fd, LOCK_EX | LOCK_NB)) {
        close(j->fd);
        return err_usage("%s is in use by another sweep", path);
    }
    struct stat sb;
    char *buf = NULL;
    long long good = -1;
    if (fstat(j->fd, &sb) || !(buf = malloc((size_t)sb.st_size + 1)) ||
        pread(j->fd, buf, (size_t)sb.st_size, 0) != sb.st_size)
        err_msg("cannot read %s: %s", path, strerror(errno ? errno : EIO));
    else
        good = journal_parse(j, buf, (size_t)sb.st_size, id);
    free(buf);
    if (good < 0) {
        journal_close(j, 0);
        return PN_EXIT_USAGE;
    }
    /* cut off a torn tail; a new journal gets its header */
    if (ftruncate(j->fd, good) || lseek(j->fd, 0, SEEK_END) < 0) {
        journal_close(j, 0);
        return err_usage("cannot write %s: %s", path, strerror(errno));
    }
    if (good == 0) {
        char head[256];
        int n = snprintf(head, sizeof head, MAGIC "%s\n", id);
        if (write(j->fd, head, (size_t)n) != n || fdatasync(j->fd)) {
            journal_close(j, 0);
            return err_usage("cannot write %s: %s", path, strerror(errno));
        }
    }
    return 0;
}

int journal_append(journal *j, long long row, const char *line)
{
    size_t len = strlen(line);
    char *buf = malloc(len + 10);
    if (!buf) return err_usage("out of memory");
    snprintf(buf, 10, "%08lx", (unsigned long)fnv32(line, len));
    buf[8] = ' ';
    memcpy(buf + 9, line, len);
    ssize_t w = write(j->fd, buf, len + 9);
    free(buf);
    if (w != (ssize_t)(len + 9) || fdatasync(j->fd))
        return err_usage("cannot write %s: %s", j->path, strerror(errno ? errno : EIO));
    return keep(j, row, line, len);
}

void journal_close(journal *j, int remove)
{
    if (j->fd >= 0) {
        if (remove) unlink(j->path);
        close(j->fd);
    }
    j->fd = -1;
    for (long long i = 0; i < j->n; i++) free(j->line[i]);
    free(j->line);
    free(j->row);
    j->line = NULL;
    j->row = NULL;
    j->n = 0;
}
