/* vframe.h — the "vectors gen" paths that need a frame: --unit region
 * (one region's memory images, vec_region.h) and --set frame (operands
 * captured while the machine renders, vec_capture.h).  The frame is a
 * scene (--from-scene NAME with the scene options and --normals, the
 * configuration from --config/--set) or a command-stream file (--stream
 * F.pnc, which carries its own configuration). */
#ifndef VFRAME_H
#define VFRAME_H

#include "cli/sceneopt.h"
#include "config/config.h"
#include "vectors/vec.h"
#include <stdio.h>

typedef struct vframe_args {
    scene_args sa;       /* sa.given: --from-scene or --scene-file */
    const char *stream;  /* --stream F.pnc */
    const char *normals; /* --normals (scenes only) */
    const char *region;  /* --region RX,RY */
} vframe_args;

/* vectors gen --unit region -o PREFIX: 0, or 2 after one message. */
int vframe_region(const vframe_args *a, const config_args *ca, const char *prefix);
/* vectors gen --unit U --set frame: the unit's parameters are the
 * configuration's (the machine's own instance).  0, 1 (a unit gave an
 * output wider than its field) or 2. */
int vframe_capture(const vframe_args *a, const config_args *ca, vec_unit u, vec_format fmt, const char *out);

/* Writes a vector file out (with readmemh, its .svh beside it, named in
 * svh) through one outset: wr(ctx, fp) writes the vectors and returns as
 * vec_write.  Shared by every "vectors gen".  0, 1 (a unit gave an output
 * wider than its field) or 2, after one message. */
int vframe_write(const char *out, const vec_header_info *h, int (*wr)(void *ctx, FILE *fp), void *ctx, char *svh,
                 size_t n);

#endif
