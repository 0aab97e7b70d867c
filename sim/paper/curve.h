/* curve.h — the 2-D example of the paper's Figures 1 and 2: a curve with
 * a parabolic point, its Gauss map, and its polygonalization's normals
 * under linear (Phong) and exact (parametric) interpolation.
 *
 * The curve: y = f(x) = 0.6 x + x^3 / 12 on [-2.4, 2.4], the unit normal
 *     n(x) = (-f'(x), 1) / sqrt(1 + f'(x)^2),   f'(x) = 0.6 + x^2 / 4 > 0.
 * Its curvature changes sign at x = 0 (f'' = x / 2): the parabolic point
 * (a 2-D inflection).  There the Gauss map folds: the normal's angle
 * rises to its extreme and turns back, so n_y has its one maximum at
 * x = 0, and a highlight whose half vector crosses that direction is
 * created or annihilated there (event a).
 *
 * The polygonalization: vertices at x_i = -2.4 + 1.0 i, i = 0..4 (and
 * the end point 2.4 is x_4 + 0.8: the last segment is shorter).  Linear
 * interpolation of the unit vertex normals along a segment sweeps the arc
 * between them monotonically (no normal here is vertical), so the
 * interpolated n_y can only peak at a vertex: the event moves to the
 * vertex with the largest n_y (event b).  Exact (parametric) interpolation
 * evaluates n at the interpolated parameter x and keeps a. */
#ifndef CURVE_H
#define CURVE_H

#define CURVE_X0 (-2.4)
#define CURVE_X1 2.4
#define CURVE_NVERT 6

double curve_f(double x);
void curve_normal(double x, double n[2]);
/* Vertex i's x (i = 0 .. CURVE_NVERT-1). */
double curve_vertex(int i);
/* Phong's normal at x: normalized lerp of the segment's vertex normals. */
void curve_linear_normal(double x, double n[2]);
/* The events: a, where n_y peaks (0), and b, where linear's n_y peaks. */
double curve_event_a(void);
double curve_event_b(void);

/* The data files of the two figures into folder dir (curve.dat,
 * gauss.dat, poly.dat, fig2.dat, events.dat; columns in each file's first
 * line), samples points per curve.  0, or 2 after one message. */
int curve_write(const char *dir, int samples);

#endif
