/* panels.c — labelled panels side by side (panels.h). */
#include "paper/panels.h"
#include "report/text.h"
#include "util/err.h"
#include <stdlib.h>
#include <string.h>

/* f x f block means of a w x h image into a new one of ceil(w/f) x ceil(h/f). */
static unsigned char *shrink_img(const panels_img *p, int f, int *ow, int *oh)
{
    int W = (p->w + f - 1) / f, H = (p->h + f - 1) / f;
    unsigned char *o = malloc((size_t)W * H * 3);
    if (!o) return NULL;
    for (int Y = 0; Y < H; Y++)
        for (int X = 0; X < W; X++)
            for (int c = 0; c < 3; c++) {
                long sum = 0, n = 0;
                for (int y = Y * f; y < Y * f + f && y < p->h; y++)
                    for (int x = X * f; x < X * f + f && x < p->w; x++, n++) sum += p->rgb[((size_t)y * p->w + x) * 3 + c];
                o[((size_t)Y * W + X) * 3 + c] = (unsigned char)((2 * sum + n) / (2 * n));
            }
    *ow = W;
    *oh = H;
    return o;
}

int panels_compose(const panels_img *in, int n, int cols, int shrink, const char *title, unsigned char **out,
                   int *w, int *h)
{
    static const unsigned char bg[3] = {24, 24, 28}, fg[3] = {225, 225, 225};
    if (n < 1 || n > PANELS_MAX || cols < 1 || shrink < 1) return err_usage("panels: bad layout");
    unsigned char *img[PANELS_MAX] = {0};
    int iw[PANELS_MAX], ih[PANELS_MAX], cw = 0, ch = 0, rc = 0;
    for (int i = 0; i < n && !rc; i++) {
        if (!(img[i] = shrink_img(&in[i], shrink, &iw[i], &ih[i]))) rc = err_usage("panels: out of memory");
        else {
            cw = iw[i] > cw ? iw[i] : cw;
            ch = ih[i] > ch ? ih[i] : ch;
        }
    }
    int px = cw / 24 < 12 ? 12 : cw / 24 > 20 ? 20 : cw / 24;
    text_font *f = rc ? NULL : text_open(px);
    text_font *ft = rc || !title ? NULL : text_open(px + 4);
    if (!rc && (!f || (title && !ft))) rc = PN_EXIT_USAGE;
    if (rc) {
        for (int i = 0; i < n; i++) free(img[i]);
        text_close(f);
        text_close(ft);
        return rc;
    }
    if (cols > n) cols = n;
    int rows = (n + cols - 1) / cols, lab = text_ascent(f) + text_descent(f) + 4;
    int top = title ? text_ascent(ft) + text_descent(ft) + PANELS_GAP : 0;
    int W = cols * cw + (cols + 1) * PANELS_GAP, H = top + rows * (lab + ch) + (rows + 1) * PANELS_GAP;
    if (title && text_width(ft, title) + 2 * PANELS_GAP > W) W = text_width(ft, title) + 2 * PANELS_GAP;
    unsigned char *o = malloc((size_t)W * H * 3);
    if (!o) rc = err_usage("panels: out of memory");
    for (size_t i = 0; !rc && i < (size_t)W * H; i++) memcpy(o + 3 * i, bg, 3);
    if (!rc && title) text_draw(ft, o, W, H, PANELS_GAP, PANELS_GAP + text_ascent(ft), title, fg);
    for (int i = 0; i < n && !rc; i++) {
        int r = i / cols, c = i % cols;
        int x0 = PANELS_GAP + c * (cw + PANELS_GAP), y0 = top + PANELS_GAP + r * (lab + ch + PANELS_GAP);
        if (in[i].label && *in[i].label) text_draw(f, o, W, H, x0, y0 + text_ascent(f), in[i].label, fg);
        int ox = x0 + (cw - iw[i]) / 2, oy = y0 + lab + (ch - ih[i]) / 2;
        for (int y = 0; y < ih[i]; y++)
            memcpy(o + ((size_t)(oy + y) * W + ox) * 3, img[i] + (size_t)y * iw[i] * 3, (size_t)iw[i] * 3);
    }
    for (int i = 0; i < n; i++) free(img[i]);
    text_close(f);
    text_close(ft);
    if (rc) { free(o); return rc; }
    *out = o;
    *w = W;
    *h = H;
    return 0;
}
