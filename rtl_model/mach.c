/* mach.c — the stream, the frame and the workers. */
#include "mach.h"
#include "mprog.h"
#include "mregion.h"
#include "mshade.h"
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MACH_C_INFO(f, name, unit, desc) {name, unit, desc},
const mach_counter_info mach_counters[MACH_NCOUNTER] = {MACH_COUNTERS(MACH_C_INFO)};
#undef MACH_C_INFO
#define MACH_Q_INFO(f, oname, odesc, sname, sdesc) {oname, odesc, sname, sdesc},
const mach_fx_info mach_fx_counters[MACH_NFX_COUNTER] = {MACH_FX_COUNTERS(MACH_Q_INFO)};
#undef MACH_Q_INFO
#define MACH_PH_INFO(id, name, desc) {name, desc},
const mach_phase_info mach_phases[MACH_NPHASE] = {MACH_PHASES(MACH_PH_INFO)};
#undef MACH_PH_INFO

void mach_stats_add(mach_stats *d, const mach_stats *s)
{
    for (int p = 0; p < MACH_NPHASE; p++) d->cycles[p] += s->cycles[p];
#define MACH_C_ADD(f, name, unit, desc) d->f += s->f;
    MACH_COUNTERS(MACH_C_ADD)
#undef MACH_C_ADD
#define MACH_Q_ADD(f, oname, odesc, sname, sdesc) d->f.overflow += s->f.overflow, d->f.saturate += s->f.saturate;
    MACH_FX_COUNTERS(MACH_Q_ADD)
#undef MACH_Q_ADD
}

cmd_tri_fmt mach_tri_fmt(const mach_cfg *c)
{
    return (cmd_tri_fmt){c->edge_width, c->depth_width, c->normal_width};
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
    return mprog_map(c, &map, msg, msglen);
}

static int fmt(char *msg, size_t n, const char *f, ...)
{
    va_list ap;
    va_start(ap, f);
    vsnprintf(msg, n, f, ap);
    va_end(ap);
    return -1;
}

/* A region's commands: words [start, end) of the stream, REGION first and
 * SHADE last; its TRIs' side-band images start at exact_at. */
typedef struct span { size_t start, end, exact_at; } span;

/* What the stream's header commands set up, read by every worker. */
typedef struct frame_ctx {
    mregion_ctx x;
    pemem_map map;
    mshade sh;
    mach_frame *f;
    uint64_t *region_cycles;
} frame_ctx;

typedef struct job {
    const frame_ctx *fc;
    const uint64_t *w;
    size_t n;
    const span *sp;
    int nspan, first, step;    /* this worker's regions: first, first+step, ... */
    mregion m;
    int err_region;            /* lowest region that failed, or -1 */
    char err[sizeof ((mregion *)0)->msg];
} job;

/* One region, command by command (the scan checked the framing). */
static int run_span(job *j, const span *sp)
{
    mregion *m = &j->m;
    m->exact_at = sp->exact_at;
    for (size_t i = sp->start; i < sp->end;) {
        cmd_view v = {.at = i};
        int rc = cmd_next(j->w, j->n, &i, &j->fc->x.fmt, &v, m->msg, sizeof m->msg);
        if (!rc) {
            cmd_region r;
            switch (v.h.op) {
            case CMD_REGION: r = cmd_region_of(j->w[v.at], v.p); rc = mregion_begin(m, &r); break;
            case CMD_TRI: rc = mregion_tri(m, &v); break;
            default: rc = mshade_region(&j->fc->sh, m, j->fc->f); break;
            }
        }
        const mach_obs *ob = j->fc->x.obs;
        if (!rc && ob && v.h.op != CMD_SHADE) {
            mach_obs_view ov = mregion_view(m);
            if (v.h.op == CMD_REGION && ob->region) ob->region(ob->ctx, &ov);
            if (v.h.op == CMD_TRI && ob->tri) ob->tri(ob->ctx, &ov, &v);
        }
        if (rc) {
            char tmp[sizeof m->msg + 32];
            snprintf(tmp, sizeof tmp, "word %zu: %s", v.at, m->msg);
            snprintf(m->msg, sizeof m->msg, "%.500s", tmp);
            return -1;
        }
    }
    return 0;
}

