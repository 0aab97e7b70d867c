/* vec_rvcd.c — a region's waveform through the machine's observer. */
#include "vectors/vec_rvcd.h"
#include "mprog.h"
#include "render/render.h"
#include "util/version.h"
#include "vectors/vcd.h"
#include <stdlib.h>
#include <string.h>

enum { PH_COV, PH_DEPTH, PH_NORMAL, PH_RENORM, PH_LIGHTING, PH_FBWRITE, PH_IDLE = 7 };

typedef struct rv {
    vcd_writer w;
    int R, npe, ntri, declared, err;
    const int (*pe)[2];
    uint64_t base;      /* the region's clock where the current TRI began */
    int clk, phase, tri;
    int *xv, *vv;       /* [unit][row]: the chain's column and output */
    int en[VEC_RVCD_MAXPE], cov[VEC_RVCD_MAXPE], pass[VEC_RVCD_MAXPE], rgb[VEC_RVCD_MAXPE];
    int xbits;
} rv;

static void declare(rv *s, const mach_obs_view *ov)
{
    static const char *const units[MPROG_NUNIT] = {"edge", "depth", "normal"};
    char name[32];
    s->R = ov->R;
    s->xbits = pn_bitlen((pn_u128)ov->R);
    vcd_scope(&s->w, "region");
    s->clk = vcd_var(&s->w, "clk", 1);
    s->phase = vcd_var(&s->w, "phase", 3);
    s->tri = vcd_var(&s->w, "tri", 16);
    vcd_upscope(&s->w);
    s->xv = malloc(sizeof *s->xv * (size_t)(MPROG_NUNIT * s->R));
    s->vv = malloc(sizeof *s->vv * (size_t)(MPROG_NUNIT * s->R));
    if (!s->xv || !s->vv) { s->err = 1; return; }
    for (int u = 0; u < MPROG_NUNIT; u++) {
        vcd_scope(&s->w, units[u]);
        for (int y = 0; y < s->R; y++) {
            snprintf(name, sizeof name, "row%d_x", y);
            s->xv[u * s->R + y] = vcd_var(&s->w, name, s->xbits);
            snprintf(name, sizeof name, "row%d_v", y);
            s->vv[u * s->R + y] = vcd_var(&s->w, name, ov->pee[u].cfg.width);
        }
        vcd_upscope(&s->w);
    }
    for (int k = 0; k < s->npe; k++) {
        snprintf(name, sizeof name, "pe_%d_%d", s->pe[k][0], s->pe[k][1]);
        vcd_scope(&s->w, name);
        s->en[k] = vcd_var(&s->w, "en", 1);
        s->cov[k] = vcd_var(&s->w, "cov", 1);
        s->pass[k] = vcd_var(&s->w, "pass", 1);
        s->rgb[k] = vcd_var(&s->w, "rgb", 24);
        vcd_upscope(&s->w);
    }
    if (s->rgb[s->npe ? s->npe - 1 : 0] < 0 || s->vv[MPROG_NUNIT * s->R - 1] < 0) s->err = 1;
    s->declared = 1;
}

static void sample(rv *s, const mach_obs_view *ov)
{
    for (int u = 0; u < MPROG_NUNIT; u++)
        for (int y = 0; y < s->R; y++) {
            const pee_chain *c = &ov->pee[u].ch[y];
            vcd_set(&s->w, s->xv[u * s->R + y], c->x < 0 ? pn_mask(s->xbits) : (pn_u128)c->x);
            vcd_set(&s->w, s->vv[u * s->R + y], c->e[0]);
        }
    for (int k = 0; k < s->npe; k++) {
        int p = s->pe[k][1] * s->R + s->pe[k][0];
        vcd_set(&s->w, s->en[k], ov->inside[p]);
        vcd_set(&s->w, s->cov[k], ov->covered[p]);
        vcd_set(&s->w, s->pass[k], ov->pass[p]);
    }
}

