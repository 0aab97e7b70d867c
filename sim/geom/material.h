/* material.h — surface materials: the constants of the lighting formula
 * (sim/ref/shade.h step 5, the machine's FRAME constants) and the named
 * presets --material takes.
 *
 *   c_k = ambient_light_k ambient_k + light_k (diffuse_k max(N.L,0)
 *         + specular_k max(N.H,0)^shininess) + reflect_k env_k(R)
 *
 * Presets (docs/geometry.md, "Materials"):
 *   plastic  ambient (0.12,0.03,0.02) diffuse (0.70,0.16,0.10)
 *            specular 0.55, shininess 50, reflect 0      (the teapot)
 *   mirror   ambient 0.05, diffuse 0, specular 0.4, shininess 80,
 *            reflect 0.85 into the environment         (the blob)
 *   matte    ambient 0.15, diffuse (0.75,0.72,0.66), no specular
 *            (shininess 1), reflect 0                  (pure Lambert)
 *
 * A material file is INI with one [material] section: optional
 * `preset = plastic|mirror|matte` (the base; default all zero with
 * shininess 1), then any of ambient, diffuse, specular, reflect (r, g, b
 * in 0..1) and shininess (an integer 0..65535: the machine raises N.H to
 * an integer power, so the reference uses the same one).
 */
#ifndef MATERIAL_H
#define MATERIAL_H

#define MATERIAL_MAX_SHININESS 65535

typedef struct material {
    double ambient[3];  /* times ambient light */
    double diffuse[3];
    double specular[3];
    double shininess;   /* Blinn-Phong exponent e in (N.H)^e, an integer */
    double reflect[3];  /* mirror reflection weight into the environment */
} material;

/* The preset called name: 0, or -1 if there is none. */
int material_preset(const char *name, material *m);
/* "plastic, mirror, matte" (for messages and help). */
const char *material_preset_names(void);
/* Reads a material file over *m (zeroed first, shininess 1, unless it
 * names a preset).  0, or 2 after one "FILE:LINE: ..." message. */
int material_read(const char *path, material *m);
/* The material keys that layer sets (scenefile.h), over *m. */
struct scenefile;
void material_apply(material *m, const struct scenefile *sf, int layer);

#endif
