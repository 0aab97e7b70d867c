/* The machine's frame against the reference renderer (render.h). */
#include "render/render.h"
#include "geom/camera.h"
#include "util/err.h"
#include "ref/ref.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Marks the pixels within one pixel of every degenerate point of every
 * surface (a collapsed edge maps to one point: corners and edge midpoints
 * find it). */
static void mark_degenerate(const scene *s, const camera_view *v, int w, int h, unsigned char *ex)
{
    static const double at[8][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0}, {0.5, 1}, {0, 0.5}, {1, 0.5}};
    for (int i = 0; i < s->nsurf; i++)
        for (int k = 0; k < 8; k++) {
            surface_pt sp;
            s->surf[i].eval(&s->surf[i], at[k][0], at[k][1], &sp);
            if (!sp.degenerate) continue;
            camera_pt c;
            camera_project(v, sp.p, &c);
            if (c.behind) continue;
            for (int y = (int)floor(c.y - 2); y <= (int)ceil(c.y + 2); y++)
                for (int x = (int)floor(c.x - 2); x <= (int)ceil(c.x + 2); x++)
                    if (x >= 0 && y >= 0 && x < w && y < h && fabs(x + 0.5 - c.x) <= 1.5 && fabs(y + 0.5 - c.y) <= 1.5)
                        ex[(size_t)y * w + x] |= 1;
        }
}

void render_ref_opts(const setup_opts *o, ref_opts *ro)
{
    ro->normals = o->mode == SETUP_LINEAR ? REF_LINEAR : o->mode == SETUP_FLAT ? REF_FLAT : REF_EXACT;
    ro->persp_uv = o->mode == SETUP_EXACT_PERSP;
}

int render_ref(const scene *s, const mesh *m, const setup_opts *o, int threads, ref_image *out)
{
    ref_opts ro = {.w = o->w, .h = o->h, .threads = threads};
    render_ref_opts(o, &ro);
    return ref_render_mesh(s, m, &ro, out);
}

int render_compare(const scene *s, const mesh *m, const setup_opts *o, const render_result *r,
                   render_cmp *out, const heatmap_scale *sc, unsigned char *diff)
{
    ref_image im;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    int rc = render_ref(s, m, o, 2, &im);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double t = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    if (rc) { memset(out, 0, sizeof *out); out->t_ref = t; return rc; }
    rc = render_compare_ref(s, o, &im, r, out, sc, diff);
    out->t_ref = t;
    ref_image_free(&im);
    return rc;
}

int render_compare_ref(const scene *s, const setup_opts *o, const ref_image *im, const render_result *r,
                       render_cmp *out, const heatmap_scale *sc, unsigned char *diff)
{
    memset(out, 0, sizeof *out);
    int w = o->w, h = o->h, rc = 0;
    size_t np = (size_t)w * h;
    float *rf = malloc(np * 7 * sizeof *rf), *mf = malloc(np * 7 * sizeof *mf);
    unsigned char *ex = calloc(np, 1);
    camera_view v;
    if (!rf || !mf || !ex || camera_setup(&v, &s->cam, w, h)) {
        rc = err_usage("render --ref: out of memory or bad camera");
        goto done;
    }
    for (size_t i = 0; i < np; i++) {
        for (int c = 0; c < 3; c++) {
            rf[7 * i + c] = (float)im->rgb[3 * i + c];
            rf[7 * i + 3 + c] = (float)im->n[3 * i + c];
            mf[7 * i + c] = r->f.rgb[3 * i + c] / 255.0f;
            mf[7 * i + 3 + c] = r->f.n[3 * i + c];
        }
        rf[7 * i + 6] = im->alpha[i];
        mf[7 * i + 6] = r->f.surf[i] >= 0;
        if (im->alpha[i] && r->f.surf[i] >= 0 && im->patch[i] != r->f.surf[i]) ex[i] |= 2;
    }
    mark_degenerate(s, &v, w, h, ex);
    compare_img a = {w, h, {{0}}}, b = {w, h, {{0}}};
    for (int c = 0; c < COMPARE_NCH; c++) {
        a.ch[c] = (compare_chan){mf + c, 7};
        b.ch[c] = (compare_chan){rf + c, 7};
    }
    for (size_t i = 0; i < np; i++) {
        int cov = im->alpha[i] || r->f.surf[i] >= 0;
        if (!cov) continue;
        if (ex[i] & 1) out->excl_degenerate++;
        else if (ex[i] & 2) out->excl_depth++;
    }
    if (compare_images(&a, &b, ex, &out->cs) || (diff && compare_diff_image(&a, &b, ex, sc, diff)))
        rc = err_usage("render --ref: comparison failed");
done:
    free(rf); free(mf); free(ex);
    return rc;
}
