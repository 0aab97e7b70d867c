/* text.c — FreeType text into RGB8 images (text.h). */
#include "report/text.h"
#include "util/err.h"
#include <ft2build.h>
#include FT_FREETYPE_H
#include <stdlib.h>

struct text_font {
    FT_Library lib;
    FT_Face face;
};

text_font *text_open(int px)
{
    text_font *f = calloc(1, sizeof *f);
    if (!f) { err_msg("text: out of memory"); return NULL; }
    if (px < 6) px = 6;
    if (px > 200) px = 200;
    if (FT_Init_FreeType(&f->lib)) { err_msg("text: FreeType does not start"); free(f); return NULL; }
    if (FT_New_Face(f->lib, TEXT_FONT, 0, &f->face) || FT_Set_Pixel_Sizes(f->face, 0, (FT_UInt)px)) {
        err_msg("cannot load the font %s (Debian package fonts-dejavu-core)", TEXT_FONT);
        FT_Done_FreeType(f->lib);
        free(f);
        return NULL;
    }
    return f;
}

void text_close(text_font *f)
{
    if (!f) return;
    FT_Done_Face(f->face);
    FT_Done_FreeType(f->lib);
    free(f);
}

int text_ascent(const text_font *f) { return (int)((f->face->size->metrics.ascender + 63) >> 6); }
int text_descent(const text_font *f) { return (int)((-f->face->size->metrics.descender + 63) >> 6); }

/* The next code point of a UTF-8 string ('?' for a malformed sequence). */
static unsigned long next_cp(const char **sp)
{
    const unsigned char *s = (const unsigned char *)*sp;
    unsigned long c = *s++;
    int more = c >= 0xf0 ? 3 : c >= 0xe0 ? 2 : c >= 0xc0 ? 1 : 0;
    if (c >= 0x80 && !more) c = '?';
    else if (more) {
        c &= 0x3fu >> more;
        for (int k = 0; k < more; k++, s++) {
            if ((*s & 0xc0) != 0x80) { c = '?'; break; }
            c = c << 6 | (*s & 0x3f);
        }
    }
    *sp = (const char *)s;
    return c;
}

/* Draws (rgb != NULL) or measures s; returns the advance. */
static int run(text_font *f, unsigned char *rgb, int w, int h, int x, int y, const char *s, const unsigned char col[3])
{
    int pen = x;
    while (*s) {
        unsigned long cp = next_cp(&s);
        if (FT_Load_Char(f->face, cp, rgb ? FT_LOAD_RENDER : FT_LOAD_DEFAULT)) continue;
        FT_GlyphSlot g = f->face->glyph;
        if (rgb) {
            const FT_Bitmap *b = &g->bitmap;
            for (unsigned r = 0; r < b->rows; r++)
                for (unsigned c = 0; c < b->width; c++) {
                    int X = pen + g->bitmap_left + (int)c, Y = y - g->bitmap_top + (int)r;
                    unsigned a = b->buffer[r * (unsigned)b->pitch + c];
                    if (!a || X < 0 || Y < 0 || X >= w || Y >= h) continue;
                    unsigned char *o = rgb + 3 * ((size_t)Y * w + X);
                    for (int k = 0; k < 3; k++) o[k] = (unsigned char)((2 * (o[k] * (255 - a) + col[k] * a) + 255) / 510);
                }
        }
        pen += (int)((g->advance.x + 32) >> 6);
    }
    return pen - x;
}

int text_width(text_font *f, const char *s) { return run(f, NULL, 0, 0, 0, 0, s, NULL); }

int text_draw(text_font *f, unsigned char *rgb, int w, int h, int x, int y, const char *s, const unsigned char col[3])
{
    return run(f, rgb, w, h, x, y, s, col);
}
