/* scratch_dir.h — a test's own temporary folder: made in the group setup,
 * emptied and removed in the teardown.  Header-only; each test binary
 * includes it once. */
#ifndef SCRATCH_DIR_H
#define SCRATCH_DIR_H

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char scratch_dir[256];

/* name: a short tag for the folder name.  0, or -1. */
static inline int scratch_make(const char *name)
{
    snprintf(scratch_dir, sizeof scratch_dir, "/tmp/pnsim_%s_XXXXXX", name);
    return mkdtemp(scratch_dir) ? 0 : -1;
}

/* Removes the folder and everything in it (one level of sub-folders). */
static inline void scratch_remove(void)
{
    DIR *d = opendir(scratch_dir);
    if (d) {
        struct dirent *e;
        char p[512];
        while ((e = readdir(d)))
            if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
                snprintf(p, sizeof p, "%s/%s", scratch_dir, e->d_name);
                if (rmdir(p)) remove(p);
            }
        closedir(d);
    }
    rmdir(scratch_dir);
}

#endif
