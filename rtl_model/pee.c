/* pee.c — polynomial expression evaluator: clocked model, fast twin and the
 * model-only overflow monitor (see pee.h for the contract). */
#include "pee.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- 256-bit helpers (monitor shadow) ----------------------------------- */

static inline pee_i256 add256(pee_i256 a, pee_i256 b)
{
    pee_i256 r;
    r.lo = a.lo + b.lo;
    r.hi = a.hi + b.hi + (r.lo < a.lo);
    return r;
}

/* |v| as a double, relative error below 2^-52. */
static double abs256_d(pee_i256 v)
{
    if ((pn_i128)v.hi < 0) {
        v.lo = ~v.lo + 1;
        v.hi = ~v.hi + (v.lo == 0);
    }
    return ldexp((double)v.hi, 128) + (double)v.lo;
}

int pee_i256_fits(pee_i256 v, int w)
{
    /* Bits w-1 .. 255 must all equal the sign bit. */
    pn_u128 top = v.lo >> (w - 1);          /* 129 - w bits of lo */
    if (v.hi == 0) return top == 0;
    if (v.hi == PN_U128_MAX) return top == pn_mask(129 - w);
    return 0;
}

/* ---- configuration and cost --------------------------------------------- */

int pee_cfg_check(const pee_cfg *c)
{
    if (!c) return -1;
    if (c->deg < 0 || c->deg > PEE_MAX_DEG) return -1;
    if (c->width < 1 || c->width > 128) return -1;
    if (c->r < 1 || c->r > PEE_MAX_R) return -1;
    return 0;
}

uint64_t pee_cycles(const pee_cfg *c, uint64_t n)
{
    return n ? n * (uint64_t)c->r + (uint64_t)c->r - 1 : 0;
}

uint64_t pee_adders(const pee_cfg *c)
{
    uint64_t d = (uint64_t)c->deg;
    return d * (d + 1) / 2 + (uint64_t)c->r * d;
}

uint64_t pee_adder_bits(const pee_cfg *c) { return pee_adders(c) * (uint64_t)c->width; }

uint64_t pee_reg_bits(const pee_cfg *c)
{
    uint64_t d = (uint64_t)c->deg;
    return (2 * (uint64_t)PEE_NREG(d) + (uint64_t)c->r * (d + 1)) * (uint64_t)c->width;
}

/* Degree of an image of nreg words, or -1 if nreg is not triangular. */
static int image_deg(const pee_state *s, int nreg)
{
    for (int d = 0; d <= s->cfg.deg; d++)
        if (PEE_NREG(d) == nreg) return d;
    return -1;
}

static int expr_ok(const pee_state *s, const pee_expr *e)
{
    return e && e->img && image_deg(s, e->nreg) >= 0;
}

/* Can the 256-bit shadow carry this image exactly over the whole region?
 * Every register's true value is sum_{k'>=k, j'>=j} a[k'][j'] C(X,k'-k)
 * C(Y,j'-j), bounded by sum |a| M(k') M(j'). */
static int monitor_ok(const pee_state *s, const pee_i256 *a, int nreg)
{
    double b = 0;
    for (int n = 0; PEE_NREG(n) <= nreg; n++)
        for (int j = 0; j <= n; j++)
            b += abs256_d(a[pee_idx(n - j, j)]) * s->bm[n - j] * s->bm[j];
    return b * (1 + 0x1p-30) < 0x1p253;
}

