#include "mach_shade.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
    return 0;
}

/* Scratch of the shading phases (docs/machine.md, memory map): renorm
 * works in ss (2nb) and root (nb); lighting's live peak (docs/shading.md,
 * registers) is in its reflect step: diff, spec, nv, R and the dot
 * accumulator, with N held in the n fields in place of u.  The colour
 * step's registers (diff, spec, texel, colour accumulator, rgb) reuse
 * those bits. */
void mshade_declare(const mach_cfg *c, pemem_map *map)
{
    int ws = c->shade_frac + 4;
    pemem_declare(map, "ss", 2 * c->normal_bits, 2);
    pemem_declare(map, "root", c->normal_bits, 2);
    pemem_declare(map, "diff", ws, 3);
    pemem_declare(map, "spec", ws, 3);
    pemem_declare(map, "nv", ws, 3);
    pemem_declare(map, "R.x", ws, 3);
    pemem_declare(map, "R.y", ws, 3);
    pemem_declare(map, "R.z", ws, 3);
    pemem_declare(map, "acc", 2 * c->shade_frac + 4, 3);
}

static int field(const pemem_map *m, const char *name)
{
    for (int i = 0; i < m->n; i++)
        if (!strcmp(m->f[i].name, name)) return i;
    return -1;
}

static int loaded(mshade *s, int rc)
{
    s->light_mul = light_unit_cycles(&s->lc, &s->fr, LIGHT_U_MUL);
    s->light_div = light_unit_cycles(&s->lc, &s->fr, LIGHT_U_DIV);
    s->light_latency = light_latency(&s->lc, &s->fr);
    s->ready = rc == 0;
    return rc;
}

int mshade_frame(mshade *s, const mach_cfg *c, const uint64_t *words, char *msg, size_t msglen)
{
    cfgs(c, &s->rc, &s->lc);
    for (int i = 0; i < CMD_LIGHT_WORDS; i++) s->words[i] = (int64_t)words[i];
    s->framed = 1;
    /* with the environment on, the constants load with the ENVMAP */
    if (s->words[CMD_LIGHT_ENV]) return 0;
    return loaded(s, light_frame_load(&s->fr, &s->lc, s->words, NULL, msg, msglen));
}

int mshade_envmap(mshade *s, const mach_cfg *c, unsigned size, const uint64_t *w, unsigned nw,
                  char *msg, size_t msglen)
{
    (void)c;
    if (!s->framed || size < 1 || size > 1024 || nw != 3u * size * size) {
        snprintf(msg, msglen, "bad ENVMAP (size %u, %u words)", size, nw);
        return -1;
    }
    free(s->env);
    s->env = malloc(nw * sizeof *w);
    if (!s->env) { snprintf(msg, msglen, "out of memory"); return -1; }
    memcpy(s->env, w, nw * sizeof *w);
    s->lc.env_size = (int)size;
    return loaded(s, light_frame_load(&s->fr, &s->lc, s->words, s->env, msg, msglen));
}

void mshade_bind(mshade *s, const pemem_map *map)
{
    s->fld_u[0] = field(map, "n.x");
    s->fld_u[1] = field(map, "n.y");
    s->fld_u[2] = field(map, "n.z");
    s->busy_mul = renorm_unit_cycles(&s->rc, RENORM_U_MUL);
    s->busy_sqrt = renorm_unit_cycles(&s->rc, RENORM_U_SQRT);
    s->busy_div = renorm_unit_cycles(&s->rc, RENORM_U_DIV);
}

void mshade_pixel(const mshade *s, const mach_cfg *c, pemem *mem, int pe, int has, const pn_i128 n[3],
                  mshade_out *o, mach_stats *st)
{
    pn_i128 u[3] = {0, 0, 0};
    renorm_out r = {{0, 0, 0}, 0, renorm_latency(&s->rc)};
    if (has) {
        r = c->clocked ? renorm_run(&s->rc, n) : renorm_eval(&s->rc, n);
        st->zero_normals += (uint64_t)r.zero;
        for (int k = 0; k < 3; k++) {
            pemem_set(mem, pe, s->fld_u[k], pn_trunc((pn_u128)r.u[k], c->normal_bits));
            u[k] = pn_sext(pemem_get(mem, pe, s->fld_u[k]), c->normal_bits);
        }
        st->busy_mul += s->busy_mul;
        st->busy_sqrt += s->busy_sqrt;
        st->busy_div += s->busy_div;
    }
    /* A processor without a surface runs the program too (lockstep) but
     * outputs the background: its events are not counted, and the twin
     * need not compute what is discarded. */
    light_ctrs lc = {{0, 0}, {0, 0}, 0};
    light_out l;
    if (c->clocked) l = light_run(&s->lc, &s->fr, u, has, &lc);
    else if (has) l = light_eval(&s->lc, &s->fr, u, has, &lc);
    else {
        memcpy(l.rgb, s->fr.bg8, 3);
        l.cycles = s->light_latency;
    }
    if (has) {
        st->shade_ctr.overflow += lc.datapath.overflow + lc.rgb.overflow;
        st->shade_ctr.saturate += lc.datapath.saturate + lc.rgb.saturate;
    }
    st->busy_mul += s->light_mul;
    st->busy_div += s->light_div;
    memcpy(o->rgb, l.rgb, 3);
    for (int k = 0; k < 3; k++) o->n[k] = (float)((double)u[k] / (double)((pn_i128)1 << c->unit_frac));
    o->cycles_renorm = r.cycles;
    o->cycles_light = l.cycles;
}

void mshade_cycles(const mshade *s, const mach_cfg *c, mshade_out *o)
{
    (void)c;
    o->cycles_renorm = renorm_latency(&s->rc);
    o->cycles_light = light_latency(&s->lc, &s->fr);
}

void mshade_free(mshade *s)
{
    free(s->env);
    s->env = NULL;
}
