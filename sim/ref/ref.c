#include "ref/ref.h"
#include "util/err.h"
#include "setup/raster.h"
#include "ref/envbox.h"
#include "ref/raycast.h"
#include "ref/shade.h"
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* A triangle ready for rasterization: the coverage expressions plus what
 * the depth test and the deferred shading need. */
typedef struct rtri {
    int64_t a[3], b[3], c[3];
    int64_t area2;
    int bias[3];
    int x0, y0, x1, y1;
    int v[3];        /* mesh vertex indices, in raster order */
    int id;          /* mesh triangle index */
    double dep[3];
} rtri;

typedef struct job {
    const scene *s;
    const mesh *m;
    const ref_opts *o;
    const shade_ctx *sh;
    const camera_view *cv;
    const camera_pt *cp;      /* per mesh vertex */
    const rtri *t;
    const int *bin_start;  /* CSR bins per strip */
    const int *bin;
    int *best;             /* per pixel: the winning drawn triangle, -1 */
    double tol;            /* REF_TRUE: Newton's tolerance, world units */
    int nstrips, nthreads, self, phase;
    ref_image *img;
    long frags, covered, true_flip, true_hit, true_added, true_fallback, true_iters;
    int true_iter_max;
} job;

static const char *const mode_names[REF_NMODES] = {"linear", "exact", "true", "flat"};

int ref_parse_mode(const char *s, ref_mode *m)
{
    if (!strcmp(s, "parametric")) s = "exact";
    for (int i = 0; i < REF_NMODES; i++)
        if (!strcmp(s, mode_names[i])) { *m = (ref_mode)i; return 0; }
    return -1;
}

const char *ref_mode_name(ref_mode m) { return (unsigned)m < REF_NMODES ? mode_names[m] : "?"; }

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void raster_strip(job *j, int strip, int *best)
{
    ref_image *img = j->img;
    int w = img->w, ys = strip * REF_STRIP, ye = ys + REF_STRIP;
    if (ye > img->h) ye = img->h;
    for (int k = j->bin_start[strip]; k < j->bin_start[strip + 1]; k++) {
        const rtri *t = &j->t[j->bin[k]];
        int y0 = t->y0 > ys ? t->y0 : ys, y1 = t->y1 < ye - 1 ? t->y1 : ye - 1;
        double inva = 1.0 / (double)t->area2;
        for (int Y = y0; Y <= y1; Y++) {
            int64_t e0 = t->a[0] * t->x0 + t->b[0] * Y + t->c[0];
            int64_t e1 = t->a[1] * t->x0 + t->b[1] * Y + t->c[1];
            int64_t e2 = t->a[2] * t->x0 + t->b[2] * Y + t->c[2];
            size_t row = (size_t)Y * w;
            for (int X = t->x0; X <= t->x1; X++, e0 += t->a[0], e1 += t->a[1], e2 += t->a[2]) {
                if ((e0 | e1 | e2) < 0) continue;
                size_t p = row + X;
                img->cover[p]++;
                j->frags++;
                /* Unbiased edge values are the barycentric numerators. */
                double z = ((double)(e0 + t->bias[0]) * t->dep[0] + (double)(e1 + t->bias[1]) * t->dep[1] +
                            (double)(e2 + t->bias[2]) * t->dep[2]) * inva;
                if (z < img->depth[p]) { img->depth[p] = z; best[p] = j->bin[k]; }
            }
        }
    }
}

static void normalize_or(double n[3], const double alt[3])
{
    double l = sqrt(dot3(n, n));
    if (l > 1e-300 && isfinite(l)) { n[0] /= l; n[1] /= l; n[2] /= l; }
    else { n[0] = alt[0]; n[1] = alt[1]; n[2] = alt[2]; }
}

static double clamp01(double x) { return !(x > 0) ? 0 : x > 1 ? 1 : x; }

