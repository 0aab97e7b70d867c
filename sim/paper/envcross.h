/* envcross.h — a cube map unfolded as a cross, for looking at it (the
 * right half of the paper's Figure 6):
 *          +Y
 *     -X   +Z   +X   -Z
 *          -Y
 * (OpenGL's convention, shade.h: each face as stored, s to the right, t
 * down), S x S texels per face sampled at texel centres with shade_env,
 * each face labelled with its name and the wall it is in the scene. */
#ifndef ENVCROSS_H
#define ENVCROSS_H

#include "ref/shade.h"

/* A new malloc'd 4S x 3S image (unused cells dark).  names: six labels in
 * face order, or NULL for "+X" .. "-Z".  0, or 2 after one message. */
int envcross_draw(const shade_ctx *c, int S, const char *const names[6], unsigned char **out, int *w, int *h);

#endif
