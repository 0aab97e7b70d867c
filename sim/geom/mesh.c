/* mesh.c — surfaces to triangles (scene.h).
 *
 * Surface k becomes a (g+1) x (g+1) vertex grid, vertex (i,j) at
 * (u,v) = (i/g, j/g), index base_k + j*(g+1) + i, and g*g quads, each split
 * along the (i,j)-(i+1,j+1) diagonal into (00,10,11) and (00,11,01): both
 * counter-clockwise in (u,v), so seen from the side Su x Sv points to.
 *
 * Welding: border vertices (i or j = 0 or g) of all surfaces whose
 * positions lie within TESS_WELD_REL * (bounding-box diagonal) of an
 * earlier border vertex take that vertex's position bit for bit (the first
 * one in vertex order wins), so edges shared by patches are watertight and
 * collapsed edges are single points.  Each vertex keeps its own
 * (u,v), surface and normal: coincident vertices of different patches may
 * have different true normals where the patches meet with a crease.
 */
#include "util/err.h"
#include "geom/scene.h"
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define TESS_MAX_G 1024
#define TESS_MAX_VERTS 50000000L
#define TESS_WELD_REL 1e-9

void mesh_free(mesh *m)
{
    free(m->v);
    free(m->t);
    memset(m, 0, sizeof *m);
}

static int unit_or(double n[3], const double alt[3])
{
    double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l > 1e-300 && isfinite(l)) { n[0] /= l; n[1] /= l; n[2] /= l; return 0; }
    memcpy(n, alt, 3 * sizeof *n);
    return -1;
}

void mesh_facet_normal(const mesh *m, const mesh_tri *t, double n[3])
{
    const double *p0 = m->v[t->v[0]].p, *p1 = m->v[t->v[1]].p, *p2 = m->v[t->v[2]].p;
    double e1[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    double e2[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]}, avg[3];
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    for (int k = 0; k < 3; k++) avg[k] = m->v[t->v[0]].n[k] + m->v[t->v[1]].n[k] + m->v[t->v[2]].n[k];
    unit_or(avg, m->v[t->v[0]].n);
    unit_or(n, avg);
}

static uint64_t cell_hash(int64_t x, int64_t y, int64_t z)
{
    uint64_t h = (uint64_t)x * 0x9e3779b97f4a7c15ull;
    h ^= (uint64_t)y * 0xc2b2ae3d27d4eb4full + (h >> 29);
    h ^= (uint64_t)z * 0x165667b19e3779f9ull + (h >> 32);
    return h ^ (h >> 31);
}

/* Snap every border vertex (i or j = 0 or g) to the first earlier border
 * vertex within tol.  Interior vertices are left alone: a shared edge only
 * ever joins borders, and this keeps welding O(borders). */
