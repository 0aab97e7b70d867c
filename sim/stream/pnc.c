/* pnc.c — command-stream files: sections, checksums, reading, writing,
 * and cutting one region out of a stream. */
#include "stream/pnc.h"
#include "util/err.h"
#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

static const char magic[8] = {'P', 'N', 'S', 'I', 'M', 'C', 'M', 'D'};

enum { S_CONFIG, S_HOST, S_STREAM, S_SIDEBAND, S_CHECK, S_N };
static const char *const tags[S_N] = {"CONFIG", "HOST", "STREAM", "SIDEBAND", "CHECK"};

static uint64_t word_of(const char *s8)
{
    uint64_t w = 0;
    for (int i = 7; i >= 0; i--) w = w << 8 | (unsigned char)s8[i];
    return w;
}

static uint64_t tag_word(const char *tag)
{
    char b[8];
    memset(b, ' ', 8);
    memcpy(b, tag, strlen(tag));
    return word_of(b);
}

/* CRC-32 (IEEE 802.3, reflected, as zlib's) of words' little-endian bytes. */
static uint32_t crc_table[256];
static uint32_t crc_words(const uint64_t *w, size_t n)
{
    if (!crc_table[1])
        for (uint32_t i = 0; i < 256; i++) {
            uint32_t c = i;
            for (int k = 0; k < 8; k++) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
            crc_table[i] = c;
        }
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; i++)
        for (int b = 0; b < 8; b++) c = crc_table[(c ^ (uint32_t)(w[i] >> (8 * b))) & 0xffu] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

static size_t nblocks(size_t words) { return (words + PNC_BLOCK - 1) / PNC_BLOCK; }

/* ---- the HOST section: one "key value" line per field ---- */

typedef enum { HK_LONG, HK_INT, HK_DOUBLE, HK_MODE, HK_STR } hkind;
#define H(f, k) {#f, k, offsetof(pnc_host, ss.f), 0}
#define S(f) {#f, HK_STR, offsetof(pnc_host, f), sizeof ((pnc_host *)0)->f}
static const struct hkey { const char *name; hkind k; size_t off, size; } hkeys[] = {
    S(scene), S(view), S(variant), {"tess", HK_INT, offsetof(pnc_host, tess), 0},
    {"width", HK_INT, offsetof(pnc_host, so.w), 0},
    {"height", HK_INT, offsetof(pnc_host, so.h), 0},
    {"normals", HK_MODE, offsetof(pnc_host, so.mode), 0},
    {"degree", HK_INT, offsetof(pnc_host, so.degree), 0},
    H(tris, HK_LONG), H(culled_near, HK_LONG), H(culled_range, HK_LONG), H(empty, HK_LONG),
    H(tri_regions, HK_LONG), H(regions_x, HK_INT), H(regions_y, HK_INT), H(normal_degree, HK_INT),
    H(depth_min, HK_DOUBLE), H(depth_max, HK_DOUBLE), H(drift_max_lsb, HK_DOUBLE), H(drift_over_lsb, HK_LONG),
    H(drift_meas_max_lsb, HK_DOUBLE), H(drift_meas_over_lsb, HK_LONG),
};
#undef H
#undef S
#define NHKEYS (sizeof hkeys / sizeof hkeys[0])
static const char *const mode_names[] = {"linear", "poly", "exact"};

void pnc_host_set(pnc_host *h, const setup_stats *ss, const setup_opts *so, const render_id *id)
{
    memset(h, 0, sizeof *h);
    h->ss = *ss;
    h->so = *so;
    h->so.threads = 0;
    snprintf(h->scene, sizeof h->scene, "%s", id && id->scene ? id->scene : "");
    snprintf(h->view, sizeof h->view, "%s", id && id->view ? id->view : "");
    snprintf(h->variant, sizeof h->variant, "%s", id && id->variant ? id->variant : "");
    h->tess = id ? id->tess : 0;
}

render_id pnc_host_id(const pnc_host *h)
{
    return (render_id){h->scene, h->view[0] ? h->view : NULL, h->variant[0] ? h->variant : NULL, h->tess};
}

