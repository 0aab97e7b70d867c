/* mregion.c — REGION and TRI on one region's processors. */
#include "mregion.h"
#include "mprog.h"
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(mregion *m, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m->msg, sizeof m->msg, fmt, ap);
    va_end(ap);
    return -1;
}

/* A processor consumes one delivered value.  The schedule (mprog.h)
 * guarantees that a pixel's edges arrive before its depth and its depth
 * before its normal components, so each decision is made on arrival. */
static void deliver(mregion *m, int tag, int i, pn_u128 v)
{
    const mach_cfg *c = m->c;
    m->val[tag][i] = v;
    if (tag == CMD_TRI_E2) {
        unsigned neg = 0;
        for (int e = 0; e < 3; e++) neg |= (unsigned)(m->val[CMD_TRI_E0 + e][i] >> (c->edge_width - 1)) & 1u;
        m->covered[i] = m->inside[i] && !neg;
        m->pass[i] = 0;
        m->n_in += m->inside[i];
        m->n_cov += m->covered[i];
    } else if (tag == CMD_TRI_Z && m->covered[i]) {
        fx_fmt zf = {0, c->depth_bits, 0};
        pn_i128 z = fx_quant(pn_sext(v, c->depth_width), c->depth_width - c->depth_bits - 1, zf, FX_TRN, FX_SAT,
                             &m->st.store_depth);
        if ((pn_u128)z < pemem_get(&m->mem, i, MPROG_F_DEPTH)) {
            m->pass[i] = 1;
            m->n_pass++;
            pemem_set(&m->mem, i, MPROG_F_DEPTH, (pn_u128)z);
        }
    } else if (tag == CMD_TRI_NZ && m->pass[i]) {
        fx_fmt nf = {1, c->normal_bits, 0};
        for (int k = 0; k < 3; k++) {
            pn_i128 n = fx_quant(pn_sext(m->val[CMD_TRI_NX + k][i], c->normal_width), c->normal_width - c->normal_bits,
                                 nf, (fx_qmode)c->normal_qmode, (fx_omode)c->normal_omode, &m->st.store_normal);
            pemem_set(&m->mem, i, MPROG_F_NX + k, (pn_u128)n);
        }
        pemem_set(&m->mem, i, MPROG_F_SURFACE, m->tri_id);
    }
}

static void sink(void *ctx, int tag, int x, int y, pn_u128 v)
{
    mregion *m = ctx;
    deliver(m, tag, y * m->R + x, v);
}

int mregion_init(mregion *m, const mregion_ctx *x, uint64_t *region_cycles)
{
    const mach_cfg *c = x->c;
    int R = c->region;
    size_t np = (size_t)R * R;
    memset(m, 0, sizeof *m);
    m->x = x;
    m->c = c;
    m->R = R;
    m->region = -1;
    m->st.region_cycles = region_cycles;
    m->st.nregion = x->rx * x->ry;
    if (pemem_alloc(&m->mem, x->map, R * R)) return fail(m, "out of memory");
    if (x->obs && x->obs->mem_fill)
        for (size_t i = 0; i < np * (size_t)m->mem.nw; i++) m->mem.w[i] = x->obs->mem_fill;
    for (int e = 0; e < CMD_TRI_NEXPR; e++)
        if (!(m->val[e] = calloc(np, sizeof(pn_u128)))) return fail(m, "out of memory");
    for (int e = 0; e < 3; e++)
        if (!(m->win[e] = calloc(np, sizeof(pn_u128))) || !(m->e64[e] = calloc(np, sizeof(uint64_t))))
            return fail(m, "out of memory");
    m->inside = calloc(np, 1); m->covered = calloc(np, 1); m->pass = calloc(np, 1);
    if (!m->inside || !m->covered || !m->pass) return fail(m, "out of memory");
    pee_cfg pc[MPROG_NUNIT] = {{1, c->edge_width, R}, {1, c->depth_width, R}, {c->max_degree, c->normal_width, R}};
    for (int k = 0; k < MPROG_NUNIT; k++)
        if (pee_init(&m->pee[k], &pc[k], sink, m)) return fail(m, "evaluator configuration out of range");
    return 0;
}

void mregion_free(mregion *m)
{
    pemem_free(&m->mem);
    for (int e = 0; e < CMD_TRI_NEXPR; e++) free(m->val[e]);
    for (int e = 0; e < 3; e++) { free(m->win[e]); free(m->e64[e]); }
    free(m->inside); free(m->covered); free(m->pass);
    for (int k = 0; k < MPROG_NUNIT; k++)
        if (m->pee[k].ch) pee_free(&m->pee[k]);
}

