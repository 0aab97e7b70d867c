/* imul.h — serial-parallel integer multiplier / squarer.
 *
 * Contract
 *   parameters  width W, 1 <= W <= 64; signed or unsigned; radix 2 or 4
 *   inputs      a, b: W-bit patterns (two's complement when signed)
 *   output      p = a * b exactly, a 2W-bit pattern (two's complement when
 *               signed).  Squaring is a == b.
 *   latency     radix 2: W cycles (one multiplier bit per cycle, shift-add;
 *               the signed form subtracts the partial product of the sign
 *               bit, as in Baugh-Wooley / a Booth last step)
 *               radix 4: ceil(W/2) cycles (two multiplier bits per cycle,
 *               radix-4 Booth recoding)
 *               independent of the data.
 *
 * Protocol as isqrt.h.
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
    pn_u128 acc;      /* accumulator */
    int step;
    int busy, done;
    unsigned op_cycles;
    uint64_t cycles, busy_cycles;
} imul_state;

int imul_cfg_check(const imul_cfg *c);
unsigned imul_latency(const imul_cfg *c);
void imul_reset(imul_state *s, const imul_cfg *c);
void imul_start(imul_state *s, pn_u128 a, pn_u128 b);
void imul_clock(imul_state *s);
int imul_done(const imul_state *s);
imul_out imul_result(const imul_state *s);
imul_out imul_run(const imul_cfg *c, pn_u128 a, pn_u128 b);
imul_out imul_eval(const imul_cfg *c, pn_u128 a, pn_u128 b);

#endif
