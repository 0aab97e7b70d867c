#include "mach_tri.h"
#include "cmd.h"
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(mach *m, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m->msg, sizeof m->msg, fmt, ap);
    va_end(ap);
    return -1;
}

void mtri_map(const mach_cfg *c, pemem_map *map, int *z, int n[3], int *surf)
{
    memset(map, 0, sizeof *map);
    map->memory_bits = c->memory_bits;
    n[0] = pemem_declare(map, "n.x", c->normal_bits, 0);
    n[1] = pemem_declare(map, "n.y", c->normal_bits, 0);
    n[2] = pemem_declare(map, "n.z", c->normal_bits, 0);
    *surf = pemem_declare(map, "surface", c->patch_bits, 0);
    *z = pemem_declare(map, "depth", c->depth_bits, 1); /* dead once the region's triangles are done */
    mshade_declare(c, map);
}

/* A processor consumes one delivered value.  The schedule (mtri_tri)
 * guarantees that a pixel's edges arrive before its depth and its depth
 * before its normal components, so each decision is made on arrival. */
static void deliver(mach *m, int tag, int i, pn_u128 v)
{
    const mach_cfg *c = m->c;
    m->val[tag][i] = v;
    if (tag == EXPR_E2) {
        unsigned neg = 0;
        for (int e = 0; e < 3; e++) neg |= (unsigned)(m->val[EXPR_E0 + e][i] >> (c->edge_width - 1)) & 1u;
        m->covered[i] = m->inside[i] && !neg;
        m->pass[i] = 0;
        m->n_in += m->inside[i];
        m->n_cov += m->covered[i];
    } else if (tag == EXPR_Z && m->covered[i]) {
        fx_fmt zf = {0, c->depth_bits, 0};
        pn_i128 z = fx_quant(pn_sext(v, c->depth_width), c->depth_width - c->depth_bits - 1, zf, FX_TRN, FX_SAT,
                             &m->st.store_depth);
        if ((pn_u128)z < pemem_get(&m->mem, i, m->s->fld_z)) {
            m->pass[i] = 1;
            m->n_pass++;
            pemem_set(&m->mem, i, m->s->fld_z, (pn_u128)z);
        }
    } else if (tag == EXPR_NZ && m->pass[i]) {
        fx_fmt nf = {1, c->normal_bits, 0};
        for (int k = 0; k < 3; k++) {
            pn_i128 n = fx_quant(pn_sext(m->val[EXPR_NX + k][i], c->normal_width), c->normal_width - c->normal_bits,
                                 nf, (fx_qmode)c->normal_qmode, (fx_omode)c->normal_omode, &m->st.store_normal);
            pemem_set(&m->mem, i, m->s->fld_n[k], pn_trunc((pn_u128)n, c->normal_bits));
        }
        pemem_set(&m->mem, i, m->s->fld_surf, m->tri_id);
    }
}

static void sink(void *ctx, int tag, int x, int y, pn_u128 v)
{
    mach *m = ctx;
    deliver(m, tag, y * m->R + x, v);
}

int mtri_init(mach *m, const mach_shared *s)
{
    const mach_cfg *c = s->c;
    int R = s->R;
    size_t np = (size_t)R * R;
    memset(m, 0, sizeof *m);
    m->s = s;
    m->c = c;
    m->R = R;
    m->region = -1;
    if (pemem_alloc(&m->mem, &s->map, R * R)) return fail(m, "out of memory");
    for (int e = 0; e < NEXPR; e++)
        if (!(m->val[e] = calloc(np, sizeof(pn_u128)))) return fail(m, "out of memory");
    for (int e = 0; e < 3; e++)
        if (!(m->win[e] = calloc(np, sizeof(pn_u128))) || !(m->e64[e] = calloc(np, sizeof(uint64_t))))
            return fail(m, "out of memory");
    m->inside = calloc(np, 1); m->covered = calloc(np, 1); m->pass = calloc(np, 1);
    if (!m->inside || !m->covered || !m->pass) return fail(m, "out of memory");
    pee_cfg pc[3] = {{1, c->edge_width, R}, {1, c->depth_width, R}, {c->max_degree, c->normal_width, R}};
    for (int k = 0; k < 3; k++)
        if (pee_init(&m->pee[k], &pc[k], sink, m)) return fail(m, "evaluator configuration out of range");
    return 0;
}

