#include "pemem.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int pemem_declare(pemem_map *m, const char *name, int bits, int phase)
{
    if (m->n >= PEMEM_MAX_FIELDS) return -1;
    m->f[m->n] = (pemem_field){name, bits, phase, 0};
    return m->n++;
}

int pemem_layout(pemem_map *m, char *msg, size_t msglen)
{
    int persist = 0, scratch_max = 0;
    for (int i = 0; i < m->n; i++)
        if (m->f[i].phase == 0) { m->f[i].off = persist; persist += m->f[i].bits; }
    for (int ph = 1; ph < 8; ph++) {
        int off = persist;
        for (int i = 0; i < m->n; i++)
            if (m->f[i].phase == ph) { m->f[i].off = off; off += m->f[i].bits; }
        if (off - persist > scratch_max) scratch_max = off - persist;
    }
    m->used_bits = persist + scratch_max;
    if (m->used_bits <= m->memory_bits) return 0;
    size_t k = (size_t)snprintf(msg, msglen, "PE memory map does not fit: fields");
    for (int i = 0; i < m->n && k < msglen; i++)
        k += m->f[i].phase ? (size_t)snprintf(msg + k, msglen - k, " %s:%d(phase %d)", m->f[i].name,
                                              m->f[i].bits, m->f[i].phase)
                           : (size_t)snprintf(msg + k, msglen - k, " %s:%d", m->f[i].name, m->f[i].bits);
    if (k < msglen)
        snprintf(msg + k, msglen - k, " need %d bits (persistent %d + largest phase %d), memory has %d",
                 m->used_bits, persist, scratch_max, m->memory_bits);
    return -1;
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

pn_u128 pemem_get(const pemem *mem, int pe, int field)
{
    const pemem_field *f = &mem->map->f[field];
    const uint64_t *w = mem->w + (size_t)pe * mem->nw;
    pn_u128 v = 0;
    for (int b = 0; b < f->bits;) {
        int bit = f->off + b, wi = bit >> 6, sh = bit & 63;
        int take = 64 - sh < f->bits - b ? 64 - sh : f->bits - b;
        v |= (pn_u128)((w[wi] >> sh) & (uint64_t)pn_mask(take)) << b;
        b += take;
    }
    return v;
}

void pemem_set(pemem *mem, int pe, int field, pn_u128 v)
{
    const pemem_field *f = &mem->map->f[field];
    uint64_t *w = mem->w + (size_t)pe * mem->nw;
    for (int b = 0; b < f->bits;) {
        int bit = f->off + b, wi = bit >> 6, sh = bit & 63;
        int take = 64 - sh < f->bits - b ? 64 - sh : f->bits - b;
        uint64_t m = (uint64_t)pn_mask(take) << sh;
        w[wi] = (w[wi] & ~m) | (((uint64_t)(v >> b) << sh) & m);
        b += take;
    }
}
