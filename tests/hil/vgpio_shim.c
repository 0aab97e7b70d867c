/* vgpio_shim.c — an LD_PRELOAD library that puts a virtual GPIO chip at
 * the kernel's interface, beneath an unmodified libgpiod 1.6 (and the
 * programs on it: pnsim hil, gpiodetect, gpioinfo).  It interposes what
 * libgpiod calls through libc's dynamic symbols:
 *
 *   open("/dev/gpiochipN")                     a chip fd
 *   stat, lstat                                a character device node
 *   access, open, read of
 *     /sys/bus/gpio/devices/gpiochipN/dev      "MAJOR:MINOR\n", as the node
 *   scandir("/dev")                            the chip among /dev's entries
 *   ioctl: GPIO_GET_CHIPINFO_IOCTL, GPIO_GET_LINEINFO_IOCTL (used lines
 *          report their consumer), GPIO_GET_LINEHANDLE_IOCTL (a line-handle
 *          fd), GPIOHANDLE_GET/SET_LINE_VALUES_IOCTL
 *   close                                      a handle fd releases its lines
 *
 * Everything else goes to libc.  The chip's state is in the file named by
 * $PNSIM_VGPIO (vgpio.h), locked with flock per operation, so several
 * processes see one chip.  Lines held by a process that died are released
 * when another looks at them, as the kernel releases them at exit; that
 * is logged as "reclaim", an explicit close as "release" (in STATE.log).
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <linux/gpio.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>
#include "vgpio.h"
#include "vgpio_bridge.h"

#define API __attribute__((visibility("default")))
#define FDMAX 4096

static int (*real_open)(const char *, int, ...);
static int (*real_close)(int);
static ssize_t (*real_read)(int, void *, size_t);
static int (*real_ioctl)(int, unsigned long, ...);
static int (*real_stat)(const char *, struct stat *);
static int (*real_lstat)(const char *, struct stat *);
static int (*real_access)(const char *, int);
static int (*real_scandir)(const char *, struct dirent ***, int (*)(const struct dirent *),
                           int (*)(const struct dirent **, const struct dirent **));

enum { FD_NONE, FD_CHIP, FD_SYSDEV, FD_HANDLE };
typedef struct vfd {
    int kind;
    size_t pos;                    /* FD_SYSDEV: read position */
    uint32_t handle;               /* FD_HANDLE */
    int out, n;
    int off[GPIOHANDLES_MAX];
    uint8_t low[GPIOHANDLES_MAX];
} vfd;

static vfd fds[FDMAX];
static vgpio_state *S;     /* NULL: no virtual chip (no $PNSIM_VGPIO) */
static int state_fd = -1;
static char log_path[4200];
static char chip_path[64], sys_path[96], dev_str[32];

static void attach(void);

/* The libc functions beneath, found on first use: other libraries'
 * constructors may call open before this library's own would run. */
static void resolve(void)
{
    static int done;
    if (done) return;
    done = 1;
    real_open = (int (*)(const char *, int, ...))dlsym(RTLD_NEXT, "open");
    real_close = (int (*)(int))dlsym(RTLD_NEXT, "close");
    real_read = (ssize_t (*)(int, void *, size_t))dlsym(RTLD_NEXT, "read");
    real_ioctl = (int (*)(int, unsigned long, ...))dlsym(RTLD_NEXT, "ioctl");
    real_stat = (int (*)(const char *, struct stat *))dlsym(RTLD_NEXT, "stat");
    real_lstat = (int (*)(const char *, struct stat *))dlsym(RTLD_NEXT, "lstat");
    real_access = (int (*)(const char *, int))dlsym(RTLD_NEXT, "access");
    real_scandir = (int (*)(const char *, struct dirent ***, int (*)(const struct dirent *),
                            int (*)(const struct dirent **, const struct dirent **)))dlsym(RTLD_NEXT, "scandir");
    attach();
}

