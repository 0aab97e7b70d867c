#include "sweep/rows.h"
#include "config/config.h"
#include "render/render.h"
#include "sweep/cost.h"
#include "util/err.h"
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int add(rows_cols *c, const char *name)
{
    char **nn = realloc(c->name, sizeof *nn * (size_t)(c->n + 1));
    if (!nn) return -1;
    c->name = nn;
    if (!(c->name[c->n] = strdup(name))) return -1;
    c->n++;
    return 0;
}

static int add_stats(rows_cols *c, const stats *st)
{
    for (int i = 0; i < st->n; i++)
        if (add(c, st->l[i].name)) return -1;
    return 0;
}

int rows_columns(rows_cols *c)
{
    memset(c, 0, sizeof *c);
    /* the names from the functions that fill them, on an empty frame */
    pn_config cfg;
    config_defaults(&cfg);
    setup_opts so = {.mode = SETUP_EXACT, .w = 1, .h = 1, .threads = 1};
    render_id id = {"", NULL, NULL, 1};
    render_result r;
    render_cmp cmp;
    memset(&r, 0, sizeof r);
    memset(&cmp, 0, sizeof cmp);
    stats ids = {0}, st = {0};
    render_stats_id(&ids, &id, &so);
    render_stats(&r, &cfg, &so, &st);
    render_stats_cmp(&st, &cmp);
    int bad = add(c, "row") || add(c, "status") || add(c, "reason") || add_stats(c, &ids);
    c->first_key = c->n;
    char name[64];
    for (int k = 0; k < config_nkeys() && !bad; k++) {
        config_key_name(k, name, sizeof name);
        bad = add(c, name);
    }
    c->nkeys = config_nkeys();
    c->first_stat = c->n;
    bad = bad || add_stats(c, &st);
    for (int k = 0; k < COST_NCOL && !bad; k++) bad = add(c, cost_names[k]);
    stats_free(&ids);
    stats_free(&st);
    if (bad) {
        rows_cols_free(c);
        return err_usage("out of memory");
    }
    return 0;
}

void rows_cols_free(rows_cols *c)
{
    for (int i = 0; i < c->n; i++) free(c->name[i]);
    free(c->name);
    memset(c, 0, sizeof *c);
}

int rows_find(const rows_cols *c, const char *name)
{
    for (int i = 0; i < c->n; i++)
        if (!strcmp(c->name[i], name)) return i;
    return -1;
}

char *rows_encode(char *const *v, int n)
{
    size_t len = 2;
    for (int i = 0; i < n; i++) len += 2 * strlen(v[i] ? v[i] : "") + 3;
    char *s = malloc(len), *o = s;
    if (!s) return NULL;
    for (int i = 0; i < n; i++) {
        const char *f = v[i] ? v[i] : "";
        if (i) *o++ = ',';
        if (strpbrk(f, ",\"\r\n")) {
            *o++ = '"';
            for (; *f; f++) {
                if (*f == '"') *o++ = '"';
                *o++ = *f;
            }
            *o++ = '"';
        } else {
            size_t l = strlen(f);
            memcpy(o, f, l);
            o += l;
        }
    }
    *o++ = '\n';
    *o = 0;
    return s;
}

void rows_fields_free(char **v, int n)
{
    for (int i = 0; i < n; i++) free(v[i]);
    free(v);
}

/* One record of buf[0, len): its fields into *out (NULL: only measured).
 * Returns the bytes it takes, with its LF; 0 if buf ends before the LF
 * (with at_end, the end of buf ends it instead); -1 if malformed. */
