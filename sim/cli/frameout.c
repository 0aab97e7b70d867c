/* frameout.c — the frame commands' outputs and summary. */
#include "cli/frameout.h"
#include "report/image.h"
#include "util/err.h"
#include "util/version.h"
#include <stdio.h>
#include <stdlib.h>

int frameout_claim(frameout *o)
{
    if (o->path[FO_STATS]) {
        snprintf(o->json, sizeof o->json, "%s.json", o->path[FO_STATS]);
        o->path[FO_JSON] = o->json;
    }
    for (int k = 0; k < FO_N; k++)
        if (o->path[k] && !(o->tmp[k] = outset_add(&o->os, o->path[k]))) return outset_finish(&o->os, PN_EXIT_USAGE);
    return 0;
}

static float *exr_pixels(const render_result *r)
{
    size_t np = (size_t)r->f.w * r->f.h;
    float *px = malloc(np * 8 * sizeof *px);
    if (!px) return NULL;
    for (size_t p = 0; p < np; p++) {
        float *o = px + 8 * p;
        for (int c = 0; c < 3; c++) { o[c] = r->f.rgb[3 * p + c] / 255.0f; o[4 + c] = r->f.n[3 * p + c]; }
        o[3] = r->f.surf[p] >= 0;
        o[7] = (float)r->f.surf[p];
    }
    return px;
}

int frameout_images(const frameout *o, const render_result *r, const image_meta *meta)
{
    if (image_write_png8_meta(o->tmp[FO_PNG], r->f.w, r->f.h, r->f.rgb, meta)) return PN_EXIT_USAGE;
    if (!o->tmp[FO_EXR]) return 0;
    static const char *names[] = {"R", "G", "B", "A", "N.X", "N.Y", "N.Z", "patch"};
    float *px = exr_pixels(r);
    int rc = !px ? err_usage("out of memory") : image_write_exr_meta(o->tmp[FO_EXR], r->f.w, r->f.h, 8, names, px, meta);
    free(px);
    return rc ? PN_EXIT_USAGE : 0;
}

void frameout_summary(const render_result *r, const pn_config *cfg, const char *mode)
{
    const mach_stats *m = &r->ms;
    double secs = (double)m->total_cycles / (cfg->clock_mhz * 1e6);
    long drawn = r->ss.tris - r->ss.culled_near - r->ss.culled_range - r->ss.empty;
    printf("render: %s normals (degree %d), %ld triangles drawn, %llu TRI commands in %llu region%s\n", mode,
           r->ss.normal_degree, drawn, (unsigned long long)m->tris, (unsigned long long)m->regions,
           m->regions == 1 ? "" : "s");
    printf("render: %llu cycles: coverage %llu, depth %llu, normals %llu, renorm %llu, lighting %llu, fb %llu\n",
           (unsigned long long)m->total_cycles, (unsigned long long)m->cycles[MACH_PH_COVERAGE],
           (unsigned long long)m->cycles[MACH_PH_DEPTH], (unsigned long long)m->cycles[MACH_PH_NORMALS],
           (unsigned long long)m->cycles[MACH_PH_RENORM], (unsigned long long)m->cycles[MACH_PH_LIGHTING],
           (unsigned long long)m->cycles[MACH_PH_FBWRITE]);
    printf("render: at %g MHz: %.3f ms/frame, %.1f frames/s, %.0f triangles/s\n", cfg->clock_mhz, secs * 1e3,
           secs > 0 ? 1 / secs : 0, secs > 0 ? drawn / secs : 0);
    printf("render: overflow: evaluator %llu edge, %llu depth, %llu normal; stores %llu depth, %llu normal; "
           "shading %llu; zero normals %llu\n",
           (unsigned long long)m->overflow_edge, (unsigned long long)m->overflow_depth,
           (unsigned long long)m->overflow_normal, (unsigned long long)m->store_depth.overflow,
           (unsigned long long)m->store_normal.overflow, (unsigned long long)m->shade_ctr.overflow,
           (unsigned long long)m->zero_normals);
    printf("render: wall time: setup %.3f s, machine %.3f s\n", r->t_setup, r->t_machine);
}

void frameout_stats(stats *st, const render_result *r, const pn_config *cfg, const setup_opts *so,
                    const render_id *id, const render_cmp *cmp, const char *cmdline)
{
    stats_text(st, "version", PNSIM_VERSION, "pnsim version");
    st->command = cmdline; /* JSON only: stats.txt stays comparable between runs */
    render_stats_id(st, id, so);
    render_stats(r, cfg, so, st);
    if (cmp) render_stats_cmp(st, cmp);
    render_stats_regions(r, st);
}

void frameout_wrote(const frameout *o)
{
    for (int k = 0; k < FO_N; k++)
        if (o->path[k] && k != FO_JSON) {
            if (k == FO_STATS) printf("wrote %s and %s\n", o->path[k], o->json);
            else printf("wrote %s\n", o->path[k]);
        }
}
