/* outset.h — a command's output files, all or nothing: each is claimed as
 * a temporary beside its destination (afile.h: created at once, so an
 * unwritable folder is refused before any work, and removed by a fatal
 * signal), the writers write the temporaries in place, and only when
 * every one was written are they renamed into place; on any failure the
 * temporaries are removed.
 *
 *   outset os = {0};
 *   const char *t = outset_add(&os, "a.png");  NULL: message printed
 *   ... write the file at t ...
 *   rc = outset_finish(&os, rc);               renames all iff rc == 0
 */
#ifndef OUTSET_H
#define OUTSET_H

#include "util/afile.h"

#define OUTSET_MAX 32 /* region vectors: a file per memory field */

typedef struct outset {
    int n;
    struct { const char *path; char tmp[AFILE_PATH_MAX]; } o[OUTSET_MAX];
} outset;

/* The temporary to write path to; NULL after printing an error. */
const char *outset_add(outset *s, const char *path);
/* rc == 0: rename every file (returns 0, or 2 if a rename fails, with
 * the files already renamed removed); else remove every temporary and
 * return rc. */
int outset_finish(outset *s, int rc);

#endif
