/* journal.h — the finished rows of a running sweep, safe against kill -9
 * and power loss: OUT.journal beside the output, one line per row,
 *
 *   # pnsim sweep journal 1 ID            (the sweep's identity)
 *   CHECK ROW-CSV                         (CHECK: FNV-1a 32 of ROW-CSV, hex)
 *
 * ROW-CSV is one CSV record with its LF (rows.h; a quoted field may hold
 * LF), appended with one write(2) per row and fdatasync'd before the row counts
 * as done.  On reopening, a line that is cut short or fails its check (the
 * tail of a crash) ends the journal: it is cut off and its row runs again,
 * so no finished row is lost and no partial row survives.  The journal is
 * locked (flock) while open: a second sweep on the same output is refused. */
#ifndef JOURNAL_H
#define JOURNAL_H

#include <stddef.h>

typedef struct journal {
    int fd;
    char path[4096];
    long long n;     /* rows in it */
    char **line;     /* their CSV lines (with LF), in journal order */
    long long *row;  /* their row indices */
} journal;

/* An empty journal with no file (fd -1): for journal_parse alone. */
void journal_init(journal *j);
/* The reader (journal_open's, and a fuzz target's entry point): the rows of
 * the journal text buf[0, len) of the sweep ID are added to j.  Returns the
 * length of its valid part (what follows it, a tail cut short or failing
 * its check, is to be cut off; 0 for an empty or torn header), or -1 after
 * one message if it is another sweep's journal (or memory runs out). */
long long journal_parse(journal *j, const char *buf, size_t len, const char *id);
/* Opens (creates) PATH for the sweep ID; rows already in it are loaded.
 * 0, or 2 after one message (another sweep's journal, locked, unreadable). */
int journal_open(journal *j, const char *path, const char *id);
/* Appends one row's CSV line (with LF): 0, or 2 after one message. */
int journal_append(journal *j, long long row, const char *line);
/* Closes; with remove = 1 the file is deleted (the sweep is complete). */
void journal_close(journal *j, int remove);

#endif
