/* fx.h — fixed-point formats and quantization.
 *
 * A format is (signed or unsigned, total width W, fraction bits F).  The
 * stored integer X (W bits) means the real value X * 2^-F.  F may exceed W
 * (a purely fractional format with leading zeros) and may be negative (the
 * LSB weighs 2^-F > 1).  Ranges: 1 <= W <= 128, -256 <= F <= 256.
 *
 *   signed   W bits:  -2^(W-1) <= X <= 2^(W-1)-1
 *   unsigned W bits:         0 <= X <= 2^W - 1
 *
 * Quantization (what happens to bits below the LSB), as in ap_fixed /
 * ac_fixed / sc_fixed:
 *   FX_TRN       floor (toward -inf): the hardware default, just drop bits
 *   FX_TRN_ZERO  toward zero
 *   FX_RND       round to nearest, ties toward +inf (half up)
 *   FX_RND_ZERO  round to nearest, ties toward zero
 *   FX_RND_CONV  round to nearest, ties to even (convergent)
 * Overflow (what happens when the quantized value does not fit W bits):
 *   FX_WRAP      keep the low W bits (two's complement wrap): the default
 *   FX_SAT       clamp to the nearest representable extreme
 * Quantization happens first, on the exact value, then overflow.
 *
 * Every conversion that overflows increments ctr->overflow; with FX_SAT it
 * also increments ctr->saturate.  Counters belong to a unit, so a report can
 * say which unit lost range.  ctr may be NULL only in tests that check the
 * arithmetic alone.
 *
 * Doubles: converted exactly (a double is m * 2^e), then quantized as
 * above.  NaN gives 0 and counts an overflow (in both modes; it is not a
 * clamp, so saturate is not counted); +-inf overflow to the
 * positive/negative extreme (SAT, counted as a saturation) or to 0 (WRAP:
 * the low W bits of an infinitely large power of two).  +-0 give 0.
 *
 * Stored integers are pn_i128: signed formats sign-extended, unsigned ones
 * zero-extended, so an unsigned 128-bit value is a bit pattern to be read
 * as pn_u128 (its fx_max is the all-ones pattern, -1 as pn_i128).
 *
 * Preconditions (asserted): fx_fmt_check(fmt) == 0, and for fx_quant
 * -256 <= xf <= 512.  Check formats from configuration with fx_fmt_check.
 *
 * Example, a signed 8-bit format with F = 4 (ap_fixed<8,4>):
 *
 *    7   6   5   4   3   2   1   0
 *  +---+---+---+---+---+---+---+---+
 *  | S |  2^2..2^0 |  2^-1 .. 2^-4 |    value = X * 2^-4, -8 .. 7.9375
 *  +---+---+---+---+---+---+---+---+
 */
#ifndef FX_H
#define FX_H

#include <stdint.h>
#include "pn_types.h"

typedef enum fx_qmode { FX_TRN, FX_TRN_ZERO, FX_RND, FX_RND_ZERO, FX_RND_CONV } fx_qmode;
typedef enum fx_omode { FX_WRAP, FX_SAT } fx_omode;

typedef struct fx_fmt {
    int sgn; /* 1 signed (two's complement), 0 unsigned */
    int w;   /* total bits, 1..128 */
    int f;   /* fraction bits, -256..256 */
} fx_fmt;

typedef struct fx_ctr {
    uint64_t overflow; /* conversions whose quantized value did not fit */
    uint64_t saturate; /* of those, how many were clamped (FX_SAT) */
} fx_ctr;

/* 0 when the format is within range, else -1. */
int fx_fmt_check(fx_fmt fmt);
/* Smallest / largest stored integer of the format. */
pn_i128 fx_min(fx_fmt fmt);
pn_i128 fx_max(fx_fmt fmt);

/* Quantize the exact value x * 2^-xf (x any 128-bit signed integer,
 * -256 <= xf <= 512) into fmt.  Returns the stored integer: sign-extended
 * for signed formats, zero-extended for unsigned. */
pn_i128 fx_quant(pn_i128 x, int xf, fx_fmt fmt, fx_qmode q, fx_omode o, fx_ctr *ctr);
/* The same from a double. */
pn_i128 fx_from_double(double d, fx_fmt fmt, fx_qmode q, fx_omode o, fx_ctr *ctr);
/* The real value X * 2^-F, rounded to nearest double (ties to even; never
 * subnormal or infinite for valid formats).  X is taken as its low W bits,
 * read signed or unsigned as the format says. */
double fx_to_double(pn_i128 x, fx_fmt fmt);

/* Names as in the documentation and configuration files ("TRN", "SAT"...);
 * the parsers also take the library spellings with an AP_, AC_ or SC_
 * prefix ("AP_RND_CONV"), are case-sensitive, and return -1 for an unknown
 * name (also for modes this model lacks, such as AP_RND_INF or AP_SAT_SYM).
 * The name functions return "?" for a value outside the enum. */
const char *fx_qmode_name(fx_qmode q);
const char *fx_omode_name(fx_omode o);
int fx_qmode_parse(const char *s);
int fx_omode_parse(const char *s);

#endif