int pee_init(pee_state *s, const pee_cfg *c, pee_sink sink, void *ctx)
{
    memset(s, 0, sizeof *s);
    if (pee_cfg_check(c)) return -1;
    s->cfg = *c;
    s->sink = sink;
    s->ctx = ctx;
    s->ch = calloc((size_t)c->r, sizeof *s->ch);
    /* Twin rows: (D+1) rows of R words, padded to whole vectors. */
    size_t rp = ((size_t)c->r + 3) & ~(size_t)3;
    s->scratch = aligned_alloc(32, (size_t)(c->deg + 1) * rp * sizeof(pn_u128));
    if (!s->ch || !s->scratch) { pee_free(s); return -1; }
    /* M(n) = max_{i<=n} C(R-1, i) */
    double cb = 1, mx = 0;
    for (int n = 0; n <= PEE_MAX_DEG; n++) {
        if (cb > mx) mx = cb;
        s->bm[n] = mx;
        cb = cb * (double)(c->r - 1 - n) / (double)(n + 1);
        if (cb < 0) cb = 0;
    }
    pee_reset(s);
    return 0;
}

void pee_free(pee_state *s)
{
    free(s->ch);
    free(s->scratch);
    s->ch = NULL;
    s->scratch = NULL;
}

void pee_reset(pee_state *s)
{
    memset(&s->st, 0, sizeof s->st);
    s->in_full = 0;
    s->y_next = s->cfg.r;
    s->inflight = 0;
    for (int y = 0; y < s->cfg.r; y++) s->ch[y].x = -1;
}

int pee_busy(const pee_state *s)
{
    return s->in_full || s->y_next < s->cfg.r || s->inflight > 0;
}

/* ---- clocked model ------------------------------------------------------- */

int pee_load(pee_state *s, const pee_expr *e)
{
    if (!expr_ok(s, e)) return -1;
    if (s->in_full) return 1;
    int n = PEE_NREG(s->cfg.deg);
    pn_u128 m = pn_mask(s->cfg.width);
    for (int i = 0; i < n; i++) {
        pee_i256 v = i < e->nreg ? e->img[i] : (pee_i256){ 0, 0 };
        s->in_t[i] = v;
        s->in_reg[i] = v.lo & m;
    }
    s->in_m.enable = e->enable;
    s->in_m.tag = e->tag;
    s->in_m.mon = monitor_ok(s, e->img, e->nreg);
    if (!s->in_m.mon) s->st.monitor_skipped++;
    s->in_full = 1;
    s->st.exprs++;
    return 0;
}

static void deliver(pee_state *s, const pee_chain *c, int y)
{
    int r = s->cfg.r;
    s->st.values++;
    if (c->m.mon && (!c->m.enable || c->m.enable[(size_t)y * r + c->x]) &&
        !pee_i256_fits(c->t[0], s->cfg.width))
        s->st.overflow++;
    if (s->sink) s->sink(s->ctx, c->m.tag, c->x, y, c->e[0]);
}

/* One y step: b[k][j] <- b[k][j] + b[k][j+1] for all k + j < D (ascending
 * j in place reads only old values). */
static void ystep(pee_state *s, const pn_u128 *sr, const pee_i256 *st)
{
    int d = s->cfg.deg;
    pn_u128 m = pn_mask(s->cfg.width);
    if (sr != s->y_reg) memcpy(s->y_reg, sr, sizeof(pn_u128) * (size_t)PEE_NREG(d));
    if (st != s->y_t) memcpy(s->y_t, st, sizeof(pee_i256) * (size_t)PEE_NREG(d));
    for (int k = 0; k < d; k++)
        for (int j = 0; j < d - k; j++) {
            int a = pee_idx(k, j), b = pee_idx(k, j + 1);
            s->y_reg[a] = (s->y_reg[a] + s->y_reg[b]) & m;
            s->y_t[a] = add256(s->y_t[a], s->y_t[b]);
        }
}

