/* fx.c — fixed-point quantization (contract in fx.h).
 *
 * Every conversion is reduced to one exact integer problem: the target
 * stored integer is x * 2^s with s = F - xf.  For s < 0 the discarded bits
 * are classified against one half of an LSB, rounded by mode, and the
 * result (which always fits 128 bits) gets s = 0.  For s > 0 the value is
 * exact and may be far wider than 128 bits, so it is never formed: its
 * width is known from bitlen(x) + s, and its low W bits from a shift.
 */
#include "fx.h"

#include <assert.h>
#include <math.h>
#include <string.h>

int fx_fmt_check(fx_fmt fmt)
{
    if (fmt.sgn != 0 && fmt.sgn != 1) return -1;
    if (fmt.w < 1 || fmt.w > 128) return -1;
    if (fmt.f < -256 || fmt.f > 256) return -1;
    return 0;
}

pn_i128 fx_min(fx_fmt fmt)
{
    if (!fmt.sgn) return 0;
    return -(pn_i128)(((pn_u128)1 << (fmt.w - 1)) - 1) - 1;
}

pn_i128 fx_max(fx_fmt fmt)
{
    if (fmt.sgn) return (pn_i128)pn_mask(fmt.w - 1);
    return (pn_i128)pn_mask(fmt.w); /* all ones; for W = 128 read as pn_u128 */
}

/* Where the discarded part d (0 <= d < 1 LSB) lies against 1/2 LSB. */
enum { REM_ZERO, REM_BELOW, REM_HALF, REM_ABOVE };

/* floor(x / 2^k) and the class of what was dropped, any k >= 1. */
static pn_i128 shr_floor(pn_i128 x, int k, int *rem)
{
    if (k >= 128) {
        /* |x| <= 2^127 <= 2^(k-1): the quotient is 0 or -1.  For x < 0 the
         * remainder 2^k + x >= 2^(k-1), equal only when k = 128, x = -2^127. */
        if (x == 0) { *rem = REM_ZERO; return 0; }
        if (x > 0) { *rem = REM_BELOW; return 0; }
        *rem = (k == 128 && (pn_u128)x == (pn_u128)1 << 127) ? REM_HALF : REM_ABOVE;
        return -1;
    }
    pn_u128 r = (pn_u128)x & pn_mask(k), half = (pn_u128)1 << (k - 1);
    *rem = r == 0 ? REM_ZERO : r < half ? REM_BELOW : r == half ? REM_HALF : REM_ABOVE;
    return x >> k; /* arithmetic shift: GCC defines it, and the Makefile is GCC */
}

/* Apply the quantization mode: fl is the floor, neg the sign of the value. */
static pn_i128 round_mode(pn_i128 fl, int rem, int neg, fx_qmode q)
{
    int up = 0;
    switch (q) {
    case FX_TRN:      up = 0; break;
    case FX_TRN_ZERO: up = neg && rem != REM_ZERO; break;
    case FX_RND:      up = rem >= REM_HALF; break;
    case FX_RND_ZERO: up = rem == REM_ABOVE || (rem == REM_HALF && neg); break;
    case FX_RND_CONV: up = rem == REM_ABOVE || (rem == REM_HALF && (fl & 1)); break;
    }
    return fl + up; /* fl < 2^126 whenever anything was dropped: no overflow */
}

static void count(fx_ctr *ctr, fx_omode o)
{
    if (!ctr) return;
    ctr->overflow++;
    if (o == FX_SAT) ctr->saturate++;
}

