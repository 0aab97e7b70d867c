#include "pemem.h"
#include <stdio.h>
#include <stdlib.h>

int pemem_declare(pemem_map *m, const char *name, int bits, int first, int last)
{
    if (m->n >= PEMEM_MAX_FIELDS) return -1;
    m->f[m->n] = (pemem_field){name, bits, first, last, 0};
    return m->n++;
}

static int live_together(const pemem_field *a, const pemem_field *b)
{
    return a->first <= b->last && b->first <= a->last;
}

static int share_bits(const pemem_field *a, const pemem_field *b)
{
    return a->off < b->off + b->bits && b->off < a->off + a->bits;
}

static size_t put_life(char *s, size_t n, const pemem_map *m, const pemem_field *f)
{
    const char *const *sn = m->step_names;
    int k;
    if (sn && f->first == f->last) k = snprintf(s, n, "(%s)", sn[f->first]);
    else if (sn) k = snprintf(s, n, "(%s..%s)", sn[f->first], sn[f->last]);
    else k = snprintf(s, n, "(%d..%d)", f->first, f->last);
    return k < 0 ? 0 : (size_t)k;
}

int pemem_layout(pemem_map *m, char *msg, size_t msglen)
{
    m->used_bits = 0;
    for (int i = 0; i < m->n; i++) {
        pemem_field *f = &m->f[i];
        f->off = 0;
        for (int j = 0; j < i;)
            if (live_together(f, &m->f[j]) && share_bits(f, &m->f[j])) {
                f->off = m->f[j].off + m->f[j].bits;
                j = 0;
            } else {
                j++;
            }
        if (f->off + f->bits > m->used_bits) m->used_bits = f->off + f->bits;
    }
    if (m->used_bits <= m->memory_bits) return pemem_check(m, msg, msglen);
    size_t k = (size_t)snprintf(msg, msglen, "PE memory map does not fit: fields");
    for (int i = 0; i < m->n && k < msglen; i++) {
        if (!m->f[i].bits) continue; /* absent in this configuration */
        k += (size_t)snprintf(msg + k, msglen - k, " %s:%d", m->f[i].name, m->f[i].bits);
        if (k < msglen) k += put_life(msg + k, msglen - k, m, &m->f[i]);
    }
    if (k < msglen) snprintf(msg + k, msglen - k, " need %d bits, memory has %d", m->used_bits, m->memory_bits);
    return -1;
}

int pemem_check(const pemem_map *m, char *msg, size_t msglen)
{
    for (int i = 0; i < m->n; i++) {
        const pemem_field *a = &m->f[i];
        if (a->bits == 0) continue; /* declared absent (a configuration without it) */
        if (a->bits < 1 || a->bits > 128 || a->off < 0 || a->off + a->bits > m->memory_bits) {
            snprintf(msg, msglen, "PE memory map: field %s (bits %d..%d) is not inside the %d-bit memory", a->name,
                     a->off, a->off + a->bits - 1, m->memory_bits);
            return -1;
        }
        for (int j = 0; j < i; j++) {
            const pemem_field *b = &m->f[j];
            if (!live_together(a, b) || !share_bits(a, b)) continue;
            int lo = a->off > b->off ? a->off : b->off, hi = a->off + a->bits < b->off + b->bits
                                                                 ? a->off + a->bits : b->off + b->bits;
            size_t k = (size_t)snprintf(msg, msglen, "PE memory map: fields %s", b->name);
            if (k < msglen) k += put_life(msg + k, msglen - k, m, b);
            if (k < msglen) k += (size_t)snprintf(msg + k, msglen - k, " and %s", a->name);
            if (k < msglen) k += put_life(msg + k, msglen - k, m, a);
            if (k < msglen) snprintf(msg + k, msglen - k, " are live together but share bits %d..%d", lo, hi - 1);
            return -1;
        }
    }
    return 0;
}

int pemem_alloc(pemem *mem, const pemem_map *map, int npe)
{
    mem->map = map;
    mem->npe = npe;
    mem->nw = (map->memory_bits + 63) / 64;
    mem->w = calloc((size_t)npe * (size_t)mem->nw, sizeof *mem->w);
    return mem->w ? 0 : -1;
}

void pemem_free(pemem *mem)
{
    free(mem->w);
    mem->w = NULL;
}
