#include "setup/cmdbuf.h"
#include <stdlib.h>
#include <string.h>

/* Makes room for `need` elements of `size` bytes in *p (capacity *cap). */
static int grow(void **p, size_t *cap, size_t need, size_t size, int *fixed)
{
    if (need <= *cap) return 0;
    if (*fixed) { *fixed = 2; return -1; } /* a window cannot grow */
    size_t c = *cap ? *cap : 4096;
    while (c < need) c *= 2;
    void *np = realloc(*p, c * size);
    if (!np) return -1;
    *p = np;
    *cap = c;
    return 0;
}

int cmdbuf_put_words(cmdbuf *b, const uint64_t *w, size_t n)
{
    if (grow((void **)&b->w, &b->cap, b->n + n, sizeof *b->w, &b->fixed)) return -1;
    memcpy(b->w + b->n, w, n * sizeof *w);
    b->n += n;
    return 0;
}

int cmdbuf_put(cmdbuf *b, uint64_t w) { return cmdbuf_put_words(b, &w, 1); }

int cmdbuf_put_tri(cmdbuf *b, const cmd_tri_fmt *f, unsigned d, unsigned id, const pn_u128 *reg,
                   const pee_i256 *exact)
{
    size_t nw = 1 + (size_t)cmd_tri_nwords(f, d), nr = cmd_tri_nregs(d);
    if (grow((void **)&b->w, &b->cap, b->n + nw, sizeof *b->w, &b->fixed) ||
        grow((void **)&b->exact, &b->capexact, b->nexact + nr, sizeof *b->exact, &b->fixed))
        return -1;
    cmd_tri_pack(b->w + b->n, f, d, id, reg);
    memcpy(b->exact + b->nexact, exact, nr * sizeof *exact);
    b->n += nw;
    b->nexact += nr;
    return 0;
}

int cmdbuf_append(cmdbuf *b, const cmdbuf *src)
{
    if (grow((void **)&b->exact, &b->capexact, b->nexact + src->nexact, sizeof *b->exact, &b->fixed) ||
        cmdbuf_put_words(b, src->w, src->n))
        return -1;
    memcpy(b->exact + b->nexact, src->exact, src->nexact * sizeof *src->exact);
    b->nexact += src->nexact;
    return 0;
}

void cmdbuf_free(cmdbuf *b)
{
    free(b->w);
    free(b->exact);
    memset(b, 0, sizeof *b);
}
