/* image.h — image files through OpenImageIO (C++ shim in image_oiio.cpp).
 *
 * Pixels are interleaved, top row first, row-major: pixel (x,y) channel c
 * is at [(y*w + x)*nch + c].
 *
 * Writers write to a temporary name beside the destination (same
 * extension, so OIIO picks the format from it) and rename: the file is
 * complete or absent.  Every function returns 0, or prints one line
 * "pnsim: cannot write PATH: reason" / "pnsim: cannot read PATH: reason"
 * and returns 2 (PN_EXIT_USAGE).  No C++ exception escapes the shim. */
#ifndef IMAGE_H
#define IMAGE_H

#define IMAGE_MAX_DIM 65536   /* refuse larger images (both writers and readers) */
#define IMAGE_MAX_CH 64       /* most channels an image may have */
#define IMAGE_CHNAME_MAX 64   /* longest channel name, including the NUL */

#ifdef __cplusplus
extern "C" {
#endif

/* 8-bit RGB, 3 bytes per pixel.  Format from the extension (.png, ...). */
int image_write_png8(const char *path, int w, int h, const unsigned char *rgb);

/* Float (32-bit) channels, nch per pixel, channel c named names[c]
 * exactly (names unique, 1..IMAGE_CHNAME_MAX-1 characters).  OpenEXR
 * stores channels sorted by name and OIIO reads them back in its own
 * order (R G B A first), so readers must find channels by name. */
int image_write_exr(const char *path, int w, int h, int nch,
                    const char *const *names, const float *pixels);

/* Text attributes for a written image (its provenance): name, value
 * pairs, OIIO attribute names ("Software", "ImageDescription", or
 * "pnsim:..."), stored as PNG tEXt chunks and EXR string attributes.  No
 * file gets a date (OpenEXR's would be the time of writing), so a file is
 * the same bits for the same inputs. */
#define IMAGE_META_MAX 16
typedef struct image_meta {
    int n;
    const char *name[IMAGE_META_MAX], *value[IMAGE_META_MAX];
} image_meta;
/* image_write_png8 and image_write_exr with attributes (meta may be NULL). */
int image_write_png8_meta(const char *path, int w, int h, const unsigned char *rgb, const image_meta *meta);
int image_write_exr_meta(const char *path, int w, int h, int nch, const char *const *names, const float *pixels,
                         const image_meta *meta);

/* Any format OIIO reads, converted to float RGB (3 per pixel; a 1- or
 * 2-channel image is grey, replicated; 8-bit values become v/255).
 * On success *rgb is malloc'd (caller frees). */
int image_read_rgb_float(const char *path, int *w, int *h, float **rgb);

/* A float image with named channels, as read from an EXR. */
typedef struct image_f {
    int w, h, nch;
    char names[IMAGE_MAX_CH][IMAGE_CHNAME_MAX];
    float *px; /* w*h*nch, interleaved, malloc'd */
} image_f;

/* Read every channel of subimage 0 as float (OIIO's conversion: half and
 * float exact, integer types normalized).  On failure *img is zeroed. */
int image_read_exr(const char *path, image_f *img);
/* Index of the channel named exactly name, or -1. */
int image_channel(const image_f *img, const char *name);
/* Free img->px and zero the struct; safe on a zeroed struct. */
void image_free(image_f *img);

#ifdef __cplusplus
}
#endif

#endif