/* The screen-affine barycentrics of t at pixel (X, Y) (extrapolated
 * outside it), for t's vertices in raster order. */
static void bary(const rtri *t, int X, int Y, double lam[3])
{
    for (int i = 0; i < 3; i++)
        lam[i] = (double)(t->a[i] * X + t->b[i] * Y + t->c[i] + t->bias[i]) / (double)t->area2;
}

/* (u,v) at the pixel: screen-affine, or perspective-correct with persp. */
static void interp_uv(const job *j, const rtri *t, const double lam[3], int persp, double uv[2])
{
    const mesh *m = j->m;
    double wsum = 0, us = 0, vs = 0;
    for (int i = 0; i < 3; i++) {
        double wi = persp ? lam[i] / j->cp[t->v[i]].z : lam[i];
        wsum += wi; us += wi * m->v[t->v[i]].uv[0]; vs += wi * m->v[t->v[i]].uv[1];
    }
    uv[0] = us / wsum; uv[1] = vs / wsum;
}

/* Everything a shaded pixel stores; N unit. */
static void store(job *j, size_t p, const double N[3], double u, double v, const surface *sf, int tri,
                  const surface_pt *sp)
{
    ref_image *img = j->img;
    if (j->o->curvature) {
        surface_pt q;
        if (!sp) { sf->eval(sf, u, v, &q); sp = &q; }
        img->ksign[p] = (signed char)surface_curv_sign(sp);
    }
    double rgb[3];
    shade_pixel(j->sh, N, rgb);
    for (int k = 0; k < 3; k++) {
        img->rgb[3 * p + k] = rgb[k];
        img->rgb8[3 * p + k] = shade_to8(rgb[k]);
        img->n[3 * p + k] = N[k];
    }
    img->uv[2 * p] = u; img->uv[2 * p + 1] = v;
    img->alpha[p] = 1;
    img->patch[p] = sf->id;
    img->tri[p] = tri;
}

static void shade_one(job *j, size_t p, int X, int Y, const rtri *t)
{
    const mesh *m = j->m;
    const mesh_vert *mv[3] = {&m->v[t->v[0]], &m->v[t->v[1]], &m->v[t->v[2]]};
    double lam[3], uv[2];
    bary(t, X, Y, lam);
    interp_uv(j, t, lam, j->o->persp_uv, uv);
    double u = clamp01(uv[0]), v = clamp01(uv[1]);
    const mesh_tri *mt = &m->t[t->id];
    const surface *sf = &j->s->surf[mt->surf];
    double N[3];
    surface_pt sp;
    int have_sp = 0;
    if (j->o->normals == REF_LINEAR) {
        int big = lam[1] > lam[0] ? 1 : 0;
        if (lam[2] > lam[big]) big = 2;
        for (int k = 0; k < 3; k++)
            N[k] = lam[0] * mv[0]->n[k] + lam[1] * mv[1]->n[k] + lam[2] * mv[2]->n[k];
        normalize_or(N, mv[big]->n);
    } else if (j->o->normals == REF_FLAT) {
        mesh_facet_normal(m, mt, N);
    } else {
        sf->eval(sf, u, v, &sp);
        have_sp = 1;
        surface_unit_normal(&sp, N);
    }
    store(j, p, N, u, v, sf, t->id, have_sp ? &sp : NULL);
}

/* REF_TRUE at pixel (X, Y): Newton from the winning triangle's (u,v)
 * and from the winners of the 8 neighbouring pixels that lie on other
 * surfaces (a seam's other patch, a rim in front of another, the surface
 * just past the tessellation's silhouette); the nearest hit in front of
 * the near plane is shaded.  No hit: a covered pixel keeps the
 * tessellation's exact shading (a counted fallback), an uncovered one
 * stays background. */
