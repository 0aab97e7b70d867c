/* vec_region.h — region test vectors: a one-region command stream and the
 * expected memory image of every processor after each step of the
 * region's program, field by field, as $readmemh files, with the frame
 * buffer tile (docs/vectors.md, "Region vectors").
 *
 * Images, in order: "region" (after REGION), "tri.K" (after TRI K, its
 * decisions applied), "renorm", "lighting" (after those programs), and
 * "fbwrite" (after SHADE).  Fields: every field of mprog.h's memory map
 * (its width and offset from the map of the stream's configuration), then
 * the enable bits "cov" (covered) and "pass" (the depth test), and "rgb",
 * the frame-buffer pixel (R 23..16, G 15..8, B 7..0).  A word is defined
 * when its field is live at the image's step and the program wrote it: the
 * region is run twice, with memories that power up all zeros and all ones,
 * and a word that differs was never written (x digits in the files).
 * cov and pass are defined in the TRI images, rgb in fbwrite inside the
 * image. */
#ifndef VEC_REGION_H
#define VEC_REGION_H

#include <stddef.h>
#include <stdint.h>
#include "config/config.h"
#include "pemem.h"
#include "setup/cmdbuf.h"
#include "stream/pnc.h"
#include "util/afile.h"

#define VEC_REGION_MAXF (PEMEM_MAX_FIELDS + 3)
enum { VEC_RF_COV = -1, VEC_RF_PASS = -2, VEC_RF_RGB = -3 };

typedef struct vec_rfield {
    char name[16];
    int bits, off;   /* off: bit offset in PE memory, -1 for cov, pass, rgb */
    int map;         /* index in the memory map, or VEC_RF_COV, _PASS, _RGB */
    int first, last; /* live steps (mprog.h); cov, pass: triangles; rgb: fbwrite */
} vec_rfield;

typedef struct vec_rimage {
    char name[16];
    int step;        /* mprog.h step */
    size_t word;     /* stream word of the command it follows (SHADE for the last three) */
} vec_rimage;

typedef struct vec_region {
    pemem_map map;
    int R, npe, nw, region, x0, y0, fw, fh; /* nw: memory words per processor */
    int nimg, nf;
    vec_rimage *img;
    vec_rfield f[VEC_REGION_MAXF];
    uint64_t *mem[2];   /* per run: nimg images of npe x nw words */
    uint8_t *bits;      /* cov, pass per TRI image: [img][2][npe] */
    uint32_t *rgb;      /* fbwrite tile, npe; inside[] says where */
    uint8_t *inside;
    char (*paths)[AFILE_PATH_MAX]; /* the written files' names (the outset keeps pointers) */
} vec_region;

/* Runs the one-region stream `one` (pnc_cut_region) on cfg's machine,
 * clocked or with the twins, twice; 0, or -1 with the machine's reason in
 * msg. */
int vec_region_run(const pn_config *cfg, const cmdbuf *one, int clocked, vec_region *v, char *msg, size_t n);
void vec_region_free(vec_region *v);
/* Field f of image k at processor p; 1 if defined (*val set), else 0. */
int vec_region_word(const vec_region *v, int f, int k, int p, pn_u128 *val);

/* Writes PREFIX.pnc (the one-region stream with its configuration and the
 * frame's host lines), PREFIX.map, PREFIX.svh and PREFIX.<field>.hex
 * through the caller's outset (os, written at its temporaries; v keeps
 * the names until vec_region_free, after outset_finish).  0 or 2 after
 * one message. */
struct outset;
int vec_region_write(vec_region *v, const pn_config *cfg, const pnc_host *h, const cmdbuf *one,
                     const char *prefix, struct outset *os);

/* Reads PREFIX.map, re-runs its stream with the clocked model and compares
 * every defined word of every field file (a device's, or the generated
 * ones) but the comma-separated ignore list; the first max_errors
 * mismatches to stdout as "FILE:LINE: image I, processor P (x X, y Y): got
 * G expected E".  0 all match, 1 mismatches, 2 malformed (one message). */
int vec_region_verify(const char *map, const char *ignore, uint64_t max_errors, uint64_t *checked,
                      uint64_t *mismatches);
/* 1 if the file starts as a region map. */
int vec_region_is_map(const char *path);

#endif
