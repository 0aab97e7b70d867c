/* text.h — text drawn into 8-bit RGB images (legends, panel labels),
 * rasterized by FreeType from DejaVu Sans (Debian fonts-dejavu-core), so
 * the same version gives the same pixels on every machine.
 *
 * Strings are UTF-8 (a malformed byte draws as '?').  Glyphs are
 * anti-aliased: each pixel becomes rgb + (col - rgb) * coverage / 255,
 * rounded half up.  Pixels outside the image are skipped. */
#ifndef TEXT_H
#define TEXT_H

#define TEXT_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"

typedef struct text_font text_font;

/* A font at px pixels (em height, 6..200).  NULL after one message
 * (the font file is missing or unreadable). */
text_font *text_open(int px);
void text_close(text_font *f);

/* Ascent and descent below the baseline (both >= 0), pixels. */
int text_ascent(const text_font *f);
int text_descent(const text_font *f);
/* Advance width of s, pixels. */
int text_width(text_font *f, const char *s);
/* Draws s with its baseline at y starting at x into the w x h image;
 * returns the advance width. */
int text_draw(text_font *f, unsigned char *rgb, int w, int h, int x, int y, const char *s,
              const unsigned char col[3]);

#endif
