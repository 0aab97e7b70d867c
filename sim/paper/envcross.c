/* envcross.c — the unfolded cube map (envcross.h). */
#include "paper/envcross.h"
#include "report/text.h"
#include "util/err.h"
#include <stdlib.h>
#include <string.h>

int envcross_draw(const shade_ctx *c, int S, const char *const names[6], unsigned char **out, int *w, int *h)
{
    static const char *const faces[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    static const int cell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}}; /* column, row */
    int W = 4 * S, H = 3 * S;
    unsigned char *o = calloc((size_t)W * H, 3);
    if (!o) return err_usage("cube map: out of memory");
    for (size_t i = 0; i < (size_t)W * H; i++) o[3 * i] = o[3 * i + 1] = o[3 * i + 2] = 24;
    text_font *f = text_open(S / 10 < 10 ? 10 : S / 10);
    if (!f) { free(o); return PN_EXIT_USAGE; }
    for (int face = 0; face < 6; face++) {
        int x0 = cell[face][0] * S, y0 = cell[face][1] * S;
        for (int r = 0; r < S; r++)
            for (int q = 0; q < S; q++) {
                double R[3], rgb[3];
                shade_cube_dir(face, (q + 0.5) / S, (r + 0.5) / S, R);
                shade_env(c, R, rgb);
                unsigned char *p = o + ((size_t)(y0 + r) * W + x0 + q) * 3;
                for (int k = 0; k < 3; k++) p[k] = shade_to8(rgb[k]);
            }
        const unsigned char *p = o + ((size_t)(y0 + S / 2) * W + x0 + S / 2) * 3;
        int lum = 299 * p[0] + 587 * p[1] + 114 * p[2];
        const unsigned char ink[3] = {lum > 128000 ? 0 : 255, lum > 128000 ? 0 : 255, lum > 128000 ? 0 : 255};
        const char *label = names && names[face] ? names[face] : faces[face];
        text_draw(f, o, W, H, x0 + S / 16, y0 + S / 16 + text_ascent(f), label, ink);
    }
    text_close(f);
    *out = o;
    *w = W;
    *h = H;
    return 0;
}
