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

static void sink(void *ctx, int tag, int x, int y, pn_u128 v)
{
    mach *m = ctx;
    m->val[tag][y * m->R + x] = v;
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
        if (!(m->win[e] = calloc(np, sizeof(pn_u128)))) return fail(m, "out of memory");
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
    for (int e = 0; e < 3; e++) free(m->win[e]);
    free(m->inside); free(m->covered); free(m->pass);
    for (int k = 0; k < 3; k++)
        if (m->pee[k].ch) pee_free(&m->pee[k]);
}

/* A rectangle of the region, inclusive; empty when x0 > x1. */
typedef struct box { int x0, y0, x1, y1; } box;

/* Runs n expressions of one kind on its evaluator (clocked or twin);
 * values land in m->val[first..first+n-1], valid at least inside win (the
 * only pixels whose processors use them; the twin computes just those, the
 * hardware and its statistics cover the whole region either way). */
static int run_exprs(mach *m, int kind, const pee_expr *ex, int n, int first, box win, uint64_t *ovf,
                     uint64_t *cycles)
{
    pee_state *s = &m->pee[kind];
    int R = m->R;
    pee_reset(s);
    if (win.x0 > win.x1) win = (box){0, 0, 0, 0}; /* nothing used: still run, for the statistics */
    if (m->c->clocked) {
        for (int i = 0; i < n; i++)
            for (int r; (r = pee_load(s, &ex[i])) != 0; pee_clock(s))
                if (r < 0) return fail(m, "evaluator rejected an expression");
        while (pee_busy(s)) pee_clock(s);
    } else if (win.x0 == 0 && win.y0 == 0 && win.x1 == R - 1 && win.y1 == R - 1) {
        if (pee_eval(s, ex, n, m->val + first)) return fail(m, "evaluator rejected an expression");
    } else {
        if (pee_eval_window(s, ex, n, win.x0, win.y0, win.x1, win.y1, m->win))
            return fail(m, "evaluator rejected an expression");
        int ww = win.x1 - win.x0 + 1;
        for (int i = 0; i < n; i++)
            for (int y = win.y0; y <= win.y1; y++)
                memcpy(&m->val[first + i][y * R + win.x0], &m->win[i][(y - win.y0) * ww], (size_t)ww * sizeof(pn_u128));
    }
    *ovf += s->st.overflow;
    *cycles = s->st.cycles;
    return 0;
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

/* One TRI: edges, then depth, then the normal components, each kind on
 * its own evaluator; each processor decides on the delivered values. */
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
    pee_i256 img[NEXPR][PEE_MAX_NREG];
    if (!CMD_TRI_W0_SHADED(p[1])) return fail(m, "TRI w0 without the shaded flag");
    if (read_images(m, p + 2, ne, img)) return -1;
    pee_expr ex[3];
    uint64_t cyc[3];

    box all = {0, 0, R - 1, R - 1}, cov = {R, R, -1, -1};
    for (int e = 0; e < 3; e++) ex[e] = (pee_expr){img[EXPR_E0 + e], 3, m->inside, EXPR_E0 + e};
    if (run_exprs(m, 0, ex, 3, EXPR_E0, all, &st->overflow_edge, &cyc[0])) return -1;
    uint64_t nin = 0, ncov = 0, npass = 0;
    for (int i = 0; i < R * R; i++) {
        unsigned neg = 0;
        for (int e = 0; e < 3; e++) neg |= (unsigned)(m->val[EXPR_E0 + e][i] >> (c->edge_width - 1)) & 1u;
        m->covered[i] = m->inside[i] && !neg;
        m->pass[i] = 0;
        nin += m->inside[i];
        if (!m->covered[i]) continue;
        ncov++;
        int x = i % R, y = i / R;
        cov.x0 = x < cov.x0 ? x : cov.x0; cov.x1 = x > cov.x1 ? x : cov.x1;
        cov.y0 = y < cov.y0 ? y : cov.y0; cov.y1 = y > cov.y1 ? y : cov.y1;
    }

    ex[0] = (pee_expr){img[EXPR_Z], 3, m->covered, EXPR_Z};
    if (run_exprs(m, 1, ex, 1, EXPR_Z, cov, &st->overflow_depth, &cyc[1])) return -1;
    fx_fmt zf = {0, c->depth_bits, 0};
    int gd = c->depth_width - c->depth_bits - 1;
    for (int y = cov.y0; y <= cov.y1; y++)
    for (int i = y * R + cov.x0; i <= y * R + cov.x1; i++) {
        if (!m->covered[i]) continue;
        pn_i128 z = fx_quant(pn_sext(m->val[EXPR_Z][i], c->depth_width), gd, zf, FX_TRN, FX_SAT,
                             &st->store_depth);
        if ((pn_u128)z < pemem_get(&m->mem, i, m->s->fld_z)) {
            m->pass[i] = 1;
            npass++;
            pemem_set(&m->mem, i, m->s->fld_z, (pn_u128)z);
        }
    }

    for (int k = 0; k < 3; k++) ex[k] = (pee_expr){img[EXPR_NX + k], ne, m->pass, EXPR_NX + k};
    if (run_exprs(m, 2, ex, 3, EXPR_NX, cov, &st->overflow_normal, &cyc[2])) return -1;
    fx_fmt nf = {1, c->normal_bits, 0};
    int gn = c->normal_width - c->normal_bits;
    for (int y = cov.y0; y <= cov.y1; y++)
    for (int i = y * R + cov.x0; i <= y * R + cov.x1; i++) {
        if (!m->pass[i]) continue;
        for (int k = 0; k < 3; k++) {
            pn_i128 v = fx_quant(pn_sext(m->val[EXPR_NX + k][i], c->normal_width), gn, nf,
                                 (fx_qmode)c->normal_qmode, (fx_omode)c->normal_omode, &st->store_normal);
            pemem_set(&m->mem, i, m->s->fld_n[k], pn_trunc((pn_u128)v, c->normal_bits));
        }
        pemem_set(&m->mem, i, m->s->fld_surf, id);
    }

    st->cycles[MACH_PH_COVERAGE] += cyc[0];
    st->cycles[MACH_PH_DEPTH] += cyc[1];
    st->cycles[MACH_PH_NORMALS] += cyc[2];
    m->s->region_cycles[m->region] += cyc[0] + cyc[1] + cyc[2];
    st->total_cycles += cyc[0] + cyc[1] + cyc[2];
    st->tris++;
    st->pe_slots_tri += nin;
    st->pe_covered += ncov;
    st->pe_pass += npass;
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

