/* vec_light.c — the lighting program (rtl_model/light.h) as two vector
 * units.  light: a unit normal, the covered bit and the frame's lighting
 * constants (with the environment on, also the texel the cube-map memory
 * returns) give RGB, the saturation flags, the texel address and the
 * cycles.  envmap: a reflection vector gives the face, s, t, the texel
 * address and the cycles of the env step up to the read. */
#include "vectors/vec_unit.h"
#include "config/config.h"
#include "idiv.h"
#include "imul.h"
#include "light.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { P_UF, P_FS, P_S, P_MR, P_DR, P_ENV };
static const vec_pdef li_p[] = {
    {"ufrac", 4, 30, NULL, 0, 0, "fraction bits of the unit normal (renorm.frac)"},
    {"frac", 8, 30, NULL, 0, 0, "shading fraction bits Fs (shade.frac)"},
    {"env_size", 1, 1024, NULL, 0, 0, "cube-map texels per face side (shade.env_size)"},
    {"mul_radix", 2, 4, NULL, 0, 0, "multiplier radix (renorm.mul_radix)"},
    {"div_radix", 2, 4, NULL, 0, 0, "divider radix (renorm.div_radix)"},
    {"env", 0, 1, NULL, 1, 0, "environment reflection on (default on)"},
};
static const int li_def[] = {16, 14, 64, 2, 2, 1};

static void li_config(vec_params *p, const pn_config *c)
{
    p->v[P_UF] = c->unit_frac;
    p->v[P_FS] = c->shade_frac;
    p->v[P_S] = c->env_size;
    p->v[P_MR] = c->mul_radix;
    p->v[P_DR] = c->div_radix;
}

static int li_extra(const vec_params *p, int cli, char *msg, size_t n)
{
    return vec_check_radix(p, P_MR, cli, msg, n) || vec_check_radix(p, P_DR, cli, msg, n) ? -1 : 0;
}

static light_cfg cfg_of(const vec_params *p)
{
    return (light_cfg){p->v[P_UF], p->v[P_FS], p->v[P_S], p->v[P_MR], p->v[P_DR]};
}

/* log2 of a power-of-two cube side, else -1 (light.h: the face divider). */
static int log2_side(int s) { return s & (s - 1) ? -1 : __builtin_ctz((unsigned)s); }
static int addr_bits(int s) { return pn_bitlen((pn_u128)6 * (unsigned)s * (unsigned)s - 1); }
static int coord_bits(int s) { return s > 1 ? pn_bitlen((pn_u128)(s - 1)) : 1; }

/* ---- light: fields ---- */

/* Inputs: normal, covered, then the FRAME constants in cmd.h's order
 * (the reflect weights only with env), the exponent, and with env the
 * texel; FI_* index them. */
enum { FI_U = 0, FI_COV = 3, FI_L = 4, FI_H = 7, FI_V = 10, FI_AMB = 13, FI_KD = 16, FI_KS = 19, FI_KR = 22 };
static const char *const const_names[8][3] = {
    {"lx", "ly", "lz"}, {"hx", "hy", "hz"}, {"vx", "vy", "vz"}, {"ar", "ag", "ab"},
    {"dr", "dg", "db"}, {"sr", "sg", "sb"}, {"rr", "rg", "rb"}, {"br", "bg", "bb"},
};

/* Field index of constant group k (0 L .. 7 background) and of the rest. */
static int fi_const(const vec_params *p, int k) { return FI_L + 3 * (k < 6 || p->v[P_ENV] ? k : k - 1); }
static int fi_exp(const vec_params *p) { return fi_const(p, 7) + 3; }
static int nin_of(const vec_params *p) { return fi_exp(p) + 1 + p->v[P_ENV]; }