static void host_write(FILE *f, const pnc_host *h)
{
    for (size_t i = 0; i < NHKEYS; i++) {
        const char *p = (const char *)h + hkeys[i].off;
        fprintf(f, "%s ", hkeys[i].name);
        switch (hkeys[i].k) {
        case HK_LONG: fprintf(f, "%ld\n", *(const long *)p); break;
        case HK_INT: fprintf(f, "%d\n", *(const int *)p); break;
        case HK_DOUBLE: fprintf(f, "%a\n", *(const double *)p); break; /* exact */
        case HK_STR: fprintf(f, "%s\n", p); break;
        default: fprintf(f, "%s\n", mode_names[*(const setup_mode *)p]);
        }
    }
}

/* 0, or -1 with "line L: what" in msg. */
static int host_read(char *text, pnc_host *h, char *msg, size_t n)
{
    int seen[NHKEYS] = {0}, line = 0;
    memset(h, 0, sizeof *h);
    for (char *s = text, *nl; *s; s = nl + 1) {
        line++;
        if (!(nl = strchr(s, '\n'))) { snprintf(msg, n, "line %d: no newline at the end", line); return -1; }
        *nl = 0;
        char *sp = strchr(s, ' ');
        size_t k = 0;
        while (k < NHKEYS && (!sp || strlen(hkeys[k].name) != (size_t)(sp - s) || strncmp(hkeys[k].name, s, (size_t)(sp - s))))
            k++;
        if (k == NHKEYS) {
            snprintf(msg, n, "line %d: unknown key '%.*s'", line, sp && sp - s < 40 ? (int)(sp - s) : 40, s);
            return -1;
        }
        if (seen[k]++) { snprintf(msg, n, "line %d: key '%s' given twice", line, hkeys[k].name); return -1; }
        char *v = sp + 1, *end = v;
        char *p = (char *)h + hkeys[k].off;
        errno = 0;
        switch (hkeys[k].k) {
        case HK_LONG: *(long *)p = strtol(v, &end, 10); break;
        case HK_INT: {
            long x = strtol(v, &end, 10);
            if (x < -1000000000L || x > 1000000000L) errno = ERANGE;
            *(int *)p = (int)x;
            break;
        }
        case HK_DOUBLE: *(double *)p = strtod(v, &end); break;
        case HK_STR: /* the rest of the line, "" allowed */
            if (strlen(v) >= hkeys[k].size) errno = ERANGE;
            else snprintf(p, hkeys[k].size, "%s", v);
            end = v + strlen(v);
            break;
        default:
            for (int m = 0; m < 3; m++)
                if (!strcmp(v, mode_names[m])) *(setup_mode *)p = (setup_mode)m, end = v + strlen(v);
        }
        if ((end == v && hkeys[k].k != HK_STR) || *end || errno) {
            snprintf(msg, n, "line %d: %s: '%.40s' is not a valid value", line, hkeys[k].name, v);
            return -1;
        }
    }
    for (size_t k = 0; k < NHKEYS; k++)
        if (!seen[k]) { snprintf(msg, n, "key '%s' is missing", hkeys[k].name); return -1; }
    return 0;
}

/* ---- writing ---- */

typedef struct wbuf { uint64_t *w; size_t n, cap; int oom; } wbuf;

static void put(wbuf *b, uint64_t v)
{
    if (b->n == b->cap) {
        size_t cap = b->cap ? 2 * b->cap : 1 << 16;
        uint64_t *nw = realloc(b->w, cap * sizeof *nw);
        if (!nw) { b->oom = 1; return; }
        b->w = nw;
        b->cap = cap;
    }
    b->w[b->n++] = v;
}

static void put_text(wbuf *b, int sec, const char *s, size_t len)
{
    put(b, tag_word(tags[sec]));
    put(b, 1 + (len + 7) / 8);
    put(b, len);
    for (size_t i = 0; i < len; i += 8) {
        char c[8] = {0};
        memcpy(c, s + i, len - i < 8 ? len - i : 8);
        put(b, word_of(c));
    }
}

