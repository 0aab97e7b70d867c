#include "geom/camera.h"
#include "util/err.h"
#include <math.h>
#include <string.h>

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double o[3])
{
    double t0 = a[1] * b[2] - a[2] * b[1];
    double t1 = a[2] * b[0] - a[0] * b[2];
    double t2 = a[0] * b[1] - a[1] * b[0];
    o[0] = t0; o[1] = t1; o[2] = t2;
}

static double norm3(double a[3])
{
    double l = sqrt(dot3(a, a));
    if (l > 0) { a[0] /= l; a[1] /= l; a[2] /= l; }
    return l;
}

int camera_setup(camera_view *v, const camera *c, int w, int h)
{
    if (w < 1 || h < 1) return err_usage("camera: image size %dx%d is empty", w, h);
    v->ortho = c->ortho;
    v->w = w; v->h = h;
    double f[3] = {c->at[0] - c->eye[0], c->at[1] - c->eye[1], c->at[2] - c->eye[2]};
    double dist = norm3(f);
    if (!(dist > 0) || !isfinite(dist)) return err_usage("camera: eye and target coincide");
    double r[3];
    cross3(f, c->up, r);
    /* A nearly parallel up vector would give a meaningless roll. */
    double ul = sqrt(dot3(c->up, c->up));
    if (!(norm3(r) > 1e-9 * ul)) return err_usage("camera: up vector is parallel to the view direction");
    double d[3];
    cross3(f, r, d);
    norm3(d);
    for (int i = 0; i < 3; i++) {
        v->eye[i] = c->eye[i]; v->f[i] = f[i]; v->r[i] = r[i]; v->d[i] = d[i];
        v->V[i] = -f[i];
    }
    v->zn = CAM_NEAR_FRAC * dist;
    v->k = 0; v->s = 0;
    if (c->ortho) {
        if (!(c->ortho_h > 0) || !isfinite(c->ortho_h))
            return err_usage("camera: orthographic height %g is not positive", c->ortho_h);
        v->s = h / c->ortho_h;
    } else {
        if (!(c->fovy_deg > 0 && c->fovy_deg < 180))
            return err_usage("camera: field of view %g is not in (0,180) degrees", c->fovy_deg);
        v->k = 0.5 * h / tan(0.5 * c->fovy_deg * (M_PI / 180.0));
    }
    return 0;
}

void camera_project(const camera_view *v, const double p[3], camera_pt *o)
{
    double q[3] = {p[0] - v->eye[0], p[1] - v->eye[1], p[2] - v->eye[2]};
    double z = dot3(q, v->f), qr = dot3(q, v->r), qd = dot3(q, v->d);
    o->z = z;
    o->behind = !(z >= v->zn);
    if (v->ortho) {
        o->x = 0.5 * v->w + v->s * qr;
        o->y = 0.5 * v->h + v->s * qd;
        o->depth = z;
    } else if (!o->behind) {
        o->x = 0.5 * v->w + v->k * qr / z;
        o->y = 0.5 * v->h + v->k * qd / z;
        o->depth = 1.0 - v->zn / z;
    } else {
        o->x = o->y = 0; /* never rasterized */
        o->depth = 0;
    }
}

void camera_ray(const camera_view *v, double x, double y, double o[3], double dir[3])
{
    double sc = v->ortho ? v->s : v->k, a = (x - 0.5 * v->w) / sc, b = (y - 0.5 * v->h) / sc;
    for (int i = 0; i < 3; i++) {
        if (v->ortho) { o[i] = v->eye[i] + a * v->r[i] + b * v->d[i]; dir[i] = v->f[i]; }
        else { o[i] = v->eye[i]; dir[i] = v->f[i] + a * v->r[i] + b * v->d[i]; }
    }
    norm3(dir);
}

void camera_orbit(camera *c, const double at[3], double az, double el, double dist, double fovy)
{
    double a = az * M_PI / 180, e = el * M_PI / 180;
    memset(c, 0, sizeof *c);
    memcpy(c->at, at, sizeof c->at);
    c->eye[0] = at[0] + dist * cos(e) * cos(a);
    c->eye[1] = at[1] + dist * cos(e) * sin(a);
    c->eye[2] = at[2] + dist * sin(e);
    if (fabs(cos(e)) < 1e-6) {
        c->up[0] = -sin(e) * cos(a);
        c->up[1] = -sin(e) * sin(a);
        c->up[2] = cos(e);
    } else {
        c->up[2] = 1;
    }
    c->fovy_deg = fovy;
    c->ortho_h = 2 * dist * tan(fovy * M_PI / 360);
}

int camera_fit(camera *c, const double t[3], const double (*p)[3], long n, int w, int h, double fill)
{
    double u[3] = {c->eye[0] - c->at[0], c->eye[1] - c->at[1], c->eye[2] - c->at[2]};
    if (!(norm3(u) > 0)) return err_usage("camera: eye and target coincide");
    double f[3] = {-u[0], -u[1], -u[2]}, r[3], d[3];
    cross3(f, c->up, r);
    if (!(norm3(r) > 1e-9 * sqrt(dot3(c->up, c->up))))
        return err_usage("camera: up vector is parallel to the view direction");
    cross3(f, r, d);
    norm3(d);
    double hx = fill * w / 2, hy = fill * h / 2, k = c->ortho ? 0 : 0.5 * h / tan(0.5 * c->fovy_deg * (M_PI / 180.0));
    double D = 0, oh = 0, rad = 0;
    for (long i = 0; i < n; i++) {
        double q[3] = {p[i][0] - t[0], p[i][1] - t[1], p[i][2] - t[2]};
        double a = fabs(dot3(q, r)), b = fabs(dot3(q, d)), z = dot3(q, f);
        rad = fmax(rad, sqrt(dot3(q, q)));
        D = fmax(D, fmax(fmax(k * a / hx - z, k * b / hy - z), -z / (1 - CAM_NEAR_FRAC)));
        oh = fmax(oh, fmax(h * a / hx, h * b / hy));
    }
    if (!(rad > 0)) D = oh = rad = 1;
    if (c->ortho) {
        c->ortho_h = oh;
        D = 2 * rad;
    } else {
        c->ortho_h = 2 * D * tan(c->fovy_deg * M_PI / 360);
    }
    for (int i = 0; i < 3; i++) { c->at[i] = t[i]; c->eye[i] = t[i] + D * u[i]; }
    return 0;
}

void camera_rel_dir(const camera_view *v, double az, double el, double out[3])
{
    double a = az * M_PI / 180, e = el * M_PI / 180;
    for (int i = 0; i < 3; i++) out[i] = cos(e) * (cos(a) * v->V[i] + sin(a) * v->r[i]) - sin(e) * v->d[i];
}