static void li_layout(const vec_params *p, vec_layout *l)
{
    static const char *const u[] = {"ux", "uy", "uz"}, *const rgb[] = {"r", "g", "b"};
    int ws = p->v[P_FS] + 4;
    for (int i = 0; i < 3; i++) vec_layout_add(l, u[i], p->v[P_UF] + 2);
    vec_layout_add(l, "cov", 1);
    for (int k = 0; k < 8; k++)
        if (k != 6 || p->v[P_ENV])
            for (int i = 0; i < 3; i++) vec_layout_add(l, const_names[k][i], ws);
    vec_layout_add(l, "exp", 16);
    if (p->v[P_ENV]) vec_layout_add(l, "tex", 24);
    for (int i = 0; i < 3; i++) vec_layout_add(l, rgb[i], 8);
    vec_layout_add(l, "csat", 1);
    vec_layout_add(l, "dsat", 1);
    vec_layout_add(l, "nhc", 1);
    if (p->v[P_ENV]) vec_layout_add(l, "addr", addr_bits(p->v[P_S]));
    vec_layout_add(l, "cycles", VEC_CYCLE_BITS);
    vec_layout_done(l, nin_of(p));
}

/* Directions must be unit vectors' components: |x| <= 1. */
static int li_check_in(const vec_params *p, const pn_u128 *v, char *msg, size_t n)
{
    int ws = p->v[P_FS] + 4;
    pn_i128 one = (pn_i128)1 << p->v[P_FS];
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 3; i++) {
            pn_i128 x = pn_sext(v[fi_const(p, k) + i], ws);
            if (x > one || x < -one) {
                snprintf(msg, n, "field %s: %.6g is outside [-1, 1] (a direction's component)",
                         const_names[k][i], ldexp((double)x, -p->v[P_FS]));
                return -1;
            }
        }
    return 0;
}

/* ---- light: computation ---- */

typedef struct li_ctx {
    uint64_t *env; /* the texel memory: 3 S^2 words, zero but for one texel */
} li_ctx;

static int li_init(void *ctx, const vec_params *p)
{
    li_ctx *c = ctx;
    if (!p->v[P_ENV]) return 0;
    c->env = calloc((size_t)3 * (size_t)p->v[P_S] * (size_t)p->v[P_S], sizeof *c->env);
    return c->env ? 0 : -1;
}

static void li_fini(void *ctx) { free(((li_ctx *)ctx)->env); }

static void frame_of(const vec_params *p, const pn_u128 *v, const uint64_t *env, light_frame *f)
{
    int64_t w[CMD_LIGHT_WORDS] = {0};
    int ws = p->v[P_FS] + 4;
    for (int k = 0; k < 8; k++)
        if (k != 6 || p->v[P_ENV])
            for (int i = 0; i < 3; i++) w[3 * k + i] = (int64_t)pn_sext(v[fi_const(p, k) + i], ws);
    w[CMD_LIGHT_EXPONENT] = (int64_t)v[fi_exp(p)];
    w[CMD_LIGHT_ENV] = p->v[P_ENV];
    light_cfg c = cfg_of(p);
    char msg[200];
    if (light_frame_load(f, &c, w, env, msg, sizeof msg)) abort(); /* li_check_in holds */
}

static size_t texel_index(int s, int face, int row, int col)
{
    return ((size_t)face * (size_t)s + (size_t)row) * (size_t)s + (size_t)col;
}

/* The frame, normal and covered bit of a line; with env, the memory
 * holds the line's texel at the address the lighting reaches (found by
 * the twin, which reads no texel before it), and *ti is that address.  A
 * clocked model reading elsewhere reads 0, and addr shows it. */
static void li_prepare(li_ctx *cx, const vec_params *p, const pn_u128 *v, light_frame *f, pn_i128 *u, int *cov,
                       size_t *ti)
{
    light_cfg c = cfg_of(p);
    frame_of(p, v, cx->env, f);
    for (int i = 0; i < 3; i++) u[i] = pn_sext(v[FI_U + i], c.unit_frac + 2);
    *cov = (int)v[FI_COV];
    *ti = 0;
    if (!p->v[P_ENV]) return;
    light_out a = light_eval(&c, f, u, *cov, NULL);
    *ti = texel_index(c.env_size, a.face, a.row, a.col);
    cx->env[*ti >> 1] |= (uint64_t)v[nin_of(p) - 1] << (32 * (*ti & 1));
}

