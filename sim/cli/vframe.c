/* vframe.c — a frame for the vectors (a scene set up, or a stream file),
 * region vectors and the frame set. */
#include "cli/vframe.h"
#include "render/render.h"
#include "stream/pnc.h"
#include "util/err.h"
#include "util/outset.h"
#include "util/par.h"
#include "vectors/vec_capture.h"
#include "vectors/vec_region.h"
#include <errno.h>
#include <stdlib.h>
#include <string.h>

/* The frame: configuration, host lines, stream (and its side band). */
typedef struct vsrc {
    pnc_file pf;     /* cfg, host, cb; from the file or the scene */
    char from[200];  /* the header's "from:" */
} vsrc;

static void vsrc_free(vsrc *s) { pnc_free(&s->pf); }

/* Loads the frame.  With obs, runs the machine on it observed (a scene's
 * render is that run).  0 or 2. */
static int vsrc_load(const vframe_args *a, const config_args *ca, const mach_obs *obs, vsrc *s)
{
    memset(s, 0, sizeof *s);
    char msg[1200], where[1400];
    if (!a->stream == !a->sa.given)
        return err_usage("vectors gen: give one of --from-scene NAME (or --scene-file F.ini) or --stream F.pnc");
    if (a->stream) {
        if (ca->nfile || ca->nset)
            return err_usage("vectors gen: --stream: the file carries its configuration (no --config or --set)");
        if (a->normals || a->sa.nopt)
            return err_usage("vectors gen: --stream: scene options (--normals, --view, --tess, --size, ...) "
                             "are for --from-scene");
        if (pnc_read(a->stream, &s->pf)) return PN_EXIT_USAGE;
        if (render_check(&s->pf.cfg, msg, sizeof msg))
            return err_usage("%s: CONFIG section: %s", a->stream, msg);
        snprintf(s->from, sizeof s->from, "stream %.180s", a->stream);
        if (!obs) return 0;
        render_result r = {0};
        int rc = render_machine(&s->pf.cfg, &s->pf.cb, 0, par_default_threads(), obs, &r, msg, sizeof msg);
        render_result_free(&r);
        if (rc) {
            pnc_where(&s->pf, msg, where, sizeof where);
            return err_usage("%s: %s", a->stream, where);
        }
        return 0;
    }
    pn_config *cfg = &s->pf.cfg;
    if (config_resolve(cfg, ca)) return PN_EXIT_USAGE;
    if (render_check(cfg, msg, sizeof msg)) return err_usage("%s", msg);
    scene_args sa = a->sa;
    scene sc;
    int rc = sceneopt_load(&sa, "vectors gen", &sc);
    if (rc) return rc;
    setup_opts so = {0};
    if (setup_parse_mode(a->normals ? a->normals : sceneopt_default_mode(&sc), &so)) {
        scene_free(&sc);
        return PN_EXIT_USAGE;
    }
    so.w = sa.w;
    so.h = sa.h;
    mesh m = {0};
    render_result r = {0};
    rc = mesh_tessellate(&sc, (int)sa.tess, &m);
    if (!rc) rc = render_run_ext(&sc, &m, cfg, &so, 0, par_default_threads(), obs, &s->pf.cb, &r);
    render_id id = {sc.name, sc.view, sc.variant[0] ? sc.variant : NULL, (int)sa.tess};
    pnc_host_set(&s->pf.host, &r.ss, &so, &id);
    char mode[16];
    setup_mode_name(&so, mode, sizeof mode);
    snprintf(s->from, sizeof s->from, "scene %.60s view %.40s tess %ld size %dx%d normals %s", sc.name, sc.view,
             sa.tess, sa.w, sa.h, mode);
    render_result_free(&r);
    mesh_free(&m);
    scene_free(&sc);
    return rc;
}

/* The FRAME's lighting words and the ENVMAP payload (NULL: none); 0, or
 * -1 without a FRAME. */
static int frame_words(const pnc_file *f, int64_t w[CMD_LIGHT_WORDS], const uint64_t **env)
{
    cmd_tri_fmt fmt = {f->cfg.edge_width, f->cfg.depth_width, f->cfg.normal_width};
    size_t i = 0;
    char msg[200];
    int found = -1;
    *env = NULL;
    while (i < f->cb.n) {
        cmd_view v;
        if (cmd_next(f->cb.w, f->cb.n, &i, &fmt, &v, msg, sizeof msg) || v.h.op == CMD_REGION) break;
        if (v.h.op == CMD_FRAME) {
            cmd_frame fr = cmd_frame_of(v.p);
            memcpy(w, fr.light, sizeof fr.light);
            found = 0;
        }
        if (v.h.op == CMD_ENVMAP) *env = v.p;
    }
    return found;
}