void mtri_free(mach *m)
{
    pemem_free(&m->mem);
    for (int e = 0; e < NEXPR; e++) free(m->val[e]);
    for (int e = 0; e < 3; e++) { free(m->win[e]); free(m->e64[e]); }
    free(m->inside); free(m->covered); free(m->pass);
    for (int k = 0; k < 3; k++)
        if (m->pee[k].ch) pee_free(&m->pee[k]);
}

static int read_images(mach *m, const uint64_t *q, int ne, pee_i256 img[NEXPR][PEE_MAX_NREG])
{
    const mach_cfg *c = m->c;
    int total = 12 + 3 * ne;
    const pee_i256 *x = NULL;
    if (m->s->exact) {
        if (m->exact_at + (size_t)total > m->s->exact->n) return fail(m, "monitor side band too short");
        x = m->s->exact->img + m->exact_at;
        m->exact_at += (size_t)total;
    }
    for (int e = 0; e < NEXPR; e++) {
        int wd = e < 3 ? c->edge_width : e == EXPR_Z ? c->depth_width : c->normal_width;
        int vw = CMD_VWORDS(wd), nreg = e <= EXPR_Z ? 3 : ne;
        for (int r = 0; r < nreg; r++, q += vw) {
            pn_u128 v = q[0];
            if (vw > 1) v |= (pn_u128)q[1] << 64;
            img[e][r] = pee_i256_from_i128(pn_sext(v, wd));
            if (x) {
                /* the side band must agree with the registers mod 2^W */
                if ((x->lo & pn_mask(wd)) != v) return fail(m, "monitor side band disagrees with the stream");
                img[e][r] = *x++;
            }
        }
    }
    return 0;
}

/* One TRI.  Three evaluators — edge, depth, normal — start staggered so
 * that every pixel's values arrive in the order its decisions need:
 *
 *   clock   0: the edge unit takes E0 E1 E2   pixel (X,Y) of E2 at 2R+X+Y+1
 *   clock  3R: the depth unit takes Z         pixel (X,Y) at 3R+X+Y+1
 *   clock  4R: the normal unit takes NX NY NZ pixel (X,Y) of NZ at 6R+X+Y+1
 *
 * so a TRI costs 4R + pee_cycles(3) = 8R - 1 clocks (1023 at R = 128),
 * booked as coverage 3R, depth R, normals 4R - 1. */
static uint64_t tri_cycles(int R) { return 8 * (uint64_t)R - 1; }

static int load_all(mach *m, pee_state *s, const pee_expr *ex, int n, int *next)
{
    while (*next < n) {
        int r = pee_load(s, &ex[*next]);
        if (r < 0) return fail(m, "evaluator rejected an expression");
        if (r) break;
        ++*next;
    }
    return 0;
}

/* The clocked schedule: all three units clocked together. */
static int tri_clocked(mach *m, pee_expr ex[NEXPR], uint64_t *cycles)
{
    int R = m->R, nx[3] = {0, 0, 0};
    static const int first[3] = {EXPR_E0, EXPR_Z, EXPR_NX}, count[3] = {3, 1, 3};
    uint64_t start[3] = {0, 3 * (uint64_t)R, 4 * (uint64_t)R}, t = 0;
    for (int k = 0; k < 3; k++) pee_reset(&m->pee[k]);
    for (;;) {
        int busy = 0;
        for (int k = 0; k < 3; k++) {
            if (t >= start[k] && load_all(m, &m->pee[k], ex + first[k], count[k], &nx[k])) return -1;
            busy |= nx[k] < count[k] || pee_busy(&m->pee[k]);
        }
        if (!busy) break;
        for (int k = 0; k < 3; k++) pee_clock(&m->pee[k]);
        t++;
    }
    *cycles = t;
    return 0;
}

