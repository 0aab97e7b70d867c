/* isqrt.h — digit-recurrence integer square-root unit.
 *
 * Contract
 *   parameters  width W, 2 <= W <= 128; radix 2 or 4
 *   input       x, W bits, unsigned (bits above W are ignored)
 *   outputs     q = floor(sqrt(x)),   ceil(W/2) bits
 *               r = x - q*q,          ceil(W/2)+1 bits  (0 <= r <= 2q)
 *   rounding    floor (truncation); r says how far below the next square
 *   latency     radix 2: ceil(W/2) cycles (one root bit per cycle)
 *               radix 4: ceil(W/4) cycles (two root bits per cycle)
 *               independent of the data; x = 0 is an ordinary input
 *               (q = r = 0), as at a degenerate patch corner.
 *   W odd       x is zero-extended by one bit to an even width first;
 *               radix 4 with ceil(W/2) odd zero-extends by two more bits
 *               (the first root digit's upper bit is then always 0).
 *
 * Algorithm: restoring digit recurrence, compare-and-select form (the
 * trial subtraction is made every clock and its sign picks the result, so
 * no restore cycle).  n = ceil(W/2) root bits, k = digits per clock.
 *
 *   x   [ d(top) | d | ... | d | 0..0 ]   128-bit shift register, the
 *         \_ 2k radicand bits leave at the top each clock (left-aligned)
 *   q   [ partial root        ]   n bits (radix 4: 2*ceil(n/2), top 0)
 *   q3  [ 3*q                 ]   n+2 bits    (radix 4 only)
 *   r   [ partial remainder   ]   n+1 bits    (r <= 2q)
 *
 *   radix 2, one clock:  R = 4r + pair,  T = 4q + 1
 *                        R >= T ? (r = R-T, q = 2q+1) : (r = R, q = 2q)
 *   radix 4, one clock:  R = 16r + quad
 *                        T1 = 8q+1, T2 = 16q+4, T3 = 8*(3q)+9
 *                        d = largest of 0..3 with R >= Td (3 comparators
 *                        in parallel), r = R - Td, q = 4q+d, q3 = 4*q3+3d
 *
 * Protocol (clocked model): the cfg must pass isqrt_cfg_check.  isqrt_reset;
 * isqrt_start(x) latches the operand (not a clock; a start while busy
 * abandons the running operation); each isqrt_clock is one rising edge;
 * isqrt_done goes true after exactly isqrt_latency() clocks and the outputs
 * are then valid until the next start.  Clocks while idle do nothing but
 * count (cycles advances, busy_cycles does not).  isqrt_eval is the fast
 * functional twin: same bits, same cycle count.
 */
#ifndef ISQRT_H
#define ISQRT_H

#include <stdint.h>
#include "pn_types.h"

typedef struct isqrt_cfg { int width; int radix; } isqrt_cfg;

typedef struct isqrt_out {
    pn_u128 q, r;
    unsigned cycles; /* latency of this operation */
} isqrt_out;

typedef struct isqrt_state {
    isqrt_cfg cfg;
    pn_u128 x;        /* operand shift register: radicand pairs, MSB first */
    pn_u128 q;        /* partial root */
    pn_u128 q3;       /* 3*q, kept beside q for the radix-4 T3 candidate */
    pn_u128 r;        /* partial remainder */
    int step;         /* root digits still to produce */
    int busy, done;
    unsigned op_cycles;  /* clocks spent on the current operation */
    uint64_t cycles;     /* all clocks since reset */
    uint64_t busy_cycles;
} isqrt_state;

/* 0 if the configuration is supported, else -1. */
int isqrt_cfg_check(const isqrt_cfg *c);
/* Clocks per operation (0 for an unsupported cfg). */
unsigned isqrt_latency(const isqrt_cfg *c);
void isqrt_reset(isqrt_state *s, const isqrt_cfg *c);
void isqrt_start(isqrt_state *s, pn_u128 x);
void isqrt_clock(isqrt_state *s);
int isqrt_done(const isqrt_state *s);
/* The output registers (valid once done); cycles = clocks of this op. */
isqrt_out isqrt_result(const isqrt_state *s);
/* Reset, start and clock to completion: the clocked model in one call. */
isqrt_out isqrt_run(const isqrt_cfg *c, pn_u128 x);
/* Fast functional twin. */
isqrt_out isqrt_eval(const isqrt_cfg *c, pn_u128 x);

#endif
