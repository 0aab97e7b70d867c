/* vec_capture.h — the frame set: a unit's operands captured while the
 * machine runs a stream, deduplicated, each with where it first came
 * from as the vector line's comment (docs/vectors.md, "The frame set").
 *
 *   renorm  every shaded processor's stored normal n.x n.y n.z, just
 *           before renormalization ("px X,Y")
 *   light   every shaded processor's unit normal after renormalization,
 *           covered, with the FRAME's constants and (environment on) the
 *           texel its lighting reads from the ENVMAP ("px X,Y")
 *   envmap  every shaded processor's mirror direction R.x R.y R.z after
 *           lighting (the FRAME must enable the environment; "px X,Y")
 *   pee     every TRI's normal expressions NX NY NZ: part=array, the
 *           register image (a lower-degree TRI's image is the prefix of
 *           the degree-D one, pee.h) with y = R-1, the row with the most
 *           steps; part=cell, the chain of row 0, a[k][0] for k = 0..D
 *           ("region N tri K n.x": K counts the region's TRIs from 0)
 *
 * The other units have no operands of their own in a frame (sqrt, div and
 * mul work inside renorm and lighting, whose vectors cover them; fx's
 * quantizations are setup's and the normal store's).
 * Regions run on several workers: each keeps its own list, merged in
 * region order, so the file is the same for any thread count. */
#ifndef VEC_CAPTURE_H
#define VEC_CAPTURE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "mach.h"
#include "vectors/vec.h"

typedef struct vec_capture vec_capture;

/* 0 if p's unit can be captured (has_env: the FRAME enables the
 * environment), else
 * -1 with the reason in msg. */
int vec_capture_check(const vec_params *p, int has_env, char *msg, size_t n);
/* A capture for a frame of nregions regions of side R whose TRIs have
 * the shape fmt; NULL: no memory. */
vec_capture *vec_capture_new(const vec_params *p, const cmd_tri_fmt *fmt, int nregions, int R);
/* The parameters the file is written with. */
const vec_params *vec_capture_params(const vec_capture *c);
/* The observer to run the machine with (valid while c lives). */
const mach_obs *vec_capture_obs(vec_capture *c);
/* light: the stream's FRAME lighting words and ENVMAP payload (NULL
 * without), before vec_capture_finish; env must outlive c.  The FRAME's
 * env_enabled sets light's env parameter (vec_capture_params). */
void vec_capture_frame(vec_capture *c, const int64_t light[CMD_LIGHT_WORDS], const uint64_t *env);
/* After the run: merges and deduplicates.  The count, or -1 (out of
 * memory, a region outside the frame, light without its frame). */
int64_t vec_capture_finish(vec_capture *c);
/* Operands seen before deduplication. */
uint64_t vec_capture_seen(const vec_capture *c);
/* Writes the file: h->count must be vec_capture_finish's count, outputs
 * by the fast twin.  Returns as vec_write. */
int vec_capture_write(vec_capture *c, FILE *fp, const vec_header_info *h);
void vec_capture_free(vec_capture *c);

#endif
