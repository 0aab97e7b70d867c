#include "machine.h"
#include "cmd.h"
#include "mach_shade.h"
#include "pee.h"
#include "pemem.h"
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { EXPR_E0, EXPR_E1, EXPR_E2, EXPR_Z, EXPR_NX, EXPR_NY, EXPR_NZ, NEXPR };

typedef struct mach {
    const mach_cfg *c;
    mach_frame *f;
    mach_stats *st;
    int R, w, h, rx, ry;
    pemem_map map;
    int fld_z, fld_n[3], fld_surf;
    pemem mem;
    pee_state pee[3];          /* edge, depth and normal evaluators */
    pn_u128 *val[NEXPR];       /* delivered values of the current TRI */
    uint8_t *inside;           /* processor inside the image */
    uint8_t *covered, *pass;
    int x0, y0;                /* current region origin */
    int region;                /* current region index, -1 none */
    mshade sh;                 /* lighting constants and cube map */
    const mach_exact *exact;   /* monitor side band, or NULL */
    size_t exact_at;
    char *msg;
    size_t msglen;
} mach;

static int fail(mach *m, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m->msg, m->msglen, fmt, ap);
    va_end(ap);
    return -1;
}

static int build_map(const mach_cfg *c, pemem_map *map, int *z, int n[3], int *surf)
{
    memset(map, 0, sizeof *map);
    map->memory_bits = c->memory_bits;
    n[0] = pemem_declare(map, "n.x", c->normal_bits, 0);
    n[1] = pemem_declare(map, "n.y", c->normal_bits, 0);
    n[2] = pemem_declare(map, "n.z", c->normal_bits, 0);
    *surf = pemem_declare(map, "surface", c->patch_bits, 0);
    *z = pemem_declare(map, "depth", c->depth_bits, 1); /* dead once the region's triangles are done */
    mshade_declare(c, map);
    return 0;
}

int mach_check(const mach_cfg *c, char *msg, size_t msglen)
{
    pee_cfg pc = {c->max_degree, c->normal_width, c->region};
    pee_cfg pe = {1, c->edge_width, c->region}, pd = {1, c->depth_width, c->region};
    if (pee_cfg_check(&pc) || pee_cfg_check(&pe) || pee_cfg_check(&pd)) {
        snprintf(msg, msglen, "evaluator configuration out of range");
        return -1;
    }
    if (mshade_check(c, msg, msglen)) return -1;
    pemem_map map;
    int z, n[3], s;
    build_map(c, &map, &z, n, &s);
    return pemem_layout(&map, msg, msglen);
}

static void sink(void *ctx, int tag, int x, int y, pn_u128 v)
{
    mach *m = ctx;
    m->val[tag][y * m->R + x] = v;
}

/* Runs n expressions of one kind on its evaluator (clocked or twin);
 * values land in m->val[first..first+n-1]. */
