/* idiv.h — digit-recurrence unsigned fixed-point divider.
 *
 * Contract
 *   parameters  width W, 1 <= W <= 64; fraction bits F, 0 <= F <= 64;
 *               radix 2 or 4
 *   inputs      a, b, W bits each, unsigned
 *   outputs     q  = floor(a * 2^F / b),   W+F bits
 *               r  = a * 2^F - q * b,      W bits  (0 <= r < b)
 *               dz = 1 when b = 0, else 0
 *   b = 0       q = all ones (W+F bits), r = a, dz = 1 (the RISC-V rule)
 *   latency     radix 2: W+F cycles (one quotient bit per cycle)
 *               radix 4: ceil((W+F)/2) cycles (two bits per cycle)
 *               independent of the data, b = 0 included.
 *
 * Protocol as isqrt.h: reset, start (latches), clock, done, result; run =
 * clocked model in one call; eval = fast twin, same bits and cycles.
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
    pn_u128 q, r;     /* partial quotient and remainder */
    int step;
    int dz, busy, done;
    unsigned op_cycles;
    uint64_t cycles, busy_cycles;
} idiv_state;

int idiv_cfg_check(const idiv_cfg *c);
unsigned idiv_latency(const idiv_cfg *c);
void idiv_reset(idiv_state *s, const idiv_cfg *c);
void idiv_start(idiv_state *s, pn_u128 a, pn_u128 b);
void idiv_clock(idiv_state *s);
int idiv_done(const idiv_state *s);
idiv_out idiv_result(const idiv_state *s);
idiv_out idiv_run(const idiv_cfg *c, pn_u128 a, pn_u128 b);
idiv_out idiv_eval(const idiv_cfg *c, pn_u128 a, pn_u128 b);

#endif
