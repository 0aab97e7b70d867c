/* idiv.h — digit-recurrence unsigned fixed-point divider.
 *
 * Contract
 *   parameters  width W, 1 <= W <= 64; fraction bits F, 0 <= F <= 64;
 *               radix 2 or 4
 *   inputs      a, b, W bits each, unsigned (bits above W are ignored)
 *   outputs     q  = floor(a * 2^F / b),   W+F bits
 *               r  = a * 2^F - q * b,      W bits  (0 <= r < b)
 *               dz = 1 when b = 0, else 0
 *   rounding    floor (truncation) of the exact quotient
 *   b = 0       q = all ones (W+F bits), r = a, dz = 1 (the RISC-V rule)
 *   latency     radix 2: W+F cycles (one quotient bit per cycle)
 *               radix 4: ceil((W+F)/2) cycles (two bits per cycle)
 *               independent of the data, b = 0 included.
 *   F > W       allowed: the dividend a*2^F simply has more low zeros.
 *
 * Algorithm: restoring division, compare-and-select form (every clock
 * forms R and picks the largest multiple of b not above it; no restore
 * cycle).  N = W+F dividend bits (radix 4: padded with a leading 0 to an
 * even count).
 *
 *   n   [ a*2^F, MSB first | 0..0 ]   128-bit shift register, left-aligned
 *   d   [ b ]       W bits            d3 [ 3b ]   W+2 bits (radix 4 only,
 *                                                 formed as b is latched)
 *   r   [ partial remainder ] W bits  q  [ quotient ] W+F bits, shifts left
 *   a   [ a ]       W bits: held for the b = 0 remainder bypass
 *
 *   radix 2, one clock:  R = 2r + next bit               (W+1 bit wire)
 *                        R >= b ? (r = R-b, q = 2q+1) : (r = R, q = 2q)
 *   radix 4, one clock:  R = 4r + next two bits           (W+2 bit wire)
 *                        j = largest of 0..3 with R >= j*b (comparators
 *                        against b, 2b = b<<1 and the 3b register, in
 *                        parallel), r = R - j*b, q = 4q + j
 *
 * b = 0 needs no special recurrence: every comparison against 0 succeeds,
 * so q fills with ones by itself; dz is latched at start and selects the
 * held a onto the r output (the r register itself holds wrapped bits).
 *
 * Protocol as isqrt.h: reset, start (latches; the cfg must pass
 * idiv_cfg_check), clock, done, result; run = clocked model in one call;
 * eval = fast twin, same bits and cycles.
 */
#ifndef IDIV_H
#define IDIV_H

#include <stdint.h>
#include "pn_types.h"

typedef struct idiv_cfg { int width; int frac; int radix; } idiv_cfg;

typedef struct idiv_out {
    pn_u128 q, r;
    int dz;
    unsigned cycles;
} idiv_out;

typedef struct idiv_state {
    idiv_cfg cfg;
    pn_u128 n;        /* dividend a*2^F, consumed MSB first */
    pn_u128 d;        /* divisor */
    pn_u128 d3;       /* 3 * divisor (radix 4) */
    pn_u128 a;        /* dividend as latched, for the b = 0 output */
    pn_u128 q, r;     /* partial quotient and remainder */
    int step;
    int dz, busy, done;
    unsigned op_cycles;
    uint64_t cycles, busy_cycles;
} idiv_state;

int idiv_cfg_check(const idiv_cfg *c);
/* Clocks per operation (0 for an unsupported cfg). */
unsigned idiv_latency(const idiv_cfg *c);
void idiv_reset(idiv_state *s, const idiv_cfg *c);
void idiv_start(idiv_state *s, pn_u128 a, pn_u128 b);
void idiv_clock(idiv_state *s);
int idiv_done(const idiv_state *s);
/* The outputs (valid once done); cycles = clocks of this operation. */
idiv_out idiv_result(const idiv_state *s);
idiv_out idiv_run(const idiv_cfg *c, pn_u128 a, pn_u128 b);
idiv_out idiv_eval(const idiv_cfg *c, pn_u128 a, pn_u128 b);

#endif
