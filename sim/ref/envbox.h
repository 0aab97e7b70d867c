/* envbox.h — the environment drawn as geometry (the paper's Figure 6):
 * the cube map's box, walls at |x|, |y|, |z| = S around the origin.  A
 * wall point p shows the environment's colour in direction p, which is
 * exactly the cube map seen from the centre; walls are unlit (the box is
 * the emitter the mirror reflects).  The wall facing the camera (on the
 * major axis of the eye's position, the side it lies on) is left out, so
 * that the inside can be seen from outside. */
#ifndef ENVBOX_H
#define ENVBOX_H

#include "ref/shade.h"

/* The face (0..5, shade.h order) facing a camera at eye. */
int envbox_open_face(const double eye[3]);
/* The nearest wall (not face open) the ray o + t d (t > 0) meets: 0 with
 * *t and its colour, or -1 if it meets none. */
int envbox_hit(const shade_ctx *c, double S, int open, const double o[3], const double d[3], double *t, double rgb[3]);

#endif