/* Maps the chip's state file, if $PNSIM_VGPIO names one. */
static void attach(void)
{
    const char *path = getenv(VGPIO_ENV);
    if (!path || !*path) return;
    int fd = real_open(path, O_RDWR | O_CLOEXEC);
    if (fd < 0) return; /* no state: no chip, as on a machine without one */
    void *p = mmap(NULL, sizeof(vgpio_state), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    if (p == MAP_FAILED) { real_close(fd); return; }
    vgpio_state *s = p;
    if (s->magic != VGPIO_MAGIC || s->version != VGPIO_VERSION || s->size != sizeof(vgpio_state)) {
        fprintf(stderr, "vgpio: %s is not a vgpio state file of this build\n", path);
        munmap(p, sizeof(vgpio_state));
        real_close(fd);
        return;
    }
    S = s;
    state_fd = fd;
    snprintf(log_path, sizeof log_path, "%s.log", path);
    snprintf(chip_path, sizeof chip_path, "/dev/gpiochip%d", S->chip_num);
    snprintf(sys_path, sizeof sys_path, "/sys/bus/gpio/devices/gpiochip%d/dev", S->chip_num);
    snprintf(dev_str, sizeof dev_str, "%d:%d\n", VGPIO_MAJOR, S->chip_num);
}

static void lock(void) { flock(state_fd, LOCK_EX); }
static void unlock(void) { flock(state_fd, LOCK_UN); }

static int is_chip(const char *p) { return S && p && !strcmp(p, chip_path); }
static int is_sys(const char *p) { return S && p && !strcmp(p, sys_path); }

static void logf_(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void logf_(const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    int fd = real_open(log_path, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) return;
    if (write(fd, buf, (size_t)n) < 0) { /* the log is best effort */ }
    real_close(fd);
}

/* A placeholder fd for a virtual object. */
static int new_fd(int kind, int cloexec)
{
    int fd = real_open("/dev/null", O_RDWR | (cloexec ? O_CLOEXEC : 0));
    if (fd < 0) return -1;
    if (fd >= FDMAX) { real_close(fd); errno = EMFILE; return -1; }
    memset(&fds[fd], 0, sizeof fds[fd]);
    fds[fd].kind = kind;
    return fd;
}

static vfd *vf(int fd) { return fd >= 0 && fd < FDMAX && fds[fd].kind ? &fds[fd] : NULL; }

/* ---- the chip's lines (called locked) ---- */

static void force_stuck(void)
{
    for (int i = 0; i < S->nlines; i++)
        if (S->stuck[i] >= 0) S->lv[i] = (uint8_t)S->stuck[i];
}

/* The lines changed: the device sees them (a CLK edge clocks it). */
static void settle(void)
{
    force_stuck();
    if (S->bridge[0]) vgpio_bridge_update(S);
    else hil_dev_update(&S->dev, S->lv, S->nlines);
    force_stuck();
}

static int alive(int pid) { return kill(pid, 0) == 0 || errno == EPERM; }

static void list_lines(uint32_t handle, char *buf, size_t n)
{
    size_t o = 0;
    buf[0] = 0;
    for (int i = 0; i < S->nlines && o + 8 < n; i++)
        if (S->line[i].used && S->line[i].handle == handle)
            o += (size_t)snprintf(buf + o, n - o, "%s%d", o ? "," : "", i);
}

static void free_handle(uint32_t handle)
{
    for (int i = 0; i < S->nlines; i++) {
        vgpio_line *l = &S->line[i];
        if (!l->used || l->handle != handle) continue;
        l->used = 0;
        l->pid = 0;
        l->handle = 0;
        l->consumer[0] = 0;
    }
}

/* Releases the lines of processes that are gone, as the kernel does. */
static void reclaim(void)
{
    for (int i = 0; i < S->nlines; i++) {
        vgpio_line *l = &S->line[i];
        if (!l->used || alive(l->pid)) continue;
        char lines[1024];
        int pid = l->pid;
        uint32_t h = l->handle;
        list_lines(h, lines, sizeof lines);
        free_handle(h);
        S->reclaims++;
        logf_("reclaim pid=%d handle=%u lines=%s\n", pid, h, lines);
    }
}

static int chipinfo(struct gpiochip_info *ci)
{
    memset(ci, 0, sizeof *ci);
    snprintf(ci->name, sizeof ci->name, "gpiochip%d", S->chip_num);
    snprintf(ci->label, sizeof ci->label, "%s", S->label);
    ci->lines = (uint32_t)S->nlines;
    return 0;
}

static uint32_t info_flags(const vgpio_line *l)
{
    uint32_t f = 0, r = l->flags;
    if (l->used) f |= GPIOLINE_FLAG_KERNEL;
    if (l->out) f |= GPIOLINE_FLAG_IS_OUT;
    if (r & GPIOHANDLE_REQUEST_ACTIVE_LOW) f |= GPIOLINE_FLAG_ACTIVE_LOW;
    if (r & GPIOHANDLE_REQUEST_OPEN_DRAIN) f |= GPIOLINE_FLAG_OPEN_DRAIN;
    if (r & GPIOHANDLE_REQUEST_OPEN_SOURCE) f |= GPIOLINE_FLAG_OPEN_SOURCE;
    if (r & GPIOHANDLE_REQUEST_BIAS_PULL_UP) f |= GPIOLINE_FLAG_BIAS_PULL_UP;
    if (r & GPIOHANDLE_REQUEST_BIAS_PULL_DOWN) f |= GPIOLINE_FLAG_BIAS_PULL_DOWN;
    if (r & GPIOHANDLE_REQUEST_BIAS_DISABLE) f |= GPIOLINE_FLAG_BIAS_DISABLE;
    return f;
}

static int lineinfo(struct gpioline_info *li)
{
    if (li->line_offset >= (uint32_t)S->nlines) { errno = EINVAL; return -1; }
    lock();
    reclaim();
    const vgpio_line *l = &S->line[li->line_offset];
    li->flags = info_flags(l);
    snprintf(li->name, sizeof li->name, "%s", l->name);
    snprintf(li->consumer, sizeof li->consumer, "%s", l->used ? l->consumer : "");
    unlock();
    return 0;
}

static int linehandle(struct gpiohandle_request *r)
{
    if (r->lines == 0 || r->lines > GPIOHANDLES_MAX) { errno = EINVAL; return -1; }
    int out = (r->flags & GPIOHANDLE_REQUEST_OUTPUT) != 0;
    if (out && (r->flags & GPIOHANDLE_REQUEST_INPUT)) { errno = EINVAL; return -1; }
    lock();
    reclaim();
    for (uint32_t i = 0; i < r->lines; i++) {
        uint32_t off = r->lineoffsets[i];
        if (off >= (uint32_t)S->nlines) { unlock(); errno = EINVAL; return -1; }
        int twice = 0;
        for (uint32_t j = 0; j < i; j++) twice |= r->lineoffsets[j] == off;
        if (S->line[off].used || twice) { unlock(); errno = EBUSY; return -1; }
    }
    int fd = new_fd(FD_HANDLE, 1); /* the kernel gives handle fds O_CLOEXEC */
    if (fd < 0) { unlock(); return -1; }
    vfd *h = &fds[fd];
    h->handle = ++S->next_handle;
    h->out = out;
    h->n = (int)r->lines;
    int low = (r->flags & GPIOHANDLE_REQUEST_ACTIVE_LOW) != 0;
    for (uint32_t i = 0; i < r->lines; i++) {
        uint32_t off = r->lineoffsets[i];
        vgpio_line *l = &S->line[off];
        l->used = 1;
        l->out = (uint8_t)out;
        l->active_low = (uint8_t)low;
        l->flags = r->flags;
        l->pid = getpid();
        l->handle = h->handle;
        snprintf(l->consumer, sizeof l->consumer, "%s", r->consumer_label[0] ? r->consumer_label : "?");
        h->off[i] = (int)off;
        h->low[i] = (uint8_t)low;
        if (out) S->lv[off] = (uint8_t)((r->default_values[i] != 0) ^ low);
    }
    settle();
    S->requests++;
    char lines[1024];
    list_lines(h->handle, lines, sizeof lines);
    unlock();
    logf_("request pid=%d handle=%u consumer=%s dir=%s lines=%s\n", getpid(), h->handle,
          r->consumer_label[0] ? r->consumer_label : "?", out ? "out" : "in", lines);
    r->fd = fd;
    return 0;
}

static int values(vfd *h, struct gpiohandle_data *d, int set)
{
    if (set && !h->out) { errno = EPERM; return -1; }
    lock();
    if (set) {
        for (int i = 0; i < h->n; i++) S->lv[h->off[i]] = (uint8_t)((d->values[i] != 0) ^ h->low[i]);
        settle();
        S->sets++;
    } else {
        memset(d, 0, sizeof *d);
        for (int i = 0; i < h->n; i++) d->values[i] = (uint8_t)(S->lv[h->off[i]] ^ h->low[i]);
        S->gets++;
    }
    unlock();
    return 0;
}

static void release(vfd *h)
{
    lock();
    char lines[1024];
    list_lines(h->handle, lines, sizeof lines);
    free_handle(h->handle);
    S->releases++;
    unlock();
    logf_("release pid=%d handle=%u lines=%s\n", getpid(), h->handle, lines);
}

/* ---- the interposed calls ---- */

API int open(const char *path, int flags, ...)
{
    resolve();
    mode_t mode = 0;
    if (flags & (O_CREAT | __O_TMPFILE)) {
        va_list ap;
        va_start(ap, flags);
        mode = (mode_t)va_arg(ap, int);
        va_end(ap);
    }
    if (is_chip(path)) return new_fd(FD_CHIP, (flags & O_CLOEXEC) != 0);
    if (is_sys(path)) return new_fd(FD_SYSDEV, (flags & O_CLOEXEC) != 0);
    return real_open(path, flags, mode);
}

API ssize_t read(int fd, void *buf, size_t n)
{
    resolve();
    vfd *v = vf(fd);
    if (!v) return real_read(fd, buf, n);
    if (v->kind != FD_SYSDEV) { errno = EINVAL; return -1; }
    size_t len = strlen(dev_str);
    size_t k = v->pos < len ? len - v->pos : 0;
    if (k > n) k = n;
    memcpy(buf, dev_str + v->pos, k);
    v->pos += k;
    return (ssize_t)k;
}

API int close(int fd)
{
    resolve();
    vfd *v = vf(fd);
    if (v) {
        if (v->kind == FD_HANDLE) release(v);
        v->kind = FD_NONE;
    }
    return real_close(fd);
}

static void fake_stat(struct stat *st, int chr)
{
    memset(st, 0, sizeof *st);
    st->st_mode = chr ? S_IFCHR | 0660 : S_IFREG | 0444;
    st->st_rdev = chr ? makedev(VGPIO_MAJOR, (unsigned)S->chip_num) : 0;
    st->st_nlink = 1;
    st->st_blksize = 4096;
    st->st_size = chr ? 0 : (off_t)strlen(dev_str);
}

API int stat(const char *path, struct stat *st)
{
    resolve();
    if (is_chip(path) || is_sys(path)) { fake_stat(st, is_chip(path)); return 0; }
    return real_stat(path, st);
}

API int lstat(const char *path, struct stat *st)
{
    resolve();
    if (is_chip(path) || is_sys(path)) { fake_stat(st, is_chip(path)); return 0; }
    return real_lstat(path, st);
}

API int access(const char *path, int mode)
{
    resolve();
    if (is_chip(path) || is_sys(path)) return 0;
    return real_access(path, mode);
}

API int scandir(const char *dir, struct dirent ***list, int (*filter)(const struct dirent *),
                int (*compar)(const struct dirent **, const struct dirent **))
{
    resolve();
    int n = real_scandir(dir, list, filter, compar);
    if (n < 0 || !S || (strcmp(dir, "/dev") && strcmp(dir, "/dev/"))) return n;
    struct dirent *e = calloc(1, sizeof *e);
    if (!e) return n;
    snprintf(e->d_name, sizeof e->d_name, "gpiochip%d", S->chip_num);
    e->d_type = DT_CHR;
    e->d_reclen = sizeof *e;
    for (int i = 0; i < n; i++)
        if (!strcmp((*list)[i]->d_name, e->d_name)) { free(e); return n; }
    if (filter && !filter(e)) { free(e); return n; }
    struct dirent **nl = realloc(*list, (size_t)(n + 1) * sizeof *nl);
    if (!nl) { free(e); return n; }
    nl[n++] = e;
    *list = nl;
    if (compar) qsort(nl, (size_t)n, sizeof *nl, (int (*)(const void *, const void *))compar);
    return n;
}

API int ioctl(int fd, unsigned long req, ...)
{
    resolve();
    va_list ap;
    va_start(ap, req);
    void *arg = va_arg(ap, void *);
    va_end(ap);
    vfd *v = vf(fd);
    if (!v) return real_ioctl(fd, req, arg);
    if (v->kind == FD_CHIP) {
        if (req == GPIO_GET_CHIPINFO_IOCTL) return chipinfo(arg);
        if (req == GPIO_GET_LINEINFO_IOCTL) return lineinfo(arg);
        if (req == GPIO_GET_LINEHANDLE_IOCTL) return linehandle(arg);
    } else if (v->kind == FD_HANDLE) {
        if (req == GPIOHANDLE_SET_LINE_VALUES_IOCTL) return values(v, arg, 1);
        if (req == GPIOHANDLE_GET_LINE_VALUES_IOCTL) return values(v, arg, 0);
    }
    errno = ENOTTY; /* what the kernel says to an ioctl this chip does not serve */
    return -1;
}