static void li_compute(void *ctx, const vec_params *p, pn_u128 *v, int clocked)
{
    li_ctx *cx = ctx;
    light_cfg c = cfg_of(p);
    light_frame f;
    pn_i128 u[3];
    int cov;
    size_t ti;
    li_prepare(cx, p, v, &f, u, &cov, &ti);
    light_ctrs k = {{0, 0}, {0, 0}, 0};
    light_out o = clocked ? light_run(&c, &f, u, cov, &k) : light_eval(&c, &f, u, cov, &k);
    if (p->v[P_ENV]) cx->env[ti >> 1] = 0;
    pn_u128 *out = v + nin_of(p);
    for (int i = 0; i < 3; i++) *out++ = o.rgb[i];
    *out++ = k.rgb.overflow != 0;
    *out++ = k.datapath.overflow != 0;
    *out++ = k.nh_clamp != 0;
    if (p->v[P_ENV]) *out++ = texel_index(c.env_size, o.face, o.row, o.col);
    *out = o.cycles;
}

/* A frame capture's inputs (vec_capture.c): the unit normal u and the
 * covered bit are in v already; the FRAME's constants w and (env) the
 * texel the lighting reads from the ENVMAP payload env go in. */
void vec_light_frame_inputs(const vec_params *p, const int64_t w[CMD_LIGHT_WORDS], const uint64_t *env, pn_u128 *v)
{
    int ws = p->v[P_FS] + 4;
    for (int k = 0; k < 8; k++)
        if (k != 6 || p->v[P_ENV])
            for (int i = 0; i < 3; i++) v[fi_const(p, k) + i] = pn_trunc((pn_u128)w[3 * k + i], ws);
    v[fi_exp(p)] = (pn_u128)w[CMD_LIGHT_EXPONENT] & 0xffff;
    if (!p->v[P_ENV]) return;
    light_cfg c = cfg_of(p);
    light_frame f;
    char msg[200];
    if (light_frame_load(&f, &c, w, env, msg, sizeof msg)) abort(); /* the machine loaded it */
    pn_i128 u[3];
    for (int i = 0; i < 3; i++) u[i] = pn_sext(v[FI_U + i], c.unit_frac + 2);
    light_out a = light_eval(&c, &f, u, (int)v[FI_COV], NULL);
    size_t ti = texel_index(c.env_size, a.face, a.row, a.col);
    v[nin_of(p) - 1] = cmd_envmap_texel(env, ti);
}

/* ---- waveforms ---- */

static void li_clock(void *s) { light_clock(s); }
static int li_done(const void *s) { return light_done(s); }

/* The env step's registers (light.h: shading words of Ws bits; sc + ma
 * and 2 ma one more; the face divider's quotient), and its units. */
static void trace_env(vec_tracer *t, light_state *s, const light_cfg *c)
{
    int ws = c->frac + 4, cb = coord_bits(c->env_size);
    for (int i = 0; i < 3; i++) vec_trace_sign(t, "a", i, ws, &s->a[i], VEC_T_U128);
    for (int i = 0; i < 3; i++) vec_trace_sign(t, "cmp", i, 1, &s->cmp[i], VEC_T_NAT);
    vec_trace_sig(t, "face", 4, &s->face, VEC_T_INT, 0); /* -1 with env off */
    vec_trace_sig(t, "ma", ws, &s->ma, VEC_T_U128, 0);
    vec_trace_sig(t, "den", ws + 1, &s->den, VEC_T_U128, 0);
    vec_trace_sig(t, "sc", ws + 1, &s->sc, VEC_T_I128, 0);
    vec_trace_sig(t, "tc", ws + 1, &s->tc, VEC_T_I128, 0);
    for (int j = 0; j < 2; j++) vec_trace_sign(t, "num", j, ws + 1, &s->num[j], VEC_T_U128);
    for (int j = 0; j < 2; j++) vec_trace_sign(t, "q", j, c->frac + 15, &s->q[j], VEC_T_U128);
    vec_trace_sig(t, "row", cb, &s->row, VEC_T_NAT, 0);
    vec_trace_sig(t, "col", cb, &s->col, VEC_T_NAT, 0);
}

static void trace_ctl(vec_tracer *t, light_state *s)
{
    vec_trace_sig(t, "pc", pn_bitlen((pn_u128)s->nops), &s->pc, VEC_T_NAT, 0);
    vec_trace_sig(t, "unit_on", 1, &s->unit_on, VEC_T_NAT, 0);
    vec_trace_sig(t, "busy", 1, &s->busy, VEC_T_NAT, 0);
    vec_trace_sig(t, "done", 1, &s->done, VEC_T_NAT, 0);
}

