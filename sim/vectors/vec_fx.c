/* vec_fx.c — fixed-point quantization (rtl_model/fx.h) as a vector unit:
 * a value x of the input format, quantized into the output format by one
 * Q mode and one O mode, gives y and the overflow flag.  Combinational:
 * no cycles field.  The defaults are the machine's normal store (the
 * normal register quantized into the stored component). */
#include "vectors/vec_unit.h"
#include "config/config.h"
#include "fx.h"
#include <stdio.h>

enum { P_IW, P_IF, P_IS, P_W, P_F, P_S, P_Q, P_O };
static const char *const qnames[] = {"TRN", "TRN_ZERO", "RND", "RND_ZERO", "RND_CONV", NULL};
static const char *const onames[] = {"WRAP", "SAT", NULL};
static const vec_pdef fx_p[] = {
    {"in_width", 1, 128, NULL, 0, 0, "input bits (configuration: normal.width)"},
    {"in_frac", -256, 512, NULL, 0, 0, "input fraction bits (normal.width - normal.bits)"},
    {"in_signed", 0, 1, NULL, 1, 0, "two's-complement input (default on)"},
    {"width", 1, 128, NULL, 0, 0, "output bits (normal.bits)"},
    {"frac", -256, 256, NULL, 0, 0, "output fraction bits (0)"},
    {"signed", 0, 1, NULL, 1, 0, "two's-complement output (default on)"},
    {"qmode", 0, 4, qnames, 0, 0, "TRN|TRN_ZERO|RND|RND_ZERO|RND_CONV (normal.qmode)"},
    {"omode", 0, 1, onames, 0, 0, "WRAP|SAT (normal.omode)"},
};
static const int fx_def[] = {24, 8, 1, 16, 0, 1, FX_TRN, FX_WRAP};

static void fx_config(vec_params *p, const pn_config *c)
{
    p->v[P_IW] = c->normal_width;
    p->v[P_IF] = c->normal_width - c->normal_bits;
    p->v[P_W] = c->normal_bits;
    p->v[P_Q] = c->normal_qmode;
    p->v[P_O] = c->normal_omode;
}

/* fx_quant takes the input as a signed 128-bit value. */
static int fx_extra(const vec_params *p, int cli, char *msg, size_t n)
{
    if (p->v[P_IS] || p->v[P_IW] < 128) return 0;
    snprintf(msg, n, "%s: an unsigned input has at most 127 bits", cli ? "--no-in-signed --in-width 128" : "in_signed=0 in_width=128");
    return -1;
}

static void fx_layout(const vec_params *p, vec_layout *l)
{
    vec_layout_add(l, "x", p->v[P_IW]);
    vec_layout_add(l, "y", p->v[P_W]);
    vec_layout_add(l, "ovf", 1);
    vec_layout_done(l, 1);
}

static fx_fmt out_fmt(const vec_params *p) { return (fx_fmt){p->v[P_S], p->v[P_W], p->v[P_F]}; }

static pn_i128 in_value(const vec_params *p, pn_u128 x)
{
    return p->v[P_IS] ? pn_sext(x, p->v[P_IW]) : (pn_i128)pn_trunc(x, p->v[P_IW]);
}

static void fx_compute(void *ctx, const vec_params *p, pn_u128 *v, int clocked)
{
    (void)ctx;
    (void)clocked; /* combinational: one model */
    fx_ctr c = {0, 0};
    pn_i128 y = fx_quant(in_value(p, v[0]), p->v[P_IF], out_fmt(p), (fx_qmode)p->v[P_Q], (fx_omode)p->v[P_O], &c);
    v[1] = pn_trunc((pn_u128)y, p->v[P_W]);
    v[2] = c.overflow != 0;
}

/* ---- sets ---- */

/* Input range as values. */
static void in_range(const vec_params *p, pn_i128 *lo, pn_i128 *hi)
{
    fx_fmt f = {p->v[P_IS], p->v[P_IW], 0};
    *lo = fx_min(f);
    *hi = p->v[P_IS] || p->v[P_IW] < 128 ? fx_max(f) : (pn_i128)(PN_U128_MAX >> 1);
}

static int add_value(const vec_params *p, vec_tab *t, pn_i128 x)
{
    pn_i128 lo, hi;
    in_range(p, &lo, &hi);
    if (x < lo || x > hi) return 0;
    pn_u128 v = pn_trunc((pn_u128)x, p->v[P_IW]);
    return vec_tab_add_unique(t, &v);
}