int mregion_begin(mregion *m, const cmd_region *r)
{
    const mregion_ctx *x = m->x;
    int R = m->R;
    if (r->idx >= (unsigned)(x->rx * x->ry))
        return fail(m, "REGION %u outside the %dx%d region grid", r->idx, x->rx, x->ry);
    m->region = (int)r->idx;
    m->x0 = (int)r->x0;
    m->y0 = (int)r->y0;
    if (m->x0 != (int)(r->idx % x->rx) * R || m->y0 != (int)(r->idx / x->rx) * R)
        return fail(m, "REGION %u origin (%d,%d) is not the region's", r->idx, m->x0, m->y0);
    for (int i = 0; i < R * R; i++) {
        m->inside[i] = m->x0 + i % R < x->w && m->y0 + i / R < x->h;
        pemem_set(&m->mem, i, MPROG_F_DEPTH, PN_U128_MAX);
        pemem_set(&m->mem, i, MPROG_F_SURFACE, PN_U128_MAX);
    }
    m->st.regions++;
    return 0;
}

/* The TRI's register images as the evaluators take them: from the
 * stream, or the side band's exact values where there is one. */
static int read_images(mregion *m, const cmd_view *v, pee_i256 img[CMD_TRI_NEXPR][PEE_MAX_NREG])
{
    const cmd_tri_fmt *f = &m->x->fmt;
    unsigned d = v->h.flags, total = cmd_tri_nregs(d);
    const pee_i256 *x = NULL;
    if (m->x->exact) {
        if (m->exact_at + total > m->x->exact->n) return fail(m, "monitor side band too short");
        x = m->x->exact->img + m->exact_at;
        m->exact_at += total;
    }
    for (int e = 0; e < CMD_TRI_NEXPR; e++) {
        int wd = cmd_tri_expr_width(f, e);
        for (int r = 0; r < cmd_tri_expr_nreg(d, e); r++) {
            pn_u128 val = cmd_tri_reg(v->p, f, d, e, r);
            img[e][r] = pee_i256_from_i128(pn_sext(val, wd));
            if (x) {
                /* the side band must agree with the registers mod 2^W */
                if ((x->lo & pn_mask(wd)) != val) return fail(m, "monitor side band disagrees with the stream");
                img[e][r] = *x++;
            }
        }
    }
    return 0;
}

static int load_all(mregion *m, pee_state *s, const pee_expr *ex, int n, int *next)
{
    while (*next < n) {
        int r = pee_load(s, &ex[*next]);
        if (r < 0) return fail(m, "evaluator rejected an expression");
        if (r) break;
        ++*next;
    }
    return 0;
}

/* The clocked schedule: all three units clocked together, each taking its
 * expressions from its start clock on. */
static int tri_clocked(mregion *m, pee_expr ex[CMD_TRI_NEXPR], uint64_t *cycles)
{
    int nx[MPROG_NUNIT] = {0, 0, 0};
    uint64_t t = 0;
    for (int k = 0; k < MPROG_NUNIT; k++) pee_reset(&m->pee[k]);
    for (;;) {
        int busy = 0;
        for (int k = 0; k < MPROG_NUNIT; k++) {
            if (t >= mprog_tri_start(m->R, k) &&
                load_all(m, &m->pee[k], ex + mprog_unit_first(k), mprog_unit_nexpr(k), &nx[k]))
                return -1;
            busy |= nx[k] < mprog_unit_nexpr(k) || pee_busy(&m->pee[k]);
        }
        if (!busy) break;
        for (int k = 0; k < MPROG_NUNIT; k++) pee_clock(&m->pee[k]);
        t++;
        if (m->x->obs && m->x->obs->clock) {
            mach_obs_view ov = mregion_view(m);
            m->x->obs->clock(m->x->obs->ctx, &ov, t);
        }
    }
    *cycles = t;
    return 0;
}

/* The twin: each unit's expressions evaluated at once, then the
 * processors' decisions in arrival order; depth and normals only over the
 * covered pixels' box. */
