/* afile.h — outputs are complete or absent: write to a temporary name in
 * the destination's folder, then rename over the destination.
 *
 *   afile f;
 *   if (afile_open(&f, path)) return PN_EXIT_USAGE;  (message printed)
 *   fprintf(f.fp, ...);
 *   return afile_commit(&f) ? PN_EXIT_USAGE : 0;    (or afile_abort(&f))
 *
 * For writers that need a path rather than a FILE* (OpenImageIO), or for
 * several files committed together (outset.h): afile_claim, write the
 * file at the temporary name, then afile_rename or afile_discard.
 *
 * Every live temporary is in a registry: SIGINT, SIGTERM or SIGHUP
 * removes them all, then the signal is raised again with its default
 * action, so the exit status is the signal's and an interrupted run leaves
 * no file behind.  (A signal the process ignored when the first temporary
 * was claimed, as under nohup, stays ignored.)
 *
 * Errors are one line naming the user's path and the reason:
 * "pnsim: cannot write PATH: No such file or directory". */
#ifndef AFILE_H
#define AFILE_H

#include <stddef.h>
#include <stdio.h>

#define AFILE_PATH_MAX 4096
#define AFILE_MAX_LIVE 40 /* temporaries alive at once */

/* Creates an empty temporary ".NAME.tmpPID_N.EXT" beside path (it keeps
 * path's extension, so OpenImageIO picks the format from it) and
 * registers it; tmp receives its name (n >= AFILE_PATH_MAX).  0, or -1
 * after "pnsim: cannot write PATH: reason" (the folder is missing or not
 * writable, the name is too long, too many temporaries). */
int afile_claim(const char *path, char *tmp, size_t n);
/* rename(tmp, path) and unregister; on failure removes tmp, prints
 * "pnsim: cannot write PATH: reason" and returns -1. */
int afile_rename(const char *tmp, const char *path);
/* Removes tmp and unregisters it. */
void afile_discard(const char *tmp);
/* The destination a live temporary stands for, or NULL if p is none: a
 * writer handed one writes it in place and names the destination in its
 * messages. */
const char *afile_dest(const char *p);
/* Removes every live temporary (async-signal-safe: unlink only), for a
 * process about to end without returning from its command. */
void afile_remove_all(void);
/* afile_dest(p) if p is a live temporary, else p: the name for messages. */
const char *afile_shown(const char *p);

typedef struct afile {
    FILE *fp;
    char path[AFILE_PATH_MAX];
    char tmp[AFILE_PATH_MAX];
} afile;

/* afile_claim and fopen; 0, or -1 after the message. */
int afile_open(afile *f, const char *path);
/* Flush, close and rename; 0, or -1 (message printed, temporary removed). */
int afile_commit(afile *f);
/* Close and remove the temporary. */
void afile_abort(afile *f);

#endif