static void true_pixel(job *j, size_t p, int X, int Y)
{
    const ref_image *img = j->img;
    int w = img->w, h = img->h, cand[9], nc = 0, own = j->best[p];
    if (own >= 0) cand[nc++] = own;
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
            int x = X + dx, y = Y + dy;
            if ((!dx && !dy) || x < 0 || y < 0 || x >= w || y >= h) continue;
            int b = j->best[(size_t)y * w + x], dup = 0;
            if (b < 0) continue;
            for (int k = 0; k < nc; k++) dup |= j->m->t[j->t[cand[k]].id].surf == j->m->t[j->t[b].id].surf;
            if (!dup) cand[nc++] = b;
        }
    if (!nc) return;
    const camera_view *cv = j->cv;
    double o[3], d[3], zbest = INFINITY, N[3], uvb[2] = {0, 0};
    camera_ray(cv, X + 0.5, Y + 0.5, o, d);
    int won = -1;
    surface_pt spb;
    for (int k = 0; k < nc; k++) {
        const rtri *t = &j->t[cand[k]];
        const mesh_tri *mt = &j->m->t[t->id];
        const surface *sf = &j->s->surf[mt->surf];
        double lam[3], uv[2], fn[3];
        bary(t, X, Y, lam);
        interp_uv(j, t, lam, !cv->ortho, uv); /* where the ray meets the facet's plane */
        raycast_hit hit;
        int r = raycast_newton(sf, o, d, uv[0], uv[1], j->tol, &hit);
        j->true_iters += hit.iters;
        if (hit.iters > j->true_iter_max) j->true_iter_max = hit.iters;
        if (r != RAYCAST_HIT) continue;
        surface_pt sp;
        sf->eval(sf, hit.u, hit.v, &sp);
        double q[3] = {sp.p[0] - cv->eye[0], sp.p[1] - cv->eye[1], sp.p[2] - cv->eye[2]};
        double z = dot3(q, cv->f);
        if (!(z >= cv->zn) || !(z < zbest)) continue;
        /* a root on the sheet the facet stands for faces the ray the same
         * way; near a silhouette Newton can reach the other sheet's */
        mesh_facet_normal(j->m, mt, fn);
        if (dot3(fn, d) * dot3(sp.n, d) < 0) { j->true_flip++; continue; }
        zbest = z; won = k; spb = sp;
        uvb[0] = hit.u; uvb[1] = hit.v;
    }
    if (won >= 0) {
        const rtri *t = &j->t[cand[won]];
        const surface *sf = &j->s->surf[j->m->t[t->id].surf];
        surface_unit_normal(&spb, N);
        store(j, p, N, uvb[0], uvb[1], sf, t->id, &spb);
        j->img->depth[p] = cv->ortho ? zbest : 1.0 - cv->zn / zbest;
        j->img->hit[p] = own >= 0 ? REF_HIT_NEWTON : REF_HIT_ADDED;
        if (own >= 0) j->true_hit++;
        else j->true_added++;
        return;
    }
    if (own < 0) return;
    shade_one(j, p, X, Y, &j->t[own]);
    j->img->hit[p] = REF_HIT_FALLBACK;
    j->true_fallback++;
}

/* Phase 0 rasterizes every strip of this thread; phase 1 shades them
 * (REF_TRUE reads the winners of neighbouring rows, so shading waits for
 * every strip's rasterization). */
static void *run(void *arg)
{
    job *j = arg;
    ref_image *img = j->img;
    int w = img->w;
    for (int strip = j->self; strip < j->nstrips; strip += j->nthreads) {
        if (j->phase == 0) { raster_strip(j, strip, j->best); continue; }
        int ys = strip * REF_STRIP, ye = ys + REF_STRIP < img->h ? ys + REF_STRIP : img->h;
        for (int Y = ys; Y < ye; Y++)
            for (int X = 0; X < w; X++) {
                size_t p = (size_t)Y * w + X;
                if (img->cover[p]) j->covered++;
                int b = j->best[p];
                if (j->o->normals == REF_TRUE) true_pixel(j, p, X, Y);
                else if (b >= 0) shade_one(j, p, X, Y, &j->t[b]);
            }
    }
    return NULL;
}