static void *worker(void *arg)
{
    job *j = arg;
    for (int r = j->first; r < j->nspan; r += j->step)
        if (run_span(j, &j->sp[r])) {
            j->err_region = r;
            memcpy(j->err, j->m.msg, sizeof j->err);
            break;
        }
    return NULL;
}

/* Walks the stream once: the header commands are applied, the regions are
 * listed (their TRIs' contents are checked by the workers). */
static int scan(frame_ctx *fc, const uint64_t *w, size_t n, span **out, int *nspan, char *msg, size_t msglen)
{
    const mach_cfg *c = fc->x.c;
    int framed = 0, ended = 0, cap = 0, ns = 0;
    span *sp = NULL, *cur = NULL;
    size_t i = 0, exact_at = 0;
    int rc = 0;
    while (!rc && i < n && !ended) {
        cmd_view v;
        if ((rc = cmd_next(w, n, &i, &fc->x.fmt, &v, msg, msglen))) break;
        unsigned op = v.h.op;
        if (v.at == 0 && (op != CMD_STREAM || v.h.arg != CMD_VERSION)) {
            rc = fmt(msg, msglen, "word 0: not a version %d STREAM command", CMD_VERSION);
            break;
        }
        if (v.at > 0 && !framed && op != CMD_FRAME) { rc = fmt(msg, msglen, "word %zu: FRAME must follow STREAM", v.at); break; }
        if (op != CMD_TRI && op != CMD_SHADE && cur) { rc = fmt(msg, msglen, "word %zu: region without SHADE", v.at); break; }
        switch (op) {
        case CMD_STREAM:
            if (v.at) rc = fmt(msg, msglen, "word %zu: a second STREAM", v.at);
            break;
        case CMD_FRAME: {
            if (framed) { rc = fmt(msg, msglen, "word %zu: a second FRAME", v.at); break; }
            framed = 1;
            cmd_frame f = cmd_frame_of(v.p);
            int R = c->region;
            if (f.w < 1 || f.h < 1 || f.w > 1u << 20 || f.h > 1u << 20) {
                rc = fmt(msg, msglen, "word %zu: FRAME size %ux%u is outside 1..%u", v.at, f.w, f.h, 1u << 20);
                break;
            }
            if (f.rx != (f.w + R - 1) / R || f.ry != (f.h + R - 1) / R) {
                rc = fmt(msg, msglen, "word %zu: FRAME %ux%u with a %ux%u region grid does not match region %d",
                         v.at, f.w, f.h, f.rx, f.ry, R);
                break;
            }
            fc->x.w = (int)f.w; fc->x.h = (int)f.h; fc->x.rx = (int)f.rx; fc->x.ry = (int)f.ry;
            rc = mshade_frame(&fc->sh, c, &f, msg, msglen);
            break;
        }
        case CMD_ENVMAP:
            rc = mshade_envmap(&fc->sh, v.h.arg, v.p, v.h.nwords, msg, msglen);
            break;
        case CMD_REGION:
            if (!fc->sh.ready) { rc = fmt(msg, msglen, "word %zu: REGION before the lighting is loaded", v.at); break; }
            if (ns == cap) {
                cap = cap ? 2 * cap : 64;
                span *nsp = realloc(sp, sizeof *sp * (size_t)cap);
                if (!nsp) { rc = fmt(msg, msglen, "out of memory"); break; }
                sp = nsp;
            }
            cur = &sp[ns++];
            cur->start = v.at;
            cur->exact_at = exact_at;
            break;
        case CMD_TRI:
            if (!cur) { rc = fmt(msg, msglen, "word %zu: TRI outside a region", v.at); break; }
            exact_at += cmd_tri_nregs(v.h.flags);
            break;
        case CMD_SHADE:
            if (!cur) { rc = fmt(msg, msglen, "word %zu: SHADE outside a region", v.at); break; }
            cur->end = i;
            cur = NULL;
            break;
        default: /* CMD_END */
            ended = 1;
        }
    }
    if (!rc && !ended) rc = fmt(msg, msglen, "stream has no END");
    if (!rc && i != n) rc = fmt(msg, msglen, "word %zu: data after END", i);
    if (!rc && fc->x.exact && exact_at != fc->x.exact->n)
        rc = fmt(msg, msglen, "monitor side band has %zu images, the stream needs %zu", fc->x.exact->n, exact_at);
    if (rc) { free(sp); return -1; }
    *out = sp;
    *nspan = ns;
    return 0;
}