static void trace_units(vec_tracer *t, light_state *s, const imul_cfg *mc, int nmc, const light_cfg *c)
{
    int ws = c->frac + 4, k = log2_side(c->env_size);
    idiv_cfg dc = k >= 0 ? (idiv_cfg){ws + 1, k, c->div_radix} : (idiv_cfg){ws + 11, 0, c->div_radix};
    if (nmc) {
        vec_trace_scope(t, "mul");
        vec_trace_imul(t, &s->mul, mc, nmc);
        vec_trace_up(t);
    }
    vec_trace_scope(t, "div");
    vec_trace_idiv(t, &s->div, &dc);
    vec_trace_up(t);
}

/* The program's registers (light.h's formats: products of two shading
 * words and their sums 2 Fs + 10 bits, the colour accumulator 2 Fs + 18,
 * the product register up to the power chain's 2 (2 Fs + 1) bits). */
static int li_trace(vec_tracer *t, void *ctx, const vec_params *p, const pn_u128 *v)
{
    light_cfg c = cfg_of(p);
    light_frame f;
    pn_i128 u[3];
    int cov, fs = c.frac, ws = fs + 4;
    size_t ti;
    li_prepare(ctx, p, v, &f, u, &cov, &ti);
    light_state *s = malloc(sizeof *s);
    if (!s) return -1;
    light_reset(s, &c, &f);
    vec_trace_scope(t, "light");
    for (int i = 0; i < 3; i++) vec_trace_sign(t, "u", i, c.unit_frac + 2, &s->u[i], VEC_T_I128);
    vec_trace_sig(t, "covered", 1, &s->covered, VEC_T_NAT, 0);
    for (int i = 0; i < 3; i++) vec_trace_sign(t, "N", i, ws, &s->N[i], VEC_T_I128);
    vec_trace_sig(t, "acc", 2 * fs + 18, &s->acc, VEC_T_I128, 0);
    vec_trace_sig(t, "p", 4 * fs + 4, &s->p, VEC_T_I128, 0);
    vec_trace_sig(t, "nl", ws, &s->nl, VEC_T_I128, 0);
    vec_trace_sig(t, "diff", ws, &s->diff, VEC_T_I128, 0);
    vec_trace_sig(t, "nh", 2 * fs + 10, &s->nh, VEC_T_I128, 0);
    vec_trace_sig(t, "x", 2 * fs + 1, &s->x, VEC_T_U128, 0);
    vec_trace_sig(t, "y", 2 * fs + 1, &s->y, VEC_T_U128, 0);
    vec_trace_sig(t, "spec", ws, &s->spec, VEC_T_I128, 0);
    vec_trace_sig(t, "nv", ws, &s->nv, VEC_T_I128, 0);
    for (int i = 0; i < 3; i++) vec_trace_sign(t, "R", i, ws, &s->R[i], VEC_T_I128);
    trace_env(t, s, &c);
    vec_trace_sig(t, "texel", 24, &s->texel, VEC_T_U32, 0);
    for (int i = 0; i < 3; i++) vec_trace_sign(t, "rgb", i, 8, &s->rgb[i], VEC_T_U8);
    trace_ctl(t, s);
    imul_cfg mc[3] = {{ws, 1, c.mul_radix}, {2 * fs + 1, 0, c.mul_radix}, {ws + 1, 0, c.mul_radix}};
    trace_units(t, s, mc, log2_side(c.env_size) < 0 && p->v[P_ENV] ? 3 : 2, &c);
    int rc = vec_trace_begin(t);
    if (!rc) {
        light_start(s, u, cov);
        rc = vec_trace_run(t, s, li_clock, li_done);
    }
    if (p->v[P_ENV]) ((li_ctx *)ctx)->env[ti >> 1] = 0;
    free(s);
    return rc;
}

/* ---- light: sets ---- */

/* Lighting setups: directions and colours as reals, exponent separate. */
typedef struct li_setup { double L[3], V[3], amb, kd, ks, kr, bg[3]; } li_setup;

static void norm3(double *d)
{
    double n = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int i = 0; i < 3; i++) d[i] /= n;
}

