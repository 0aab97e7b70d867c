/* unit_corners.h — shared helpers for the arithmetic-unit tests:
 * TestFloat-style integer corner patterns and pn_u128 <-> GMP conversion. */
#ifndef UNIT_CORNERS_H
#define UNIT_CORNERS_H

#include <gmp.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include "pn_types.h"

#define UC_MAX_PATTERNS (3 + 4 * 128)

static inline size_t uc_add(pn_u128 *out, size_t n, pn_u128 v)
{
    for (size_t i = 0; i < n; i++)
        if (out[i] == v) return n;
    out[n] = v;
    return n + 1;
}

/* Patterns of width w (1..128), deduplicated: 0, 1, all ones, single bits,
 * runs of leading ones, trailing-ones masks, all ones but one bit.
 * out must hold UC_MAX_PATTERNS. */
static inline size_t uc_patterns(int w, pn_u128 *out)
{
    pn_u128 max = pn_mask(w);
    size_t n = 0;
    n = uc_add(out, n, 0);
    n = uc_add(out, n, 1);
    n = uc_add(out, n, max);
    for (int k = 0; k < w; k++) n = uc_add(out, n, (pn_u128)1 << k);
    for (int k = 1; k <= w; k++) n = uc_add(out, n, max ^ pn_mask(w - k));
    for (int k = 1; k <= w; k++) n = uc_add(out, n, pn_mask(k));
    for (int k = 0; k < w; k++) n = uc_add(out, n, max ^ ((pn_u128)1 << k));
    return n;
}

static inline void uc_to_mpz(mpz_t z, pn_u128 v)
{
    uint64_t w[2] = { (uint64_t)v, (uint64_t)(v >> 64) }; /* least first */
    mpz_import(z, 2, -1, sizeof w[0], 0, 0, w);
}

/* Signed 128-bit value into z. */
static inline void uc_to_mpz_s(mpz_t z, pn_i128 v)
{
    uc_to_mpz(z, v < 0 ? -(pn_u128)v : (pn_u128)v);
    if (v < 0) mpz_neg(z, z);
}

/* z (0 <= z < 2^128) as pn_u128; aborts if it does not fit. */
static inline pn_u128 uc_from_mpz(const mpz_t z)
{
    if (mpz_sgn(z) < 0 || mpz_sizeinbase(z, 2) > 128) abort();
    uint64_t w[2] = { 0, 0 };
    mpz_export(w, NULL, -1, sizeof w[0], 0, 0, z);
    return ((pn_u128)w[1] << 64) | w[0];
}

#endif