/* The FRAME's env_enabled word: the lighting program computes R. */
static int has_envmap(const pnc_file *f)
{
    int64_t w[CMD_LIGHT_WORDS];
    const uint64_t *env;
    return !frame_words(f, w, &env) && w[CMD_LIGHT_ENV] != 0;
}

static int strip_suffix(const char *p, const char *suf, char *out, size_t n)
{
    size_t lp = strlen(p), ls = strlen(suf);
    if (lp >= ls && !strcmp(p + lp - ls, suf)) lp -= ls;
    if (lp + 1 > n) return -1;
    memcpy(out, p, lp);
    out[lp] = 0;
    return 0;
}

int vframe_region(const vframe_args *a, const config_args *ca, const char *out)
{
    if (!a->region) return err_usage("vectors gen: --unit region needs --region RX,RY (the region's column and row)");
    int rx, ry, nc = 0;
    if (sscanf(a->region, "%d,%d%n", &rx, &ry, &nc) != 2 || a->region[nc] || rx < 0 || ry < 0)
        return err_usage("vectors gen: --region '%s': expected RX,RY (the region's column and row, from 0)", a->region);
    char prefix[AFILE_PATH_MAX];
    if (strip_suffix(out, ".map", prefix, sizeof prefix - 16) || !prefix[0])
        return err_usage("vectors gen: -o '%s': expected a file prefix (PREFIX or PREFIX.map)", out);
    vsrc s;
    int rc = vsrc_load(a, ca, NULL, &s);
    if (rc) { vsrc_free(&s); return rc; }
    const pn_config *cfg = &s.pf.cfg;
    const setup_stats *ss = &s.pf.host.ss;
    if (rx >= ss->regions_x || ry >= ss->regions_y) {
        rc = err_usage("vectors gen: --region %d,%d is outside the frame (%dx%d pixels: %dx%d regions of %d)", rx, ry,
                       s.pf.host.so.w, s.pf.host.so.h, ss->regions_x, ss->regions_y, cfg->region);
        vsrc_free(&s);
        return rc;
    }
    char msg[1200];
    cmd_tri_fmt fmt = {cfg->edge_width, cfg->depth_width, cfg->normal_width};
    mach_exact ex = {s.pf.cb.exact, s.pf.cb.nexact};
    cmdbuf one = {0};
    vec_region v;
    memset(&v, 0, sizeof v);
    if (pnc_cut_region(s.pf.cb.w, s.pf.cb.n, s.pf.cb.nexact ? &ex : NULL, &fmt,
                       (unsigned)(ry * ss->regions_x + rx), &one, msg, sizeof msg))
        rc = err_usage("vectors gen: --region %d,%d: %s", rx, ry, msg);
    if (!rc && vec_region_run(cfg, &one, 0, &v, msg, sizeof msg))
        rc = err_usage("vectors gen: --region %d,%d: %s", rx, ry, msg);
    outset os = {0};
    if (!rc) rc = vec_region_write(&v, cfg, &s.pf.host, &one, prefix, &os);
    rc = outset_finish(&os, rc);
    if (!rc)
        printf("wrote %s.pnc, %s.map, %s.svh and %d field files %s.*.hex: region %d,%d (pixels %d,%d), %d images "
               "(%d TRIs) of %d processors\n", prefix, prefix, prefix, v.nf, prefix, rx, ry, v.x0, v.y0, v.nimg,
               v.nimg - 4, v.npe);
    vec_region_free(&v);
    cmdbuf_free(&one);
    vsrc_free(&s);
    return rc;
}

int vframe_write(const char *out, const vec_header_info *h, int (*wr)(void *ctx, FILE *fp), void *ctx, char *svh,
                 size_t n)
{
    outset os = {0};
    int rc = 0;
    svh[0] = 0;
    const char *t = outset_add(&os, out);
    FILE *fp = t ? fopen(t, "wb") : NULL;
    if (!fp) rc = t ? err_usage("cannot write %s: %s", out, strerror(errno)) : PN_EXIT_USAGE;
    if (!rc) {
        int w = wr(ctx, fp), e = errno;
        if (fclose(fp) && !w) w = -1;
        if (w == -2) {
            err_msg("vectors gen: the %s unit gave an output wider than its field (a unit bug)", vec_unit_name(h->p.unit));
            rc = PN_EXIT_FAIL;
        } else if (w) {
            rc = err_usage("cannot write %s: %s", out, strerror(e));
        }
    }
    if (!rc && h->format == VEC_FMT_READMEMH) {
        snprintf(svh, n, "%.*s.svh", (int)strlen(out) - 4, out);
        t = outset_add(&os, svh);
        fp = t ? fopen(t, "wb") : NULL;
        if (!fp) rc = t ? err_usage("cannot write %s: %s", svh, strerror(errno)) : PN_EXIT_USAGE;
        else if ((vec_write_svh(fp, h, out) | fclose(fp)) != 0)
            rc = err_usage("cannot write %s: %s", svh, strerror(errno));
    }
    if (rc || h->format != VEC_FMT_READMEMH) svh[0] = 0;
    return outset_finish(&os, rc);
}

