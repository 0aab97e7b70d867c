/* vec_read.c — the strict line reader of vector files, every version and
 * format.  A malformed file is reported with the line and what is wrong;
 * the first bad thing wins. */
#include "vectors/vec.h"
#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#define RD_BUF (1u << 20)
#define RD_MAX_HEADER_LINE 65536   /* a header line names up to VEC_MAXF fields */

/* ---- a line reader over large fread blocks ---- */
typedef struct lreader {
    FILE *fp;
    char *buf;
    size_t pos, end, max;
    int eof;
    uint64_t lineno;
} lreader;

enum { LR_LINE = 1, LR_EOF = 0, LR_LONG = -1, LR_IOERR = -2 };

/* The next line without its "\n" (*nl tells whether it had one). */
static int lr_next(lreader *r, const char **line, size_t *len, int *nl)
{
    for (;;) {
        char *s = r->buf + r->pos;
        size_t have = r->end - r->pos;
        char *e = memchr(s, '\n', have);
        if (!e && have >= r->max) { r->lineno++; return LR_LONG; }
        if (e || (r->eof && have)) {
            *line = s;
            *len = e ? (size_t)(e - s) : have;
            *nl = e != NULL;
            r->pos += *len + (e != NULL);
            r->lineno++;
            return LR_LINE;
        }
        if (r->eof) return LR_EOF;
        memmove(r->buf, s, have);
        r->pos = 0;
        r->end = have;
        size_t got = fread(r->buf + have, 1, RD_BUF - have, r->fp);
        if (got == 0) {
            if (ferror(r->fp)) return LR_IOERR;
            r->eof = 1;
        }
        r->end += got;
    }
}

enum { H_UNIT, H_PARAMS, H_SET, H_SEED, H_COUNT, H_INPUTS, H_OUTPUTS, H_FORMAT, H_FROM, H_N };
static const char *const hkeys[H_N] = {"unit", "params", "set", "seed", "count", "inputs", "outputs", "format", "from"};

struct vec_reader {
    lreader lr;
    vec_header_info h;
    vec_layout l;
    int has_count;
    int state;            /* 1 reading, 0 ended, -1 failed */
    const char *pfx;      /* "# " or "// " */
    size_t pfxlen;
    uint64_t nvec, header_lines, count_line;
    const char *pend;     /* the first vector line, read with the header */
    size_t pend_len;
    int pend_nl;
    uint64_t err_line;
    char msg[320], err[4400], name[4000];
    char val[H_N][RD_MAX_HEADER_LINE];
    uint64_t hline[H_N];  /* 0: absent */
    const char *comment;  /* the last vector's, in the line buffer */
    size_t comment_len;
};

static int fail(vec_reader *r, uint64_t line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int fail(vec_reader *r, uint64_t line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->msg, sizeof r->msg, fmt, ap);
    va_end(ap);
    r->err_line = line;
    if (line) snprintf(r->err, sizeof r->err, "%s:%llu: %s", r->name, (unsigned long long)line, r->msg);
    else snprintf(r->err, sizeof r->err, "%s: %s", r->name, r->msg);
    r->state = -1;
    return -1;
}

static int parse_u64(const char *s, uint64_t *out)
{
    if (*s < '0' || *s > '9') return -1;
    char *end;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (*end || errno) return -1;
    *out = v;
    return 0;
}

/* "key=value ...": every parameter of the unit exactly once, any order. */
static int parse_params(vec_reader *r, uint64_t ln, char *s, vec_params *p)
{
    int np, seen[VEC_MAXP] = {0};
    const vec_pdef *pd = vec_unit_params(p->unit, &np);
    char *save = NULL;
    for (char *tok = strtok_r(s, " ", &save); tok; tok = strtok_r(NULL, " ", &save)) {
        char *eq = strchr(tok, '=');
        if (!eq) return fail(r, ln, "params: '%s' is not key=value", tok);
        *eq = 0;
        int k = vec_param_index(p->unit, tok);
        if (k < 0) return fail(r, ln, "params: unknown parameter '%s' for %s", tok, vec_unit_name(p->unit));
        if (seen[k]) return fail(r, ln, "params: '%s' given twice", tok);
        if (vec_param_value_parse(p->unit, k, eq + 1, &p->v[k])) {
            if (pd[k].names) return fail(r, ln, "params: %s='%s' is not a %s value", tok, eq + 1, tok);
            return fail(r, ln, "params: %s='%s' is not a small %sinteger", tok, eq + 1,
                        pd[k].lo < 0 ? "" : "unsigned ");
        }
        seen[k] = 1;
    }
    for (int k = 0; k < np; k++)
        if (!seen[k]) {
            char all[200] = "";
            for (int j = 0, o = 0; j < np; j++)
                o += snprintf(all + o, sizeof all - (size_t)o, "%s%s", j ? ", " : "", pd[j].name);
            return fail(r, ln, "params: '%s' is missing (need %s)", pd[k].name, all);
        }
    char msg[200];
    if (vec_params_check(p, 0, msg, sizeof msg)) return fail(r, ln, "params: %s", msg);
    return 0;
}

