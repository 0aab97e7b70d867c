/* panels.h — labelled panels side by side: a figure made of images.
 *
 * Layout: an optional title line on top, then a grid of cols columns;
 * every cell is as large as the largest (shrunk) input, holds its label
 * above the image, the image centred; PANELS_GAP pixels between cells
 * and round the edge; background dark grey (24,24,28), text light grey.
 * Inputs are shrunk by an integer factor (the mean of each f x f block,
 * rounded half up; a ragged edge block averages what it has). */
#ifndef PANELS_H
#define PANELS_H

#define PANELS_GAP 8
#define PANELS_MAX 32

typedef struct panels_img {
    int w, h;
    unsigned char *rgb;  /* 3 per pixel, row-major */
    const char *label;   /* may be NULL or empty */
} panels_img;

/* A new malloc'd w x h image of n panels (n <= PANELS_MAX).  0, or 2
 * after one message (no font, out of memory). */
int panels_compose(const panels_img *in, int n, int cols, int shrink, const char *title, unsigned char **out,
                   int *w, int *h);

#endif