/* One input vector from a normal (reals or a raw pattern), a setup, an
 * exponent and a texel. */
static void li_make(const vec_params *p, const double *un, const pn_u128 *raw, int cov, const li_setup *s,
                    unsigned e, uint32_t tex, pn_u128 *v)
{
    int uf = p->v[P_UF], fs = p->v[P_FS], ws = fs + 4;
    for (int i = 0; i < 3; i++) v[FI_U + i] = raw ? raw[i] : vec_fixed(un[i], uf, uf + 2);
    v[FI_COV] = (pn_u128)cov;
    double H[3];
    for (int i = 0; i < 3; i++) H[i] = s->L[i] + s->V[i];
    if (H[0] * H[0] + H[1] * H[1] + H[2] * H[2] < 1e-12) H[2] = 1;
    norm3(H);
    const double *dirs[3] = {s->L, H, s->V};
    double col[5] = {s->amb, s->kd, s->ks, s->kr, 0};
    for (int k = 0; k < 8; k++) {
        if (k == 6 && !p->v[P_ENV]) continue;
        for (int i = 0; i < 3; i++) {
            double x = k < 3 ? dirs[k][i] : k == 7 ? s->bg[i] : col[k - 3];
            pn_u128 w = vec_fixed(x, fs, ws);
            if (k < 3) { /* keep rounding inside [-1, 1] */
                pn_i128 one = (pn_i128)1 << fs, y = pn_sext(w, ws);
                w = pn_trunc((pn_u128)(y > one ? one : y < -one ? -one : y), ws);
            }
            v[fi_const(p, k) + i] = w;
        }
    }
    v[fi_exp(p)] = e;
    if (p->v[P_ENV]) v[fi_exp(p) + 1] = tex;
}

/* Normals (axes, diagonals, the zero normal, a normal facing away, the
 * widest out-of-contract patterns) x four setups (head-on, oblique,
 * colours at the format's extremes, a light behind) x exponents 0, 1, 2,
 * 3, 50, 255, 65535; background pixels for the first normal. */
static int li_corner(const vec_params *p, vec_tab *t)
{
    const double r3 = 1 / sqrt(3.0), r2 = 1 / sqrt(2.0);
    static const double axes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    double nrm[10][3];
    memcpy(nrm, axes, sizeof axes);
    double diag[4][3] = {{r3, r3, r3}, {-r3, r3, -r3}, {r2, 0, r2}, {0, 0, 0}};
    memcpy(nrm[6], diag, sizeof diag);
    int uf = p->v[P_UF], uw = uf + 2;
    pn_u128 wide[2][3] = {{pn_mask(uw - 1), pn_mask(uw - 1), pn_mask(uw - 1)},
                          {(pn_u128)1 << (uw - 1), (pn_u128)1 << (uw - 1), pn_mask(uw - 1)}};
    double big = 8 - ldexp(1, -p->v[P_FS]);
    const li_setup su[4] = {
        {{0, 0, 1}, {0, 0, 1}, 0.1, 0.7, 0.3, 0.25, {0.2, 0.3, 0.4}},
        {{0.6, 0, 0.8}, {0, 0.28, 0.96}, 0.05, 0.9, 0.6, 0.5, {0, 0, 0}},
        {{0, 0, 1}, {0, 0, 1}, big, -8, big, big, {big, -8, 1}},
        {{0, 0, -1}, {0, 0.6, -0.8}, 0, 1, 1, 1, {1, 1, 1}},
    };
    static const unsigned ex[] = {0, 1, 2, 3, 50, 255, 65535};
    static const uint32_t tex[] = {0, 0xffffff, 0x80ff01, 0x123456};
    pn_u128 v[VEC_MAXF];
    unsigned n = 0;
    for (int s = 0; s < 4; s++)
        for (size_t e = 0; e < sizeof ex / sizeof ex[0]; e++) {
            for (int k = 0; k < 12; k++, n++) {
                li_make(p, k < 10 ? nrm[k] : NULL, k < 10 ? NULL : wide[k - 10], 1, &su[s], ex[e], tex[n % 4], v);
                if (vec_tab_add_unique(t, v)) return -1;
            }
            li_make(p, nrm[4], NULL, 0, &su[s], ex[e], tex[n % 4], v);
            if (vec_tab_add_unique(t, v)) return -1;
        }
    return 0;
}

