/* vec.h — test-vector files for the machine's units: the unit registry
 * (parameters, fields, sets), the file formats, the line reader, the
 * writer and the verifier.  docs/vectors.md is the user's description.
 *
 * Text formats, one header block then one vector per line:
 *
 *   version 1                       version 2 ($readmemh reads it as is)
 *   # pnsim-vectors 1               // pnsim-vectors 2
 *   # unit: div                     // unit: div
 *   # params: width=16 frac=8 radix=2 signed=0
 *   # set: corner                   (every header line "// KEY: VALUE")
 *   # seed: 0
 *   # count: 3600
 *   # inputs: a:16 b:16
 *   # outputs: q:24 r:16 dz:1 cycles:16
 *   0000 0000 ffffff 0000 1 0018
 *
 * Every field is lowercase hex, zero-padded to ceil(bits/4) digits, fields
 * separated by one space, inputs first, then outputs, in header order;
 * signed fields are two's-complement patterns within their width.  Every
 * line, the last included, ends with "\n".  In version 2 and readmemh a
 * vector line may end in a comment, " // " and printable text up to the
 * newline (where a captured vector came from: "// px 12,40"), which
 * $readmemh skips; header lines may add "// from: ..." (what was
 * captured).
 *
 * readmemh (F.hex): the version-2 header plus "// format: readmemh", then
 * one word per vector: every field concatenated, the first field in the
 * most significant bits, as ceil(B/4) hex digits (B = the sum of the
 * field widths):
 *
 *     B-1                                                0
 *    +--------+--------+-------+-------+------+----------+
 *    |   a    |   b    |   q   |   r   |  dz  |  cycles  |   {a, b, q, r, dz, cycles}
 *    +--------+--------+-------+-------+------+----------+
 *                                                  ^ off = 0
 *
 * The reader takes all three; the writer makes each (readmemh with its
 * .svh of localparams beside it).
 */
#ifndef VEC_H
#define VEC_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "pn_types.h"
#include "util/rng.h"

typedef enum vec_unit {
    VEC_SQRT, VEC_DIV, VEC_MUL, VEC_FX, VEC_PEE, VEC_RENORM, VEC_LIGHT, VEC_ENVMAP, VEC_NUNIT
} vec_unit;
/* The sets a file may name; frame: operands captured from the machine
 * rendering a frame (vec_capture.h). */
typedef enum vec_set { VEC_CORNER, VEC_RANDOM, VEC_EXHAUSTIVE, VEC_FRAME, VEC_NSET } vec_set;
typedef enum vec_format { VEC_FMT_V1, VEC_FMT_V2, VEC_FMT_READMEMH } vec_format;

#define VEC_MAXP 10        /* most parameters of a unit */
#define VEC_MAXF 672       /* most fields in a line */
#define VEC_CYCLE_BITS 16  /* width of the cycles field */
#define VEC_MAX_PATTERNS (3 + 4 * 128)
#define VEC_EXHAUSTIVE_LOG2_MAX 32 /* exhaustive sets up to 2^32 vectors */
#define VEC_MAX_COUNT (1ull << VEC_EXHAUSTIVE_LOG2_MAX) /* random sets as many */

/* A unit's parameters: v[i] is the i-th of vec_unit_params(unit). */
typedef struct vec_params {
    vec_unit unit;
    int v[VEC_MAXP];
} vec_params;
/* The arithmetic units' parameters (sqrt, div, mul), in this order. */
enum { VEC_P_WIDTH, VEC_P_FRAC, VEC_P_RADIX, VEC_P_SIGNED };

/* One parameter: its header key (the option is --key, '_' written '-'). */
typedef struct vec_pdef {
    const char *name;
    int lo, hi;                /* range */
    const char *const *names;  /* enumerated: the value names (header and
                                * option spell the name), NULL-terminated */
    int flag;                  /* 0/1: the option is --key / --no-key */
    int need;                  /* no default: must be given */
    const char *what;          /* for --help */
} vec_pdef;