void pee_clock(pee_state *s)
{
    int r = s->cfg.r, d = s->cfg.deg;
    pn_u128 m = pn_mask(s->cfg.width);
    int delivered = 0;
    s->st.cycles++;
    /* Chains in flight step one column and drive the next value. */
    for (int y = 0; y < r; y++) {
        pee_chain *c = &s->ch[y];
        if (c->x < 0) continue;
        for (int k = 0; k < d; k++) {
            c->e[k] = (c->e[k] + c->e[k + 1]) & m;
            c->t[k] = add256(c->t[k], c->t[k + 1]);
        }
        c->x++;
        deliver(s, c, y);
        delivered = 1;
        if (c->x == r - 1) { c->x = -1; s->inflight--; }
    }
    /* The y-stepper hands its current row to that row's chain: from its own
     * registers, or, when idle, straight from the input buffer. */
    const pn_u128 *sr;
    const pee_i256 *st;
    if (s->y_next < r) {
        sr = s->y_reg; st = s->y_t;
    } else if (s->in_full) {
        sr = s->in_reg; st = s->in_t;
        s->y_m = s->in_m;
        s->y_next = 0;
        s->in_full = 0;
    } else {
        if (delivered) s->st.busy_cycles++;
        return;
    }
    int y = s->y_next;
    pee_chain *c = &s->ch[y];
    if (c->x >= 0) abort();   /* cannot happen: chain Y frees R clocks later */
    for (int k = 0; k <= d; k++) { c->e[k] = sr[pee_idx(k, 0)]; c->t[k] = st[pee_idx(k, 0)]; }
    c->x = 0;
    c->m = s->y_m;
    deliver(s, c, y);
    if (r > 1) s->inflight++;
    else c->x = -1;
    s->st.busy_cycles++;
    if (y < r - 1) { ystep(s, sr, st); s->y_next = y + 1; }
    else s->y_next = r;
}

/* ---- fast twin ------------------------------------------------------------ */

typedef uint64_t v2u64 __attribute__((vector_size(16)));

/* Row-vector order (vectorises across X; the values are the same integers
 * mod 2^W as the chains'): V[j][X] = dy^j P(X,Y), stepped one row at a time. */
static void kern64(uint64_t *V, size_t rp, int d, int r, const pee_i256 *a,
                   uint64_t m, uint64_t *o64, pn_u128 *o128)
{
    for (int j = 0; j <= d; j++) {
        uint64_t t[PEE_MAX_DEG + 1];
        for (int k = 0; k <= d - j; k++) t[k] = (uint64_t)a[pee_idx(k, j)].lo;
        uint64_t *row = V + (size_t)j * rp;
        for (int x = 0; x < r; x++) {
            row[x] = t[0];
            for (int k = 0; k < d - j; k++) t[k] += t[k + 1];
        }
    }
    size_t nv = rp / 2;
    for (int y = 0; y < r; y++) {
        const uint64_t *row = V;
        if (o64) { uint64_t *o = o64 + (size_t)y * r; for (int x = 0; x < r; x++) o[x] = row[x] & m; }
        if (o128) { pn_u128 *o = o128 + (size_t)y * r; for (int x = 0; x < r; x++) o[x] = row[x] & m; }
        if (y == r - 1) break;
        for (int j = 0; j < d; j++) {
            v2u64 *p = (v2u64 *)(V + (size_t)j * rp);
            const v2u64 *q = (const v2u64 *)(V + (size_t)(j + 1) * rp);
            for (size_t i = 0; i < nv; i++) p[i] += q[i];
        }
    }
}

static void kern128(pn_u128 *V, size_t rp, int d, int r, const pee_i256 *a,
                    pn_u128 m, pn_u128 *o128)
{
    for (int j = 0; j <= d; j++) {
        pn_u128 t[PEE_MAX_DEG + 1];
        for (int k = 0; k <= d - j; k++) t[k] = a[pee_idx(k, j)].lo;
        pn_u128 *row = V + (size_t)j * rp;
        for (int x = 0; x < r; x++) {
            row[x] = t[0];
            for (int k = 0; k < d - j; k++) t[k] += t[k + 1];
        }
    }
    for (int y = 0; y < r; y++) {
        pn_u128 *o = o128 + (size_t)y * r;
        for (int x = 0; x < r; x++) o[x] = V[x] & m;
        if (y == r - 1) break;
        for (int j = 0; j < d; j++) {
            pn_u128 *p = V + (size_t)j * rp;
            const pn_u128 *q = p + rp;
            for (int x = 0; x < r; x++) p[x] += q[x];
        }
    }
}