/* Random directions, setups and exponents: colours mostly in [0, 1], one
 * in eight anywhere in the shading word; exponents half below 100, a
 * quarter below 1000, a quarter up to 65535; one normal in sixteen an
 * arbitrary pattern, one pixel in sixteen background. */
static void li_random(vec_gen *g, uint64_t i, pn_u128 *v)
{
    (void)i;
    const vec_params *p = &g->p;
    rng *r = &g->r;
    li_setup s;
    double n[3];
    vec_rand_dir(r, n);
    vec_rand_dir(r, s.L);
    vec_rand_dir(r, s.V);
    int wide = (rng_next(r) & 7) == 0;
    double *c[4] = {&s.amb, &s.kd, &s.ks, &s.kr};
    for (int k = 0; k < 4; k++) *c[k] = wide ? 16 * rng_unit(r) - 8 : rng_unit(r);
    for (int k = 0; k < 3; k++) s.bg[k] = rng_unit(r);
    uint64_t sel = rng_next(r);
    unsigned e = (sel & 2) == 0 ? (unsigned)rng_below(r, 100)
               : (sel & 1) ? (unsigned)rng_below(r, 1000) : (unsigned)rng_below(r, 65536);
    pn_u128 raw[3];
    int rawn = (sel >> 2 & 15) == 0, cov = (sel >> 6 & 15) != 0;
    for (int k = 0; k < 3; k++) raw[k] = rng_bits(r, p->v[P_UF] + 2);
    li_make(p, n, rawn ? raw : NULL, cov, &s, e, (uint32_t)rng_bits(r, 24), v);
}

const vec_unitdef vec_unit_light = {
    .name = "light", .p = li_p, .np = 6, .def = li_def, .config = li_config, .extra = li_extra,
    .layout = li_layout, .corner = li_corner, .random = li_random, .ctx_size = sizeof(li_ctx),
    .init = li_init, .fini = li_fini, .compute = li_compute, .check_in = li_check_in, .trace = li_trace,
};

/* ---- envmap ---- */

enum { E_FS, E_S, E_MR, E_DR };
static const vec_pdef en_p[] = {
    {"frac", 8, 30, NULL, 0, 0, "shading fraction bits Fs (shade.frac)"},
    {"env_size", 1, 1024, NULL, 0, 0, "cube-map texels per face side (shade.env_size)"},
    {"mul_radix", 2, 4, NULL, 0, 0, "multiplier radix (renorm.mul_radix)"},
    {"div_radix", 2, 4, NULL, 0, 0, "divider radix (renorm.div_radix)"},
};
static const int en_def[] = {14, 64, 2, 2};

static void en_config(vec_params *p, const pn_config *c)
{
    p->v[E_FS] = c->shade_frac;
    p->v[E_S] = c->env_size;
    p->v[E_MR] = c->mul_radix;
    p->v[E_DR] = c->div_radix;
}

static int en_extra(const vec_params *p, int cli, char *msg, size_t n)
{
    return vec_check_radix(p, E_MR, cli, msg, n) || vec_check_radix(p, E_DR, cli, msg, n) ? -1 : 0;
}

static light_cfg en_cfg(const vec_params *p)
{
    return (light_cfg){4, p->v[E_FS], p->v[E_S], p->v[E_MR], p->v[E_DR]};
}

static void en_layout(const vec_params *p, vec_layout *l)
{
    int ws = p->v[E_FS] + 4, cb = coord_bits(p->v[E_S]);
    vec_layout_add(l, "rx", ws);
    vec_layout_add(l, "ry", ws);
    vec_layout_add(l, "rz", ws);
    vec_layout_add(l, "face", 3);
    vec_layout_add(l, "s", cb);
    vec_layout_add(l, "t", cb);
    vec_layout_add(l, "addr", addr_bits(p->v[E_S]));
    vec_layout_add(l, "cycles", VEC_CYCLE_BITS);
    vec_layout_done(l, 3);
}

