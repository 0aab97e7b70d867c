/* vec_unit.h — what the vector code needs of each unit: its parameters,
 * fields, input sets and the models that compute its outputs.  Internal
 * to sim/vectors; one vec_unitdef per unit (vec_arith.c, ...). */
#ifndef VEC_UNIT_H
#define VEC_UNIT_H

#include "vectors/vec.h"

struct pn_config;
struct vec_tracer;

/* Appends one input vector unless an equal one is there already (linear
 * search: corner sets are small); 0, or -1 out of memory. */
int vec_tab_add_unique(vec_tab *t, const pn_u128 *in);
/* Appends without the search (the caller's order has no repeats). */
int vec_tab_add(vec_tab *t, const pn_u128 *in);

typedef struct vec_unitdef {
    const char *name;
    const vec_pdef *p;
    int np;
    const int *def;        /* built-in defaults, np values */
    /* Defaults from the machine configuration (NULL: built-in only). */
    void (*config)(vec_params *p, const struct pn_config *c);
    /* Every rule on the parameters (ranges included) when set; otherwise
     * the ranges of p[] are checked and then extra (may be NULL). */
    int (*check)(const vec_params *p, int cli, char *msg, size_t n);
    int (*extra)(const vec_params *p, int cli, char *msg, size_t n);
    void (*layout)(const vec_params *p, vec_layout *l);
    /* Sets.  corner: fills t (NULL: the unit has no corner set).
     * exhaustive: the size of the input space (into *count when at most
     * 2^VEC_EXHAUSTIVE_LOG2_MAX) as log2 rounded up, and the i-th input
     * (NULL: none).  random: the i-th random input from g's generator. */
    int (*corner)(const vec_params *p, vec_tab *t);
    int (*exh_log2)(const vec_params *p, uint64_t *count);
    void (*exh_input)(const vec_params *p, uint64_t i, pn_u128 *v);
    void (*random)(vec_gen *g, uint64_t i, pn_u128 *v);
    /* Computation: ctx_size bytes of scratch set up by init (may be NULL). */
    size_t ctx_size;
    int (*init)(void *ctx, const vec_params *p);
    void (*fini)(void *ctx);
    void (*compute)(void *ctx, const vec_params *p, pn_u128 *v, int clocked);
    int (*check_in)(const vec_params *p, const pn_u128 *v, char *msg, size_t n);
    /* Waveform of one operation on inputs v (NULL: no clocked model):
     * reset the clocked model, declare its registers (vec_trace_sig and
     * the like), vec_trace_begin, start it, vec_trace_run. */
    int (*trace)(struct vec_tracer *t, void *ctx, const vec_params *p, const pn_u128 *v);
} vec_unitdef;

const vec_unitdef *vec_unitdef_of(vec_unit u);
/* The engine's unit scratch (vec_unitdef.init's ctx). */
void *vec_engine_ctx(vec_engine *e);
extern const vec_unitdef vec_unit_sqrt, vec_unit_div, vec_unit_mul, vec_unit_fx, vec_unit_pee,
    vec_unit_renorm, vec_unit_light, vec_unit_envmap;

/* Parameter checks shared by units: a radix (2 or 4). */
int vec_check_radix(const vec_params *p, int i, int cli, char *msg, size_t n);

/* Random operands (g's generator): a w-bit pattern drawn 4:2:2 as uniform,
 * a uniform value of a uniformly chosen bit length (negated with
 * probability 1/2 when sgn), or one of pat[0..npat-1]. */
pn_u128 vec_rand_operand(vec_gen *g, int w, int sgn, const pn_u128 *pat, size_t npat);
/* A uniformly random unit vector (deterministic: the generator and IEEE
 * arithmetic only). */
void vec_rand_dir(rng *r, double d[3]);
/* round(x 2^f) clamped to the signed w-bit range, as a w-bit pattern. */
pn_u128 vec_fixed(double x, int f, int w);

/* ---- waveforms (vec_trace.c) ----
 * A register is dumped from its address in the model's state at every
 * clock edge; its type says how to read it and whether it is signed.  A
 * value that does not fit its declared width is a pnsim bug, reported. */
typedef struct vec_tracer vec_tracer;
/* u128, i128 (signed), int (signed), int >= 0, unsigned, uint8_t, uint32_t */
typedef enum vec_tty { VEC_T_U128, VEC_T_I128, VEC_T_INT, VEC_T_NAT, VEC_T_UNS, VEC_T_U8, VEC_T_U32 } vec_tty;
void vec_trace_scope(vec_tracer *t, const char *name);
void vec_trace_up(vec_tracer *t);
/* Register name, width bits, at addr; shift: the value is read >> shift
 * first (a left-aligned shift register's top bits). */
void vec_trace_sig(vec_tracer *t, const char *name, int width, const void *addr, vec_tty ty, int shift);
void vec_trace_sign(vec_tracer *t, const char *prefix, int k, int width, const void *addr, vec_tty ty); /* "u0" */
/* The arithmetic units' registers, widths for the widest of n configs. */
struct isqrt_state; struct idiv_state; struct imul_state;
struct isqrt_cfg; struct idiv_cfg; struct imul_cfg;
void vec_trace_isqrt(vec_tracer *t, const struct isqrt_state *s, const struct isqrt_cfg *c);
void vec_trace_idiv(vec_tracer *t, const struct idiv_state *s, const struct idiv_cfg *c);
void vec_trace_imul(vec_tracer *t, const struct imul_state *s, const struct imul_cfg *c, int n);
/* The reset edge: closes the unit's scope (one, opened by its trace
 * function, named after the model: isqrt, renorm, ...) and tb, ends the
 * declarations, dumps the state. */
int vec_trace_begin(vec_tracer *t);
/* Edge 0 (start = 1), then clock(st) and an edge until done(st), then two
 * idle clocks; 0 or -1 (message in the tracer). */
int vec_trace_run(vec_tracer *t, void *st, void (*clock)(void *), int (*done)(const void *));

/* light's inputs of a frame capture (vec_light.c): the FRAME's lighting
 * words (cmd.h) and, with env, the texel the lighting of v's normal reads
 * from the ENVMAP payload env, into v (normal and covered bit set). */
void vec_light_frame_inputs(const vec_params *p, const int64_t w[26], const uint64_t *env, pn_u128 *v);

/* Layout building: fields in order, then vec_layout_done(l, nin). */
void vec_layout_start(vec_layout *l);
void vec_layout_add(vec_layout *l, const char *name, int bits);
void vec_layout_addn(vec_layout *l, const char *prefix, int i, int bits); /* "a7" */
void vec_layout_done(vec_layout *l, int nin);

#endif
