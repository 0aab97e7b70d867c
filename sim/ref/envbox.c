/* envbox.c — the environment's box as walls (envbox.h). */
#include "ref/envbox.h"
#include <math.h>

int envbox_open_face(const double eye[3])
{
    double ax = fabs(eye[0]), ay = fabs(eye[1]), az = fabs(eye[2]);
    int axis = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
    return 2 * axis + (eye[axis] < 0);
}

int envbox_hit(const shade_ctx *c, double S, int open, const double o[3], const double d[3], double *t, double rgb[3])
{
    double best = INFINITY, p[3] = {0, 0, 0};
    for (int f = 0; f < 6; f++) {
        int a = f / 2;
        double plane = f & 1 ? -S : S;
        if (f == open || d[a] == 0) continue;
        double s = (plane - o[a]) / d[a];
        if (!(s > 0) || !(s < best)) continue;
        double q[3];
        for (int k = 0; k < 3; k++) q[k] = o[k] + s * d[k];
        q[a] = plane;
        if (fabs(q[(a + 1) % 3]) > S || fabs(q[(a + 2) % 3]) > S) continue;
        best = s;
        for (int k = 0; k < 3; k++) p[k] = q[k];
    }
    if (!isfinite(best)) return -1;
    shade_env(c, p, rgb);
    *t = best;
    return 0;
}
