/* vec_fmt.c — the text of vector files: hex fields, packed readmemh words,
 * header blocks and the .svh of localparams (formats: vec.h,
 * docs/vectors.md). */
#include "vectors/vec.h"
#include <ctype.h>
#include <stdio.h>
#include <string.h>

static const char hexd[] = "0123456789abcdef";

void vec_put_hex(char *dst, pn_u128 v, int digits)
{
    uint64_t lo = (uint64_t)v, hi = (uint64_t)(v >> 64);
    int i = digits - 1;
    for (int k = 0; k < 16 && i >= 0; k++, i--) { dst[i] = hexd[lo & 15]; lo >>= 4; }
    for (; i >= 0; i--) { dst[i] = hexd[hi & 15]; hi >>= 4; }
}

size_t vec_format_line(const vec_layout *l, const pn_u128 *v, char *dst)
{
    char *d = dst;
    for (int i = 0; i < l->nf; i++) {
        vec_put_hex(d, v[i], l->f[i].digits);
        d += l->f[i].digits;
        *d++ = ' ';
    }
    d[-1] = '\n';
    return (size_t)(d - dst);
}

/* The packed word is built a hex digit at a time from the LSB end: digit
 * k (from the right) holds bits 4k..4k+3. */
size_t vec_format_word(const vec_layout *l, const pn_u128 *v, char *dst)
{
    int nd = (l->bits + 3) / 4;
    memset(dst, 0, (size_t)nd);
    for (int i = 0; i < l->nf; i++) {
        pn_u128 x = v[i];
        for (int b = l->f[i].off, left = l->f[i].bits; left > 0;) {
            int sh = b & 3, take = 4 - sh < left ? 4 - sh : left;
            dst[nd - 1 - b / 4] |= (char)((unsigned)(x & pn_mask(take)) << sh);
            x >>= take;
            b += take;
            left -= take;
        }
    }
    for (int k = 0; k < nd; k++) dst[k] = hexd[(unsigned char)dst[k]];
    dst[nd] = '\n';
    return (size_t)nd + 1;
}

/* Digit value + 1 of each lowercase hex character; 0 for anything else. */
static const unsigned char hexval1[256] = {
    ['0'] = 1, ['1'] = 2, ['2'] = 3, ['3'] = 4, ['4'] = 5, ['5'] = 6, ['6'] = 7, ['7'] = 8,
    ['8'] = 9, ['9'] = 10, ['a'] = 11, ['b'] = 12, ['c'] = 13, ['d'] = 14, ['e'] = 15, ['f'] = 16,
};

/* Up to 16 digits into 64 bits; a bad digit sets *err (no branch per
 * digit: verification parses every field of every line). */
static inline uint64_t hex64(const char *s, size_t len, unsigned *err)
{
    uint64_t v = 0;
    unsigned e = 0;
    for (size_t i = 0; i < len; i++) {
        unsigned d = hexval1[(unsigned char)s[i]];
        e |= d == 0;
        v = (v << 4) | ((d - 1) & 15);
    }
    *err |= e;
    return v;
}

int vec_parse_hex(const char *s, size_t len, pn_u128 *out, size_t *bad)
{
    unsigned err = 0;
    pn_u128 v;
    if (len <= 16) v = hex64(s, len, &err);
    else if (len <= 32) v = ((pn_u128)hex64(s, len - 16, &err) << 64) | hex64(s + len - 16, 16, &err);
    else v = 0, err = 1;
    if (err) { /* find the first bad character (or the digit past 32) */
        size_t i = 0;
        while (i < len && hexval1[(unsigned char)s[i]] && i < 32) i++;
        if (i < len) {
            if (bad) *bad = i;
            return -1;
        }
    }
    *out = v;
    return 0;
}