int pnc_write(FILE *fp, const pn_config *cfg, const pnc_host *h, const cmdbuf *cb)
{
    wbuf b = {0};
    char *text = NULL;
    size_t len = 0;
    put(&b, word_of(magic));
    put(&b, PNC_VERSION);
    FILE *m = open_memstream(&text, &len);
    if (!m) return -1;
    config_write_ini(m, cfg, 0);
    if (fclose(m)) { free(text); return -1; }
    put_text(&b, S_CONFIG, text, len);
    free(text);
    if (!(m = open_memstream(&text, &len))) { free(b.w); return -1; }
    host_write(m, h);
    if (fclose(m)) { free(text); free(b.w); return -1; }
    put_text(&b, S_HOST, text, len);
    free(text);
    put(&b, tag_word(tags[S_STREAM]));
    put(&b, cb->n);
    for (size_t i = 0; i < cb->n; i++) put(&b, cb->w[i]);
    if (cb->nexact) {
        put(&b, tag_word(tags[S_SIDEBAND]));
        put(&b, 4 * cb->nexact);
        for (size_t i = 0; i < cb->nexact; i++) {
            const pee_i256 *x = &cb->exact[i];
            put(&b, (uint64_t)x->lo); put(&b, (uint64_t)(x->lo >> 64));
            put(&b, (uint64_t)x->hi); put(&b, (uint64_t)(x->hi >> 64));
        }
    }
    size_t covered = b.n, nb = nblocks(covered);
    put(&b, tag_word(tags[S_CHECK]));
    put(&b, (nb + 1) / 2);
    for (size_t k = 0; k < nb; k += 2) {
        uint64_t c = crc_words(b.w + k * PNC_BLOCK, k * PNC_BLOCK + PNC_BLOCK <= covered ? PNC_BLOCK : covered - k * PNC_BLOCK);
        if (k + 1 < nb) {
            size_t at = (k + 1) * PNC_BLOCK;
            c |= (uint64_t)crc_words(b.w + at, at + PNC_BLOCK <= covered ? PNC_BLOCK : covered - at) << 32;
        }
        put(&b, c);
    }
    int rc = b.oom ? -1 : 0;
    unsigned char out[8 * 4096];
    for (size_t i = 0; !rc && i < b.n; i += 4096) {
        size_t k = b.n - i < 4096 ? b.n - i : 4096;
        for (size_t j = 0; j < k; j++)
            for (int q = 0; q < 8; q++) out[8 * j + (size_t)q] = (unsigned char)(b.w[i + j] >> (8 * q));
        if (fwrite(out, 8, k, fp) != k) rc = -1;
    }
    free(b.w);
    return rc;
}

/* ---- reading ---- */

static int bad(const pnc_file *f, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int bad(const pnc_file *f, const char *fmt, ...)
{
    char m[600];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m, sizeof m, fmt, ap);
    va_end(ap);
    return err_usage("%s: %s", f->path, m);
}

/* The text payload of section at word at (payload p, nw words). */
static int text_of(const pnc_file *f, int sec, size_t at, const uint64_t *p, uint64_t nw, char **out)
{
    if (nw < 1 || p[0] > 8 * (nw - 1) || (p[0] + 7) / 8 != nw - 1)
        return bad(f, "word %zu: %s text of %llu bytes does not fill its %llu words", at + 2, tags[sec],
                   (unsigned long long)(nw ? p[0] : 0), (unsigned long long)nw);
    size_t len = (size_t)p[0];
    char *s = malloc(len + 1);
    if (!s) return bad(f, "out of memory");
    for (size_t i = 0; i < len; i++) {
        s[i] = (char)(p[1 + i / 8] >> (8 * (i % 8)));
        if (!s[i]) { free(s); return bad(f, "word %zu: NUL byte in the %s text", at + 3 + i / 8, tags[sec]); }
    }
    s[len] = 0;
    *out = s;
    return 0;
}

static int read_words(FILE *fp, pnc_file *f, uint64_t **w, size_t *n)
{
    size_t cap = 1 << 16, got = 0, k;
    unsigned char *buf = malloc(cap);
    if (!buf) return bad(f, "out of memory");
    while ((k = fread(buf + got, 1, cap - got, fp)) > 0) {
        got += k;
        if (got == cap) {
            unsigned char *nb = realloc(buf, cap *= 2);
            if (!nb) { free(buf); return bad(f, "out of memory"); }
            buf = nb;
        }
    }
    if (ferror(fp)) { free(buf); return bad(f, "read error: %s", strerror(errno)); }
    if (got % 8 && (got < 8 || memcmp(buf, magic, 8))) {
        free(buf);
        return bad(f, "word 0: not a pnsim command-stream file (no PNSIMCMD magic)");
    }
    if (got % 8) {
        free(buf);
        return bad(f, "word %zu: the file ends inside a word (%zu bytes): truncated", got / 8, got);
    }
    *n = got / 8;
    *w = malloc((*n ? *n : 1) * sizeof **w);
    if (!*w) { free(buf); return bad(f, "out of memory"); }
    for (size_t i = 0; i < *n; i++) {
        uint64_t v = 0;
        for (int q = 7; q >= 0; q--) v = v << 8 | buf[8 * i + (size_t)q];
        (*w)[i] = v;
    }
    free(buf);
    return 0;
}

