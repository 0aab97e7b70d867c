/* autokey.h — configuration keys that may be given as "auto" (--set
 * renorm.frac=auto, or "frac = auto" in an INI file), and the documented
 * rules that derive them from the other keys:
 *
 *   normal.width           normal.bits + g, g = the guard bits that keep
 *                          the forward-difference drift bound below one
 *                          stored LSB at normal.max_degree over a region
 *                          (fdiff_guard_bits: least g with
 *                          1/2 sum_{m<=d} C(2R-2, m) < 2^g)
 *   renorm.frac            normal.bits - 2 (the unit normal is stored in
 *                          place of the normal: renorm.frac + 2 <= bits)
 *   shade.frac             the built-in default (14), or normal.bits - 4
 *                          where that is less (lighting's N, shade.frac + 4
 *                          bits, is stored in place of the normal too)
 *   machine.pe_memory_bits what the memory map of the configuration needs
 *                          (so it always fits; the size is reported as the
 *                          cost hw.pe.memory_bits_used)
 *
 * applied in that order (the memory map depends on the others).  The
 * marks live in pn_config.auto_keys; a later concrete value clears one. */
#ifndef AUTOKEY_H
#define AUTOKEY_H

#include "config/config.h"

/* 1 if key i (config_key_find) has a rule. */
int autokey_has(int key);
/* The keys that have a rule, for messages. */
const char *autokey_list(void);
/* The rule of key i in words, or NULL. */
const char *autokey_rule(int key);
/* Derives every key marked auto; 0, or 2 after one message naming the
 * key when a derived value falls outside the key's range. */
int autokey_resolve(pn_config *c);

#endif