static void field_list(const vec_layout *l, int lo, int hi, char *buf, size_t n)
{
    size_t o = 0;
    buf[0] = 0;
    for (int i = lo; i < hi && o < n; i++)
        o += (size_t)snprintf(buf + o, n - o, "%s%s:%d", i > lo ? " " : "", l->f[i].name, l->f[i].bits);
}

/* Checks the collected header; firstvec is the line after it. */
static int check_header(vec_reader *r, uint64_t firstvec)
{
    vec_header_info *h = &r->h;
    for (int k = 0; k < H_N; k++)
        if (!r->hline[k] && k != H_COUNT && k != H_FORMAT && k != H_FROM)
            return fail(r, firstvec, "missing header line '%s%s: ...' before the vectors", r->pfx, hkeys[k]);
    vec_unit u;
    if (vec_unit_parse(r->val[H_UNIT], &u))
        return fail(r, r->hline[H_UNIT], "unknown unit '%s' (%s)", r->val[H_UNIT], vec_unit_list());
    vec_params_default(&h->p, u);
    if (parse_params(r, r->hline[H_PARAMS], r->val[H_PARAMS], &h->p)) return -1;
    if (vec_set_parse(r->val[H_SET], &h->set))
        return fail(r, r->hline[H_SET], "unknown set '%s' (corner, random, exhaustive or frame)", r->val[H_SET]);
    if (parse_u64(r->val[H_SEED], &h->seed))
        return fail(r, r->hline[H_SEED], "seed '%s' is not an unsigned 64-bit integer", r->val[H_SEED]);
    r->has_count = r->hline[H_COUNT] != 0;
    if (r->has_count && parse_u64(r->val[H_COUNT], &h->count))
        return fail(r, r->hline[H_COUNT], "count '%s' is not an unsigned integer", r->val[H_COUNT]);
    if (r->hline[H_FROM]) snprintf(h->from, sizeof h->from, "%.*s", (int)sizeof h->from - 1, r->val[H_FROM]);
    if (r->hline[H_FORMAT]) {
        if (strcmp(r->val[H_FORMAT], "readmemh"))
            return fail(r, r->hline[H_FORMAT], "unknown format '%s' (the only one is readmemh)", r->val[H_FORMAT]);
        h->format = VEC_FMT_READMEMH;
    }
    vec_layout_of(&h->p, &r->l);
    static char want[RD_MAX_HEADER_LINE];
    char ps[400];
    vec_params_str(&h->p, ps, sizeof ps);
    field_list(&r->l, 0, r->l.nin, want, sizeof want);
    if (strcmp(want, r->val[H_INPUTS]))
        return fail(r, r->hline[H_INPUTS], "inputs '%.60s' do not match unit %s %s (expected '%.200s')",
                    r->val[H_INPUTS], vec_unit_name(u), ps, want);
    field_list(&r->l, r->l.nin, r->l.nf, want, sizeof want);
    if (strcmp(want, r->val[H_OUTPUTS]))
        return fail(r, r->hline[H_OUTPUTS], "outputs '%.60s' do not match unit %s %s (expected '%.200s')",
                    r->val[H_OUTPUTS], vec_unit_name(u), ps, want);
    size_t need = (size_t)(h->format == VEC_FMT_READMEMH ? (r->l.bits + 3) / 4 + 1 : r->l.line_len);
    r->lr.max = need + 64 + VEC_COMMENT_MAX > 4096 ? need + 64 + VEC_COMMENT_MAX : 4096;
    return 0;
}