/* The regions on nt workers; the lowest failing region's message. */
static int run_workers(const frame_ctx *fc, const uint64_t *w, size_t n, const span *sp, int ns, mach_stats *st,
                       char *msg, size_t msglen)
{
    int rc = 0, nt = fc->x.c->threads < 1 ? 1 : fc->x.c->threads > ns ? (ns ? ns : 1) : fc->x.c->threads;
    job *jobs = calloc((size_t)nt, sizeof *jobs);
    pthread_t *th = calloc((size_t)nt, sizeof *th);
    int started = 0;
    if (!jobs || !th) rc = fmt(msg, msglen, "out of memory");
    for (int t = 0; t < nt && !rc; t++) {
        jobs[t] = (job){fc, w, n, sp, ns, t, nt, {0}, -1, ""};
        if (mregion_init(&jobs[t].m, &fc->x, fc->region_cycles)) { rc = fmt(msg, msglen, "%s", jobs[t].m.msg); break; }
        started++;
    }
    if (!rc) {
        int spawned = 0;
        for (int t = 1; t < nt; t++, spawned++)
            if (pthread_create(&th[t], NULL, worker, &jobs[t])) break;
        worker(&jobs[0]);
        for (int t = 1; t <= spawned; t++) pthread_join(th[t], NULL);
        for (int t = spawned + 1; t < nt; t++) worker(&jobs[t]); /* threads unavailable */
        int bad = -1;
        for (int t = 0; t < nt; t++)
            if (jobs[t].err_region >= 0 && (bad < 0 || jobs[t].err_region < jobs[bad].err_region)) bad = t;
        if (bad >= 0) rc = fmt(msg, msglen, "%s", jobs[bad].err);
        for (int t = 0; t < nt; t++) mach_stats_add(st, &jobs[t].m.st);
    }
    for (int t = 0; t < started; t++) mregion_free(&jobs[t].m);
    free(th);
    free(jobs);
    return rc;
}

int mach_run(const mach_cfg *c, const uint64_t *w, size_t n, const mach_exact *exact, mach_frame *f,
             mach_stats *st, char *msg, size_t msglen)
{
    return mach_run_obs(c, w, n, exact, NULL, f, st, msg, msglen);
}

int mach_run_obs(const mach_cfg *c, const uint64_t *w, size_t n, const mach_exact *exact, const mach_obs *obs,
                 mach_frame *f, mach_stats *st, char *msg, size_t msglen)
{
    memset(f, 0, sizeof *f);
    memset(st, 0, sizeof *st);
    if (mach_check(c, msg, msglen)) return -1;
    frame_ctx fc;
    memset(&fc, 0, sizeof fc);
    fc.x.c = c;
    fc.x.map = &fc.map;
    fc.x.fmt = mach_tri_fmt(c);
    fc.x.exact = exact;
    fc.x.obs = obs;
    fc.f = f;
    mprog_map(c, &fc.map, msg, msglen);
    span *sp = NULL;
    int ns = 0, rc = scan(&fc, w, n, &sp, &ns, msg, msglen);
    if (rc) { mshade_free(&fc.sh); return -1; }
    size_t npix = (size_t)fc.x.w * (size_t)fc.x.h;
    f->w = fc.x.w; f->h = fc.x.h;
    f->rgb = calloc(npix, 3);
    f->n = calloc(npix * 3, sizeof(float));
    f->surf = malloc(npix * sizeof(int));
    st->nregion = fc.x.rx * fc.x.ry;
    st->region_cycles = fc.region_cycles = calloc((size_t)st->nregion, sizeof(uint64_t));
    st->mem_bits_used = (uint64_t)fc.map.used_bits;
    if (!f->rgb || !f->n || !f->surf || !st->region_cycles) {
        rc = fmt(msg, msglen, "out of memory");
    } else {
        for (size_t i = 0; i < npix; i++) f->surf[i] = -1;
        rc = run_workers(&fc, w, n, sp, ns, st, msg, msglen);
    }
    free(sp);
    mshade_free(&fc.sh);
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
