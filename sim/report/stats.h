/* stats.h — statistics in the style of cycle-level simulators: a list of
 * "name value # description" lines, written as stats.txt (followed by the
 * resolved configuration as INI comments-free text) and as JSON. */
#ifndef STATS_H
#define STATS_H

#include <stdio.h>
#include "config/config.h"

typedef struct stats_line {
    char name[64];
    char value[1024];   /* room for a command line */
    int is_text;
    char desc[128];
} stats_line;

typedef struct stats {
    stats_line *l;
    int n, cap;
    const char *scene;   /* the resolved scene as scene-file lines, or NULL */
    const char *command; /* the command line, for the JSON only; NULL: none */
} stats;

void stats_u64(stats *s, const char *name, unsigned long long v, const char *desc);
void stats_f(stats *s, const char *name, double v, const char *desc);
void stats_text(stats *s, const char *name, const char *v, const char *desc);
/* A number already formatted (e.g. compare.h's lines). */
void stats_num(stats *s, const char *name, const char *v, const char *desc);
void stats_free(stats *s);
/* Aligned lines to f, each prefixed by prefix. */
void stats_print(FILE *f, const stats *s, const char *prefix);
/* txt: the lines, then the resolved scene (if any) and the resolved
 * configuration as INI, each after a "# resolved ..." line: from "#
 * resolved scene" on, the text is a scene file that redraws the frame
 * with its configuration.  json: {"command": "...", "stats": {...},
 * "scene": {section: {key: "value"}}, "config": {...}} ("command" and
 * "scene" if set).  Callers write to temporary names
 * (outset.h).  0 or 2. */
int stats_write(const char *txt, const char *json, const stats *s, const pn_config *cfg);

#endif
