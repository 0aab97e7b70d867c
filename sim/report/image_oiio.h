/* image_oiio.h — the interface of the image module: image_oiio.cpp built
 * as the shared object IMAGE_OIIO_MODULE beside the pnsim executable, the
 * only code that links OpenImageIO.  image.c loads it with dlopen on the
 * first image read or write, so commands that touch no image never pay for
 * loading OpenImageIO's libraries.
 *
 * The module exports one symbol, image_oiio_module(host), returning its table;
 * the loader refuses a table whose abi differs from IMAGE_OIIO_ABI (a
 * module left over from another build).  The entries have the contracts
 * of the same-named functions of image.h. */
#ifndef IMAGE_OIIO_H
#define IMAGE_OIIO_H

#include <stddef.h>
#include "report/image.h"

#define IMAGE_OIIO_MODULE "pnsim-image.so"
#define IMAGE_OIIO_SYMBOL "image_oiio_module"
#define IMAGE_OIIO_ABI 3

#ifdef __cplusplus
extern "C" {
#endif

/* What the module uses of pnsim (util/afile.h's temporaries, whose
 * registry lives in pnsim, and util/err.h's one-line message), handed to
 * it at load, so the module carries no state of its own. */
typedef struct image_oiio_host {
    int (*claim)(const char *path, char *tmp, size_t n);
    int (*rename)(const char *tmp, const char *path);
    void (*discard)(const char *tmp);
    const char *(*dest)(const char *p);
    const char *(*shown)(const char *p);
    void (*msg)(const char *line); /* prints "pnsim: " line */
} image_oiio_host;

typedef struct image_oiio_ops {
    int abi; /* IMAGE_OIIO_ABI */
    /* meta: image.h's provenance attributes, or NULL */
    int (*write_png8)(const char *path, int w, int h, const unsigned char *rgb, const image_meta *meta);
    int (*write_exr)(const char *path, int w, int h, int nch, const char *const *names, const float *pixels,
                     const image_meta *meta);
    int (*read_rgb_float)(const char *path, int *w, int *h, float **rgb);
    int (*read_exr)(const char *path, image_f *img);
} image_oiio_ops;

typedef const image_oiio_ops *(*image_oiio_entry)(const image_oiio_host *host);

/* The module's table; host must outlive every call. */
const image_oiio_ops *image_oiio_module(const image_oiio_host *host);

#ifdef __cplusplus
}
#endif

#endif