static int tri_twin(mregion *m, pee_expr ex[CMD_TRI_NEXPR], uint64_t *cycles)
{
    int R = m->R;
    for (int k = 0; k < MPROG_NUNIT; k++) pee_reset(&m->pee[k]);
    int x0 = R, y0 = R, x1 = -1, y1 = -1, W = m->c->edge_width;
    if (W <= 64) {
        /* the same sign rule as deliver(), on 64-bit words: a tight loop */
        if (pee_eval64(&m->pee[MPROG_U_EDGE], ex, 3, m->e64)) return fail(m, "evaluator rejected an expression");
        for (int i = 0; i < R * R; i++) {
            unsigned neg = (unsigned)(((m->e64[0][i] | m->e64[1][i] | m->e64[2][i]) >> (W - 1)) & 1u);
            m->covered[i] = m->inside[i] & !neg;
            m->n_in += m->inside[i];
            m->n_cov += m->covered[i];
        }
    } else {
        if (pee_eval(&m->pee[MPROG_U_EDGE], ex, 3, m->val)) return fail(m, "evaluator rejected an expression");
        for (int i = 0; i < R * R; i++) deliver(m, CMD_TRI_E2, i, m->val[CMD_TRI_E2][i]);
    }
    for (int y = 0; y < R; y++)
        for (int x = 0; x < R; x++) {
            if (!m->covered[y * R + x]) continue;
            x0 = x < x0 ? x : x0; x1 = x > x1 ? x : x1;
            y0 = y < y0 ? y : y0; y1 = y > y1 ? y : y1;
        }
    if (x0 > x1) x0 = y0 = x1 = y1 = 0; /* nothing covered: run anyway, for the statistics */
    int ww = x1 - x0 + 1;
    for (int k = MPROG_U_DEPTH; k < MPROG_NUNIT; k++) {
        int f = mprog_unit_first(k), n = mprog_unit_nexpr(k);
        if (pee_eval_window(&m->pee[k], ex + f, n, x0, y0, x1, y1, m->win))
            return fail(m, "evaluator rejected an expression");
        for (int y = y0; y <= y1; y++)
            for (int x = x0; x <= x1; x++)
                for (int e = 0; e < n; e++) deliver(m, f + e, y * R + x, m->win[e][(y - y0) * ww + (x - x0)]);
    }
    *cycles = mprog_tri_cycles(R);
    return 0;
}

int mregion_tri(mregion *m, const cmd_view *v)
{
    const mach_cfg *c = m->c;
    unsigned deg = v->h.flags, id = v->h.arg;
    int R = m->R;
    if (m->region < 0) return fail(m, "TRI outside a region");
    if ((int)deg > c->max_degree) return fail(m, "TRI degree %u above normal.max_degree %d", deg, c->max_degree);
    if (id >= (1u << c->patch_bits) - 1) return fail(m, "TRI surface id %u does not fit the surface field", id);
    if (!cmd_tri_w0_shaded(v->p[0])) return fail(m, "TRI w0 without the shaded flag");
    pee_i256 img[CMD_TRI_NEXPR][PEE_MAX_NREG];
    if (read_images(m, v, img)) return -1;
    /* the monitor's masks: edges over the image, depth over covered
     * pixels, normals over those that passed (filled as values arrive) */
    pee_expr ex[CMD_TRI_NEXPR];
    for (int e = 0; e < CMD_TRI_NEXPR; e++)
        ex[e] = (pee_expr){img[e], cmd_tri_expr_nreg(deg, e),
                           e < CMD_TRI_Z ? m->inside : e == CMD_TRI_Z ? m->covered : m->pass, e};
    m->tri_id = id;
    m->n_in = m->n_cov = m->n_pass = 0;
    memset(m->covered, 0, (size_t)R * R);
    memset(m->pass, 0, (size_t)R * R);
    uint64_t cyc;
    if ((c->clocked ? tri_clocked : tri_twin)(m, ex, &cyc)) return -1;
    if (cyc != mprog_tri_cycles(R))
        return fail(m, "TRI took %llu clocks, the schedule says %llu", (unsigned long long)cyc,
                    (unsigned long long)mprog_tri_cycles(R));
    m->st.overflow_edge += m->pee[MPROG_U_EDGE].st.overflow; /* the units were reset for this TRI */
    m->st.overflow_depth += m->pee[MPROG_U_DEPTH].st.overflow;
    m->st.overflow_normal += m->pee[MPROG_U_NORMAL].st.overflow;
    mprog_book_tri(&m->st, m->region, R);
    m->st.pe_slots_tri += m->n_in;
    m->st.pe_covered += m->n_cov;
    m->st.pe_pass += m->n_pass;
    return 0;
}