typedef struct capw { vec_capture *c; const vec_header_info *h; } capw;
static int cap_write(void *ctx, FILE *fp)
{
    capw *w = ctx;
    return vec_capture_write(w->c, fp, w->h);
}

int vframe_capture(const vframe_args *a, const config_args *ca, vec_unit u, vec_format fmt, const char *out)
{
    if (a->region) return err_usage("vectors gen: --region is for --unit region");
    /* the parameters, and whether the unit can be captured, need the
     * configuration: a stream file's is known before the run */
    vsrc s;
    pn_config cfg;
    int rc = 0, has_env = -1;
    if (a->stream) {
        if ((rc = vsrc_load(a, ca, NULL, &s))) { vsrc_free(&s); return rc; }
        cfg = s.pf.cfg;
        has_env = has_envmap(&s.pf);
        vsrc_free(&s);
    } else {
        if (!a->sa.given) return err_usage("vectors gen: --set frame needs --from-scene NAME or --stream F.pnc");
        if (config_resolve(&cfg, ca)) return PN_EXIT_USAGE;
    }
    vec_params p;
    char msg[400];
    vec_params_from_config(&p, u, &cfg);
    if (vec_params_check(&p, 0, msg, sizeof msg))
        return err_usage("vectors gen: the configuration's %s unit: %s", vec_unit_name(u), msg);
    /* the environment is known before the run only for a file; a scene's
     * envmap unit is refused after it (no ENVMAP in its stream) */
    if (vec_capture_check(&p, has_env != 0, msg, sizeof msg)) return err_usage("vectors gen: %s", msg);
    int R = cfg.region;
    /* regions: enough for the largest frame a scene option allows */
    int nreg = (SCENE_MAX_SIZE + R - 1) / R;
    vec_capture *c = vec_capture_new(&p, &(cmd_tri_fmt){cfg.edge_width, cfg.depth_width, cfg.normal_width},
                                     nreg * nreg, R);
    if (!c) return err_usage("vectors gen: out of memory");
    if ((rc = vsrc_load(a, ca, vec_capture_obs(c), &s))) goto out;
    if (u == VEC_ENVMAP && !has_envmap(&s.pf)) {
        vec_capture_check(&p, 0, msg, sizeof msg);
        rc = err_usage("vectors gen: %s", msg);
        goto out;
    }
    if (u == VEC_LIGHT) {
        int64_t w[CMD_LIGHT_WORDS];
        const uint64_t *env;
        if (frame_words(&s.pf, w, &env)) { rc = err_usage("vectors gen: the stream has no FRAME"); goto out; }
        vec_capture_frame(c, w, env);
    }
    int64_t n = vec_capture_finish(c);
    p = *vec_capture_params(c);
    if (n < 0) { rc = err_usage("vectors gen: out of memory"); goto out; }
    if (fmt == VEC_FMT_READMEMH && n > 0x7fffffff) {
        rc = err_usage("vectors gen: %lld vectors do not fit VEC_COUNT, a Verilog integer", (long long)n);
        goto out;
    }
    vec_header_info h = {fmt, p, VEC_FRAME, 0, (uint64_t)n, ""};
    snprintf(h.from, sizeof h.from, "%s", s.from);
    char svh[AFILE_PATH_MAX + 8] = "";
    capw cw = {c, &h};
    rc = vframe_write(out, &h, cap_write, &cw, svh, sizeof svh);
    if (!rc) {
        vec_params_str(&p, msg, sizeof msg);
        printf("wrote %s%s%s: %lld %s vectors (%s, set frame: %llu operands captured from %s)\n", out,
               svh[0] ? " and " : "", svh, (long long)n, vec_unit_name(u), msg,
               (unsigned long long)vec_capture_seen(c), s.from);
    }
out:
    vsrc_free(&s);
    vec_capture_free(c);
    return rc;
}