typedef struct vec_field {
    char name[12];
    int bits, digits;
    int off;               /* LSB position in the packed (readmemh) word */
} vec_field;
typedef struct vec_layout {
    int nin, nf;           /* inputs, all fields */
    vec_field f[VEC_MAXF]; /* inputs then outputs */
    int line_len;          /* length of a text vector line, "\n" included */
    int bits;              /* sum of the field widths: the packed word */
} vec_layout;

/* ---- the unit registry (vec_units.c) ---- */
const char *vec_unit_name(vec_unit u);
int vec_unit_parse(const char *s, vec_unit *u);   /* 0 or -1 */
/* "sqrt, div or mul": every unit, for messages. */
const char *vec_unit_list(void);
const char *vec_set_name(vec_set s);
int vec_set_parse(const char *s, vec_set *out);   /* 0 or -1 */
const char *vec_format_name(vec_format f);        /* "v1", "v2", "readmemh" */
int vec_format_parse(const char *s, vec_format *out);
/* The unit's parameters; *n gets their number. */
const vec_pdef *vec_unit_params(vec_unit u, int *n);
/* Index of parameter name in the unit, or -1. */
int vec_param_index(vec_unit u, const char *name);
/* Built-in defaults of every parameter. */
void vec_params_default(vec_params *p, vec_unit u);
/* The defaults for the machine configuration c: the parameters of the
 * machine's own instance of the unit (radix, widths, fraction bits...). */
struct pn_config;
void vec_params_from_config(vec_params *p, vec_unit u, const struct pn_config *c);
/* 0 if the parameters are valid for their unit; else -1 and a message in
 * msg.  cli selects how a parameter is named: "--width 200" or "width=200". */
int vec_params_check(const vec_params *p, int cli, char *msg, size_t n);
/* "width=W frac=F radix=R signed=S": the header's params line. */
void vec_params_str(const vec_params *p, char *buf, size_t n);
/* The value text of parameter i ("16", "RND_CONV"). */
void vec_param_value_str(const vec_params *p, int i, char *buf, size_t n);
/* Parse the value text of parameter i; 0 or -1. */
int vec_param_value_parse(vec_unit u, int i, const char *s, int *out);
/* A file name for a set: "<unit>_w<W>[_f<F>][_s]_r<R>_<set>.vec". */
void vec_file_name(const vec_params *p, vec_set set, char *buf, size_t n);
void vec_layout_of(const vec_params *p, vec_layout *l);
/* Inputs outside the unit's contract beyond their field widths (say a
 * row outside the region): 0, or -1 naming the field in msg.  The reader
 * checks every vector with it. */
int vec_check_inputs(const vec_params *p, const pn_u128 *v, char *msg, size_t n);
/* Index of field name in l, or -1. */
int vec_field_index(const vec_layout *l, const char *name);
/* Latency of one operation of an arithmetic unit, from its header. */
unsigned vec_latency(const vec_params *p);

/* ---- hex text (vec_fmt.c) ---- */
/* Write v as exactly `digits` lowercase hex digits (v must fit). */
void vec_put_hex(char *dst, pn_u128 v, int digits);
/* One text vector line of l's fields from v[0..nf-1]; returns its length. */
size_t vec_format_line(const vec_layout *l, const pn_u128 *v, char *dst);
/* One packed word (ceil(bits/4) digits and "\n"); returns its length. */
size_t vec_format_word(const vec_layout *l, const pn_u128 *v, char *dst);
/* Parse exactly len (at most 32) lowercase hex digits; 0, or -1 at a bad
 * character (its offset in *bad). */
int vec_parse_hex(const char *s, size_t len, pn_u128 *out, size_t *bad);
/* Fields from a packed word of exactly ceil(l->bits/4) valid digits. */
void vec_unpack_word(const vec_layout *l, const char *s, pn_u128 *v);

/* What a header says besides the layout. */
typedef struct vec_header_info {
    vec_format format;
    vec_params p;
    vec_set set;
    uint64_t seed;
    uint64_t count;
    char from[200];        /* "// from: ..." (version 2; "" none) */
} vec_header_info;