/* The environment's box over the image wherever a wall is nearer than
 * the surface (there the pixel becomes background: no surface). */
static void draw_box(const shade_ctx *sh, const camera_view *cv, double S, ref_image *img)
{
    int open = envbox_open_face(cv->eye);
    for (int Y = 0; Y < img->h; Y++)
        for (int X = 0; X < img->w; X++) {
            size_t p = (size_t)Y * img->w + X;
            double o[3], d[3], t, rgb[3];
            camera_ray(cv, X + 0.5, Y + 0.5, o, d);
            if (envbox_hit(sh, S, open, o, d, &t, rgb)) continue;
            double q[3] = {o[0] + t * d[0] - cv->eye[0], o[1] + t * d[1] - cv->eye[1], o[2] + t * d[2] - cv->eye[2]};
            double z = dot3(q, cv->f), zs = cv->ortho ? img->depth[p] : cv->zn / (1 - img->depth[p]);
            if (img->alpha[p] && !(z < zs)) continue;
            img->alpha[p] = 0;
            img->patch[p] = img->tri[p] = -1;
            for (int k = 0; k < 3; k++) {
                img->rgb[3 * p + k] = clamp01(rgb[k]);
                img->rgb8[3 * p + k] = shade_to8(rgb[k]);
                img->n[3 * p + k] = 0;
            }
        }
}

void ref_image_channels(const ref_image *img, float *px)
{
    for (size_t i = 0; i < (size_t)img->w * img->h; i++) {
        for (int c = 0; c < 3; c++) {
            px[7 * i + c] = (float)img->rgb[3 * i + c];
            px[7 * i + 3 + c] = (float)img->n[3 * i + c];
        }
        px[7 * i + 6] = img->alpha[i];
    }
}

void ref_image_free(ref_image *img)
{
    free(img->rgb); free(img->rgb8); free(img->alpha); free(img->n); free(img->uv);
    free(img->patch); free(img->tri); free(img->depth); free(img->cover); free(img->ksign); free(img->hit);
    memset(img, 0, sizeof *img);
}

static int alloc_image(ref_image *img, int w, int h, int curv, int hit)
{
    size_t n = (size_t)w * h;
    memset(img, 0, sizeof *img);
    img->w = w; img->h = h;
    img->rgb = malloc(3 * n * sizeof *img->rgb);
    img->rgb8 = malloc(3 * n);
    img->alpha = calloc(n, 1);
    img->n = calloc(3 * n, sizeof *img->n);
    img->uv = calloc(2 * n, sizeof *img->uv);
    img->patch = malloc(n * sizeof *img->patch);
    img->tri = malloc(n * sizeof *img->tri);
    img->depth = malloc(n * sizeof *img->depth);
    img->cover = calloc(n, sizeof *img->cover);
    img->ksign = curv ? calloc(n, 1) : NULL;
    img->hit = hit ? calloc(n, 1) : NULL;
    if (!img->rgb || !img->rgb8 || !img->alpha || !img->n || !img->uv || !img->patch || !img->tri ||
        !img->depth || !img->cover || (curv && !img->ksign) || (hit && !img->hit)) {
        ref_image_free(img);
        return -1;
    }
    for (size_t p = 0; p < n; p++) { img->patch[p] = -1; img->tri[p] = -1; img->depth[p] = INFINITY; }
    return 0;
}

static int nomem(void) { return err_usage("reference renderer: out of memory"); }

