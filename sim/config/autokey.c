#include "config/autokey.h"
#include "mach.h"
#include "render/render.h"
#include "setup/fdiff.h"
#include "util/err.h"
#include <string.h>

static int guard_width(const pn_config *c) { return c->normal_bits + fdiff_guard_bits(c->max_degree, c->region); }
static int unit_frac(const pn_config *c) { return c->normal_bits - 2; }

/* The shipped lighting format, or less where lighting's N (shade.frac + 4
 * bits) must fit in place of the stored normal. */
static int shade_frac(const pn_config *c)
{
    pn_config d;
    config_defaults(&d);
    return d.shade_frac < c->normal_bits - 4 ? d.shade_frac : c->normal_bits - 4;
}

/* The least M whose map fits, from the machine's own check (the map fits
 * iff its size <= M, so this bisection finds the size exactly); the
 * range's top if the configuration fails for another reason, which the
 * validation that follows then names. */
static int map_bits(const pn_config *c)
{
    double lo, hi;
    config_key_range(config_key_find("machine.pe_memory_bits"), &lo, &hi);
    pn_config t = *c;
    mach_cfg mc;
    char msg[512];
    int a = (int)lo, b = (int)hi;
    t.pe_memory_bits = b;
    render_mach_cfg(&t, 0, 1, &mc);
    if (mach_check(&mc, msg, sizeof msg)) return b;
    while (a < b) {
        int m = a + (b - a) / 2;
        t.pe_memory_bits = m;
        render_mach_cfg(&t, 0, 1, &mc);
        if (mach_check(&mc, msg, sizeof msg)) a = m + 1;
        else b = m;
    }
    return a;
}

static const struct rule {
    const char *key, *doc;
    int (*derive)(const pn_config *c);
} rules[] = {
    {"normal.width", "normal.bits + the guard bits the drift bound needs at normal.max_degree over a region",
     guard_width},
    {"renorm.frac", "normal.bits - 2", unit_frac},
    {"shade.frac", "the default 14, or normal.bits - 4 if less", shade_frac},
    {"machine.pe_memory_bits", "what the memory map needs", map_bits},
};
#define NRULES (sizeof rules / sizeof rules[0])

static const struct rule *rule_of(int key)
{
    char name[64];
    if (key < 0 || key >= config_nkeys()) return NULL;
    config_key_name(key, name, sizeof name);
    for (size_t i = 0; i < NRULES; i++)
        if (!strcmp(rules[i].key, name)) return &rules[i];
    return NULL;
}

int autokey_has(int key) { return rule_of(key) != NULL; }
const char *autokey_rule(int key) { const struct rule *r = rule_of(key); return r ? r->doc : NULL; }
const char *autokey_list(void)
{
    return "auto is allowed for normal.width, renorm.frac, shade.frac, machine.pe_memory_bits";
}

int autokey_resolve(pn_config *c)
{
    for (size_t i = 0; i < NRULES; i++) {
        int k = config_key_find(rules[i].key);
        if (!(c->auto_keys >> k & 1)) continue;
        int v = rules[i].derive(c);
        double lo, hi;
        config_key_range(k, &lo, &hi);
        if (v < lo || v > hi)
            return err_usage("%s=auto gives %d (%s), outside %g..%g", rules[i].key, v, rules[i].doc, lo, hi);
        config_key_set_int(c, k, v);
    }
    return 0;
}