/* One header line (not the first): "# key: value" or "// key: value". */
static int header_line(vec_reader *r, uint64_t ln, const char *s, size_t len)
{
    if (memchr(s, 0, len)) return fail(r, ln, "NUL byte in a header line");
    size_t p = r->pfxlen;
    if (len < p || memcmp(s, r->pfx, p)) return fail(r, ln, "header lines start with '%s'", r->pfx);
    size_t klen = 0; /* the key: lowercase letters after the prefix */
    while (p + klen < len && s[p + klen] >= 'a' && s[p + klen] <= 'z') klen++;
    int k = 0;
    while (k < H_N && (strlen(hkeys[k]) != klen || memcmp(s + p, hkeys[k], klen))) k++;
    if ((k == H_FORMAT || k == H_FROM) && r->h.format == VEC_FMT_V1)
        return fail(r, ln, "header '%s' is for version 2 files", hkeys[k]);
    if (k == H_N) {
        size_t shown = klen ? klen : len - p;
        return fail(r, ln, "unknown header '%.*s'", (int)(shown > 40 ? 40 : shown), s + p);
    }
    const char *colon = s + p + klen;
    if (colon + 2 >= s + len || colon[0] != ':' || colon[1] != ' ')
        return fail(r, ln, "header '%s' needs '%s%s: VALUE'", hkeys[k], r->pfx, hkeys[k]);
    if (r->hline[k]) return fail(r, ln, "header '%s' given twice (first on line %llu)", hkeys[k],
                                 (unsigned long long)r->hline[k]);
    size_t vlen = (size_t)(s + len - (colon + 2));
    memcpy(r->val[k], colon + 2, vlen);
    r->val[k][vlen] = 0;
    r->hline[k] = ln;
    return 0;
}

static int io_fail(vec_reader *r, int k)
{
    if (k == LR_LONG) return fail(r, r->lr.lineno, "line longer than %zu bytes", r->lr.max);
    fail(r, 0, "%s", strerror(errno ? errno : EIO));
    snprintf(r->err, sizeof r->err, "cannot read %s: %s", r->name, r->msg); /* as an open failure says */
    return -1;
}

vec_reader *vec_reader_begin(FILE *fp, const char *name)
{
    vec_reader *r = calloc(1, sizeof *r);
    char *buf = malloc(RD_BUF);
    if (!r || !buf) {
        free(r);
        free(buf);
        return NULL;
    }
    snprintf(r->name, sizeof r->name, "%s", name);
    r->lr = (lreader){fp, buf, 0, 0, RD_MAX_HEADER_LINE, 0, 0};
    r->state = 1;
    const char *s;
    size_t len;
    int nl, k;
    while (r->state == 1 && (k = lr_next(&r->lr, &s, &len, &nl)) == LR_LINE) {
        uint64_t ln = r->lr.lineno;
        if (!nl) { fail(r, ln, "the last line has no newline (truncated file?)"); break; }
        if (ln == 1) {
            static const char m1[] = "# pnsim-vectors 1", m2[] = "// pnsim-vectors 2";
            if (len == sizeof m1 - 1 && !memcmp(s, m1, len)) {
                r->h.format = VEC_FMT_V1;
                r->pfx = "# ";
            } else if (len == sizeof m2 - 1 && !memcmp(s, m2, len)) {
                r->h.format = VEC_FMT_V2;
                r->pfx = "// ";
            } else {
                fail(r, 1, "not a pnsim vector file (the first line must be '%s' or '%s')", m1, m2);
                break;
            }
            r->pfxlen = strlen(r->pfx);
            continue;
        }
        if (len && (s[0] == '#' || s[0] == '/')) { /* either version's comment */
            header_line(r, ln, s, len);
            continue;
        }
        r->header_lines = ln - 1;
        if (check_header(r, ln)) break;
        r->pend = s;
        r->pend_len = len;
        r->pend_nl = nl;
        break;
    }
    if (r->state == 1 && !r->pend) {
        if (k != LR_EOF) io_fail(r, k);
        else if (r->lr.lineno == 0) fail(r, 0, "empty file");
        else if (!check_header(r, r->lr.lineno + 1)) fail(r, r->lr.lineno + 1, "no vectors after the header");
    }
    return r;
}

