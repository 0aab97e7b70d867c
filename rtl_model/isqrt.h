/* isqrt.h — digit-recurrence integer square-root unit.
 *
 * Contract
 *   parameters  width W, 2 <= W <= 128; radix 2 or 4
 *   input       x, W bits, unsigned
 *   outputs     q = floor(sqrt(x)),   ceil(W/2) bits
 *               r = x - q*q,          ceil(W/2)+1 bits  (0 <= r <= 2q)
 *   latency     radix 2: ceil(W/2) cycles (one root bit per cycle)
 *               radix 4: ceil(W/4) cycles (two root bits per cycle)
 *               independent of the data; x = 0 is an ordinary input
 *               (q = r = 0), as at a degenerate patch corner.
 *
 * Protocol (clocked model): isqrt_reset; isqrt_start(x) latches the operand
 * (not a clock); each isqrt_clock is one rising edge; isqrt_done goes true
 * after exactly isqrt_latency() clocks and the outputs are then valid until
 * the next start.  Clocks while idle do nothing but count idle cycles.
 * isqrt_eval is the fast functional twin: same bits, same cycle count.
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
    pn_u128 r;        /* partial remainder */
    int step;         /* root digits still to produce */
    int busy, done;
    unsigned op_cycles;  /* clocks spent on the current operation */
    uint64_t cycles;     /* all clocks since reset */
    uint64_t busy_cycles;
} isqrt_state;

/* 0 if the configuration is supported, else -1. */
int isqrt_cfg_check(const isqrt_cfg *c);
unsigned isqrt_latency(const isqrt_cfg *c);
void isqrt_reset(isqrt_state *s, const isqrt_cfg *c);
void isqrt_start(isqrt_state *s, pn_u128 x);
void isqrt_clock(isqrt_state *s);
int isqrt_done(const isqrt_state *s);
isqrt_out isqrt_result(const isqrt_state *s);
/* Reset, start and clock to completion: the clocked model in one call. */
isqrt_out isqrt_run(const isqrt_cfg *c, pn_u128 x);
/* Fast functional twin. */
isqrt_out isqrt_eval(const isqrt_cfg *c, pn_u128 x);

#endif