static void en_compute(void *ctx, const vec_params *p, pn_u128 *v, int clocked)
{
    (void)ctx;
    light_cfg c = en_cfg(p);
    pn_i128 R[3];
    for (int i = 0; i < 3; i++) R[i] = pn_sext(v[i], c.frac + 4);
    int face, row, col;
    unsigned cyc;
    if (clocked) {
        light_state s;
        light_env_reset(&s, &c);
        light_env_start(&s, R);
        while (!light_done(&s)) light_clock(&s);
        face = s.face, row = s.row, col = s.col, cyc = s.op_cycles;
    } else {
        face = light_cube(&c, R, &row, &col);
        cyc = light_env_latency(&c);
    }
    v[3] = (pn_u128)face;
    v[4] = (pn_u128)col;
    v[5] = (pn_u128)row;
    v[6] = texel_index(c.env_size, face, row, col);
    v[7] = cyc;
}

static int en_trace(vec_tracer *t, void *ctx, const vec_params *p, const pn_u128 *v)
{
    (void)ctx;
    light_cfg c = en_cfg(p);
    int ws = c.frac + 4;
    light_state *s = malloc(sizeof *s);
    if (!s) return -1;
    light_env_reset(s, &c);
    vec_trace_scope(t, "light");
    for (int i = 0; i < 3; i++) vec_trace_sign(t, "R", i, ws, &s->R[i], VEC_T_I128);
    trace_env(t, s, &c);
    int mul = log2_side(c.env_size) < 0;
    if (mul) vec_trace_sig(t, "p", 2 * (ws + 1), &s->p, VEC_T_I128, 0);
    trace_ctl(t, s);
    imul_cfg mc = {ws + 1, 0, c.mul_radix};
    trace_units(t, s, &mc, mul, &c);
    int rc = vec_trace_begin(t);
    if (!rc) {
        pn_i128 R[3];
        for (int i = 0; i < 3; i++) R[i] = pn_sext(v[i], ws);
        light_env_start(s, R);
        rc = vec_trace_run(t, s, li_clock, li_done);
    }
    free(s);
    return rc;
}

/* Every triple of 0, +-1 ulp, +-1/2, +-1, +-(1 - ulp), the word's
 * extremes: axes, edges and corners of the cube (ties between axes),
 * face borders (|sc| = ma), the zero vector (ma = 0: face +X, last
 * texel), and vectors longer than 1 as an out-of-contract normal gives. */
static int en_corner(const vec_params *p, vec_tab *t)
{
    int fs = p->v[E_FS], ws = fs + 4;
    pn_i128 one = (pn_i128)1 << fs, mx = ((pn_i128)1 << (ws - 1)) - 1;
    pn_i128 c[] = {0, 1, -1, one / 2, -one / 2, one, -one, one - 1, -one + 1, mx, -mx - 1};
    size_t nc = sizeof c / sizeof c[0];
    for (size_t i = 0; i < nc; i++)
        for (size_t j = 0; j < nc; j++)
            for (size_t k = 0; k < nc; k++) {
                pn_u128 v[3] = {pn_trunc((pn_u128)c[i], ws), pn_trunc((pn_u128)c[j], ws), pn_trunc((pn_u128)c[k], ws)};
                if (vec_tab_add_unique(t, v)) return -1;
            }
    return 0;
}

/* Three in four a random direction of length 1 (or, one in eight, up to
 * 3: a reflection of an in-contract normal stays within |R| <= 3), one in
 * four three arbitrary shading words. */
static void en_random(vec_gen *g, uint64_t i, pn_u128 *v)
{
    (void)i;
    int fs = g->p.v[E_FS];
    uint64_t sel = rng_next(&g->r);
    if ((sel & 3) == 0) {
        for (int k = 0; k < 3; k++) v[k] = rng_bits(&g->r, fs + 4);
        return;
    }
    double d[3], len = (sel & 28) == 0 ? 1 + 2 * rng_unit(&g->r) : 1;
    vec_rand_dir(&g->r, d);
    for (int k = 0; k < 3; k++) v[k] = vec_fixed(d[k] * len, fs, fs + 4);
}

const vec_unitdef vec_unit_envmap = {
    .name = "envmap", .p = en_p, .np = 4, .def = en_def, .config = en_config, .extra = en_extra,
    .layout = en_layout, .corner = en_corner, .random = en_random, .compute = en_compute,
    .trace = en_trace,
};
