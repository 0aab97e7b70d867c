#include "machine.h"
#include "cmd.h"
#include "mach_tri.h"
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
    mtri_map(c, &map, &z, n, &s);
    return pemem_layout(&map, msg, msglen);
}

/* A region's commands: words [start, end) of the stream, REGION first and
 * SHADE last; its TRIs' side-band images start at exact_at. */
typedef struct span { size_t start, end, exact_at; } span;

typedef struct job {
    mach_shared *s;
    const uint64_t *w;
    const span *sp;
    int nspan, first, step;    /* this worker's regions: first, first+step, ... */
    mach m;
    int err_region;            /* lowest region that failed, or -1 */
    char err[sizeof ((mach *)0)->msg];
} job;

static int fmt(char *msg, size_t n, const char *f, ...)
{
    va_list ap;
    va_start(ap, f);
    vsnprintf(msg, n, f, ap);
    va_end(ap);
    return -1;
}

/* One region, command by command. */
static int run_span(mach *m, const uint64_t *w, const span *sp)
{
    m->exact_at = sp->exact_at;
    for (size_t i = sp->start; i < sp->end;) {
        uint64_t h = w[i];
        unsigned nw = CMD_NWORDS(h);
        int rc = 0;
        switch (CMD_OP(h)) {
        case CMD_REGION: rc = mtri_region(m, w + i, CMD_ARG(h)); break;
        case CMD_TRI: rc = mtri_tri(m, w + i, nw, CMD_FLAGS(h), CMD_ARG(h)); break;
        case CMD_SHADE: mtri_shade(m); break;
        }
        if (rc) {
            char tmp[sizeof m->msg + 32];
            snprintf(tmp, sizeof tmp, "word %zu: %s", i, m->msg);
            snprintf(m->msg, sizeof m->msg, "%.500s", tmp);
            return -1;
        }
        i += 1 + nw;
    }
    return 0;
}

static void *worker(void *arg)
{
    job *j = arg;
    for (int r = j->first; r < j->nspan; r += j->step)
        if (run_span(&j->m, j->w, &j->sp[r])) {
            j->err_region = r;
            memcpy(j->err, j->m.msg, sizeof j->err);
            break;
        }
    return NULL;
}

static void add_stats(mach_stats *d, const mach_stats *s)
{
    for (int p = 0; p < MACH_NPHASE; p++) d->cycles[p] += s->cycles[p];
    d->total_cycles += s->total_cycles;
    d->regions += s->regions; d->tris += s->tris;
    d->pe_slots_tri += s->pe_slots_tri; d->pe_covered += s->pe_covered; d->pe_pass += s->pe_pass;
    d->pe_slots_shade += s->pe_slots_shade; d->pe_shaded += s->pe_shaded;
    d->overflow_edge += s->overflow_edge; d->overflow_depth += s->overflow_depth;
    d->overflow_normal += s->overflow_normal;
    d->store_depth.overflow += s->store_depth.overflow; d->store_depth.saturate += s->store_depth.saturate;
    d->store_normal.overflow += s->store_normal.overflow; d->store_normal.saturate += s->store_normal.saturate;
    d->shade_ctr.overflow += s->shade_ctr.overflow; d->shade_ctr.saturate += s->shade_ctr.saturate;
    d->zero_normals += s->zero_normals;
    d->busy_mul += s->busy_mul; d->busy_sqrt += s->busy_sqrt; d->busy_div += s->busy_div;
}

/* Walks the stream once: the header commands are applied, the regions are
 * listed (their TRIs are checked by the workers). */