/* Clock c: clk rises at 10 c with the values after it, falls at 10 c + 5. */
static void edge(rv *s, uint64_t c)
{
    vcd_set(&s->w, s->clk, 1);
    vcd_time(&s->w, 10 * c);
    vcd_set(&s->w, s->clk, 0);
    vcd_time(&s->w, 10 * c + 5);
}

static void o_region(void *ctx, const mach_obs_view *ov)
{
    rv *s = ctx;
    if (s->declared) { s->err = 1; return; } /* one region only */
    declare(s, ov);
    if (s->err) return;
    vcd_set(&s->w, s->phase, PH_IDLE);
    sample(s, ov);
    vcd_time(&s->w, 0);
}

static void o_clock(void *ctx, const mach_obs_view *ov, uint64_t t)
{
    rv *s = ctx;
    if (s->err) return;
    int R = s->R;
    int ph = t <= mprog_tri_start(R, MPROG_U_DEPTH) ? PH_COV : t <= mprog_tri_start(R, MPROG_U_NORMAL) ? PH_DEPTH
                                                                                                     : PH_NORMAL;
    vcd_set(&s->w, s->phase, (pn_u128)ph);
    vcd_set(&s->w, s->tri, (pn_u128)s->ntri);
    sample(s, ov);
    edge(s, s->base + t);
}

static void o_tri(void *ctx, const mach_obs_view *ov, const cmd_view *c)
{
    (void)ov;
    (void)c;
    rv *s = ctx;
    s->base += mprog_tri_cycles(s->R);
    s->ntri++;
}

static void o_shade(void *ctx, const mach_obs_view *ov, const mach_frame *f, uint64_t rn, uint64_t li)
{
    rv *s = ctx;
    if (s->err) return;
    uint64_t c = s->base;
    vcd_set(&s->w, s->phase, PH_RENORM);
    for (uint64_t i = 1; i <= rn; i++) edge(s, c + i);
    vcd_set(&s->w, s->phase, PH_LIGHTING);
    for (uint64_t i = 1; i <= li; i++) edge(s, c + rn + i);
    vcd_set(&s->w, s->phase, PH_FBWRITE);
    for (int k = 0; k < s->npe; k++) {
        int x = ov->x0 + s->pe[k][0], y = ov->y0 + s->pe[k][1], p = s->pe[k][1] * s->R + s->pe[k][0];
        if (!ov->inside[p]) continue;
        const uint8_t *px = f->rgb + 3 * ((size_t)y * (size_t)f->w + (size_t)x);
        vcd_set(&s->w, s->rgb[k], cmd_texel(px[0], px[1], px[2]));
    }
    edge(s, c + rn + li + 1);
    vcd_set(&s->w, s->phase, PH_IDLE);
    edge(s, c + rn + li + 2);
}

int vec_rvcd_write(const pn_config *cfg, const cmdbuf *one, const int (*pe)[2], int npe, FILE *fp, char *msg,
                   size_t n)
{
    rv *s = calloc(1, sizeof *s);
    if (!s || npe > VEC_RVCD_MAXPE) { free(s); snprintf(msg, n, "out of memory"); return -1; }
    s->pe = pe;
    s->npe = npe;
    vcd_open(&s->w, fp, "pnsim " PNSIM_VERSION " render --vcd", "1ns");
    mach_obs ob = {s, o_region, o_tri, o_clock, NULL, o_shade, 0};
    render_result r = {0};
    int rc = render_machine(cfg, one, 1, 1, &ob, &r, msg, n);
    render_result_free(&r);
    if (!rc && (s->err || !s->declared)) {
        snprintf(msg, n, s->declared ? "too many waveform variables" : "the stream has no region");
        rc = -1;
    }
    if (vcd_close(&s->w) && !rc) {
        snprintf(msg, n, "write error");
        rc = -1;
    }
    free(s->xv);
    free(s->vv);
    free(s);
    return rc;
}