static int run_exprs(mach *m, int kind, const pee_expr *ex, int n, int first, uint64_t *ovf,
                     uint64_t *cycles)
{
    pee_state *s = &m->pee[kind];
    pee_reset(s);
    if (m->c->clocked) {
        for (int i = 0; i < n; i++)
            for (int r; (r = pee_load(s, &ex[i])) != 0; pee_clock(s))
                if (r < 0) return fail(m, "evaluator rejected an expression");
        while (pee_busy(s)) pee_clock(s);
    } else if (pee_eval(s, ex, n, m->val + first)) {
        return fail(m, "evaluator rejected an expression");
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
    if (m->exact) {
        if (m->exact_at + (size_t)total > m->exact->n) return fail(m, "monitor side band too short");
        x = m->exact->img + m->exact_at;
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
static int do_tri(mach *m, const uint64_t *p, unsigned nw, unsigned deg, unsigned id)
{
    const mach_cfg *c = m->c;
    mach_stats *st = m->st;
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

    for (int e = 0; e < 3; e++) ex[e] = (pee_expr){img[EXPR_E0 + e], 3, m->inside, EXPR_E0 + e};
    if (run_exprs(m, 0, ex, 3, EXPR_E0, &st->overflow_edge, &cyc[0])) return -1;
    uint64_t nin = 0, ncov = 0, npass = 0;
    for (int i = 0; i < R * R; i++) {
        unsigned neg = 0;
        for (int e = 0; e < 3; e++) neg |= (unsigned)(m->val[EXPR_E0 + e][i] >> (c->edge_width - 1)) & 1u;
        m->covered[i] = m->inside[i] && !neg;
        nin += m->inside[i];
        ncov += m->covered[i];
    }

    ex[0] = (pee_expr){img[EXPR_Z], 3, m->covered, EXPR_Z};
    if (run_exprs(m, 1, ex, 1, EXPR_Z, &st->overflow_depth, &cyc[1])) return -1;
    fx_fmt zf = {0, c->depth_bits, 0};
    int gd = c->depth_width - c->depth_bits - 1;
    for (int i = 0; i < R * R; i++) {
        m->pass[i] = 0;
        if (!m->covered[i]) continue;
        pn_i128 z = fx_quant(pn_sext(m->val[EXPR_Z][i], c->depth_width), gd, zf, FX_TRN, FX_SAT,
                             &st->store_depth);
        if ((pn_u128)z < pemem_get(&m->mem, i, m->fld_z)) {
            m->pass[i] = 1;
            npass++;
            pemem_set(&m->mem, i, m->fld_z, (pn_u128)z);
        }
    }

    for (int k = 0; k < 3; k++) ex[k] = (pee_expr){img[EXPR_NX + k], ne, m->pass, EXPR_NX + k};
    if (run_exprs(m, 2, ex, 3, EXPR_NX, &st->overflow_normal, &cyc[2])) return -1;
    fx_fmt nf = {1, c->normal_bits, 0};
    int gn = c->normal_width - c->normal_bits;
    for (int i = 0; i < R * R; i++) {
        if (!m->pass[i]) continue;
        for (int k = 0; k < 3; k++) {
            pn_i128 v = fx_quant(pn_sext(m->val[EXPR_NX + k][i], c->normal_width), gn, nf,
                                 (fx_qmode)c->normal_qmode, (fx_omode)c->normal_omode, &st->store_normal);
            pemem_set(&m->mem, i, m->fld_n[k], pn_trunc((pn_u128)v, c->normal_bits));
        }
        pemem_set(&m->mem, i, m->fld_surf, id);
    }

    st->cycles[MACH_PH_COVERAGE] += cyc[0];
    st->cycles[MACH_PH_DEPTH] += cyc[1];
    st->cycles[MACH_PH_NORMALS] += cyc[2];
    st->region_cycles[m->region] += cyc[0] + cyc[1] + cyc[2];
    st->total_cycles += cyc[0] + cyc[1] + cyc[2];
    st->tris++;
    st->pe_slots_tri += nin;
    st->pe_covered += ncov;
    st->pe_pass += npass;
    return 0;
}

static int do_region(mach *m, const uint64_t *p, unsigned idx)
{
    if (idx >= (unsigned)(m->rx * m->ry)) return fail(m, "REGION %u outside the %dx%d region grid", idx, m->rx, m->ry);
    int R = m->R;
    m->region = (int)idx;
    m->x0 = (int)(uint32_t)p[1];
    m->y0 = (int)(uint32_t)(p[1] >> 32);
    if (m->x0 != (int)(idx % m->rx) * R || m->y0 != (int)(idx / m->rx) * R)
        return fail(m, "REGION %u origin (%d,%d) is not the region's", idx, m->x0, m->y0);
    for (int i = 0; i < R * R; i++) {
        int x = m->x0 + i % R, y = m->y0 + i / R;
        m->inside[i] = x < m->w && y < m->h;
        pemem_set(&m->mem, i, m->fld_z, pn_mask(m->c->depth_bits));
        pemem_set(&m->mem, i, m->fld_surf, pn_mask(m->c->patch_bits));
    }
    m->st->regions++;
    return 0;
}

static void do_shade(mach *m)
{
    int R = m->R;
    mshade_out o;
    uint64_t cyc = 0, slots = 0, shaded = 0;
    for (int i = 0; i < R * R; i++) {
        if (!m->inside[i]) continue;
        slots++;
        pn_u128 surf = pemem_get(&m->mem, i, m->fld_surf);
        int has = surf != pn_mask(m->c->patch_bits);
        pn_i128 n[3];
        for (int k = 0; k < 3; k++) n[k] = pn_sext(pemem_get(&m->mem, i, m->fld_n[k]), m->c->normal_bits);
        mshade_pixel(&m->sh, m->c, &m->mem, i, has, n, &o, m->st);
        shaded += has;
        cyc = o.cycles_renorm + o.cycles_light; /* lockstep: the same for every processor */
        int x = m->x0 + i % R, y = m->y0 + i / R;
        size_t pix = (size_t)y * m->w + x;
        memcpy(m->f->rgb + 3 * pix, o.rgb, 3);
        for (int k = 0; k < 3; k++) m->f->n[3 * pix + k] = has ? o.n[k] : 0.0f;
        m->f->surf[pix] = has ? (int)surf : -1;
    }
    if (!slots) return;
    mshade_cycles(&m->sh, m->c, &o);
    m->st->cycles[MACH_PH_RENORM] += o.cycles_renorm;
    m->st->cycles[MACH_PH_LIGHTING] += o.cycles_light;
    m->st->cycles[MACH_PH_FBWRITE] += 1;
    cyc = o.cycles_renorm + o.cycles_light + 1;
    m->st->region_cycles[m->region] += cyc;
    m->st->total_cycles += cyc;
    m->st->pe_slots_shade += slots;
    m->st->pe_shaded += shaded;
}

static int setup_machine(mach *m, const mach_cfg *c, int w, int h, int rx, int ry)
{
    int R = c->region;
    if (w < 1 || h < 1 || rx != (w + R - 1) / R || ry != (h + R - 1) / R)
        return fail(m, "FRAME %dx%d with a %dx%d region grid does not match region %d", w, h, rx, ry, R);
    m->R = R; m->w = w; m->h = h; m->rx = rx; m->ry = ry;
    build_map(c, &m->map, &m->fld_z, m->fld_n, &m->fld_surf);
    if (pemem_layout(&m->map, m->msg, m->msglen)) return -1;
    m->st->mem_bits_used = (uint64_t)m->map.used_bits;
    size_t np = (size_t)R * R, npix = (size_t)w * h;
    if (pemem_alloc(&m->mem, &m->map, R * R)) return fail(m, "out of memory");
    for (int e = 0; e < NEXPR; e++)
        if (!(m->val[e] = calloc(np, sizeof(pn_u128)))) return fail(m, "out of memory");
    m->inside = calloc(np, 1); m->covered = calloc(np, 1); m->pass = calloc(np, 1);
    m->f->w = w; m->f->h = h;
    m->f->rgb = calloc(npix, 3);
    m->f->n = calloc(npix * 3, sizeof(float));
    m->f->surf = malloc(npix * sizeof(int));
    m->st->nregion = rx * ry;
    m->st->region_cycles = calloc((size_t)rx * ry, sizeof(uint64_t));
    if (!m->inside || !m->covered || !m->pass || !m->f->rgb || !m->f->n || !m->f->surf || !m->st->region_cycles)
        return fail(m, "out of memory");
    for (size_t i = 0; i < npix; i++) m->f->surf[i] = -1;
    pee_cfg pc[3] = {{1, c->edge_width, R}, {1, c->depth_width, R}, {c->max_degree, c->normal_width, R}};
    for (int k = 0; k < 3; k++)
        if (pee_init(&m->pee[k], &pc[k], sink, m)) return fail(m, "evaluator configuration out of range");
    return 0;
}

static void teardown(mach *m)
{
    pemem_free(&m->mem);
    for (int e = 0; e < NEXPR; e++) free(m->val[e]);
    free(m->inside); free(m->covered); free(m->pass);
    for (int k = 0; k < 3; k++)
        if (m->pee[k].ch) pee_free(&m->pee[k]);
    mshade_free(&m->sh);
}

int mach_run(const mach_cfg *c, const uint64_t *w, size_t n, const mach_exact *exact, mach_frame *f,
             mach_stats *st, char *msg, size_t msglen)
{
    mach m;
    memset(&m, 0, sizeof m);
    memset(f, 0, sizeof *f);
    memset(st, 0, sizeof *st);
    m.c = c; m.f = f; m.st = st; m.msg = msg; m.msglen = msglen; m.region = -1; m.exact = exact;
    int rc = 0, framed = 0, ended = 0;
    size_t i = 0;
    if (mach_check(c, msg, msglen)) return -1;
    while (!rc && i < n && !ended) {
        uint64_t h = w[i];
        unsigned op = CMD_OP(h), nw = CMD_NWORDS(h);
        if (i + 1 + nw > n) { rc = fail(&m, "word %zu: command runs past the end of the stream", i); break; }
        const uint64_t *p = w + i;
        if (i == 0 && (op != CMD_STREAM || CMD_ARG(h) != CMD_VERSION || nw))
            rc = fail(&m, "word 0: not a version %d STREAM command", CMD_VERSION);
        else if (i > 0 && !framed && op != CMD_FRAME)
            rc = fail(&m, "word %zu: FRAME must follow STREAM", i);
        else switch (op) {
        case CMD_STREAM:
            if (i) rc = fail(&m, "word %zu: a second STREAM", i);
            break;
        case CMD_FRAME:
            if (framed || nw != 2 + CMD_LIGHT_WORDS) { rc = fail(&m, "word %zu: bad FRAME", i); break; }
            framed = 1;
            rc = setup_machine(&m, c, (int)(uint32_t)p[1], (int)(p[1] >> 32), (int)(uint32_t)p[2], (int)(p[2] >> 32));
            if (!rc) rc = mshade_frame(&m.sh, c, p + 3, msg, msglen);
            break;
        case CMD_ENVMAP:
            rc = mshade_envmap(&m.sh, c, CMD_ARG(h), p + 1, nw, msg, msglen);
            break;
        case CMD_REGION:
            rc = nw == 1 ? do_region(&m, p, CMD_ARG(h)) : fail(&m, "word %zu: bad REGION", i);
            break;
        case CMD_TRI:
            rc = m.region < 0 ? fail(&m, "word %zu: TRI outside a region", i)
                              : do_tri(&m, p, nw, CMD_FLAGS(h), CMD_ARG(h));
            break;
        case CMD_SHADE:
            if (m.region < 0 || nw) { rc = fail(&m, "word %zu: bad SHADE", i); break; }
            do_shade(&m);
            m.region = -1;
            break;
        case CMD_END:
            ended = 1;
            break;
        default:
            rc = fail(&m, "word %zu: unknown opcode 0x%02x", i, op);
        }
        i += 1 + nw;
    }
    if (!rc && !ended) rc = fail(&m, "stream has no END");
    if (!rc && i != n) rc = fail(&m, "word %zu: data after END", i);
    if (!rc && exact && m.exact_at != exact->n) rc = fail(&m, "monitor side band longer than the stream");
    teardown(&m);
    if (rc) { mach_frame_free(f); mach_stats_free(st); }
    return rc;
}

void mach_frame_free(mach_frame *f)
{
    free(f->rgb); free(f->n); free(f->surf);
    f->rgb = NULL; f->n = NULL; f->surf = NULL;
}

void mach_stats_free(mach_stats *st)
{
    free(st->region_cycles);
    st->region_cycles = NULL;
}