static int scan(mach_shared *s, const uint64_t *w, size_t n, span **out, int *nspan, char *msg, size_t msglen)
{
    const mach_cfg *c = s->c;
    int framed = 0, ended = 0, cap = 0, ns = 0;
    span *sp = NULL, *cur = NULL;
    size_t i = 0, exact_at = 0;
    int rc = 0;
    while (!rc && i < n && !ended) {
        uint64_t h = w[i];
        unsigned op = CMD_OP(h), nw = CMD_NWORDS(h);
        const uint64_t *p = w + i;
        if (i + 1 + nw > n) { rc = fmt(msg, msglen, "word %zu: command runs past the end of the stream", i); break; }
        if (i == 0 && (op != CMD_STREAM || CMD_ARG(h) != CMD_VERSION || nw)) {
            rc = fmt(msg, msglen, "word 0: not a version %d STREAM command", CMD_VERSION);
            break;
        }
        if (i > 0 && !framed && op != CMD_FRAME) { rc = fmt(msg, msglen, "word %zu: FRAME must follow STREAM", i); break; }
        if (op != CMD_TRI && op != CMD_SHADE && cur) { rc = fmt(msg, msglen, "word %zu: region without SHADE", i); break; }
        switch (op) {
        case CMD_STREAM:
            if (i) rc = fmt(msg, msglen, "word %zu: a second STREAM", i);
            break;
        case CMD_FRAME: {
            if (framed || nw != 2 + CMD_LIGHT_WORDS) { rc = fmt(msg, msglen, "word %zu: bad FRAME", i); break; }
            framed = 1;
            int fw = (int)(uint32_t)p[1], fh = (int)(p[1] >> 32), rx = (int)(uint32_t)p[2], ry = (int)(p[2] >> 32);
            int R = c->region;
            if (fw < 1 || fh < 1 || rx != (fw + R - 1) / R || ry != (fh + R - 1) / R) {
                rc = fmt(msg, msglen, "word %zu: FRAME %dx%d with a %dx%d region grid does not match region %d", i,
                         fw, fh, rx, ry, R);
                break;
            }
            s->R = R; s->w = fw; s->h = fh; s->rx = rx; s->ry = ry;
            rc = mshade_frame(&s->sh, c, p + 3, msg, msglen);
            break;
        }
        case CMD_ENVMAP:
            rc = mshade_envmap(&s->sh, c, CMD_ARG(h), p + 1, nw, msg, msglen);
            break;
        case CMD_REGION:
            if (!s->sh.ready) { rc = fmt(msg, msglen, "word %zu: REGION before the lighting is loaded", i); break; }
            if (nw != 1) { rc = fmt(msg, msglen, "word %zu: bad REGION", i); break; }
            if (ns == cap) {
                cap = cap ? 2 * cap : 64;
                span *nsp = realloc(sp, sizeof *sp * (size_t)cap);
                if (!nsp) { rc = fmt(msg, msglen, "out of memory"); break; }
                sp = nsp;
            }
            cur = &sp[ns++];
            cur->start = i;
            cur->exact_at = exact_at;
            break;
        case CMD_TRI:
            if (!cur) { rc = fmt(msg, msglen, "word %zu: TRI outside a region", i); break; }
            exact_at += 12 + 3 * (size_t)((CMD_FLAGS(h) + 1) * (CMD_FLAGS(h) + 2) / 2);
            break;
        case CMD_SHADE:
            if (!cur || nw) { rc = fmt(msg, msglen, "word %zu: bad SHADE", i); break; }
            cur->end = i + 1;
            cur = NULL;
            break;
        case CMD_END:
            ended = 1;
            break;
        default:
            rc = fmt(msg, msglen, "word %zu: unknown opcode 0x%02x", i, op);
        }
        i += 1 + nw;
    }
    if (!rc && !ended) rc = fmt(msg, msglen, "stream has no END");
    if (!rc && i != n) rc = fmt(msg, msglen, "word %zu: data after END", i);
    if (!rc && s->exact && exact_at != s->exact->n)
        rc = fmt(msg, msglen, "monitor side band has %zu images, the stream needs %zu", s->exact->n, exact_at);
    if (rc) { free(sp); return -1; }
    *out = sp;
    *nspan = ns;
    return 0;
}

int mach_run(const mach_cfg *c, const uint64_t *w, size_t n, const mach_exact *exact, mach_frame *f,
             mach_stats *st, char *msg, size_t msglen)
{
    memset(f, 0, sizeof *f);
    memset(st, 0, sizeof *st);
    if (mach_check(c, msg, msglen)) return -1;
    mach_shared s;
    memset(&s, 0, sizeof s);
    s.c = c; s.f = f; s.exact = exact;
    mtri_map(c, &s.map, &s.fld_z, s.fld_n, &s.fld_surf);
    pemem_layout(&s.map, msg, msglen);
    span *sp = NULL;
    int ns = 0, rc = scan(&s, w, n, &sp, &ns, msg, msglen);
    if (rc) { mshade_free(&s.sh); return -1; }
    mshade_bind(&s.sh, &s.map);
    size_t npix = (size_t)s.w * s.h;
    f->w = s.w; f->h = s.h;
    f->rgb = calloc(npix, 3);
    f->n = calloc(npix * 3, sizeof(float));
    f->surf = malloc(npix * sizeof(int));
    st->nregion = s.rx * s.ry;
    st->region_cycles = calloc((size_t)st->nregion, sizeof(uint64_t));
    s.region_cycles = st->region_cycles;
    st->mem_bits_used = (uint64_t)s.map.used_bits;
    int nt = c->threads < 1 ? 1 : c->threads > ns ? (ns ? ns : 1) : c->threads;
    job *jobs = calloc((size_t)nt, sizeof *jobs);
    if (!f->rgb || !f->n || !f->surf || !st->region_cycles || !jobs) {
        rc = fmt(msg, msglen, "out of memory");
    } else {
        for (size_t i = 0; i < npix; i++) f->surf[i] = -1;
        pthread_t *th = calloc((size_t)nt, sizeof *th);
        int started = 0;
        for (int t = 0; t < nt && !rc; t++) {
            jobs[t] = (job){&s, w, sp, ns, t, nt, {0}, -1, ""};
            if (mtri_init(&jobs[t].m, &s)) { rc = fmt(msg, msglen, "%s", jobs[t].m.msg); break; }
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
            for (int t = 0; t < nt; t++) add_stats(st, &jobs[t].m.st);
        }
        for (int t = 0; t < started; t++) mtri_free(&jobs[t].m);
        free(th);
    }
    free(jobs);
    free(sp);
    mshade_free(&s.sh);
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
