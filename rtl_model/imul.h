/* imul.h — serial-parallel integer multiplier / squarer.
 *
 * Contract
 *   parameters  width W, 1 <= W <= 64; signed or unsigned; radix 2 or 4
 *   inputs      a, b: W-bit patterns (two's complement when signed; bits
 *               above W are ignored)
 *   output      p = a * b exactly, a 2W-bit pattern (two's complement when
 *               signed).  Squaring is a == b.  No rounding, no overflow:
 *               even signed min * min = 2^(2W-2) fits 2W bits.
 *   latency     radix 2: W cycles (one multiplier bit per cycle, shift-add;
 *               the signed form subtracts the partial product of the sign
 *               bit, as in Baugh-Wooley / a Booth last step)
 *               radix 4: ceil(W/2) cycles (two multiplier bits per cycle,
 *               radix-4 Booth recoding)
 *               independent of the data.
 *
 * Datapath: the accumulator's low bits shift into the multiplier register
 * as its bits are used up, so b ends holding the low product half.
 * A = a read as a value (sign-extended when signed).
 *
 *        acc (high part, signed)          b (L bits)
 *   [ s s ........................ ] [ product low | multiplier left ]
 *                                  \__ shifts right by k each clock __/
 *
 *   radix 2 (k = 1, L = W): acc += b0 ? +-A : 0   (- on the last clock if
 *          signed), then (acc, b) >>= 1 arithmetic.   adder W+1 bits.
 *   radix 4 (k = 2, L = 2*ceil(W/2); b is the multiplier extended to L bits,
 *          sign- or zero-): digit j = -2*b1 + b0 + e, e = the previous
 *          pair's b1 (a 1-bit register, 0 at start); acc += j*A with
 *          j*A in {0, +-A, +-2A} (shift and invert, no carry-propagate
 *          multiple), then (acc, b) >>= 2 arithmetic.   adder W+3 bits
 *          (W+2 when signed).
 *          Unsigned with W even: the recoding of L = W bits reads the top
 *          bit as a sign, so one more digit, e, is due at weight 4^(L/2);
 *          it enters the last clock as a second addend 4*e*A (a carry-save
 *          3:2 row in front of the adder), keeping ceil(W/2) clocks.
 *   p = acc * 2^L + b, taken modulo 2^(2W).
 *
 * Protocol as isqrt.h (the cfg must pass imul_cfg_check).
 */
#ifndef IMUL_H
#define IMUL_H

#include <stdint.h>
#include "pn_types.h"

typedef struct imul_cfg { int width; int sgn; int radix; } imul_cfg;

typedef struct imul_out {
    pn_u128 p; /* 2W-bit pattern */
    unsigned cycles;
} imul_out;

typedef struct imul_state {
    imul_cfg cfg;
    pn_u128 a, b;     /* multiplicand, multiplier shift register */
    pn_u128 acc;      /* accumulator (two's complement in 128 bits) */
    int e;            /* radix 4: Booth overlap bit (previous pair's top) */
    int step;
    int busy, done;
    unsigned op_cycles;
    uint64_t cycles, busy_cycles;
} imul_state;

int imul_cfg_check(const imul_cfg *c);
/* Clocks per operation (0 for an unsupported cfg). */
unsigned imul_latency(const imul_cfg *c);
void imul_reset(imul_state *s, const imul_cfg *c);
void imul_start(imul_state *s, pn_u128 a, pn_u128 b);
void imul_clock(imul_state *s);
int imul_done(const imul_state *s);
/* The product (valid once done); cycles = clocks of this operation. */
imul_out imul_result(const imul_state *s);
imul_out imul_run(const imul_cfg *c, pn_u128 a, pn_u128 b);
imul_out imul_eval(const imul_cfg *c, pn_u128 a, pn_u128 b);

#endif