/* Exact overflow count of one expression: the y-stepper's true values in
 * 256 bits; per row, a cheap bound rules out overflow, else the row's chain
 * is run in 256 bits up to the last enabled pixel. */
static uint64_t monitor_count(const pee_state *s, const pee_i256 *a, int d,
                              const uint8_t *en)
{
    int r = s->cfg.r, w = s->cfg.width;
    double lim = ldexp(1, w - 1);
    pee_i256 T[PEE_MAX_NREG];
    uint64_t cnt = 0;
    memcpy(T, a, sizeof(pee_i256) * (size_t)PEE_NREG(d));
    for (int y = 0; y < r; y++) {
        const uint8_t *er = en ? en + (size_t)y * r : NULL;
        int xmax = r - 1;
        if (er) while (xmax >= 0 && !er[xmax]) xmax--;
        if (xmax >= 0) {
            /* |P(X,Y)| <= sum_m |e_m| C(xmax, m) for X <= xmax */
            double b = 0, cb = 1;
            for (int k = 0; k <= d; k++) {
                b += abs256_d(T[pee_idx(k, 0)]) * cb;
                cb = cb * (double)(xmax - k) / (double)(k + 1);
            }
            if (!(b * (1 + 0x1p-40) < lim)) {
                pee_i256 e[PEE_MAX_DEG + 1];
                for (int k = 0; k <= d; k++) e[k] = T[pee_idx(k, 0)];
                for (int x = 0; x <= xmax; x++) {
                    if ((!er || er[x]) && !pee_i256_fits(e[0], w)) cnt++;
                    for (int k = 0; k < d; k++) e[k] = add256(e[k], e[k + 1]);
                }
            }
        }
        if (y == r - 1) break;
        for (int k = 0; k < d; k++)
            for (int j = 0; j < d - k; j++) {
                int i0 = pee_idx(k, j);
                T[i0] = add256(T[i0], T[pee_idx(k, j + 1)]);
            }
    }
    return cnt;
}

static int eval_batch(pee_state *s, const pee_expr *e, int n, pn_u128 *const *o128,
                      uint64_t *const *o64)
{
    if (pee_busy(s) || n < 0 || (n > 0 && !e)) return -1;
    for (int i = 0; i < n; i++)
        if (!expr_ok(s, &e[i])) return -1;
    int r = s->cfg.r, w = s->cfg.width;
    size_t rp = ((size_t)r + 3) & ~(size_t)3;
    for (int i = 0; i < n; i++) {
        int d = image_deg(s, e[i].nreg);
        pn_u128 *p128 = o128 ? o128[i] : NULL;
        uint64_t *p64 = o64 ? o64[i] : NULL;
        if (p128 || p64) {
            if (w <= 64) {
                memset(s->scratch, 0, (size_t)(d + 1) * rp * sizeof(uint64_t));
                kern64(s->scratch, rp, d, r, e[i].img, (uint64_t)pn_mask(w), p64, p128);
            } else {
                kern128(s->scratch, rp, d, r, e[i].img, pn_mask(w), p128);
            }
        }
        s->st.exprs++;
        if (monitor_ok(s, e[i].img, e[i].nreg))
            s->st.overflow += monitor_count(s, e[i].img, d, e[i].enable);
        else
            s->st.monitor_skipped++;
    }
    uint64_t cyc = pee_cycles(&s->cfg, (uint64_t)n);
    s->st.cycles += cyc;
    s->st.busy_cycles += cyc;
    s->st.values += (uint64_t)n * (uint64_t)r * (uint64_t)r;
    return 0;
}

int pee_eval(pee_state *s, const pee_expr *e, int n, pn_u128 *const *out)
{
    return eval_batch(s, e, n, out, NULL);
}

int pee_eval64(pee_state *s, const pee_expr *e, int n, uint64_t *const *out)
{
    if (s->cfg.width > 64) return -1;
    return eval_batch(s, e, n, NULL, out);
}