void vec_unpack_word(const vec_layout *l, const char *s, pn_u128 *v)
{
    int nd = (l->bits + 3) / 4;
    for (int i = 0; i < l->nf; i++) {
        pn_u128 x = 0;
        int got = 0;
        for (int b = l->f[i].off, left = l->f[i].bits; left > 0;) {
            int sh = b & 3, take = 4 - sh < left ? 4 - sh : left;
            unsigned d = (unsigned)(hexval1[(unsigned char)s[nd - 1 - b / 4]] - 1);
            x |= (pn_u128)((d >> sh) & ((1u << take) - 1)) << got;
            got += take;
            b += take;
            left -= take;
        }
        v[i] = x;
    }
}

static void field_list(const vec_layout *l, int lo, int hi, char *buf, size_t n)
{
    size_t o = 0;
    buf[0] = 0;
    for (int i = lo; i < hi && o < n; i++)
        o += (size_t)snprintf(buf + o, n - o, "%s%s:%d", i > lo ? " " : "", l->f[i].name, l->f[i].bits);
}

size_t vec_header(const vec_header_info *h, char *buf, size_t n)
{
    static vec_layout l; /* large; the header is written once per file */
    vec_layout_of(&h->p, &l);
    const char *c = h->format == VEC_FMT_V1 ? "#" : "//";
    char ps[400], in[VEC_MAXF * 12], out[VEC_MAXF * 12];
    vec_params_str(&h->p, ps, sizeof ps);
    field_list(&l, 0, l.nin, in, sizeof in);
    field_list(&l, l.nin, l.nf, out, sizeof out);
    char from[sizeof h->from + 16] = "";
    if (h->from[0] && h->format != VEC_FMT_V1) snprintf(from, sizeof from, "// from: %s\n", h->from);
    int r = snprintf(buf, n,
                     "%s pnsim-vectors %d\n%s%s unit: %s\n%s params: %s\n%s set: %s\n%s%s seed: %llu\n"
                     "%s count: %llu\n%s inputs: %s\n%s outputs: %s\n",
                     c, h->format == VEC_FMT_V1 ? 1 : 2,
                     h->format == VEC_FMT_READMEMH ? "// format: readmemh\n" : "", c,
                     vec_unit_name(h->p.unit), c, ps, c, vec_set_name(h->set), from, c,
                     (unsigned long long)h->seed, c, (unsigned long long)h->count, c, in, c, out);
    return (r < 0 || (size_t)r >= n) ? 0 : (size_t)r;
}

static void upper(const char *s, char *d, size_t n)
{
    size_t i = 0;
    for (; s[i] && i + 1 < n; i++) d[i] = (char)toupper((unsigned char)s[i]);
    d[i] = 0;
}

int vec_write_svh(FILE *fp, const vec_header_info *h, const char *hexname)
{
    static vec_layout l;
    vec_layout_of(&h->p, &l);
    const char *base = strrchr(hexname, '/');
    base = base ? base + 1 : hexname;
    char ps[400], u[32];
    vec_params_str(&h->p, ps, sizeof ps);
    fprintf(fp, "// pnsim vectors gen: localparams of %s (unit %s, %s, set %s)\n", base,
            vec_unit_name(h->p.unit), ps, vec_set_name(h->set));
    fprintf(fp, "localparam integer VEC_COUNT = %llu;\n", (unsigned long long)h->count);
    fprintf(fp, "localparam integer VEC_BITS = %d;\n", l.bits);
    int np;
    const vec_pdef *pd = vec_unit_params(h->p.unit, &np);
    for (int i = 0; i < np; i++) {
        upper(pd[i].name, u, sizeof u);
        fprintf(fp, "localparam integer VEC_%s = %d;", u, h->p.v[i]);
        if (pd[i].names) fprintf(fp, " // %s", pd[i].names[h->p.v[i]]);
        fputc('\n', fp);
    }
    for (int i = 0; i < l.nf; i++) {
        upper(l.f[i].name, u, sizeof u);
        fprintf(fp, "localparam integer VEC_%s_OFF = %d;\nlocalparam integer VEC_%s_BITS = %d;\n", u,
                l.f[i].off, u, l.f[i].bits);
    }
    return ferror(fp) ? -1 : 0;
}