int ref_render_mesh(const scene *s, const mesh *m, const ref_opts *o, ref_image *img)
{
    memset(img, 0, sizeof *img);
    if (o->w < 1 || o->h < 1 || o->w > RASTER_MAX_DIM || o->h > RASTER_MAX_DIM)
        return err_usage("reference renderer: image size %dx%d out of range", o->w, o->h);
    if (o->threads < 1 || o->threads > REF_MAX_THREADS)
        return err_usage("reference renderer: %d threads out of range 1..%d", o->threads, REF_MAX_THREADS);
    camera_view cv;
    int rc = camera_setup(&cv, &s->cam, o->w, o->h);
    if (rc) return rc;
    shade_ctx sh;
    if ((rc = shade_init(&sh, s, cv.V))) return rc;

    camera_pt *cp = malloc((m->nv > 0 ? m->nv : 1) * sizeof *cp);
    rtri *t = malloc((m->nt > 0 ? m->nt : 1) * sizeof *t);
    int nstrips = (o->h + REF_STRIP - 1) / REF_STRIP;
    int *bin_start = calloc(nstrips + 1, sizeof *bin_start);
    int *bin = NULL;
    size_t np = (size_t)o->w * o->h;
    int *best = malloc(np * sizeof *best);
    if (!cp || !t || !bin_start || !best || alloc_image(img, o->w, o->h, o->curvature, o->normals == REF_TRUE))
        goto oom;
    for (size_t p = 0; p < np; p++) best[p] = -1;
    for (int i = 0; i < m->nv; i++) camera_project(&cv, m->v[i].p, &cp[i]);
    /* Newton's tolerance: REF_TRUE_TOL of the mesh's bounding-box diagonal */
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY}, diag = 0;
    for (int i = 0; i < m->nv; i++)
        for (int c = 0; c < 3; c++) {
            lo[c] = fmin(lo[c], m->v[i].p[c]);
            hi[c] = fmax(hi[c], m->v[i].p[c]);
        }
    for (int c = 0; c < 3 && m->nv; c++) diag += (hi[c] - lo[c]) * (hi[c] - lo[c]);
    double tol = REF_TRUE_TOL * (diag > 0 ? sqrt(diag) : 1);

    ref_stats st = {0};
    st.tris = m->nt;
    int nd = 0;
    for (int i = 0; i < m->nt; i++) {
        const int *vi = m->t[i].v;
        if (cp[vi[0]].behind || cp[vi[1]].behind || cp[vi[2]].behind) { st.culled_near++; continue; }
        double xy[3][2];
        for (int k = 0; k < 3; k++) { xy[k][0] = cp[vi[k]].x; xy[k][1] = cp[vi[k]].y; }
        raster_tri r;
        int q = raster_setup(xy, o->w, o->h, &r);
        if (q == RASTER_RANGE) { st.culled_range++; continue; }
        if (q == RASTER_EMPTY) { st.empty++; continue; }
        rtri *d = &t[nd++];
        memcpy(d->a, r.a, sizeof d->a); memcpy(d->b, r.b, sizeof d->b); memcpy(d->c, r.c, sizeof d->c);
        memcpy(d->bias, r.bias, sizeof d->bias);
        d->area2 = r.area2;
        d->x0 = r.x0; d->y0 = r.y0; d->x1 = r.x1; d->y1 = r.y1;
        for (int k = 0; k < 3; k++) { d->v[k] = vi[r.vi[k]]; d->dep[k] = cp[d->v[k]].depth; }
        d->id = i;
    }
    st.drawn = nd;
    /* Bins in CSR form; filling in triangle order keeps mesh order. */
    for (int i = 0; i < nd; i++)
        for (int b = t[i].y0 / REF_STRIP; b <= t[i].y1 / REF_STRIP; b++) bin_start[b + 1]++;
    for (int b = 0; b < nstrips; b++) bin_start[b + 1] += bin_start[b];
    bin = malloc((bin_start[nstrips] > 0 ? bin_start[nstrips] : 1) * sizeof *bin);
    int *fill = malloc(nstrips * sizeof *fill);
    if (!bin || !fill) { free(fill); goto oom; }
    memcpy(fill, bin_start, nstrips * sizeof *fill);
    for (int i = 0; i < nd; i++)
        for (int b = t[i].y0 / REF_STRIP; b <= t[i].y1 / REF_STRIP; b++) bin[fill[b]++] = i;
    free(fill);

    int nth = o->threads < nstrips ? o->threads : nstrips;
    job jobs[REF_MAX_THREADS];
    pthread_t th[REF_MAX_THREADS];
    for (int k = 0; k < nth; k++) {
        jobs[k] = (job){.s = s, .m = m, .o = o, .sh = &sh, .cv = &cv, .cp = cp, .t = t, .bin_start = bin_start,
                        .bin = bin, .best = best, .tol = tol, .nstrips = nstrips, .nthreads = nth, .self = k,
                        .img = img};
    }
    for (int phase = 0; phase < 2; phase++) {
        for (int k = 0; k < nth; k++) jobs[k].phase = phase;
        int started = 1;
        for (int k = 1; k < nth; k++) {
            if (pthread_create(&th[k], NULL, run, &jobs[k])) break;
            started++;
        }
        /* Strips of threads that failed to start run here, so the image is
         * the same whatever the system allows. */
        for (int k = started; k < nth; k++) run(&jobs[k]);
        run(&jobs[0]);
        for (int k = 1; k < started; k++) pthread_join(th[k], NULL);
    }
    for (int k = 0; k < nth; k++) {
        st.frags += jobs[k].frags; st.covered += jobs[k].covered;
        st.true_hit += jobs[k].true_hit; st.true_added += jobs[k].true_added;
        st.true_fallback += jobs[k].true_fallback; st.true_flip += jobs[k].true_flip; st.true_iters += jobs[k].true_iters;
        if (jobs[k].true_iter_max > st.true_iter_max) st.true_iter_max = jobs[k].true_iter_max;
    }
    img->st = st;
    memcpy(img->view, cv.V, sizeof img->view);

    /* Background. */
    for (size_t p = 0; p < np; p++) {
        if (img->alpha[p]) continue;
        for (int k = 0; k < 3; k++) {
            img->rgb[3 * p + k] = clamp01(s->background[k]);
            img->rgb8[3 * p + k] = shade_to8(s->background[k]);
        }
    }
    if (o->box > 0) draw_box(&sh, &cv, o->box, img);
    free(cp); free(t); free(bin_start); free(bin); free(best);
    shade_free(&sh);
    return 0;
