#include "util/err.h"
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

/* Length of the well-formed UTF-8 sequence of a printable character at
 * s (at most len bytes), else 0.  C1 controls (U+0080..U+009F) count as
 * not printable: some terminals act on them as on ESC [. */
static size_t utf8_len(const unsigned char *s, size_t len)
{
    unsigned c = s[0];
    size_t k = c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : 2;
    if (c < 0xc2 || c > 0xf4 || k > len) return 0;
    unsigned cp = c & (0x7f >> k);
    for (size_t i = 1; i < k; i++) {
        if ((s[i] & 0xc0) != 0x80) return 0;
        cp = cp << 6 | (s[i] & 0x3f);
    }
    static const unsigned lowest[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < lowest[k] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff) || cp < 0xa0) return 0;
    return k;
}

size_t err_escape(char *dst, size_t n, const char *src, size_t len)
{
    const unsigned char *s = (const unsigned char *)src;
    size_t o = 0;
    for (size_t i = 0, k; i < len; i += k) {
        char tmp[8];
        const char *out = tmp;
        size_t t;
        unsigned c = s[i];
        k = 1;
        if (c >= 0x20 && c < 0x7f) out = src + i, t = 1;
        else if (c == '\t') t = (size_t)snprintf(tmp, sizeof tmp, "\\t");
        else if (c == '\n') t = (size_t)snprintf(tmp, sizeof tmp, "\\n");
        else if (c == '\r') t = (size_t)snprintf(tmp, sizeof tmp, "\\r");
        else if (c >= 0x80 && (k = utf8_len(s + i, len - i))) out = src + i, t = k;
        else k = 1, t = (size_t)snprintf(tmp, sizeof tmp, "\\x%02x", c);
        for (size_t j = 0; j < t; j++, o++)
            if (o + 1 < n) dst[o] = out[j];
    }
    if (n) dst[o < n ? o : n - 1] = 0;
    return o;
}

/* A thread's capture buffer (err_capture), or NULL: stderr. */
static _Thread_local char *cap;
static _Thread_local size_t capn;

void err_capture(char *buf, size_t n)
{
    cap = buf;
    capn = n;
    if (buf && n) buf[0] = 0;
}

static void vmsg(const char *fmt, va_list ap)
{
    if (cap && cap[0]) return; /* the first message is the cause; later ones are consequences */
    char small[1024], esc[4096];
    va_list aq;
    va_copy(aq, ap);
    int len = vsnprintf(small, sizeof small, fmt, aq);
    va_end(aq);
    char *m = small, *e = esc;
    size_t mlen = len > 0 ? (size_t)len : 0;
    if (mlen >= sizeof small) {
        if ((m = malloc(mlen + 1))) vsnprintf(m, mlen + 1, fmt, ap);
        else m = small, mlen = sizeof small - 1; /* out of memory: cut short */
    }
    size_t need = err_escape(esc, sizeof esc, m, mlen);
    if (need >= sizeof esc && (e = malloc(need + 1))) err_escape(e, need + 1, m, mlen);
    else if (!e) e = esc;
    if (cap) snprintf(cap, capn, "%s", e); /* escaped too: it lands in a CSV row */
    else fprintf(stderr, "pnsim: %s\n", e);
    if (e != esc) free(e);
    if (m != small) free(m);
}

int err_usage(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vmsg(fmt, ap);
    va_end(ap);
    return PN_EXIT_USAGE;
}

void err_msg(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vmsg(fmt, ap);
    va_end(ap);
}