static long long scan(const char *buf, size_t len, int at_end, char ***out, int *nout)
{
    char **v = NULL, *f = NULL;
    int n = 0;
    size_t p = 0;
    long long rc = -1;
    if (out) { /* measured first: the fields' text is no longer than the record */
        long long l = scan(buf, len, at_end, NULL, NULL);
        if (l < 0 || (l == 0 && !at_end)) return l;
        if (!(f = malloc((size_t)l + 1))) return -1;
    }
    for (;;) {
        size_t k = 0;
        if (p < len && buf[p] == '"') {
            for (p++;; p++) {
                if (p == len) { rc = at_end ? -1 : 0; goto out; }
                if (!buf[p]) goto out;
                if (buf[p] == '"') {
                    if (p + 1 < len && buf[p + 1] == '"') { if (f) f[k++] = '"'; p++; continue; }
                    p++;
                    break;
                }
                if (f) f[k++] = buf[p];
            }
            if (p < len && buf[p] != ',' && buf[p] != '\n') goto out;
        } else {
            for (; p < len && buf[p] != ',' && buf[p] != '\n'; p++) {
                if (buf[p] == '"' || buf[p] == '\r' || !buf[p]) goto out;
                if (f) f[k++] = buf[p];
            }
        }
        if (p == len && !at_end) { rc = 0; goto out; }
        if (at_end && p < len && buf[p] == '\n') goto out; /* one record only */
        if (out) {
            char **nv = realloc(v, sizeof *nv * (size_t)(n + 1));
            if (!nv) goto out;
            v = nv;
            if (!(v[n] = strndup(f, k))) goto out;
        }
        n++;
        if (p == len || buf[p] == '\n') break;
        p++; /* the comma */
    }
    rc = p < len ? (long long)p + 1 : (long long)p;
    if (out) {
        *out = v;
        *nout = n;
        v = NULL;
        n = 0;
    }
out:
    if (v) rows_fields_free(v, n);
    free(f);
    return rc;
}

long long rows_record_len(const char *buf, size_t len) { return scan(buf, len, 0, NULL, NULL); }

int rows_decode(const char *line, char ***out, int *nout)
{
    size_t len = strlen(line);
    return scan(line, len, 1, out, nout) == (long long)len ? 0 : -1;
}

void rows_table_free(rows_table *t)
{
    rows_fields_free(t->head, t->ncol);
    for (long long r = 0; r < t->nrow; r++) {
        rows_fields_free(t->row[r], t->ncol);
        free(t->line[r]);
    }
    free(t->row);
    free(t->line);
    memset(t, 0, sizeof *t);
}

int rows_parse(const char *buf, size_t len, const char *name, rows_table *t)
{
    memset(t, 0, sizeof *t);
    long long ln = 0, cap_rows = 0;
    int rc = 0;
    for (size_t p = 0; p < len && !rc; ) {
        char **v;
        int n;
        long long l = scan(buf + p, len - p, 0, &v, &n);
        ln++;
        if (l == 0) { rc = err_usage("%s:%lld: record does not end (file cut short?)", name, ln); break; }
        if (l < 0) { rc = err_usage("%s:%lld: malformed CSV record", name, ln); break; }
        const char *rec = buf + p;
        p += (size_t)l;
        if (ln == 1) { t->head = v; t->ncol = n; continue; }
        if (n != t->ncol) {
            rows_fields_free(v, n);
            rc = err_usage("%s:%lld: %d fields, the header has %d", name, ln, n, t->ncol);
            break;
        }
        if (t->nrow == cap_rows) {
            cap_rows = cap_rows ? 2 * cap_rows : 64;
            char ***nr = realloc(t->row, sizeof *nr * (size_t)cap_rows);
            char **nl = realloc(t->line, sizeof *nl * (size_t)cap_rows);
            if (nr) t->row = nr;
            if (nl) t->line = nl;
            if (!nr || !nl) { rows_fields_free(v, n); rc = err_usage("out of memory"); break; }
        }
        t->row[t->nrow] = v;
        if (!(t->line[t->nrow] = strndup(rec, (size_t)l))) { rows_fields_free(v, n); rc = err_usage("out of memory"); break; }
        t->nrow++;
    }
    if (!rc && ln == 0) rc = err_usage("%s: empty file, no CSV header", name);
    if (rc) rows_table_free(t);
    return rc;
}

int rows_read(const char *path, rows_table *t)
{
    memset(t, 0, sizeof *t);
    FILE *f = fopen(path, "rb");
    if (!f) return err_usage("cannot read %s: %s", path, strerror(errno));
    char *buf = NULL;
    size_t len = 0, cap = 0, got;
    do {
        if (len == cap) {
            char *nb = realloc(buf, cap = cap ? 2 * cap : 65536);
            if (!nb) { free(buf); fclose(f); return err_usage("out of memory reading %s", path); }
            buf = nb;
        }
        errno = 0;
        len += got = fread(buf + len, 1, cap - len, f);
    } while (got);
    int bad = ferror(f) ? (errno ? errno : EIO) : 0;
    fclose(f);
    int rc = bad ? err_usage("cannot read %s: %s", path, strerror(bad)) : rows_parse(buf, len, path, t);
    free(buf);
    return rc;
}
