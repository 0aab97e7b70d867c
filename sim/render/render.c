#include "render/render.h"
#include "mprog.h"
#include "pee.h"
#include "renorm.h"
#include "setup/fdiff.h"
#include "util/err.h"
#include <stdio.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void render_mach_cfg(const pn_config *c, int clocked, int threads, mach_cfg *m)
{
    *m = (mach_cfg){
        .region = c->region,
        .memory_bits = c->pe_memory_bits,
        .edge_width = c->edge_width,
        .depth_width = c->depth_width,
        .depth_bits = c->depth_bits,
        .normal_width = c->normal_width,
        .normal_bits = c->normal_bits,
        .normal_qmode = c->normal_qmode,
        .normal_omode = c->normal_omode,
        .max_degree = c->max_degree,
        .patch_bits = c->patch_bits,
        .unit_frac = c->unit_frac,
        .renorm_reciprocal = c->renorm == CONFIG_RENORM_RECIPROCAL,
        .sqrt_radix = c->sqrt_radix,
        .div_radix = c->div_radix,
        .mul_radix = c->mul_radix,
        .shade_frac = c->shade_frac,
        .clocked = clocked,
        .threads = threads,
    };
}

int render_check(const pn_config *c, char *msg, size_t msglen)
{
    if (config_check(c, msg, msglen)) return -1;
    mach_cfg mc;
    char why[1024];
    render_mach_cfg(c, 0, 1, &mc);
    if (!mach_check(&mc, why, sizeof why)) return 0;
    snprintf(msg, msglen, "machine configuration: %s", why);
    return -1;
}

int render_machine(const pn_config *cfg, const cmdbuf *cb, int clocked, int threads, const mach_obs *obs,
                   render_result *r, char *msg, size_t msglen)
{
    mach_cfg mc;
    render_mach_cfg(cfg, clocked, threads, &mc);
    mach_exact ex = {cb->exact, cb->nexact};
    r->stream_words = cb->n;
    double t0 = now();
    int rc = mach_run_obs(&mc, cb->w, cb->n, cb->nexact ? &ex : NULL, obs, &r->f, &r->ms, msg, msglen);
    r->t_machine = now() - t0;
    return rc;
}

/* render_run_from, observed, keeping the stream when keep is not NULL */
static int run_from(const setup_exact *e, const pn_config *cfg, int clocked, int threads, const mach_obs *obs,
                    cmdbuf *keep, render_result *r)
{
    memset(r, 0, sizeof *r);
    char msg[1024];
    if (render_check(cfg, msg, sizeof msg)) return err_usage("%s", msg);
    cmdbuf cb;
    double t0 = now();
    int rc = setup_quant(e, cfg, threads, &cb, &r->ss);
    if (rc) return rc;
    r->t_setup = now() - t0;
    if (render_machine(cfg, &cb, clocked, threads, obs, r, msg, sizeof msg)) rc = err_usage("machine: %s", msg);
    if (keep && !rc) *keep = cb;
    else cmdbuf_free(&cb);
    return rc;
}

int render_run_from(const setup_exact *e, const pn_config *cfg, int clocked, int threads, render_result *r)
{
    return run_from(e, cfg, clocked, threads, NULL, NULL, r);
}

int render_run_ext(const scene *s, const mesh *m, const pn_config *cfg, const setup_opts *o, int clocked,
                   int threads, const mach_obs *obs, cmdbuf *keep, render_result *r)
{
    memset(r, 0, sizeof *r);
    char msg[1024];
    if (render_check(cfg, msg, sizeof msg)) return err_usage("%s", msg); /* before any setup */
    setup_opts so = *o;
    so.threads = threads;
    setup_exact *e;
    double t0 = now();
    int rc = setup_exact_new(s, m, &so, &e);
    if (rc) return rc;
    double t1 = now();
    rc = run_from(e, cfg, clocked, threads, obs, keep, r);
    r->t_setup += t1 - t0;
    setup_exact_free(e);
    return rc;
}

int render_run(const scene *s, const mesh *m, const pn_config *cfg, const setup_opts *o, int clocked,
               int threads, render_result *r)
{
    return render_run_ext(s, m, cfg, o, clocked, threads, NULL, NULL, r);
}

void render_result_free(render_result *r)
{
    mach_frame_free(&r->f);
    mach_stats_free(&r->ms);
}