#define VEC_COMMENT_MAX 96 /* a vector line's comment, NUL included */
/* The header block into buf; returns its length, or 0 if n is too small. */
size_t vec_header(const vec_header_info *h, char *buf, size_t n);
/* The .svh beside a readmemh file named hexname (its base name is used). */
int vec_write_svh(FILE *fp, const vec_header_info *h, const char *hexname);

/* ---- units' computation (vec_units.c) ---- */
/* Scratch a unit needs to compute (evaluator state and the like). */
typedef struct vec_engine vec_engine;
vec_engine *vec_engine_new(const vec_params *p);
void vec_engine_free(vec_engine *e);
/* Computes the outputs (v[nin..nf-1]) from the inputs (v[0..nin-1]) with
 * the fast twin (clocked = 0) or the clocked model. */
void vec_engine_compute(vec_engine *e, pn_u128 *v, int clocked);
/* The same as an engine made, used and freed. */
void vec_compute(const vec_params *p, pn_u128 *v, int clocked);

/* ---- sets and generation (vec_gen.c) ---- */
/* TestFloat-style integer patterns of a width (1..128), deduplicated, in a
 * fixed order: 0, 1, all ones, single bits (LSB first), runs of leading
 * ones (1..W long), trailing-ones masks (1..W long), all ones but one bit
 * (LSB first).  Returns how many; out holds VEC_MAX_PATTERNS. */
size_t vec_corner_patterns(int width, pn_u128 *out);

/* Input vectors of nin fields, row-major (a corner set). */
typedef struct vec_tab {
    pn_u128 *v;
    uint64_t n, cap;
    int nin;
} vec_tab;

typedef struct vec_gen {
    vec_params p;
    vec_set set;
    uint64_t seed, count, next;
    size_t npat;
    pn_u128 pat[VEC_MAX_PATTERNS]; /* corner patterns of the first input's width */
    vec_tab tab;                   /* the corner set's inputs */
    pn_u128 keep[VEC_MAXF];        /* a unit's inputs kept across vectors */
    rng r;
} vec_gen;

/* Prepares a set.  count is used by the random set only.  Returns 0, or
 * -1 with a message (an exhaustive set larger than 2^32, a random count
 * outside 1..VEC_MAX_COUNT, a set
 * the unit does not have).  Free with vec_gen_free. */
int vec_gen_init(vec_gen *g, const vec_params *p, vec_set set, uint64_t count,
                 uint64_t seed, char *msg, size_t n);
/* The next vector's inputs into v[0..nin-1]; 0 when the set is done. */
int vec_gen_next(vec_gen *g, pn_u128 *v);
void vec_gen_free(vec_gen *g);
/* Writes the whole file (header and every vector, outputs by the fast
 * twin) to fp in format fmt (readmemh: the .hex; the .svh is
 * vec_write_svh's).  0, -1 on a write error, -2 if a unit gave an output
 * wider than its field (a unit bug). */
int vec_gen_write(vec_gen *g, vec_format fmt, FILE *fp);
/* The writer under it, for any source of vectors (a capture from a
 * rendered frame, say): next fills every field of the next vector and
 * optionally its comment (VEC_COMMENT_MAX bytes, "" before each call;
 * version 1 drops comments), and returns 1, 0 at the end, -1 on failure;
 * h->count must be the number it gives.  Returns as vec_gen_write (-2: a
 * field wider than its width). */
typedef int (*vec_source)(void *ctx, pn_u128 *v, char *comment);
int vec_write(FILE *fp, const vec_header_info *h, vec_source next, void *ctx);

/* ---- the line reader (vec_read.c) ---- */
typedef struct vec_reader vec_reader;
/* Reads and checks the header of any version from fp (name is for
 * messages).  NULL on a malformed header, with "name:line: message" in
 * err (or "name: message" when no line is at fault). */
vec_reader *vec_reader_open(FILE *fp, const char *name, char *err, size_t errlen);
/* The same, but a malformed header still gives the reader (NULL only when
 * out of memory): vec_reader_next then returns -1 and vec_reader_error*
 * say what and where. */
