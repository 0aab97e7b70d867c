/* rows.h — a sweep row's columns and their CSV form.
 *
 * Columns, in order (rows_columns):
 *   row, status, reason      grid index; "ok" or "infeasible"; why not
 *   scene ... reference      what the frame is of (render_stats_id)
 *   every configuration key  as resolved ("auto" keys as derived)
 *   the frame's statistics   render_stats: cycles, overflow, drift, cost
 *   the accuracy             render_stats_cmp: against the reference
 *   the cost in cells        cost.h: hw.area.pee_cells, hw.area.renorm_cells,
 *                            area_cells (from docs/area.csv)
 * The names are those of `render --stats`, taken from the same functions,
 * so a render is a one-row sweep.  An infeasible row leaves the frame and
 * accuracy columns empty.
 *
 * CSV: one header row; a field holding a comma, a double quote, CR or LF is
 * quoted, with quotes doubled (RFC 4180); lines end in LF. */
#ifndef ROWS_H
#define ROWS_H

#include <stddef.h>

typedef struct rows_cols {
    int n;
    char **name;
    int first_key, nkeys;   /* the configuration keys: [first_key, first_key + nkeys) */
    int first_stat;         /* the frame statistics, accuracy and cells: [first_stat, n) */
} rows_cols;

enum { ROWS_ROW, ROWS_STATUS, ROWS_REASON, ROWS_FIRST_ID };

/* 0, or 2 if memory runs out. */
int rows_columns(rows_cols *c);
void rows_cols_free(rows_cols *c);
/* Index of a column name, or -1. */
int rows_find(const rows_cols *c, const char *name);

/* One CSV line (with its LF) from n fields; malloc'd, NULL if memory runs out. */
char *rows_encode(char *const *v, int n);
/* Splits one CSV record (without its final LF; a quoted field may hold
 * LF) into fields; *v is malloc'd (rows_fields_free), *n its count.  0, or
 * -1 if malformed (a quote not closed or inside an unquoted field, text
 * after a closing quote, CR or NUL outside quotes, NUL anywhere). */
int rows_decode(const char *line, char ***v, int *n);
void rows_fields_free(char **v, int n);
/* The length of the record at buf (with its LF), 0 if buf ends before it
 * does, -1 if malformed (as rows_decode): where a journal line ends. */
long long rows_record_len(const char *buf, size_t len);

/* A whole CSV file: header fields and rows of fields.  rows_parse is the
 * one reader (merge, plot; and a fuzz target's entry point): buf[0, len)
 * need not end in NUL, name is for messages.  0, or 2 after one message
 * naming name:record (malformed, a record not ended by LF, a row whose
 * field count differs from the header's, an empty file); on failure *t
 * holds nothing.  rows_read reads a file and parses it. */
typedef struct rows_table {
    int ncol;
    char **head;
    long long nrow;
    char ***row;
    char **line;   /* each row's record as read, with its LF */
} rows_table;
int rows_parse(const char *buf, size_t len, const char *name, rows_table *t);
int rows_read(const char *path, rows_table *t);
void rows_table_free(rows_table *t);

#endif