/* The value Q * 2^s (s >= 0, exact) into fmt: range check, then wrap/sat. */
static pn_i128 fit(pn_i128 Q, int s, fx_fmt fmt, fx_omode o, fx_ctr *ctr)
{
    int w = fmt.w, ok;
    if (Q == 0) return 0;
    if (!fmt.sgn)
        ok = Q > 0 && pn_bitlen((pn_u128)Q) + s <= w;
    else /* v fits W signed bits iff bitlen(v >= 0 ? v : ~v) <= W-1, and
          * ~(Q * 2^s) = (~Q) * 2^s + (2^s - 1) has bitlen(~Q) + s bits. */
        ok = pn_bitlen((pn_u128)(Q >= 0 ? Q : ~Q)) + s <= w - 1;
    if (ok) return (pn_i128)((pn_u128)Q << s); /* s < W here; unsigned: no UB */
    count(ctr, o);
    if (o == FX_SAT) return Q > 0 ? fx_max(fmt) : fx_min(fmt);
    pn_u128 low = s >= 128 ? 0 : (pn_u128)Q << s; /* low 128 bits of the value */
    return fmt.sgn ? pn_sext(low, w) : (pn_i128)pn_trunc(low, w);
}

/* x * 2^s for any s, quantized and fitted. */
static pn_i128 quant_core(pn_i128 x, int s, fx_fmt fmt, fx_qmode q, fx_omode o,
                          fx_ctr *ctr)
{
    if (s >= 0) return fit(x, s, fmt, o, ctr);
    int rem;
    pn_i128 fl = shr_floor(x, -s, &rem);
    return fit(round_mode(fl, rem, x < 0, q), 0, fmt, o, ctr);
}

pn_i128 fx_quant(pn_i128 x, int xf, fx_fmt fmt, fx_qmode q, fx_omode o, fx_ctr *ctr)
{
    assert(fx_fmt_check(fmt) == 0);
    assert(xf >= -256 && xf <= 512);
    return quant_core(x, fmt.f - xf, fmt, q, o, ctr);
}

pn_i128 fx_from_double(double d, fx_fmt fmt, fx_qmode q, fx_omode o, fx_ctr *ctr)
{
    assert(fx_fmt_check(fmt) == 0);
    if (isnan(d)) {
        if (ctr) ctr->overflow++; /* 0 is not a clamp: saturate is not counted */
        return 0;
    }
    if (isinf(d)) {
        count(ctr, o);
        if (o == FX_SAT) return d > 0 ? fx_max(fmt) : fx_min(fmt);
        return 0;
    }
    if (d == 0) return 0;
    /* d = m * 2^e exactly, |m| < 2^53; e spans about -1126..971, which
     * quant_core takes since it shifts by any amount. */
    int ex;
    double fr = frexp(d, &ex);
    int64_t m = (int64_t)ldexp(fr, 53);
    return quant_core((pn_i128)m, fmt.f + ex - 53, fmt, q, o, ctr);
}

double fx_to_double(pn_i128 x, fx_fmt fmt)
{
    assert(fx_fmt_check(fmt) == 0);
    /* One rounding only: the integer conversion rounds to nearest even, and
     * the scale 2^-F keeps every result between 2^-256 and 2^384, far from
     * subnormals and infinity, so ldexp is exact. */
    double v = fmt.sgn ? (double)pn_sext((pn_u128)x, fmt.w)
                       : (double)pn_trunc((pn_u128)x, fmt.w);
    return ldexp(v, -fmt.f);
}

static const char *const qnames[] = { "TRN", "TRN_ZERO", "RND", "RND_ZERO", "RND_CONV" };
static const char *const onames[] = { "WRAP", "SAT" };

const char *fx_qmode_name(fx_qmode q)
{
    return (unsigned)q < 5 ? qnames[q] : "?";
}

const char *fx_omode_name(fx_omode o)
{
    return (unsigned)o < 2 ? onames[o] : "?";
}

/* Accept the bare name or the library spelling (AP_, AC_ or SC_ prefix). */
static int lookup(const char *s, const char *const *names, int n)
{
    if (!s) return -1;
    if (!strncmp(s, "AP_", 3) || !strncmp(s, "AC_", 3) || !strncmp(s, "SC_", 3)) s += 3;
    for (int i = 0; i < n; i++)
        if (!strcmp(s, names[i])) return i;
    return -1;
}

int fx_qmode_parse(const char *s) { return lookup(s, qnames, 5); }
int fx_omode_parse(const char *s) { return lookup(s, onames, 2); }
