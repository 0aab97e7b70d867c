/* config.h — the machine configuration: built-in defaults, an INI file
 * (--config FILE) and "--set section.key=value" overrides.  Unknown keys
 * and out-of-range values are errors naming the key, never ignored;
 * constraints between keys are checked once, by render_check.
 * `pnsim config --defaults` prints the table below as an INI file. */
#ifndef CONFIG_H
#define CONFIG_H

#include <stddef.h>
#include <stdio.h>

typedef enum config_renorm { CONFIG_RENORM_DIVIDE, CONFIG_RENORM_RECIPROCAL } config_renorm;

typedef struct pn_config {
    /* [machine] */
    double clock_mhz;   /* modelled clock */
    int region;         /* R: the PE array is R x R, one screen region */
    int pe_memory_bits; /* M: bits of local memory per PE */
    /* [edge] */
    int edge_width;     /* edge expression register width */
    /* [depth] */
    int depth_width;    /* depth expression register width */
    int depth_bits;     /* stored depth */
    /* [normal] */
    int normal_width;   /* normal expression register width */
    int normal_bits;    /* stored normal component (signed) */
    int normal_qmode;   /* fx_qmode: register -> stored component */
    int normal_omode;   /* fx_omode */
    int max_degree;     /* highest normal polynomial degree the PEE accepts */
    int patch_bits;     /* stored surface id */
    /* [renorm] */
    int renorm;         /* config_renorm */
    int unit_frac;      /* fraction bits of the renormalized unit normal */
    int sqrt_radix, div_radix, mul_radix;
    /* [shade] */
    int shade_frac;     /* fraction bits of lighting arithmetic */
    int env_size;       /* cube-map texels per face side */
    /* keys given as "auto" (bit i: key i of the table), derived by
     * autokey_resolve (autokey.h) */
    unsigned long long auto_keys;
} pn_config;

void config_defaults(pn_config *c);
/* Apply an INI file; 0, or 2 after one message naming file:line and key. */
int config_load_file(pn_config *c, const char *path);
/* The same from an open stream; name is for messages ("NAME:LINE: "). */
int config_load_fp(pn_config *c, FILE *f, const char *name);
/* Apply "section.key=value"; 0, or 2 after one message naming the key. */
int config_set(pn_config *c, const char *assignment);

/* 1 if section is one of the configuration's ([machine], [normal], ...). */
int config_has_section(const char *section);

/* A command's --config FILE and --set S.K=V options, kept in command-line
 * order by config_arg and applied by config_resolve: the defaults, then
 * the configuration sections of the --scene-file (its other sections are
 * the scene's, geom/scenefile.h), then every file in order, then every
 * --set in order, whatever the interleaving (a --set always wins over a
 * file). */
#define CONFIG_MAX_ARGS 256
typedef struct config_args {
    const char *file[CONFIG_MAX_ARGS], *set[CONFIG_MAX_ARGS];
    int nfile, nset;
    const char *scene_file; /* or NULL */
} config_args;
struct optp;
/* Records the option's value (p->val must outlive a); 0, or 2 after one
 * message. */
int config_arg(config_args *a, const struct optp *p, int is_config_file);
/* 0, or 2 after one message (a bad file, key or value). */
int config_resolve(pn_config *c, const config_args *a);

/* The constraints between keys that need no machine (normal.bits <=
 * normal.width, depth.bits <= depth.width): 0, or -1 with one line in msg.
 * Commands validate through render_check (render/render.h), which adds
 * the machine's own constraints; config_write_ini lists them all. */
int config_check(const pn_config *c, char *msg, size_t msglen);
/* The whole configuration as INI; with comments = 1, each key's meaning
 * and range as a comment and, at the end, the constraints between keys. */
void config_write_ini(FILE *f, const pn_config *c, int comments);
/* The same as one JSON object (nested by section). */
void config_write_json(FILE *f, const pn_config *c, const char *indent);

/* The key table, for programs that walk it (sweeps): key i's name
 * "section.key", its kind, and its value as the INI file spells it. */
typedef enum config_kind { CONFIG_INT, CONFIG_REAL, CONFIG_ENUM } config_kind;
int config_nkeys(void);
/* Index of "section.key", or -1. */
int config_key_find(const char *name);
void config_key_name(int i, char *buf, size_t n);
config_kind config_key_kind(int i);
void config_key_value(const pn_config *c, int i, char *buf, size_t n);
/* Integer value of an integer key i (CONFIG_INT), and storing one. */
int config_key_int(const pn_config *c, int i);
void config_key_set_int(pn_config *c, int i, int v);
/* Its range (CONFIG_INT and CONFIG_REAL). */
void config_key_range(int i, double *lo, double *hi);

#endif