vec_reader *vec_reader_open(FILE *fp, const char *name, char *err, size_t errlen)
{
    vec_reader *r = vec_reader_begin(fp, name);
    if (!r) {
        snprintf(err, errlen, "%s: out of memory", name);
        return NULL;
    }
    if (r->state != 1) {
        snprintf(err, errlen, "%s", r->err);
        vec_reader_close(r);
        return NULL;
    }
    return r;
}

/* ---- vector lines ---- */

/* Diagnoses a text line that is not exactly l's shape or holds a bad
 * field; the caller found something wrong. */
static int bad_line(vec_reader *r, uint64_t ln, const char *s, size_t len)
{
    const vec_layout *l = &r->l;
    if (len && (s[0] == '#' || s[0] == '/')) return fail(r, ln, "header line after the vectors");
    if (len && s[len - 1] == '\r') return fail(r, ln, "carriage return at the end of the line (DOS line ends)");
    int nf = 1;
    for (size_t i = 0; i < len; i++) nf += s[i] == ' ';
    if (len == 0 || nf != l->nf) {
        char names[400];
        size_t o = 0;
        for (int i = 0; i < l->nf && o < 300; i++)
            o += (size_t)snprintf(names + o, sizeof names - o, "%s%s", i ? " " : "", l->f[i].name);
        if (o >= 300) snprintf(names + o, sizeof names - o, " ...");
        return fail(r, ln, "%d fields, expected %d (%s)", len ? nf : 0, l->nf, names);
    }
    const char *f = s;
    for (int i = 0; i < l->nf; i++) {
        const char *e = memchr(f, ' ', (size_t)(s + len - f));
        size_t n = e ? (size_t)(e - f) : (size_t)(s + len - f);
        size_t bad;
        pn_u128 v;
        if (n != (size_t)l->f[i].digits)
            return fail(r, ln, "field %s has %zu hex digits, expected %d", l->f[i].name, n, l->f[i].digits);
        if (vec_parse_hex(f, n, &v, &bad)) {
            unsigned char c = (unsigned char)f[bad];
            if (c > ' ' && c < 127)
                return fail(r, ln, "field %s: '%c' is not a lowercase hex digit", l->f[i].name, c);
            return fail(r, ln, "field %s: byte 0x%02x is not a lowercase hex digit", l->f[i].name, c);
        }
        if (v > pn_mask(l->f[i].bits))
            return fail(r, ln, "field %s: %.*s is wider than %d bits", l->f[i].name, (int)n, f, l->f[i].bits);
        f += n + 1;
    }
    return fail(r, ln, "malformed vector line");
}

/* Parses a text line of exactly l's shape into v; -1 if anything is off. */
static int parse_line(const vec_layout *l, const char *s, size_t len, pn_u128 *v)
{
    if (len + 1 != (size_t)l->line_len) return -1;
    for (int i = 0; i < l->nf; i++) {
        int n = l->f[i].digits;
        if (vec_parse_hex(s, (size_t)n, &v[i], NULL) || v[i] > pn_mask(l->f[i].bits)) return -1;
        s += n;
        if (i + 1 < l->nf && *s++ != ' ') return -1;
    }
    return 0;
}

/* A readmemh word: exactly ceil(B/4) digits, nothing above bit B-1. */
static int parse_word(vec_reader *r, uint64_t ln, const char *s, size_t len, pn_u128 *v)
{
    const vec_layout *l = &r->l;
    size_t nd = (size_t)(l->bits + 3) / 4, bad;
    pn_u128 top;
    if (len && (s[0] == '#' || s[0] == '/')) return fail(r, ln, "header line after the vectors");
    if (len && s[len - 1] == '\r') return fail(r, ln, "carriage return at the end of the line (DOS line ends)");
    for (size_t i = 0; i < len; i++)
        if (!((s[i] >= '0' && s[i] <= '9') || (s[i] >= 'a' && s[i] <= 'f'))) {
            if (len != nd) break; /* the length is the clearer message */
            unsigned char c = (unsigned char)s[i];
            if (c == ' ') return fail(r, ln, "word: a space (a readmemh line is one packed word)");
            if (c > ' ' && c < 127) return fail(r, ln, "word: '%c' is not a lowercase hex digit", c);
            return fail(r, ln, "word: byte 0x%02x is not a lowercase hex digit", c);
        }
    if (len != nd) return fail(r, ln, "word has %zu characters, expected %zu hex digits", len, nd);
    if (vec_parse_hex(s, 1, &top, &bad) == 0 && (top >> (l->bits - 4 * ((int)nd - 1))) != 0)
        return fail(r, ln, "word is wider than %d bits (the first digit is at most %x)", l->bits,
                    (unsigned)pn_mask(l->bits - 4 * ((int)nd - 1)));
    vec_unpack_word(l, s, v);
    return 0;
}