static int sections(pnc_file *f, const uint64_t *w, size_t n, size_t at[S_N], uint64_t len[S_N])
{
    if (n < 2 || w[0] != word_of(magic)) return bad(f, "word 0: not a pnsim command-stream file (no PNSIMCMD magic)");
    if (w[1] != PNC_VERSION)
        return bad(f, "word 1: file version %llu; this pnsim reads version %d", (unsigned long long)w[1], PNC_VERSION);
    int last = -1;
    size_t i = 2;
    for (int k = 0; k < S_N; k++) at[k] = 0;
    while (last != S_CHECK) {
        if (i >= n) return bad(f, "word %zu: the file ends before its CHECK section: truncated", i);
        int k = 0;
        while (k < S_N && w[i] != tag_word(tags[k])) k++;
        if (k == S_N) return bad(f, "word %zu: not a section tag (CONFIG HOST STREAM [SIDEBAND] CHECK)", i);
        if (k != last + 1 && !(k == S_CHECK && last == S_STREAM))
            return bad(f, "word %zu: section %s out of order (CONFIG HOST STREAM [SIDEBAND] CHECK)", i, tags[k]);
        if (i + 1 >= n || w[i + 1] > n - i - 2)
            return bad(f, "word %zu: section %s of %llu words runs past the end of the file (%zu words): truncated", i,
                       tags[k], i + 1 < n ? (unsigned long long)w[i + 1] : 0ULL, n);
        at[k] = i;
        len[k] = w[i + 1];
        i += 2 + (size_t)w[i + 1];
        last = k;
    }
    if (i != n) return bad(f, "word %zu: data after the CHECK section", i);
    size_t covered = at[S_CHECK], nb = nblocks(covered);
    if (len[S_CHECK] != (nb + 1) / 2)
        return bad(f, "word %zu: CHECK holds %llu words, the file needs %zu", at[S_CHECK] + 1,
                   (unsigned long long)len[S_CHECK], (nb + 1) / 2);
    for (size_t k = 0; k < nb; k++) {
        size_t b0 = k * PNC_BLOCK, bn = b0 + PNC_BLOCK <= covered ? PNC_BLOCK : covered - b0;
        uint32_t want = (uint32_t)(w[at[S_CHECK] + 2 + k / 2] >> (32 * (k & 1)));
        if (crc_words(w + b0, bn) != want)
            return bad(f, "word %zu: the block of words %zu..%zu fails its checksum: the file is corrupted", b0, b0,
                       b0 + bn - 1);
    }
    if (len[S_STREAM] == 0) return bad(f, "word %zu: the STREAM section is empty", at[S_STREAM]);
    if (at[S_SIDEBAND] && len[S_SIDEBAND] % 4)
        return bad(f, "word %zu: SIDEBAND of %llu words is not 4 words per image", at[S_SIDEBAND] + 1,
                   (unsigned long long)len[S_SIDEBAND]);
    return 0;
}

