/* pnc.h — command-stream files (.pnc): the exact stream a machine
 * consumed, with what `pnsim machine` needs to reproduce the render that
 * wrote it (the machine configuration, the host's setup statistics) and,
 * in a marked section of its own, the model-only side band of the
 * overflow monitor (mach.h, mach_exact).  docs/stream.md is the layout.
 *
 * A file is little-endian 64-bit words:
 *
 *   word 0   magic: the bytes "PNSIMCMD"
 *   word 1   63       32 31        0
 *           +-----------+-----------+
 *           |  0        | version   |   PNC_VERSION
 *           +-----------+-----------+
 *   then sections, each a tag word (8 ASCII bytes, space padded), a
 *   length word (payload words) and the payload, in this order:
 *     CONFIG    text: the resolved configuration as INI
 *     HOST      text: setup's statistics and the frame's options
 *     STREAM    the command stream (cmd.h), word for word
 *     SIDEBAND  model only, optional: 4 words per exact register image
 *               (pee_i256 lo bits 63..0, lo 127..64, hi 63..0, hi 127..64)
 *     CHECK     CRC-32 of every PNC_BLOCK-word block of the words before
 *               CHECK, block 2k in bits 31..0 of a word, 2k+1 in 63..32
 *   A text payload is its byte count, then the bytes, 8 a word, first
 *   byte in bits 7..0, NUL padded.
 *
 * Every refusal names the file word at fault ("PATH: word N: ..."); a
 * stream word K is file word stream_at + K (pnc_where says both).
 */
#ifndef PNC_H
#define PNC_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "config/config.h"
#include "mach.h"
#include "setup/cmdbuf.h"
#include "setup/setup.h"
#include "render/render.h"

#define PNC_VERSION 1
#define PNC_BLOCK 64

/* What the host knew of the frame, for the statistics (setup.h). */
typedef struct pnc_host {
    setup_stats ss;
    setup_opts so; /* mode, degree, w, h (not threads) */
    /* the frame's identity for the stats (render.h's render_id; "" none) */
    char scene[1024], view[128], variant[128];
    int tess;
} pnc_host;
/* The host lines of a frame (id's strings may be NULL). */
void pnc_host_set(pnc_host *h, const setup_stats *ss, const setup_opts *so, const render_id *id);
/* The identity as a render_id pointing into h. */
render_id pnc_host_id(const pnc_host *h);

typedef struct pnc_file {
    pn_config cfg;
    pnc_host host;
    cmdbuf cb;          /* the stream and its side band (nexact 0: none) */
    int has_exact;
    size_t stream_at;   /* file word of stream word 0 */
    char path[1024];
} pnc_file;

/* The whole file to fp.  0, or -1 on a write error or no memory. */
int pnc_write(FILE *fp, const pn_config *cfg, const pnc_host *h, const cmdbuf *cb);
/* Reads and checks path (framing, order, checksums, configuration, host
 * lines); the stream itself is the machine's to check.  0, or 2 after one
 * message naming the file and the word (or the text line) at fault. */
int pnc_read(const char *path, pnc_file *f);
void pnc_free(pnc_file *f);
/* A machine message about f's stream, "word K: what", as "word N (stream
 * word K): what"; other messages unchanged. */
void pnc_where(const pnc_file *f, const char *msg, char *out, size_t n);

/* One region of a stream as a stream of its own: STREAM FRAME [ENVMAP],
 * the region's REGION ... SHADE, END, and its TRIs' side-band images
 * (ex may be NULL).  0, or -1 with a reason in msg (not a REGION of the
 * stream, a framing error). */
int pnc_cut_region(const uint64_t *w, size_t n, const mach_exact *ex, const cmd_tri_fmt *fmt, unsigned region,
                   cmdbuf *out, char *msg, size_t msglen);

#endif
