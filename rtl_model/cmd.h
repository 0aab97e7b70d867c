/* cmd.h — the command stream: the machine's only input (version 1).
 *
 * Host setup (sim/) writes a stream of 64-bit words; the machine
 * (rtl_model/machine.h) consumes it and nothing else.  Region-level test
 * vectors are a command stream plus the expected pixel memory.
 *
 * Every command starts with a header word:
 *
 *    63      56 55      48 47                     24 23                   0
 *   +----------+----------+-------------------------+----------------------+
 *   |  opcode  |  flags   |        arg (24)         |  nwords (24)         |
 *   +----------+----------+-------------------------+----------------------+
 *
 * followed by nwords payload words.  A reader skips nothing: an unknown
 * opcode, a wrong nwords or a stream that ends inside a command is an
 * error (the machine stops and reports the word index).
 *
 * Register values (expression register images) take CMD_VWORDS(W) words
 * each, least significant word first; a W-bit value is its two's-complement
 * pattern, zero above bit W-1.
 *
 * Commands (payload in order):
 *   STREAM  arg = version (1).  No payload.  Must be first.
 *   FRAME   arg = 0.  w0: width (bits 31..0), height (63..32)
 *           w1: regions across (31..0), regions down (63..32)
 *           then CMD_LIGHT_WORDS of lighting constants (see CMD_LIGHT_*).
 *   ENVMAP  arg = texels per face side S.  6*S*S texels, +X -X +Y -Y +Z -Z,
 *           each face row-major; two texels per word, 24-bit RGB each:
 *              63    56 55          32 31    24 23           0
 *             +--------+--------------+--------+--------------+
 *             |   0    | texel 2k+1   |   0    | texel 2k     |
 *             +--------+--------------+--------+--------------+
 *           (R in bits 23..16, G 15..8, B 7..0).
 *   REGION  arg = region index (row-major).  w0: x0 (31..0), y0 (63..32),
 *           the screen position of the region's pixel (0,0).  Clears the
 *           region's PE memories (depth to all ones, surface to "none").
 *   TRI     flags = normal degree d (0..12), arg = surface id.
 *           w0: block exponent and guard (see CMD_TRI_W0_*)
 *           then 3 edge images (3 registers each, edge width),
 *           1 depth image (3 registers, depth width),
 *           3 normal images ((d+1)(d+2)/2 registers each, normal width),
 *           register order as rtl_model/pee.h defines it.
 *   SHADE   arg = 0.  No payload.  Deferred shading of the region into the
 *           frame buffer.
 *   END     No payload.  Must be last.
 */
#ifndef CMD_H
#define CMD_H

#include <stdint.h>

#define CMD_VERSION 1

enum cmd_opcode {
    CMD_STREAM = 0x01,
    CMD_FRAME = 0x02,
    CMD_ENVMAP = 0x03,
    CMD_REGION = 0x04,
    CMD_TRI = 0x05,
    CMD_SHADE = 0x06,
    CMD_END = 0x07,
};

#define CMD_OP(h) ((unsigned)((h) >> 56))
#define CMD_FLAGS(h) ((unsigned)((h) >> 48) & 0xffu)
#define CMD_ARG(h) ((unsigned)((h) >> 24) & 0xffffffu)
#define CMD_NWORDS(h) ((unsigned)(h) & 0xffffffu)
#define CMD_HEADER(op, flags, arg, n)                                                    \
    (((uint64_t)(op) << 56) | ((uint64_t)((flags) & 0xffu) << 48) |                      \
     ((uint64_t)((arg) & 0xffffffu) << 24) | (uint64_t)((n) & 0xffffffu))

#define CMD_VWORDS(w) (((w) + 63) / 64)

/* TRI w0:
 *    63                    32 31            16 15                     0
 *   +------------------------+----------------+------------------------+
 *   |       reserved (0)     | flags          | reserved (0)           |
 *   +------------------------+----------------+------------------------+
 *   flags bit 0: the triangle's normals are to be shaded (always 1 now).
 * The block exponent is implicit: setup scales each triangle's normal
 * polynomials by its own power of two, which renormalization cancels. */
#define CMD_TRI_W0_SHADED(w) ((unsigned)((w) >> 16) & 1u)

/* FRAME lighting constants, CMD_LIGHT_WORDS words, each a signed value in
 * the shading format (shade.frac fraction bits), sign-extended to 64 bits:
 *   L[3]  unit vector toward the light
 *   H[3]  unit half vector normalize(L + V)
 *   V[3]  unit vector toward the (distant) viewer
 *   ambient[3]   ambient light x material ambient
 *   diffuse[3]   light colour x material diffuse
 *   specular[3]  light colour x material specular
 *   reflect[3]   mirror reflection weight
 *   background[3]
 *   exponent     Blinn-Phong exponent e (an integer, not scaled)
 *   env_enabled  0 or 1 (not scaled) */
enum {
    CMD_LIGHT_L = 0, CMD_LIGHT_H = 3, CMD_LIGHT_V = 6, CMD_LIGHT_AMBIENT = 9,
    CMD_LIGHT_DIFFUSE = 12, CMD_LIGHT_SPECULAR = 15, CMD_LIGHT_REFLECT = 18,
    CMD_LIGHT_BACKGROUND = 21, CMD_LIGHT_EXPONENT = 24, CMD_LIGHT_ENV = 25,
    CMD_LIGHT_WORDS = 26
};

#endif
