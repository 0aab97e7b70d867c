/* curve.c — Figures 1 and 2's curve and its data files (curve.h). */
#include "paper/curve.h"
#include "util/outset.h"
#include "util/err.h"
#include <math.h>
#include <stdio.h>

double curve_f(double x) { return 0.6 * x + x * x * x / 12; }

void curve_normal(double x, double n[2])
{
    double d = 0.6 + x * x / 4, l = sqrt(1 + d * d);
    n[0] = -d / l;
    n[1] = 1 / l;
}

double curve_vertex(int i) { return i < CURVE_NVERT - 1 ? CURVE_X0 + i : CURVE_X1; }

void curve_linear_normal(double x, double n[2])
{
    int i = 0;
    while (i < CURVE_NVERT - 2 && x > curve_vertex(i + 1)) i++;
    double x0 = curve_vertex(i), x1 = curve_vertex(i + 1), t = (x - x0) / (x1 - x0), a[2], b[2];
    curve_normal(x0, a);
    curve_normal(x1, b);
    n[0] = a[0] + t * (b[0] - a[0]);
    n[1] = a[1] + t * (b[1] - a[1]);
    double l = sqrt(n[0] * n[0] + n[1] * n[1]);
    n[0] /= l;
    n[1] /= l;
}

double curve_event_a(void) { return 0; }

double curve_event_b(void)
{
    double best = -1, at = 0, n[2];
    for (int i = 0; i < CURVE_NVERT; i++) {
        curve_normal(curve_vertex(i), n);
        if (n[1] > best) { best = n[1]; at = curve_vertex(i); }
    }
    return at;
}

int curve_write(const char *dir, int samples)
{
    static const char *const names[5] = {"curve.dat", "gauss.dat", "poly.dat", "fig2.dat", "events.dat"};
    char path[5][AFILE_PATH_MAX];
    outset os = {0};
    struct { FILE *fp; } f[5] = {{0}};
    int rc = 0;
    for (int k = 0; k < 5 && !rc; k++) {
        snprintf(path[k], sizeof path[k], "%s/%s", dir, names[k]);
        const char *t = outset_add(&os, path[k]);
        if (!t) rc = PN_EXIT_USAGE;
        else if (!(f[k].fp = fopen(t, "w"))) rc = err_usage("cannot write %s", path[k]);
    }
    if (rc) {
        for (int k = 0; k < 5; k++)
            if (f[k].fp) fclose(f[k].fp);
        return outset_finish(&os, rc);
    }
    double n[2], m[2];
    fprintf(f[0].fp, "# x y nx ny (the curve y = 0.6 x + x^3/12 and its unit normal)\n");
    fprintf(f[1].fp, "# x y angle_deg (the Gauss map: the normal's point on the unit circle, drawn at radius\n"
                     "# 1 + 0.25 s, s in [0,1] along the curve, so that the fold shows as a turn back)\n");
    fprintf(f[3].fp, "# x ny_exact ny_linear (vertical normal component: exact, linear interpolation)\n");
    for (int i = 0; i < samples; i++) {
        double s = (double)i / (samples - 1), x = CURVE_X0 + s * (CURVE_X1 - CURVE_X0), r = 1 + 0.25 * s;
        curve_normal(x, n);
        curve_linear_normal(x, m);
        fprintf(f[0].fp, "%.9g %.9g %.9g %.9g\n", x, curve_f(x), n[0], n[1]);
        fprintf(f[1].fp, "%.9g %.9g %.9g\n", r * n[0], r * n[1], atan2(n[1], n[0]) * 180 / M_PI);
        fprintf(f[3].fp, "%.9g %.9g %.9g\n", x, n[1], m[1]);
    }
    fprintf(f[2].fp, "# x y nx ny (the polygonalization's vertices and their normals)\n");
    for (int i = 0; i < CURVE_NVERT; i++) {
        double x = curve_vertex(i);
        curve_normal(x, n);
        fprintf(f[2].fp, "%.9g %.9g %.9g %.9g\n", x, curve_f(x), n[0], n[1]);
    }
    double a = curve_event_a(), b = curve_event_b();
    curve_normal(a, n);
    curve_linear_normal(b, m);
    fprintf(f[4].fp, "# event x y ny (a: the fold of the exact normal, b: of linear interpolation)\n");
    fprintf(f[4].fp, "a %.9g %.9g %.9g\nb %.9g %.9g %.9g\n", a, curve_f(a), n[1], b, curve_f(b), m[1]);
    for (int k = 0; k < 5; k++)
        if (ferror(f[k].fp) | fclose(f[k].fp)) rc = err_usage("cannot write %s", path[k]);
    return outset_finish(&os, rc);
}