static int weld(mesh *m, int g, int nsurf)
{
    int n = m->nv, per = (g + 1) * (g + 1);
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < n; i++)
        for (int c = 0; c < 3; c++) {
            if (m->v[i].p[c] < lo[c]) lo[c] = m->v[i].p[c];
            if (m->v[i].p[c] > hi[c]) hi[c] = m->v[i].p[c];
        }
    double d2 = 0;
    for (int c = 0; c < 3; c++) d2 += (hi[c] - lo[c]) * (hi[c] - lo[c]);
    double tol = TESS_WELD_REL * sqrt(d2);
    if (!(tol > 0)) return 0; /* every vertex at one point: nothing to snap */
    int nb = nsurf * 4 * g;   /* border vertices per surface: 4g */
    size_t cap = 1;
    while (cap < 2 * (size_t)nb) cap <<= 1;
    int *head = malloc(cap * sizeof *head), *next = malloc((size_t)nb * sizeof *next);
    int *vid = malloc((size_t)nb * sizeof *vid);
    int64_t (*key)[3] = malloc((size_t)nb * sizeof *key);
    if (!head || !next || !vid || !key) {
        free(head); free(next); free(vid); free(key);
        return err_usage("out of memory welding %d vertices", nb);
    }
    memset(head, 0xff, cap * sizeof *head);
    int cnt = 0;
    for (int k = 0; k < nsurf; k++)
        for (int j = 0; j <= g; j++)
            for (int i = 0; i <= g; i++) {
                if (i != 0 && i != g && j != 0 && j != g) continue;
                int me = cnt++, v = k * per + j * (g + 1) + i;
                double *p = m->v[v].p;
                vid[me] = v;
                for (int c = 0; c < 3; c++) key[me][c] = (int64_t)floor((p[c] - lo[c]) / tol);
                int found = -1;
                for (int dx = -1; dx <= 1; dx++)
                    for (int dy = -1; dy <= 1; dy++)
                        for (int dz = -1; dz <= 1; dz++) {
                            int64_t k0 = key[me][0] + dx, k1 = key[me][1] + dy, k2 = key[me][2] + dz;
                            for (int r = head[cell_hash(k0, k1, k2) & (cap - 1)]; r >= 0; r = next[r]) {
                                if (key[r][0] != k0 || key[r][1] != k1 || key[r][2] != k2) continue;
                                const double *q = m->v[vid[r]].p;
                                double e0 = p[0] - q[0], e1 = p[1] - q[1], e2 = p[2] - q[2];
                                if (e0 * e0 + e1 * e1 + e2 * e2 <= tol * tol && (found < 0 || r < found)) found = r;
                            }
                        }
                if (found >= 0) {
                    memcpy(p, m->v[vid[found]].p, sizeof m->v[0].p);
                } else {
                    size_t h = cell_hash(key[me][0], key[me][1], key[me][2]) & (cap - 1);
                    next[me] = head[h];
                    head[h] = me;
                }
            }
    free(head); free(next); free(vid); free(key);
    return 0;
}

int mesh_tessellate(const scene *s, int g, mesh *out)
{
    memset(out, 0, sizeof *out);
    if (g < 1 || g > TESS_MAX_G) return err_usage("tessellation %d out of range 1..%d", g, TESS_MAX_G);
    if (s->nsurf < 1) return err_usage("scene %s has no surfaces to tessellate", s->name);
    long per = (long)(g + 1) * (g + 1);
    if ((long)s->nsurf * per > TESS_MAX_VERTS)
        return err_usage("tessellation %d of %d surfaces is too fine (over %ld vertices)", g, s->nsurf,
                         TESS_MAX_VERTS);
    mesh m;
    m.nv = (int)(s->nsurf * per);
    m.nt = 2 * g * g * s->nsurf;
    m.v = malloc((size_t)m.nv * sizeof *m.v);
    m.t = malloc((size_t)m.nt * sizeof *m.t);
    if (!m.v || !m.t) { mesh_free(&m); return err_usage("out of memory for %d vertices", m.nv); }
    int vi = 0, ti = 0;
    for (int k = 0; k < s->nsurf; k++) {
        const surface *sf = &s->surf[k];
        int base = vi;
        for (int j = 0; j <= g; j++)
            for (int i = 0; i <= g; i++) {
                mesh_vert *v = &m.v[vi++];
                double u = (double)i / g, w = (double)j / g;
                surface_pt pt;
                sf->eval(sf, u, w, &pt);
                if (sf->geom) sf->geom(sf, u, w, v->p);
                else memcpy(v->p, pt.p, sizeof v->p);
                surface_unit_normal(&pt, v->n);
                v->uv[0] = u;
                v->uv[1] = w;
                v->surf = k;
            }
        for (int j = 0; j < g; j++)
            for (int i = 0; i < g; i++) {
                int a = base + j * (g + 1) + i, b = a + 1, c = a + (g + 1), d = c + 1;
                m.t[ti++] = (mesh_tri){{a, b, d}, k};
                m.t[ti++] = (mesh_tri){{a, d, c}, k};
            }
    }
    if (weld(&m, g, s->nsurf)) { mesh_free(&m); return PN_EXIT_USAGE; }
    *out = m;
    return 0;
}
