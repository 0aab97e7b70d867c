#include "ref/shade.h"
#include "util/err.h"
#include "report/image.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static int unit3(const double a[3], double o[3])
{
    double l = sqrt(dot3(a, a));
    if (!(l > 1e-12) || !isfinite(l)) return -1;
    o[0] = a[0] / l; o[1] = a[1] / l; o[2] = a[2] / l;
    return 0;
}

int shade_init(shade_ctx *c, const scene *s, const double V[3])
{
    memset(c, 0, sizeof *c);
    if (unit3(s->light.dir, c->L)) return err_usage("scene %s: light direction is zero", s->name);
    if (unit3(V, c->V)) return err_usage("scene %s: view direction is zero", s->name);
    double h[3] = {c->L[0] + c->V[0], c->L[1] + c->V[1], c->L[2] + c->V[2]};
    if (unit3(h, c->H))
        return err_usage("scene %s: light points straight away from the viewer (L = -V)", s->name);
    for (int k = 0; k < 3; k++) {
        c->amb[k] = s->ambient[k] * s->mat.ambient[k];
        c->light[k] = s->light.color[k];
        c->kd[k] = s->mat.diffuse[k];
        c->ks[k] = s->mat.specular[k];
        c->kr[k] = s->mat.reflect[k];
    }
    c->shininess = s->mat.shininess;
    c->env_on = s->env.enabled;
    for (int f = 0; f < 6; f++) {
        memcpy(c->face[f], s->env.face[f], sizeof c->face[f]);
        if (!c->env_on || !s->env.image[f]) continue;
        if (image_read_rgb_float(s->env.image[f], &c->iw[f], &c->ih[f], &c->img[f])) {
            c->img[f] = NULL;
            shade_free(c);
            return PN_EXIT_USAGE;
        }
    }
    return 0;
}

void shade_free(shade_ctx *c)
{
    for (int f = 0; f < 6; f++) { free(c->img[f]); c->img[f] = NULL; }
}

int shade_cube(const double R[3], double *s, double *t)
{
    double ax = fabs(R[0]), ay = fabs(R[1]), az = fabs(R[2]);
    int axis = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
    int face = 2 * axis + (R[axis] < 0);
    double ma = fabs(R[axis]), sc, tc;
    switch (face) {
    case 0:  sc = -R[2]; tc = -R[1]; break;
    case 1:  sc = R[2];  tc = -R[1]; break;
    case 2:  sc = R[0];  tc = R[2];  break;
    case 3:  sc = R[0];  tc = -R[2]; break;
    case 4:  sc = R[0];  tc = -R[1]; break;
    default: sc = -R[0]; tc = -R[1]; break;
    }
    *s = 0.5 * (sc / ma + 1.0);
    *t = 0.5 * (tc / ma + 1.0);
    return face;
}

void shade_cube_dir(int face, double s, double t, double R[3])
{
    double a = s * 2 - 1, b = t * 2 - 1; /* sc/ma, tc/ma */
    switch (face) {
    case 0: R[0] = 1; R[1] = -b; R[2] = -a; break;
    case 1: R[0] = -1; R[1] = -b; R[2] = a; break;
    case 2: R[0] = a; R[1] = 1; R[2] = b; break;
    case 3: R[0] = a; R[1] = -1; R[2] = -b; break;
    case 4: R[0] = a; R[1] = -b; R[2] = 1; break;
    default: R[0] = -a; R[1] = -b; R[2] = -1; break;
    }
}

static void env_face(const shade_ctx *c, int f, double s, double t, double rgb[3])
{
    if (!c->img[f]) { memcpy(rgb, c->face[f], 3 * sizeof(double)); return; }
    int w = c->iw[f], h = c->ih[f];
    int col = (int)floor(s * w), row = (int)floor(t * h);
    if (col > w - 1) col = w - 1;
    if (row > h - 1) row = h - 1;
    if (col < 0) col = 0; /* s,t >= 0 already; guards rounding only */
    if (row < 0) row = 0;
    const float *p = c->img[f] + 3 * ((size_t)row * w + col);
    rgb[0] = p[0]; rgb[1] = p[1]; rgb[2] = p[2];
}

void shade_env(const shade_ctx *c, const double R[3], double rgb[3])
{
    if (!c->env_on) { rgb[0] = rgb[1] = rgb[2] = 0; return; }
    double s, t;
    int f = shade_cube(R, &s, &t);
    env_face(c, f, s, t, rgb);
}

static double clamp01(double x)
{
    return !(x > 0) ? 0 : x > 1 ? 1 : x; /* NaN gives 0, never UB in to8 */
}

void shade_eval(const shade_ctx *c, const double N[3], shade_terms *o)
{
    o->nl = dot3(N, c->L);
    o->diff = o->nl > 0 ? o->nl : 0;
    o->nh = dot3(N, c->H);
    o->spec = o->nh > 0 ? pow(o->nh, c->shininess) : 0;
    o->nv = dot3(N, c->V);
    for (int k = 0; k < 3; k++) o->R[k] = 2 * o->nv * N[k] - c->V[k];
    if (c->env_on) {
        o->face = shade_cube(o->R, &o->s, &o->t);
        env_face(c, o->face, o->s, o->t, o->env);
    } else {
        o->face = -1; o->s = o->t = 0;
        o->env[0] = o->env[1] = o->env[2] = 0;
    }
    for (int k = 0; k < 3; k++) {
        double v = c->amb[k] + c->light[k] * (c->kd[k] * o->diff + c->ks[k] * o->spec) +
                   c->kr[k] * o->env[k];
        o->rgb[k] = clamp01(v);
    }
}

void shade_pixel(const shade_ctx *c, const double N[3], double rgb[3])
{
    shade_terms t;
    shade_eval(c, N, &t);
    rgb[0] = t.rgb[0]; rgb[1] = t.rgb[1]; rgb[2] = t.rgb[2];
}

unsigned char shade_to8(double c)
{
    c = clamp01(c);
    return (unsigned char)floor(255.0 * c + 0.5);
}