/* The frame's statistics, in stats.txt order, each declared once:
 *   C(f)         a machine counter as mach.h declares it (name, unit, meaning)
 *   Q(f)         a machine quantization counter: its overflow and saturate lines
 *   PH()         cycles per phase (mach.h's MACH_PHASES): phase.NAME.cycles
 *   U(name, unit, meaning, value)   an integer the report derives
 *   F(name, unit, meaning, value)   a real the report derives
 * Values are expressions in render_stats's locals.  The same names for
 * every frame (a sweep's columns); the cycles per region, as many as the
 * frame has, follow in render_stats_regions. */
#define RENDER_STATS(C, Q, PH, U, F)                                                                        \
    C(total_cycles)                                                                                         \
    PH()                                                                                                    \
    F("frame.time_s", "s", "modelled frame time at machine.clock_mhz", secs)                               \
    F("frame.fps", "1/s", "modelled frames per second", secs > 0 ? 1 / secs : 0)                           \
    F("frame.triangles_per_s", "1/s", "modelled triangles (drawn) per second", secs > 0 ? drawn / secs : 0) \
    U("frame.width", "pixels", "pixels", o->w)                                                              \
    U("frame.height", "pixels", "pixels", o->h)                                                             \
    U("tri.mesh", "triangles", "triangles in the mesh", r->ss.tris)                                        \
    U("tri.drawn", "triangles", "triangles set up", drawn)                                                  \
    U("tri.empty", "triangles", "zero area or off screen", r->ss.empty)                                    \
    U("tri.culled", "triangles", "behind the near plane or out of range", r->ss.culled_near + r->ss.culled_range) \
    C(tris)                                                                                                 \
    U("tri.normal_degree", "degree", "degree of the normal expressions", r->ss.normal_degree)              \
    F("tri.cycles_mean", "cycles", "cycles per TRI command", m->tris ? (double)tri_cyc / m->tris : 0)      \
    U("stream.words", "words", "64-bit words in the command stream", r->stream_words)                     \
    U("normal.guard_bits", "bits", "normal register bits below the stored LSB", cfg->normal_width - cfg->normal_bits) \
    U("normal.guard_needed", "bits", "guard bits the drift bound needs over a region at this degree",       \
      fdiff_guard_bits(r->ss.normal_degree, cfg->region))                                                   \
    F("normal.drift_max_lsb", "stored LSBs", "worst drift bound at a drawn pixel, stored LSBs", r->ss.drift_max_lsb) \
    U("normal.drift_over_lsb", "commands", "TRI commands whose drift bound exceeds one stored LSB", r->ss.drift_over_lsb) \
    F("normal.drift_meas_max_lsb", "stored LSBs", "worst measured drift (delivered - exact) at a covered pixel",   \
      r->ss.drift_meas_max_lsb)                                                                             \
    U("normal.drift_meas_over_lsb", "commands", "TRI commands whose measured drift exceeds one stored LSB",  \
      r->ss.drift_meas_over_lsb)                                                                            \
    C(regions)                                                                                              \
    U("region.cycles_max", "cycles", "cycles of the busiest region", rmax)                                 \
    F("region.cycles_mean", "cycles", "cycles per region", m->nregion ? (double)m->total_cycles / m->nregion : 0) \
    F("pe.util_coverage", "fraction", "enabled fraction over TRI commands (covered / processors in the image)", \
      m->pe_slots_tri ? (double)m->pe_covered / m->pe_slots_tri : 0)                                      \
    F("pe.util_depth_pass", "fraction", "fraction passing the depth test",                                  \
      m->pe_slots_tri ? (double)m->pe_pass / m->pe_slots_tri : 0)                                         \
    F("pe.util_shade", "fraction", "fraction of processors holding a surface at SHADE",                     \
      m->pe_slots_shade ? (double)m->pe_shaded / m->pe_slots_shade : 0)                                   \
    C(busy_mul)                                                                                             \
    C(busy_sqrt)                                                                                            \
    C(busy_div)                                                                                             \
    F("unit.mul.busy_frac", "fraction", "of shading cycles x processors (0: nothing shaded)",               \
      shaded ? m->busy_mul / busy_of : 0)                                                                   \
    F("unit.sqrt.busy_frac", "fraction", "of shading cycles x processors (0: nothing shaded)",              \
      shaded ? m->busy_sqrt / busy_of : 0)                                                                  \
    F("unit.div.busy_frac", "fraction", "of shading cycles x processors (0: nothing shaded)",               \
      shaded ? m->busy_div / busy_of : 0)                                                                   \
    C(overflow_edge)                                                                                        \
    C(overflow_depth)                                                                                       \
    C(overflow_normal)                                                                                      \
    Q(store_depth)                                                                                          \
    Q(store_normal)                                                                                         \
    Q(shade_ctr)                                                                                            \
    C(zero_normals)                                                                                         \
    U("hw.pee.edge.adder_bits", "bits", "edge evaluator adder bits", pee_adder_bits(&pe))                  \
    U("hw.pee.edge.reg_bits", "bits", "edge evaluator register bits", pee_reg_bits(&pe))                   \
    U("hw.pee.depth.adder_bits", "bits", "depth evaluator adder bits", pee_adder_bits(&pd))                \
    U("hw.pee.depth.reg_bits", "bits", "depth evaluator register bits", pee_reg_bits(&pd))                 \
    U("hw.pee.normal.adder_bits", "bits", "normal evaluator adder bits (max_degree)", pee_adder_bits(&pn))  \
    U("hw.pee.normal.reg_bits", "bits", "normal evaluator register bits (max_degree)", pee_reg_bits(&pn))   \
    U("hw.pe.memory_bits_used", "bits", "PE memory map size (of machine.pe_memory_bits)", m->mem_bits_used) \
    U("hw.pe.count", "processors", "processors", cfg->region * cfg->region)                               \
    U("hw.renorm.latency", "cycles", "renormalization program, cycles per processor", renorm_latency(&rn))  \
    U("hw.renorm.mul_cycles", "cycles", "of those, on the multiplier", renorm_unit_cycles(&rn, RENORM_U_MUL)) \
    U("hw.renorm.sqrt_cycles", "cycles", "of those, on the square-root unit",                               \
      renorm_unit_cycles(&rn, RENORM_U_SQRT))                                                               \
    U("hw.renorm.div_cycles", "cycles", "of those, on the divider", renorm_unit_cycles(&rn, RENORM_U_DIV))  \
    U("hw.light.latency", "cycles", "lighting program, cycles per processor",                               \
      m->regions ? mprog_step_cycles(m, MPROG_S_LIGHTING) / m->regions : 0)