int pnc_read(const char *path, pnc_file *f)
{
    memset(f, 0, sizeof *f);
    snprintf(f->path, sizeof f->path, "%s", path);
    FILE *fp = fopen(path, "rb");
    if (!fp) return err_usage("cannot read %s: %s", path, strerror(errno));
    uint64_t *w = NULL, len[S_N];
    size_t n = 0, at[S_N];
    int rc = read_words(fp, f, &w, &n);
    fclose(fp);
    if (!rc) rc = sections(f, w, n, at, len);
    char *cfg = NULL, *host = NULL, msg[400];
    if (!rc) rc = text_of(f, S_CONFIG, at[S_CONFIG], w + at[S_CONFIG] + 2, len[S_CONFIG], &cfg);
    if (!rc) rc = text_of(f, S_HOST, at[S_HOST], w + at[S_HOST] + 2, len[S_HOST], &host);
    if (!rc) {
        char name[1100];
        snprintf(name, sizeof name, "%s: CONFIG section", path);
        FILE *m = fmemopen(cfg, strlen(cfg), "r");
        config_defaults(&f->cfg);
        rc = m ? config_load_fp(&f->cfg, m, name) : bad(f, "out of memory");
        if (m) fclose(m);
    }
    if (!rc && host_read(host, &f->host, msg, sizeof msg)) rc = bad(f, "HOST section %s", msg);
    if (!rc) {
        f->stream_at = at[S_STREAM] + 2;
        f->cb.n = (size_t)len[S_STREAM];
        f->cb.w = malloc(f->cb.n * sizeof *f->cb.w);
        f->has_exact = at[S_SIDEBAND] != 0;
        f->cb.nexact = f->has_exact ? (size_t)len[S_SIDEBAND] / 4 : 0;
        f->cb.exact = malloc((f->cb.nexact ? f->cb.nexact : 1) * sizeof *f->cb.exact);
        if (!f->cb.w || !f->cb.exact) rc = bad(f, "out of memory");
    }
    if (!rc) {
        memcpy(f->cb.w, w + f->stream_at, f->cb.n * sizeof *w);
        const uint64_t *x = w + at[S_SIDEBAND] + 2;
        for (size_t i = 0; i < f->cb.nexact; i++, x += 4)
            f->cb.exact[i] = (pee_i256){(pn_u128)x[1] << 64 | x[0], (pn_u128)x[3] << 64 | x[2]};
        f->cb.cap = f->cb.n;
        f->cb.capexact = f->cb.nexact;
    }
    free(cfg);
    free(host);
    free(w);
    if (rc) pnc_free(f);
    return rc;
}

void pnc_free(pnc_file *f) { cmdbuf_free(&f->cb); }

void pnc_where(const pnc_file *f, const char *msg, char *out, size_t n)
{
    unsigned long long k;
    int used = 0;
    if (sscanf(msg, "word %llu: %n", &k, &used) == 1 && used > 0)
        snprintf(out, n, "word %llu (stream word %llu): %s", (unsigned long long)f->stream_at + k, k, msg + used);
    else
        snprintf(out, n, "%s", msg);
}

/* ---- one region ---- */

int pnc_cut_region(const uint64_t *w, size_t n, const mach_exact *ex, const cmd_tri_fmt *fmt, unsigned region,
                   cmdbuf *out, char *msg, size_t msglen)
{
    memset(out, 0, sizeof *out);
    size_t i = 0, xa = 0, nx = 0;
    int in = 0, found = 0;
    pee_i256 *img = NULL;
    while (i < n) {
        cmd_view v;
        if (cmd_next(w, n, &i, fmt, &v, msg, msglen)) goto fail;
        unsigned op = v.h.op, nr = op == CMD_TRI ? cmd_tri_nregs(v.h.flags) : 0;
        if (op == CMD_REGION) in = v.h.arg == region, found |= in;
        int keep = in || op == CMD_STREAM || op == CMD_FRAME || op == CMD_ENVMAP || op == CMD_END;
        if (op == CMD_SHADE) in = 0;
        if (keep && cmdbuf_put_words(out, w + v.at, 1 + v.h.nwords)) goto oom;
        if (keep && nr && ex) {
            if (xa + nr > ex->n) { snprintf(msg, msglen, "the side band is shorter than the stream"); goto fail; }
            pee_i256 *ni = realloc(img, (nx + nr) * sizeof *img);
            if (!ni) goto oom;
            img = ni;
            memcpy(img + nx, ex->img + xa, nr * sizeof *img);
            nx += nr;
        }
        xa += nr;
    }
    if (!found) {
        snprintf(msg, msglen, "the stream has no REGION %u", region);
        goto fail;
    }
    out->exact = img;
    out->nexact = out->capexact = nx;
    return 0;
oom:
    snprintf(msg, msglen, "out of memory");
fail:
    free(img);
    cmdbuf_free(out);
    return -1;
}
