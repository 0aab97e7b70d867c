/* afile.c — complete-or-absent outputs and the registry of live
 * temporaries that a fatal signal cleans up (afile.h). */
#include "util/afile.h"
#include "util/err.h"
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdatomic.h>
#include <string.h>
#include <unistd.h>

/* A slot is FREE, BUSY while its names are written, or LIVE: the signal
 * handler reads only LIVE slots, so it never sees a half-written name. */
enum { FREE, BUSY, LIVE };

static struct slot {
    atomic_int state;
    char tmp[AFILE_PATH_MAX];
    char dest[AFILE_PATH_MAX];
} live[AFILE_MAX_LIVE];

static atomic_uint tmp_serial;
static atomic_flag handlers_set = ATOMIC_FLAG_INIT;
static const int fatal[] = {SIGINT, SIGTERM, SIGHUP};

void afile_remove_all(void)
{
    for (int i = 0; i < AFILE_MAX_LIVE; i++)
        if (atomic_load(&live[i].state) == LIVE) unlink(live[i].tmp);
}

/* Async-signal-safe: unlink and raise only. */
static void on_fatal(int sig)
{
    afile_remove_all();
    raise(sig); /* SA_RESETHAND: the default action, once this returns */
}

static void set_handlers(void)
{
    if (atomic_flag_test_and_set(&handlers_set)) return;
    for (size_t k = 0; k < sizeof fatal / sizeof fatal[0]; k++) {
        struct sigaction old, sa;
        if (sigaction(fatal[k], NULL, &old) || old.sa_handler != SIG_DFL) continue;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_fatal;
        sa.sa_flags = SA_RESETHAND;
        sigemptyset(&sa.sa_mask);
        sigaction(fatal[k], &sa, NULL);
    }
}

static struct slot *find(const char *tmp)
{
    for (int i = 0; i < AFILE_MAX_LIVE; i++)
        if (atomic_load(&live[i].state) == LIVE && !strcmp(live[i].tmp, tmp)) return &live[i];
    return NULL;
}

static void release(const char *tmp)
{
    struct slot *s = find(tmp);
    if (s) atomic_store(&s->state, FREE);
}

static int name_tmp(const char *path, char *tmp, size_t n)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    const char *dot = strrchr(base, '.');
    int dirlen = slash ? (int)(slash - path + 1) : 0;
    int r = snprintf(tmp, n, "%.*s.%.*s.tmp%ld_%u%s", dirlen, path, (int)(dot ? dot - base : (long)strlen(base)),
                     base, (long)getpid(), atomic_fetch_add(&tmp_serial, 1), dot ? dot : "");
    return r < 0 || (size_t)r >= n ? -1 : 0;
}

int afile_claim(const char *path, char *tmp, size_t n)
{
    if (strlen(path) >= AFILE_PATH_MAX || n < AFILE_PATH_MAX || name_tmp(path, tmp, AFILE_PATH_MAX)) {
        err_msg("cannot write %s: name too long", path);
        return -1;
    }
    struct slot *s = NULL;
    for (int i = 0; i < AFILE_MAX_LIVE && !s; i++) {
        int want = FREE;
        if (atomic_compare_exchange_strong(&live[i].state, &want, BUSY)) s = &live[i];
    }
    if (!s) {
        err_msg("cannot write %s: more than %d output files at once", path, AFILE_MAX_LIVE);
        return -1;
    }
    strcpy(s->tmp, tmp);
    strcpy(s->dest, path);
    set_handlers();
    atomic_store(&s->state, LIVE); /* before the file exists: a signal now removes it */
    int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0) {
        err_msg("cannot write %s: %s", path, strerror(errno));
        atomic_store(&s->state, FREE);
        return -1;
    }
    close(fd);
    return 0;
}

int afile_rename(const char *tmp, const char *path)
{
    int rc = rename(tmp, path), e = errno;
    if (rc) remove(tmp);
    release(tmp); /* after the rename: a signal before it still removes tmp */
    if (rc) {
        err_msg("cannot write %s: %s", path, strerror(e));
        return -1;
    }
    return 0;
}

void afile_discard(const char *tmp)
{
    remove(tmp);
    release(tmp);
}

const char *afile_dest(const char *p)
{
    struct slot *s = find(p);
    return s ? s->dest : NULL;
}

const char *afile_shown(const char *p)
{
    const char *d = afile_dest(p);
    return d ? d : p;
}

int afile_open(afile *f, const char *path)
{
    f->fp = NULL;
    if (afile_claim(path, f->tmp, sizeof f->tmp)) return -1;
    strcpy(f->path, path);
    f->fp = fopen(f->tmp, "w");
    if (!f->fp) {
        err_msg("cannot write %s: %s", path, strerror(errno));
        afile_discard(f->tmp);
        return -1;
    }
    return 0;
}

int afile_commit(afile *f)
{
    int bad = ferror(f->fp), e = bad ? EIO : 0;
    if (fclose(f->fp) != 0 && !bad) { bad = 1; e = errno; }
    f->fp = NULL;
    if (bad) {
        err_msg("cannot write %s: %s", f->path, strerror(e));
        afile_discard(f->tmp);
        return -1;
    }
    return afile_rename(f->tmp, f->path);
}

void afile_abort(afile *f)
{
    if (f->fp) fclose(f->fp);
    f->fp = NULL;
    afile_discard(f->tmp);
}