/* A trailing " // text" (version 2, readmemh): cut off, kept for
 * vec_reader_comment.  -1 on a malformed one. */
static int split_comment(vec_reader *r, uint64_t ln, const char *s, size_t *len)
{
    r->comment = "";
    r->comment_len = 0;
    const char *c = r->h.format == VEC_FMT_V1 || *len < 4 ? NULL : memchr(s, '/', *len);
    if (!c) return 0;
    if (c == s) return 0; /* a line of its own: "header line after the vectors" */
    if (c[-1] != ' ' || c + 1 >= s + *len || c[1] != '/')
        return fail(r, ln, "a comment is ' // text' at the end of a vector line");
    size_t n = (size_t)(s + *len - (c + 2));
    const char *t = c + 2 + (n && c[2] == ' ');
    n -= (size_t)(t - (c + 2));
    for (size_t i = 0; i < n; i++)
        if ((unsigned char)t[i] < ' ' || (unsigned char)t[i] > '~') return fail(r, ln, "comment: byte 0x%02x is not printable", (unsigned char)t[i]);
    r->comment = t;
    r->comment_len = n < VEC_COMMENT_MAX - 1 ? n : VEC_COMMENT_MAX - 1;
    *len = (size_t)(c - 1 - s);
    return 0;
}

const char *vec_reader_comment(const vec_reader *r)
{
    static __thread char b[VEC_COMMENT_MAX];
    snprintf(b, sizeof b, "%.*s", (int)r->comment_len, r->comment ? r->comment : "");
    return b;
}

int vec_reader_next(vec_reader *r, pn_u128 *v, uint64_t *line)
{
    if (r->state != 1) return r->state;
    const char *s;
    size_t len;
    int nl, k;
    if (r->pend) {
        s = r->pend;
        len = r->pend_len;
        nl = r->pend_nl;
        r->pend = NULL;
        k = LR_LINE;
    } else {
        k = lr_next(&r->lr, &s, &len, &nl);
    }
    uint64_t ln = r->lr.lineno;
    if (k == LR_EOF) {
        if (r->has_count && r->h.count != r->nvec)
            return fail(r, r->hline[H_COUNT], "count says %llu vectors but the file holds %llu (lines %llu..%llu)",
                        (unsigned long long)r->h.count, (unsigned long long)r->nvec,
                        (unsigned long long)r->header_lines + 1, (unsigned long long)r->lr.lineno);
        r->state = 0;
        return 0;
    }
    if (k != LR_LINE) return io_fail(r, k);
    if (!nl) return fail(r, ln, "the last line has no newline (truncated file?)");
    if (split_comment(r, ln, s, &len)) return -1;
    if (r->h.format == VEC_FMT_READMEMH) {
        if (parse_word(r, ln, s, len, v)) return -1;
    } else if (parse_line(&r->l, s, len, v)) {
        return bad_line(r, ln, s, len);
    }
    char msg[240];
    if (vec_check_inputs(&r->h.p, v, msg, sizeof msg)) return fail(r, ln, "%s", msg);
    r->nvec++;
    if (line) *line = ln;
    return 1;
}

const vec_header_info *vec_reader_header(const vec_reader *r, int *has_count)
{
    if (has_count) *has_count = r->has_count;
    return &r->h;
}

const vec_layout *vec_reader_layout(const vec_reader *r) { return &r->l; }
const char *vec_reader_error(const vec_reader *r) { return r->err; }

const char *vec_reader_error_msg(const vec_reader *r, uint64_t *line)
{
    if (line) *line = r->err_line;
    return r->msg;
}

void vec_reader_close(vec_reader *r)
{
    if (!r) return;
    free(r->lr.buf);
    free(r);
}
