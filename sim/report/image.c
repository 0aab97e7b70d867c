/* image.c — image.h's functions: the C helpers, and the loader of the
 * OpenImageIO module (image_oiio.h), opened on the first read or write. */
#include "report/image.h"
#include "report/image_oiio.h"
#include "util/afile.h"
#include "util/err.h"

#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Folders above the executable's own that are searched too, so the test
 * binaries in build/tests/ and build/san/tests/ find the module of the
 * tree they were built in (build/san/ holds a sanitizer build of it). */
#define IMAGE_UP_LEVELS 3

static pthread_once_t once = PTHREAD_ONCE_INIT;
static const image_oiio_ops *ops;
static char why[PATH_MAX + 512]; /* why ops is NULL */

static void one_line(char *s)
{
    for (; *s; s++)
        if (*s == '\n' || *s == '\r' || *s == '\t') *s = ' ';
}

static void host_msg(const char *line) { err_msg("%s", line); }

static const image_oiio_host host = {afile_claim, afile_rename, afile_discard, afile_dest, afile_shown, host_msg};

static void load(void)
{
    char exe[PATH_MAX], dir[PATH_MAX], path[PATH_MAX + sizeof IMAGE_OIIO_MODULE + 1];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0) {
        snprintf(why, sizeof why, "image module %s: cannot find the executable (/proc/self/exe)", IMAGE_OIIO_MODULE);
        return;
    }
    exe[n] = 0;
    memcpy(dir, exe, (size_t)n + 1);
    for (int up = 0; up <= IMAGE_UP_LEVELS; up++) {
        char *slash = strrchr(dir, '/');
        if (!slash) break;
        *slash = 0;  /* dir: the executable's folder, then its parents */
        snprintf(path, sizeof path, "%s/%s", dir, IMAGE_OIIO_MODULE);
        if (access(path, F_OK)) continue;
        void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
        if (!h) {
            snprintf(why, sizeof why, "cannot load the image module: %s", dlerror());
            one_line(why);
            return;
        }
        image_oiio_entry entry;
        *(void **)&entry = dlsym(h, IMAGE_OIIO_SYMBOL);  /* POSIX's way to a function pointer */
        const image_oiio_ops *o = entry ? entry(&host) : NULL;
        if (!o || o->abi != IMAGE_OIIO_ABI) {
            snprintf(why, sizeof why, "image module %s is not this build's (rebuild with make)", path);
            dlclose(h);
            return;
        }
        ops = o;
        return;
    }
    snprintf(why, sizeof why, "image module %s not found beside %s or up to %d folders above (build it with make)",
             IMAGE_OIIO_MODULE, exe, IMAGE_UP_LEVELS);
}

static const image_oiio_ops *get(const char *verb, const char *path)
{
    pthread_once(&once, load);
    if (!ops) err_msg("cannot %s %s: %s", verb, path, why);
    return ops;
}

int image_write_png8_meta(const char *path, int w, int h, const unsigned char *rgb, const image_meta *meta)
{
    const image_oiio_ops *o = get("write", path);
    return o ? o->write_png8(path, w, h, rgb, meta) : PN_EXIT_USAGE;
}

int image_write_exr_meta(const char *path, int w, int h, int nch, const char *const *names, const float *pixels,
                         const image_meta *meta)
{
    const image_oiio_ops *o = get("write", path);
    return o ? o->write_exr(path, w, h, nch, names, pixels, meta) : PN_EXIT_USAGE;
}

int image_write_png8(const char *path, int w, int h, const unsigned char *rgb)
{
    return image_write_png8_meta(path, w, h, rgb, NULL);
}

int image_write_exr(const char *path, int w, int h, int nch, const char *const *names, const float *pixels)
{
    return image_write_exr_meta(path, w, h, nch, names, pixels, NULL);
}

int image_read_rgb_float(const char *path, int *w, int *h, float **rgb)
{
    *rgb = NULL;
    const image_oiio_ops *o = get("read", path);
    return o ? o->read_rgb_float(path, w, h, rgb) : PN_EXIT_USAGE;
}

int image_read_exr(const char *path, image_f *img)
{
    memset(img, 0, sizeof *img);
    const image_oiio_ops *o = get("read", path);
    return o ? o->read_exr(path, img) : PN_EXIT_USAGE;
}

int image_channel(const image_f *img, const char *name)
{
    for (int c = 0; c < img->nch; c++)
        if (!strcmp(img->names[c], name)) return c;
    return -1;
}

void image_free(image_f *img)
{
    free(img->px);
    memset(img, 0, sizeof *img);
}
