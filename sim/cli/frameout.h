/* frameout.h — the output files of the commands that draw a frame on the
 * machine (render, machine): claimed together before any work (outset.h),
 * the PNG and EXR written one way, and the run's summary lines. */
#ifndef FRAMEOUT_H
#define FRAMEOUT_H

#include "render/render.h"
#include "report/image.h"
#include "util/outset.h"

/* In the order they are renamed. */
enum { FO_PNG, FO_EXR, FO_DIFF, FO_STATS, FO_JSON, FO_STREAM, FO_VCD, FO_N };

typedef struct frameout {
    const char *path[FO_N], *tmp[FO_N]; /* user paths (NULL: not asked) and their temporaries */
    char json[AFILE_PATH_MAX + 8];
    outset os;
} frameout;

/* Claims every asked output (with --stats, FILE.json beside it); 0, or 2
 * after one message with nothing left behind. */
int frameout_claim(frameout *o);
/* The PNG and, when asked, the EXR (R G B A N.X N.Y N.Z patch) of r's
 * frame at their temporaries, with meta's attributes (may be NULL); 0 or 2. */
int frameout_images(const frameout *o, const render_result *r, const image_meta *meta);
/* The machine's summary lines on stdout (label: the normal mode). */
void frameout_summary(const render_result *r, const pn_config *cfg, const char *label);
/* stats.txt's lines: what produced the frame (pnsim's version, the
 * scene), its statistics, its accuracy against the reference (cmp; NULL
 * without --ref), the cycles per region; cmdline goes to the JSON only. */
void frameout_stats(stats *st, const render_result *r, const pn_config *cfg, const setup_opts *so,
                    const render_id *id, const render_cmp *cmp, const char *cmdline);
/* "wrote F" for every output, once they are in place. */
void frameout_wrote(const frameout *o);

#endif
