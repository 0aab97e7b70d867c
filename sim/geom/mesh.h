/* mesh.h — the triangle packet passed from tessellation to the renderers
 * (reference and machine setup). */
#ifndef MESH_H
#define MESH_H

typedef struct mesh_vert {
    double p[3];  /* world position */
    double uv[2]; /* surface parameters */
    double n[3];  /* unit true surface normal at the vertex (world) */
    int surf;     /* index into scene.surf */
} mesh_vert;

typedef struct mesh_tri {
    int v[3];
    int surf;
} mesh_tri;

typedef struct mesh {
    mesh_vert *v;
    int nv;
    mesh_tri *t;
    int nt;
} mesh;

/* Frees and zeroes (sim/geom/mesh.c); harmless on a zeroed mesh. */
void mesh_free(mesh *m);

/* The unit plane normal of triangle t, (p1 - p0) x (p2 - p0) in mesh
 * order (counter-clockwise seen from the normal's side: that of
 * Su x Sv); if it vanishes, the normalized mean of the vertex normals
 * (then vertex 0's).  Flat shading in both renderers. */
void mesh_facet_normal(const mesh *m, const mesh_tri *t, double n[3]);

#endif
