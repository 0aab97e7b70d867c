/* cmdbuf.h — a growing command stream (rtl_model/cmd.h words) and its
 * model-only side band of exact register images (mach.h, mach_exact).
 * The words come from cmd.h's packers; this only stores them. */
#ifndef CMDBUF_H
#define CMDBUF_H

#include <stddef.h>
#include <stdint.h>
#include "cmd.h"
#include "pee.h"
#include "pn_types.h"

typedef struct cmdbuf {
    uint64_t *w;
    size_t n, cap;
    /* Model-only side band for the machine's overflow monitor (not part of
     * the stream, no hardware): the exact, unwrapped register images of
     * every TRI in stream order. */
    pee_i256 *exact;
    size_t nexact, capexact;
    int fixed;       /* 1: a window of another buffer that never grows (a put
                      * past its end fails and sets 2) */
} cmdbuf;

/* Each returns 0, or -1 when memory runs out. */
int cmdbuf_put(cmdbuf *b, uint64_t w);
int cmdbuf_put_words(cmdbuf *b, const uint64_t *w, size_t n);
/* A TRI (cmd_tri_pack) and its cmd_tri_nregs(d) side-band images. */
int cmdbuf_put_tri(cmdbuf *b, const cmd_tri_fmt *f, unsigned d, unsigned id, const pn_u128 *reg,
                   const pee_i256 *exact);
/* Appends src's words and side-band images. */
int cmdbuf_append(cmdbuf *b, const cmdbuf *src);
void cmdbuf_free(cmdbuf *b);

#endif