/* The twin: each kind evaluated at once, then the processors' decisions in
 * arrival order; depth and normals only over the covered pixels' box. */
static int tri_twin(mach *m, pee_expr ex[NEXPR], uint64_t *cycles)
{
    int R = m->R;
    for (int k = 0; k < 3; k++) pee_reset(&m->pee[k]);
    int x0 = R, y0 = R, x1 = -1, y1 = -1, W = m->c->edge_width;
    if (W <= 64) {
        /* the same sign rule as deliver(), on 64-bit words: a tight loop */
        if (pee_eval64(&m->pee[0], ex, 3, m->e64)) return fail(m, "evaluator rejected an expression");
        for (int i = 0; i < R * R; i++) {
            unsigned neg = (unsigned)(((m->e64[0][i] | m->e64[1][i] | m->e64[2][i]) >> (W - 1)) & 1u);
            m->covered[i] = m->inside[i] & !neg;
            m->n_in += m->inside[i];
            m->n_cov += m->covered[i];
        }
    } else {
        if (pee_eval(&m->pee[0], ex, 3, m->val)) return fail(m, "evaluator rejected an expression");
        for (int i = 0; i < R * R; i++) deliver(m, EXPR_E2, i, m->val[EXPR_E2][i]);
    }
    for (int y = 0; y < R; y++)
        for (int x = 0; x < R; x++) {
            if (!m->covered[y * R + x]) continue;
            x0 = x < x0 ? x : x0; x1 = x > x1 ? x : x1;
            y0 = y < y0 ? y : y0; y1 = y > y1 ? y : y1;
        }
    if (x0 > x1) x0 = y0 = x1 = y1 = 0; /* nothing covered: run anyway, for the statistics */
    int ww = x1 - x0 + 1;
    for (int k = 1; k < 3; k++) {
        int f = k == 1 ? EXPR_Z : EXPR_NX, n = k == 1 ? 1 : 3;
        if (pee_eval_window(&m->pee[k], ex + f, n, x0, y0, x1, y1, m->win))
            return fail(m, "evaluator rejected an expression");
        for (int y = y0; y <= y1; y++)
            for (int x = x0; x <= x1; x++)
                for (int e = 0; e < n; e++) deliver(m, f + e, y * R + x, m->win[e][(y - y0) * ww + (x - x0)]);
    }
    *cycles = tri_cycles(R);
    return 0;
}

int mtri_tri(mach *m, const uint64_t *p, unsigned nw, unsigned deg, unsigned id)
{
    const mach_cfg *c = m->c;
    mach_stats *st = &m->st;
    int R = m->R, ne = PEE_NREG(deg);
    unsigned want = 1u + 9 * CMD_VWORDS(c->edge_width) + 3 * CMD_VWORDS(c->depth_width) +
                    3 * (unsigned)ne * CMD_VWORDS(c->normal_width);
    if ((int)deg > c->max_degree) return fail(m, "TRI degree %u above normal.max_degree %d", deg, c->max_degree);
    if (nw != want) return fail(m, "TRI payload has %u words, expected %u", nw, want);
    if (id >= (1u << c->patch_bits) - 1) return fail(m, "TRI surface id %u does not fit the surface field", id);
    if (!CMD_TRI_W0_SHADED(p[1])) return fail(m, "TRI w0 without the shaded flag");
    pee_i256 img[NEXPR][PEE_MAX_NREG];
    if (read_images(m, p + 2, ne, img)) return -1;
    /* the monitor's masks: edges over the image, depth over covered
     * pixels, normals over those that passed (filled as values arrive) */
    pee_expr ex[NEXPR];
    for (int e = 0; e < NEXPR; e++)
        ex[e] = (pee_expr){img[e], e <= EXPR_Z ? 3 : ne, e < 3 ? m->inside : e == EXPR_Z ? m->covered : m->pass, e};
    m->tri_id = id;
    m->n_in = m->n_cov = m->n_pass = 0;
    for (int i = 0; i < R * R; i++) m->covered[i] = m->pass[i] = 0;
    uint64_t cyc;
    if ((c->clocked ? tri_clocked : tri_twin)(m, ex, &cyc)) return -1;
    if (cyc != tri_cycles(R)) return fail(m, "TRI took %llu clocks, the schedule says %llu",
                                          (unsigned long long)cyc, (unsigned long long)tri_cycles(R));
    st->overflow_edge += m->pee[0].st.overflow; /* the units were reset for this TRI */
    st->overflow_depth += m->pee[1].st.overflow;
    st->overflow_normal += m->pee[2].st.overflow;
    st->cycles[MACH_PH_COVERAGE] += 3 * (uint64_t)R;
    st->cycles[MACH_PH_DEPTH] += (uint64_t)R;
    st->cycles[MACH_PH_NORMALS] += 4 * (uint64_t)R - 1;
    m->s->region_cycles[m->region] += cyc;
    st->total_cycles += cyc;
    st->tris++;
    st->pe_slots_tri += m->n_in;
    st->pe_covered += m->n_cov;
    st->pe_pass += m->n_pass;
    return 0;
}