oom:
    free(cp); free(t); free(bin_start); free(bin); free(best);
    shade_free(&sh);
    ref_image_free(img);
    return nomem();
}

int ref_render(const scene *s, int tess, const ref_opts *o, ref_image *out)
{
    memset(out, 0, sizeof *out);
    int g = tess;
    if (o->normals == REF_TRUE) g = o->true_tess > 0 ? o->true_tess : REF_TRUE_TESS;
    mesh m;
    memset(&m, 0, sizeof m);
    int rc = mesh_tessellate(s, g, &m);
    if (rc) return rc;
    rc = ref_render_mesh(s, &m, o, out);
    mesh_free(&m);
    return rc;
}

long ref_normal_error(const ref_image *a, const ref_image *b, double *mean, double *max)
{
    if (a->w != b->w || a->h != b->h) return -1;
    size_t np = (size_t)a->w * a->h;
    long n = 0;
    double sum = 0, mx = 0;
    for (size_t p = 0; p < np; p++) {
        if (!a->alpha[p] || !b->alpha[p]) continue;
        const double *x = &a->n[3 * p], *y = &b->n[3 * p];
        double c[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
        double ang = atan2(sqrt(dot3(c, c)), dot3(x, y)) * (180.0 / M_PI);
        sum += ang;
        if (ang > mx) mx = ang;
        n++;
    }
    *mean = n ? sum / n : 0;
    *max = mx;
    return n;
}