/* y * 2^k + off, if it stays well inside 128 bits. */
static int add_scaled(const vec_params *p, vec_tab *t, pn_i128 y, int k, pn_i128 off)
{
    if (k < 0 || k > 124) return y == 0 ? add_value(p, t, off) : 0;
    if (y > ((pn_i128)1 << (125 - k)) || y < -((pn_i128)1 << (125 - k))) return 0;
    return add_value(p, t, y * ((pn_i128)1 << k) + off);
}

/* The input corner patterns, then around every rounding decision and
 * overflow threshold: for output steps y near 0 and the output extremes,
 * the inputs y 2^k + {0, 1, h-1, h, h+1, 2^k-1} and their negatives
 * (k = bits dropped, h = half a step); without rounding (k <= 0), the
 * inputs just inside and outside the output range. */
static int fx_corner(const vec_params *p, vec_tab *t)
{
    pn_u128 pat[VEC_MAX_PATTERNS];
    size_t n = vec_corner_patterns(p->v[P_IW], pat);
    for (size_t i = 0; i < n; i++)
        if (vec_tab_add_unique(t, &pat[i])) return -1;
    fx_fmt o = out_fmt(p);
    pn_i128 omax = o.sgn || o.w < 128 ? fx_max(o) : (pn_i128)(PN_U128_MAX >> 1), omin = fx_min(o);
    const pn_i128 imax = (pn_i128)(PN_U128_MAX >> 1), imin = -imax - 1;
    pn_i128 ys[] = {0, 1, 2, 3, -1, -2, -3, omax, omax - 1, omax < imax ? omax + 1 : omax, omin, omin + 1,
                    omin > imin ? omin - 1 : omin}; /* a 128-bit format has no value beyond */
    int k = p->v[P_IF] - p->v[P_F];
    for (size_t i = 0; i < sizeof ys / sizeof ys[0]; i++) {
        if (k <= 0) {
            if (add_scaled(p, t, ys[i], 0, 0) < 0) return -1;
            if (k < 0 && ys[i] && add_scaled(p, t, ys[i] >> (-k > 120 ? 120 : -k), 0, 0) < 0) return -1;
            continue;
        }
        pn_i128 step = k > 124 ? 0 : (pn_i128)1 << k, h = step / 2;
        pn_i128 offs[] = {0, 1, h - 1, h, h + 1, step - 1, -1, -h, -h - 1, -h + 1};
        for (size_t j = 0; j < sizeof offs / sizeof offs[0]; j++)
            if (add_scaled(p, t, ys[i], k, offs[j]) < 0) return -1;
    }
    return 0;
}

static int fx_exh_log2(const vec_params *p, uint64_t *count)
{
    if (p->v[P_IW] <= VEC_EXHAUSTIVE_LOG2_MAX) *count = (uint64_t)1 << p->v[P_IW];
    return p->v[P_IW];
}

static void fx_exh_input(const vec_params *p, uint64_t i, pn_u128 *v)
{
    (void)p;
    v[0] = i;
}

/* The operand mix of the arithmetic units, and one case in four near a
 * rounding decision: a small output step plus about half a step. */
static void fx_random(vec_gen *g, uint64_t i, pn_u128 *v)
{
    (void)i;
    const vec_params *p = &g->p;
    int k = p->v[P_IF] - p->v[P_F], w = p->v[P_IW];
    if (k > 1 && k < 120 && (rng_next(&g->r) & 3) == 0) {
        pn_i128 y = (pn_i128)rng_below(&g->r, 64) - (p->v[P_IS] ? 32 : 0);
        pn_i128 x = y * ((pn_i128)1 << k) + ((pn_i128)1 << (k - 1)) + (pn_i128)rng_below(&g->r, 5) - 2;
        v[0] = pn_trunc((pn_u128)x, w);
        return;
    }
    v[0] = vec_rand_operand(g, w, p->v[P_IS], g->pat, g->npat);
}

const vec_unitdef vec_unit_fx = {
    .name = "fx", .p = fx_p, .np = 8, .def = fx_def, .config = fx_config, .extra = fx_extra, .layout = fx_layout,
    .corner = fx_corner, .exh_log2 = fx_exh_log2, .exh_input = fx_exh_input, .random = fx_random,
    .compute = fx_compute,
};