int mtri_region(mach *m, const uint64_t *p, unsigned idx)
{
    if (idx >= (unsigned)(m->s->rx * m->s->ry)) return fail(m, "REGION %u outside the %dx%d region grid", idx, m->s->rx, m->s->ry);
    int R = m->R;
    m->region = (int)idx;
    m->x0 = (int)(uint32_t)p[1];
    m->y0 = (int)(uint32_t)(p[1] >> 32);
    if (m->x0 != (int)(idx % m->s->rx) * R || m->y0 != (int)(idx / m->s->rx) * R)
        return fail(m, "REGION %u origin (%d,%d) is not the region's", idx, m->x0, m->y0);
    for (int i = 0; i < R * R; i++) {
        int x = m->x0 + i % R, y = m->y0 + i / R;
        m->inside[i] = x < m->s->w && y < m->s->h;
        pemem_set(&m->mem, i, m->s->fld_z, pn_mask(m->c->depth_bits));
        pemem_set(&m->mem, i, m->s->fld_surf, pn_mask(m->c->patch_bits));
    }
    m->st.regions++;
    return 0;
}

void mtri_shade(mach *m)
{
    int R = m->R;
    mshade_out o;
    uint64_t cyc = 0, slots = 0, shaded = 0;
    for (int i = 0; i < R * R; i++) {
        if (!m->inside[i]) continue;
        slots++;
        pn_u128 surf = pemem_get(&m->mem, i, m->s->fld_surf);
        int has = surf != pn_mask(m->c->patch_bits);
        pn_i128 n[3];
        for (int k = 0; k < 3; k++) n[k] = pn_sext(pemem_get(&m->mem, i, m->s->fld_n[k]), m->c->normal_bits);
        mshade_pixel(&m->s->sh, m->c, &m->mem, i, has, n, &o, &m->st);
        shaded += has;
        cyc = o.cycles_renorm + o.cycles_light; /* lockstep: the same for every processor */
        int x = m->x0 + i % R, y = m->y0 + i / R;
        size_t pix = (size_t)y * m->s->w + x;
        memcpy(m->s->f->rgb + 3 * pix, o.rgb, 3);
        for (int k = 0; k < 3; k++) m->s->f->n[3 * pix + k] = has ? o.n[k] : 0.0f;
        m->s->f->surf[pix] = has ? (int)surf : -1;
    }
    if (!slots) return;
    mshade_cycles(&m->s->sh, m->c, &o);
    m->st.cycles[MACH_PH_RENORM] += o.cycles_renorm;
    m->st.cycles[MACH_PH_LIGHTING] += o.cycles_light;
    m->st.cycles[MACH_PH_FBWRITE] += 1;
    cyc = o.cycles_renorm + o.cycles_light + 1;
    m->s->region_cycles[m->region] += cyc;
    m->st.total_cycles += cyc;
    m->st.pe_slots_shade += slots;
    m->st.pe_shaded += shaded;
}

