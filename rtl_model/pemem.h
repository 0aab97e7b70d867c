/* pemem.h — the processors' local memory and its declared map.
 *
 * Each of the R x R processors has M bits of memory (default 208).  The
 * microprogram declares named fields; the map is laid out in order, in
 * three parts whose sizes add up:
 *
 *   bit 0                                                        bit M-1
 *   +------------------------+-----------------------------+---------+
 *   | persistent fields      | phase fields, one phase at  | unused  |
 *   | n.x n.y n.z (n, then   | a time:                     |         |
 *   | the unit normal, then  | 1 triangles: depth          |         |
 *   | lighting's N), surface | 2 renorm:    ss, root       |         |
 *   |                        | 3 lighting:  diff spec nv R |         |
 *   |                        |              acc            |         |
 *   +------------------------+-----------------------------+---------+
 *
 * Layouts of different phases overlay each other (their lifetimes are
 * disjoint: a region's triangles finish before renormalization, which
 * finishes before lighting starts); the map
 * fits when persistent + the largest scratch layout <= M.  A map that does
 * not fit is refused by pemem_layout with a message naming every field and
 * its size.
 *
 * Memory words: processor p's memory is words [p*nw, (p+1)*nw), nw =
 * ceil(M/64); field bit b of the map is bit (b mod 64) of word (b / 64).
 */
#ifndef PEMEM_H
#define PEMEM_H

#include <stddef.h>
#include <stdint.h>
#include "pn_types.h"

#define PEMEM_MAX_FIELDS 24

typedef struct pemem_field {
    const char *name;
    int bits;
    int phase; /* 0 persistent, >0 scratch of that phase */
    int off;   /* assigned by pemem_layout */
} pemem_field;

typedef struct pemem_map {
    pemem_field f[PEMEM_MAX_FIELDS];
    int n;
    int memory_bits;  /* M */
    int used_bits;    /* persistent + largest scratch */
} pemem_map;

/* Declare a field; returns its index. */
int pemem_declare(pemem_map *m, const char *name, int bits, int phase);
/* Assign offsets; 0 if it fits in memory_bits, else -1 with a description
 * ("fields depth:24 n.x:24 ... need 254 bits, memory has 208") in msg. */
int pemem_layout(pemem_map *m, char *msg, size_t msglen);

typedef struct pemem {
    const pemem_map *map;
    int npe, nw;
    uint64_t *w;
} pemem;

int pemem_alloc(pemem *mem, const pemem_map *map, int npe);
void pemem_free(pemem *mem);
/* Field access: unsigned pattern of the field's bits. */
pn_u128 pemem_get(const pemem *mem, int pe, int field);
void pemem_set(pemem *mem, int pe, int field, pn_u128 v);

#endif