vec_reader *vec_reader_begin(FILE *fp, const char *name);
/* The header: format, unit and parameters, set, seed, count (when the
 * file gives one; has_count says), and the field layout. */
const vec_header_info *vec_reader_header(const vec_reader *r, int *has_count);
const vec_layout *vec_reader_layout(const vec_reader *r);
/* The next vector: every field into v[0..nf-1], its 1-based line in *line.
 * 1 a vector, 0 the end (the count checked), -1 malformed (the message by
 * vec_reader_error).  After 0 or -1 it keeps returning the same. */
int vec_reader_next(vec_reader *r, pn_u128 *v, uint64_t *line);
/* The comment of the vector vec_reader_next returned last ("" none). */
const char *vec_reader_comment(const vec_reader *r);
/* "name:line: message" of the last failure ("" if none). */
const char *vec_reader_error(const vec_reader *r);
/* The same message without "name:line: ", and its line (0: no line). */
const char *vec_reader_error_msg(const vec_reader *r, uint64_t *line);
void vec_reader_close(vec_reader *r);

/* ---- verification (vec_verify.c) ---- */
typedef struct vec_verify_opts {
    uint64_t max_errors;   /* mismatches to report */
    const char *ignore;    /* comma-separated output fields not compared, or NULL */
    const char *skip;      /* a 1-bit output: skip lines where the model sets it, or NULL */
} vec_verify_opts;

/* Comparing outputs, and the mismatch report: verify compares a file with
 * the clocked model, hil a device with the file. */
typedef struct vec_cmp {
    const vec_layout *l;
    uint8_t cmp[VEC_MAXF];     /* 1: an output compared */
    int all;                   /* every output compared */
    uint64_t max_errors, checked, mismatches;
} vec_cmp;
/* Compares every output but the comma-separated ignore list (NULL: none).
 * 0, or 2 with "--ignore X: unit U has no output named 'X' (outputs: ...)"
 * in err. */
int vec_cmp_init(vec_cmp *c, const vec_layout *l, vec_unit u, const char *ignore, uint64_t max_errors,
                 char *err, size_t n);
/* Counts one vector.  On a mismatch returns 1 and, for the first
 * max_errors, writes "line L: INPUTS => got G expected E\n" to dst (else
 * ""); dst holds VEC_CMP_LINE(l) bytes.  0 on a match. */
int vec_cmp_check(vec_cmp *c, uint64_t line, const pn_u128 *got, const pn_u128 *want, char *dst);
#define VEC_CMP_LINE(l) (2 * (size_t)(l)->line_len + 64)
/* The input fields of v as a file writes them ("0000 0001") into dst. */
const char *vec_cmp_inputs(const vec_cmp *c, const pn_u128 *v, char *dst);

typedef struct vec_verify_result {
    vec_header_info h;
    uint64_t checked, mismatches, skipped;
    uint64_t err_line;    /* malformed file: the line (0: not a line) */
    char err[320];        /* malformed file or bad option: what is wrong */
    char *report;         /* the first max_errors mismatch lines, malloc'd */
    size_t report_len;
} vec_verify_result;

/* Reads a vector file from fp and recomputes every line with the clocked
 * model.  Returns 0 (all match), 1 (mismatches: the first max_errors of
 * them in r->report as "line L: inputs => got G expected E\n"), or 2
 * (malformed, or an --ignore/--skip naming no suitable field: r->err_line,
 * r->err).  Free r->report with vec_result_free. */
int vec_verify(FILE *fp, const char *name, const vec_verify_opts *o, vec_verify_result *r);
void vec_result_free(vec_verify_result *r);

/* ---- unit waveforms (vec_trace.c) ---- */
/* One operation of p's clocked model on the inputs in[0..nin-1], every
 * register at every clock edge, as VCD to fp (docs/vectors.md: trace);
 * the clocked model's outputs into out[nin..nf-1] (out may be NULL).  0,
 * or -1 with msg (a unit without a clocked model, a write error). */
int vec_trace(FILE *fp, const vec_params *p, const pn_u128 *in, pn_u128 *out, char *msg, size_t n);

#endif
