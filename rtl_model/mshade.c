/* mshade.c — SHADE: renormalization and lighting on every processor. */
#include "mshade.h"
#include "mprog.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The programs' registers in the memory map. */
static const int renorm_fields[RENORM_NREG] = {
    [RENORM_R_N0] = MPROG_F_NX, [RENORM_R_N1] = MPROG_F_NY, [RENORM_R_N2] = MPROG_F_NZ,
    [RENORM_R_SS] = MPROG_F_SS, [RENORM_R_ROOT] = MPROG_F_ROOT,
};
static const int light_fields[LIGHT_NREG] = {
    [LIGHT_R_N0] = MPROG_F_NX, [LIGHT_R_N1] = MPROG_F_NY, [LIGHT_R_N2] = MPROG_F_NZ,
    [LIGHT_R_DIFF] = MPROG_F_DIFF, [LIGHT_R_SPEC] = MPROG_F_SPEC, [LIGHT_R_NV] = MPROG_F_NV,
    [LIGHT_R_R0] = MPROG_F_RX, [LIGHT_R_R1] = MPROG_F_RY, [LIGHT_R_R2] = MPROG_F_RZ,
    [LIGHT_R_ACC] = MPROG_F_ACC,
};

static void cfgs(const mach_cfg *c, renorm_cfg *r, light_cfg *l)
{
    *r = (renorm_cfg){c->normal_bits, c->unit_frac, c->renorm_reciprocal ? RENORM_RECIPROCAL : RENORM_DIVIDE,
                      c->mul_radix, c->sqrt_radix, c->div_radix};
    *l = (light_cfg){c->unit_frac, c->shade_frac, 1, c->mul_radix, c->div_radix};
}

int mshade_check(const mach_cfg *c, char *msg, size_t msglen)
{
    renorm_cfg r;
    light_cfg l;
    cfgs(c, &r, &l);
    if (renorm_cfg_check(&r)) { snprintf(msg, msglen, "renormalization parameters out of range"); return -1; }
    if (light_cfg_check(&l)) { snprintf(msg, msglen, "lighting parameters out of range"); return -1; }
    if (c->unit_frac + 2 > c->normal_bits) {
        snprintf(msg, msglen, "renorm.frac + 2 (%d) exceeds normal.bits (%d): the unit normal is stored in place",
                 c->unit_frac + 2, c->normal_bits);
        return -1;
    }
    if (c->shade_frac + 4 > c->normal_bits) {
        snprintf(msg, msglen, "shade.frac + 4 (%d) exceeds normal.bits (%d): lighting's N is stored in place",
                 c->shade_frac + 4, c->normal_bits);
        return -1;
    }
    return 0;
}

static int loaded(mshade *s, int rc)
{
    s->busy_mul = renorm_unit_cycles(&s->rc, RENORM_U_MUL);
    s->busy_sqrt = renorm_unit_cycles(&s->rc, RENORM_U_SQRT);
    s->busy_div = renorm_unit_cycles(&s->rc, RENORM_U_DIV);
    s->light_mul = light_unit_cycles(&s->lc, &s->fr, LIGHT_U_MUL);
    s->light_div = light_unit_cycles(&s->lc, &s->fr, LIGHT_U_DIV);
    s->renorm_latency = renorm_latency(&s->rc);
    s->light_latency = light_latency(&s->lc, &s->fr);
    s->ready = rc == 0;
    return rc;
}

int mshade_frame(mshade *s, const mach_cfg *c, const cmd_frame *f, char *msg, size_t msglen)
{
    cfgs(c, &s->rc, &s->lc);
    memcpy(s->words, f->light, sizeof s->words);
    s->framed = 1;
    /* with the environment on, the constants load with the ENVMAP */
    if (s->words[CMD_LIGHT_ENV]) return 0;
    return loaded(s, light_frame_load(&s->fr, &s->lc, s->words, NULL, msg, msglen));
}

int mshade_envmap(mshade *s, unsigned size, const uint64_t *w, size_t nw, char *msg, size_t msglen)
{
    if (!s->framed || size < 1 || size > 1024) {
        snprintf(msg, msglen, "bad ENVMAP (size %u, %zu words)", size, nw);
        return -1;
    }
    free(s->env);
    s->env = malloc(nw * sizeof *w);
    if (!s->env) { snprintf(msg, msglen, "out of memory"); return -1; }
    memcpy(s->env, w, nw * sizeof *w);
    s->lc.env_size = (int)size;
    return loaded(s, light_frame_load(&s->fr, &s->lc, s->words, s->env, msg, msglen));
}