void render_stats(const render_result *r, const pn_config *cfg, const setup_opts *o, stats *st)
{
    const mach_stats *m = &r->ms;
    double secs = (double)m->total_cycles / (cfg->clock_mhz * 1e6);
    long drawn = r->ss.tris - r->ss.culled_near - r->ss.culled_range - r->ss.empty;
    uint64_t tri_cyc = mprog_step_cycles(m, MPROG_S_TRIANGLES), rmax = 0;
    for (int i = 0; i < m->nregion; i++) rmax = m->region_cycles[i] > rmax ? m->region_cycles[i] : rmax;
    uint64_t shade_cyc = mprog_step_cycles(m, MPROG_S_RENORM) + mprog_step_cycles(m, MPROG_S_LIGHTING);
    int shaded = m->pe_shaded && shade_cyc;
    double busy_of = (m->regions ? (double)shade_cyc / m->regions : 0) * m->pe_slots_shade;
    pee_cfg pe = {1, cfg->edge_width, cfg->region}, pd = {1, cfg->depth_width, cfg->region},
            pn = {cfg->max_degree, cfg->normal_width, cfg->region};
    renorm_cfg rn = {cfg->normal_bits, cfg->unit_frac,
                     cfg->renorm == CONFIG_RENORM_RECIPROCAL ? RENORM_RECIPROCAL : RENORM_DIVIDE, cfg->mul_radix,
                     cfg->sqrt_radix, cfg->div_radix};
    char name[64], desc[96];
#define S_C(f) stats_u64(st, mach_counters[MACH_C_##f].name, m->f, mach_counters[MACH_C_##f].desc);
#define S_Q(f)                                                                                             \
    stats_u64(st, mach_fx_counters[MACH_Q_##f].oname, m->f.overflow, mach_fx_counters[MACH_Q_##f].odesc); \
    stats_u64(st, mach_fx_counters[MACH_Q_##f].sname, m->f.saturate, mach_fx_counters[MACH_Q_##f].sdesc);
#define S_PH()                                                                                             \
    for (int p = 0; p < MACH_NPHASE; p++) {                                                                \
        snprintf(name, sizeof name, "phase.%s.cycles", mach_phases[p].name);                               \
        snprintf(desc, sizeof desc, "cycles: %s", mach_phases[p].desc);                                    \
        stats_u64(st, name, m->cycles[p], desc);                                                           \
    }
#define S_U(n, unit, d, v) stats_u64(st, n, (unsigned long long)(v), d);
#define S_F(n, unit, d, v) stats_f(st, n, (double)(v), d);
    RENDER_STATS(S_C, S_Q, S_PH, S_U, S_F)
#undef S_C
#undef S_Q
#undef S_PH
#undef S_U
#undef S_F
}

void render_stats_regions(const render_result *r, stats *st)
{
    char name[64];
    for (int i = 0; i < r->ms.nregion; i++) {
        snprintf(name, sizeof name, "region.%d.cycles", i);
        stats_u64(st, name, r->ms.region_cycles[i], "cycles of this region (row-major)");
    }
}

const char *render_ref_mode(const setup_opts *o)
{
    if (o->mode == SETUP_EXACT_PERSP) return "exact --persp-uv";
    return ref_mode_name(o->mode == SETUP_LINEAR ? REF_LINEAR : o->mode == SETUP_FLAT ? REF_FLAT : REF_EXACT);
}

void render_stats_id(stats *st, const render_id *id, const setup_opts *o)
{
    char v[40];
    stats_text(st, "scene", id->scene, "scene drawn");
    stats_text(st, "view", id->view ? id->view : "default", "camera view");
    stats_text(st, "variant", id->variant ? id->variant : "none", "scene variant (square)");
    stats_u64(st, "tess", (unsigned long long)id->tess, "tessellation");
    snprintf(v, sizeof v, "%dx%d", o->w, o->h);
    stats_text(st, "size", v, "image size, pixels");
    setup_mode_name(o, v, sizeof v);
    stats_text(st, "normals", v, "normal mode of the machine");
    stats_text(st, "reference", render_ref_mode(o), "normal mode of the reference it is compared with");
}

void render_stats_cmp(stats *st, const render_cmp *c)
{
    compare_line l[COMPARE_MAXLINES];
    int n = compare_stat_lines(&c->cs, l);
    for (int i = 0; i < n; i++)
        if (strncmp(l[i].name, "image.", 6)) stats_num(st, l[i].name, l[i].value, l[i].desc);
    stats_u64(st, "pixels.excluded_degenerate", (unsigned long long)c->excl_degenerate,
              "excluded: within one pixel of a degenerate surface point");
    stats_u64(st, "pixels.excluded_depth", (unsigned long long)c->excl_depth,
              "excluded: the depth tests chose different surfaces");
}

const char *render_stat_unit(const char *n)
{
    if (!strncmp(n, "phase.", 6) || !strncmp(n, "region.", 7)) return "cycles";
#define N_C(f_) if (!strcmp(n, mach_counters[MACH_C_##f_].name)) return mach_counters[MACH_C_##f_].unit;
#define N_Q(f_) if (!strcmp(n, mach_fx_counters[MACH_Q_##f_].oname) || !strcmp(n, mach_fx_counters[MACH_Q_##f_].sname)) return "values";
#define N_PH()
#define N_U(n_, unit, d, v) if (!strcmp(n, n_)) return unit;
#define N_F(n_, unit, d, v) if (!strcmp(n, n_)) return unit;
    RENDER_STATS(N_C, N_Q, N_PH, N_U, N_F)
#undef N_C
#undef N_Q
#undef N_PH
#undef N_U
#undef N_F
    return NULL;
}

void render_stats_doc(FILE *f)
{
    fprintf(f, "| name | unit | meaning |\n|---|---|---|\n");
#define D_C(f_) fprintf(f, "| `%s` | %s | %s |\n", mach_counters[MACH_C_##f_].name, mach_counters[MACH_C_##f_].unit, \
                        mach_counters[MACH_C_##f_].desc);
#define D_Q(f_)                                                                                            \
    fprintf(f, "| `%s` | values | %s |\n", mach_fx_counters[MACH_Q_##f_].oname, mach_fx_counters[MACH_Q_##f_].odesc); \
    fprintf(f, "| `%s` | values | %s |\n", mach_fx_counters[MACH_Q_##f_].sname, mach_fx_counters[MACH_Q_##f_].sdesc);
#define D_PH()                                                                                             \
    for (int p = 0; p < MACH_NPHASE; p++)                                                                  \
        fprintf(f, "| `phase.%s.cycles` | cycles | cycles: %s |\n", mach_phases[p].name, mach_phases[p].desc);
#define D_U(n, unit, d, v) fprintf(f, "| `%s` | %s | %s |\n", n, unit, d);
#define D_F(n, unit, d, v) fprintf(f, "| `%s` | %s | %s |\n", n, unit, d);
    RENDER_STATS(D_C, D_Q, D_PH, D_U, D_F)
    fprintf(f, "| `region.I.cycles` | cycles | cycles of this region (row-major), one per region |\n");
#undef D_C
#undef D_Q
#undef D_PH
#undef D_U
#undef D_F
}