/* Processor pe's programs; 0, or -1 if one ran off the lockstep. */
static int pixel(const mshade *s, mregion *m, int pe, int has, uint8_t rgb[3], float n[3])
{
    const mach_cfg *c = m->c;
    mach_stats *st = &m->st;
    light_out l;
    if (has) {
        pemem_port pr = {&m->mem, pe, renorm_fields}, pl = {&m->mem, pe, light_fields};
        const mach_obs *ob = m->x->obs && m->x->obs->pe ? m->x->obs : NULL;
        mach_obs_view ov;
        if (ob) ov = mregion_view(m), ob->pe(ob->ctx, &ov, pe, MPROG_S_TRIANGLES);
        renorm_out r = c->clocked ? renorm_run_port(&s->rc, &pr) : renorm_eval_port(&s->rc, &pr);
        if (ob) ob->pe(ob->ctx, &ov, pe, MPROG_S_RENORM);
        light_ctrs lc = {{0, 0}, {0, 0}, 0};
        l = c->clocked ? light_run_port(&s->lc, &s->fr, &pl, 1, &lc) : light_eval_port(&s->lc, &s->fr, &pl, 1, &lc);
        if (ob) ob->pe(ob->ctx, &ov, pe, MPROG_S_LIGHTING);
        if (r.cycles != s->renorm_latency) return -1;
        st->zero_normals += (uint64_t)r.zero;
        st->shade_ctr.overflow += lc.datapath.overflow + lc.rgb.overflow;
        st->shade_ctr.saturate += lc.datapath.saturate + lc.rgb.saturate;
        st->busy_mul += s->busy_mul;
        st->busy_sqrt += s->busy_sqrt;
        st->busy_div += s->busy_div;
        for (int k = 0; k < 3; k++) n[k] = (float)((double)r.u[k] / (double)((pn_i128)1 << c->unit_frac));
    } else {
        /* A processor without a surface runs the programs too (lockstep)
         * with its writes disabled, and outputs the background: its events
         * are not counted, and the twin need not compute what is
         * discarded. */
        static const pn_i128 zero[3] = {0, 0, 0};
        if (c->clocked) {
            l = light_run(&s->lc, &s->fr, zero, 0, NULL);
        } else {
            memcpy(l.rgb, s->fr.bg8, 3);
            l.cycles = s->light_latency;
        }
        n[0] = n[1] = n[2] = 0.0f;
    }
    if (l.cycles != s->light_latency) return -1;
    st->busy_mul += s->light_mul;
    st->busy_div += s->light_div;
    memcpy(rgb, l.rgb, 3);
    return 0;
}

int mshade_region(const mshade *s, mregion *m, mach_frame *f)
{
    const mach_cfg *c = m->c;
    int R = m->R;
    uint64_t slots = 0, shaded = 0;
    for (int i = 0; i < R * R; i++) {
        if (!m->inside[i]) continue;
        slots++;
        pn_u128 surf = pemem_get(&m->mem, i, MPROG_F_SURFACE);
        int has = surf != pn_mask(c->patch_bits);
        shaded += (uint64_t)has;
        size_t pix = (size_t)(m->y0 + i / R) * (size_t)f->w + (size_t)(m->x0 + i % R);
        if (pixel(s, m, i, has, f->rgb + 3 * pix, f->n + 3 * pix)) {
            snprintf(m->msg, sizeof m->msg, "SHADE: a processor's programs left the lockstep latencies");
            return -1;
        }
        f->surf[pix] = has ? (int)surf : -1;
    }
    if (m->x->obs && m->x->obs->shade) {
        mach_obs_view ov = mregion_view(m);
        m->x->obs->shade(m->x->obs->ctx, &ov, f, s->renorm_latency, s->light_latency);
    }
    if (!slots) return 0;
    mprog_book_shade(&m->st, m->region, s->renorm_latency, s->light_latency);
    m->st.pe_slots_shade += slots;
    m->st.pe_shaded += shaded;
    return 0;
}

void mshade_free(mshade *s)
{
    free(s->env);
    s->env = NULL;
}
