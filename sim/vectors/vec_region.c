/* vec_region.c — region vectors: the images (two observed runs), the
 * files ($readmemh, map, .svh, the stream) and their verification. */
#include "vectors/vec_region.h"
#include "mprog.h"
#include "render/render.h"
#include "util/err.h"
#include "util/outset.h"
#include "vectors/vec.h"
#include <ctype.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>

/* ---- the images: an observer keeping memory snapshots ---- */

typedef struct snap {
    vec_region *v;
    int run, nw, err;
    size_t cap;
    int shade_at;       /* first of the renorm, lighting, fbwrite images, or -1 */
} snap;

static size_t img_words(const vec_region *v, const snap *s) { return (size_t)v->npe * (size_t)s->nw; }

/* A new image k = a copy of the memories now (or of image `from`). */
static int new_image(snap *s, const uint64_t *from)
{
    vec_region *v = s->v;
    size_t iw = img_words(v, s);
    int k = v->nimg++;
    if ((size_t)v->nimg > s->cap) {
        s->cap = s->cap ? 2 * s->cap : 16;
        uint64_t *m = realloc(v->mem[s->run], s->cap * iw * sizeof *m);
        vec_rimage *im = realloc(v->img, s->cap * sizeof *im);
        uint8_t *b = realloc(v->bits, s->cap * 2 * (size_t)v->npe);
        if (m) v->mem[s->run] = m;
        if (im) v->img = im;
        if (b) v->bits = b;
        if (!m || !im || !b) { s->err = 1; v->nimg--; return -1; }
    }
    memcpy(v->mem[s->run] + (size_t)k * iw, from, iw * sizeof *from);
    memset(v->bits + (size_t)k * 2 * (size_t)v->npe, 0, 2 * (size_t)v->npe);
    memset(&v->img[k], 0, sizeof v->img[k]);
    return k;
}

static void name_image(vec_region *v, int k, const char *name, int step)
{
    snprintf(v->img[k].name, sizeof v->img[k].name, "%s", name);
    v->img[k].step = step;
}

static void o_region(void *ctx, const mach_obs_view *ov)
{
    snap *s = ctx;
    s->nw = s->v->nw = ov->mem->nw;
    s->v->npe = ov->R * ov->R;
    s->v->R = ov->R;
    s->v->region = ov->region;
    s->v->x0 = ov->x0;
    s->v->y0 = ov->y0;
    int k = new_image(s, ov->mem->w);
    if (k >= 0) name_image(s->v, k, "region", MPROG_S_TRIANGLES);
}

static void o_tri(void *ctx, const mach_obs_view *ov, const cmd_view *c)
{
    snap *s = ctx;
    vec_region *v = s->v;
    int k = new_image(s, ov->mem->w);
    if (k < 0) return;
    char name[16];
    snprintf(name, sizeof name, "tri.%d", k - 1);
    name_image(v, k, name, MPROG_S_TRIANGLES);
    v->img[k].word = c->at;
    memcpy(v->bits + (size_t)k * 2 * (size_t)v->npe, ov->covered, (size_t)v->npe);
    memcpy(v->bits + ((size_t)k * 2 + 1) * (size_t)v->npe, ov->pass, (size_t)v->npe);
}

/* The renorm and lighting images start as the memories before SHADE. */
static void shade_images(snap *s, const uint64_t *now)
{
    if (s->shade_at >= 0 || s->err) return;
    s->shade_at = s->v->nimg;
    if (new_image(s, now) < 0 || new_image(s, now) < 0) return;
    name_image(s->v, s->shade_at, "renorm", MPROG_S_RENORM);
    name_image(s->v, s->shade_at + 1, "lighting", MPROG_S_LIGHTING);
}

static void o_pe(void *ctx, const mach_obs_view *ov, int pe, int step)
{
    snap *s = ctx;
    shade_images(s, ov->mem->w);
    if (s->err || step == MPROG_S_TRIANGLES) return;
    int k = s->shade_at + (step == MPROG_S_LIGHTING);
    size_t at = (size_t)pe * (size_t)s->nw;
    memcpy(s->v->mem[s->run] + (size_t)k * img_words(s->v, s) + at, ov->mem->w + at, (size_t)s->nw * 8);
}

static void o_shade(void *ctx, const mach_obs_view *ov, const mach_frame *f, uint64_t rn, uint64_t li)
{
    (void)rn; (void)li;
    snap *s = ctx;
    vec_region *v = s->v;
    shade_images(s, ov->mem->w);
    int k = new_image(s, ov->mem->w);
    if (k < 0) return;
    name_image(v, k, "fbwrite", MPROG_S_FBWRITE);
    if (s->run) return;
    v->fw = f->w;
    v->fh = f->h;
    for (int p = 0; p < v->npe; p++) {
        int x = v->x0 + p % v->R, y = v->y0 + p / v->R;
        v->inside[p] = ov->inside[p];
        if (!ov->inside[p]) continue;
        const uint8_t *c = f->rgb + 3 * ((size_t)y * (size_t)f->w + (size_t)x);
        v->rgb[p] = cmd_texel(c[0], c[1], c[2]);
    }
}

/* Stream words of REGION, each TRI and SHADE, in order. */
static void command_words(vec_region *v, const cmdbuf *one, const cmd_tri_fmt *fmt)
{
    size_t i = 0;
    int k = 0;
    char msg[200];
    while (i < one->n) {
        cmd_view c;
        if (cmd_next(one->w, one->n, &i, fmt, &c, msg, sizeof msg)) return;
        if (c.h.op == CMD_REGION) v->img[0].word = c.at;
        if (c.h.op == CMD_TRI) k++;
        if (c.h.op == CMD_SHADE)
            for (int j = k + 1; j < v->nimg; j++) v->img[j].word = c.at;
    }
}

static void fields(vec_region *v, const pn_config *cfg)
{
    mach_cfg mc;
    char msg[600];
    render_mach_cfg(cfg, 0, 1, &mc);
    mprog_map(&mc, &v->map, msg, sizeof msg); /* checked by render_check */
    v->nf = 0;
    for (int i = 0; i < v->map.n; i++) {
        const pemem_field *m = &v->map.f[i];
        if (m->bits == 0) continue; /* absent in this configuration (en2 without machine.overlap) */
        vec_rfield *f = &v->f[v->nf++];
        *f = (vec_rfield){.bits = m->bits, .off = m->off, .map = i, .first = m->first, .last = m->last};
        snprintf(f->name, sizeof f->name, "%s", m->name);
    }
    static const char *const extra[] = {"cov", "pass", "rgb"};
    for (int e = 0; e < 3; e++) {
        vec_rfield *f = &v->f[v->nf++];
        *f = (vec_rfield){.bits = e < 2 ? 1 : 24, .off = -1, .map = -1 - e,
                          .first = e < 2 ? MPROG_S_TRIANGLES : MPROG_S_FBWRITE,
                          .last = e < 2 ? MPROG_S_TRIANGLES : MPROG_S_FBWRITE};
        snprintf(f->name, sizeof f->name, "%s", extra[e]);
    }
}

int vec_region_run(const pn_config *cfg, const cmdbuf *one, int clocked, vec_region *v, char *msg, size_t n)
{
    memset(v, 0, sizeof *v);
    fields(v, cfg);
    int R = cfg->region, nimg0 = -1;
    v->rgb = calloc((size_t)R * R, sizeof *v->rgb);
    v->inside = calloc((size_t)R * R, 1);
    if (!v->rgb || !v->inside) { snprintf(msg, n, "out of memory"); return -1; }
    for (int run = 0; run < 2; run++) {
        snap s = {v, run, 0, 0, 0, -1};
        v->nimg = 0;
        mach_obs ob = {&s, o_region, o_tri, NULL, o_pe, o_shade, run ? ~(uint64_t)0 : 0};
        render_result r = {0};
        int rc = render_machine(cfg, one, clocked, 1, &ob, &r, msg, n);
        int regions = rc ? 0 : (int)r.ms.regions;
        render_result_free(&r);
        if (rc) return -1;
        if (s.err) { snprintf(msg, n, "out of memory"); return -1; }
        if (regions != 1 || (nimg0 >= 0 && v->nimg != nimg0)) {
            snprintf(msg, n, "the stream holds %d regions, not one", regions);
            return -1;
        }
        nimg0 = v->nimg;
    }
    cmd_tri_fmt fmt = {cfg->edge_width, cfg->depth_width, cfg->normal_width};
    command_words(v, one, &fmt);
    return 0;
}

void vec_region_free(vec_region *v)
{
    free(v->mem[0]);
    free(v->mem[1]);
    free(v->img);
    free(v->bits);
    free(v->rgb);
    free(v->inside);
    free(v->paths);
    memset(v, 0, sizeof *v);
}

int vec_region_word(const vec_region *v, int f, int k, int p, pn_u128 *val)
{
    const vec_rfield *fd = &v->f[f];
    int step = v->img[k].step;
    if (step < fd->first || step > fd->last) return 0;
    if (fd->map == VEC_RF_RGB) {
        *val = v->rgb[p];
        return v->inside[p];
    }
    if (fd->map < 0) { /* cov, pass: the TRI images */
        if (strncmp(v->img[k].name, "tri.", 4)) return 0;
        *val = v->bits[((size_t)k * 2 + (size_t)(fd->map == VEC_RF_PASS)) * (size_t)v->npe + (size_t)p];
        return 1;
    }
    pemem m0 = {&v->map, v->npe, v->nw, v->mem[0] + (size_t)k * (size_t)v->npe * (size_t)v->nw};
    pemem m1 = {&v->map, v->npe, v->nw, v->mem[1] + (size_t)k * (size_t)v->npe * (size_t)v->nw};
    *val = pemem_get(&m0, p, fd->map);
    return *val == pemem_get(&m1, p, fd->map);
}

/* ---- files ---- */

static void upper(const char *s, char *d, size_t n)
{
    size_t i = 0;
    for (; s[i] && i + 1 < n; i++) d[i] = s[i] == '.' ? '_' : (char)toupper((unsigned char)s[i]);
    d[i] = 0;
}

static const char *base_of(const char *p)
{
    const char *b = strrchr(p, '/');
    return b ? b + 1 : p;
}

static int hex_file(FILE *fp, const vec_region *v, int f, const char *prefix)
{
    const vec_rfield *fd = &v->f[f];
    int nd = (fd->bits + 3) / 4;
    char line[40];
    fprintf(fp, "// pnsim region vectors: field %s, %d bits, of %s.map\n", fd->name, fd->bits, base_of(prefix));
    fprintf(fp, "// %d images of %d words (processor p = y %d + x), image k from word k %d\n", v->nimg, v->npe, v->R,
            v->npe);
    for (int k = 0; k < v->nimg; k++) {
        fprintf(fp, "// image %d %s\n", k, v->img[k].name);
        for (int p = 0; p < v->npe; p++) {
            pn_u128 x;
            if (vec_region_word(v, f, k, p, &x)) vec_put_hex(line, x, nd);
            else memset(line, 'x', (size_t)nd);
            line[nd] = '\n';
            fwrite(line, 1, (size_t)nd + 1, fp);
        }
    }
    return ferror(fp) ? -1 : 0;
}

static int map_file(FILE *fp, const vec_region *v, const char *prefix)
{
    const char *b = base_of(prefix);
    fprintf(fp, "pnsim-region 1\nstream %s.pnc\n", b);
    fprintf(fp, "region %d x0 %d y0 %d r %d\n", v->region, v->x0, v->y0, v->R);
    fprintf(fp, "images %d\n", v->nimg);
    for (int k = 0; k < v->nimg; k++)
        fprintf(fp, "image %d %s step %s word %zu\n", k, v->img[k].name, mprog_step_names[v->img[k].step],
                v->img[k].word);
    fprintf(fp, "fields %d\n", v->nf);
    for (int f = 0; f < v->nf; f++) {
        const vec_rfield *fd = &v->f[f];
        fprintf(fp, "field %s bits %d off %d live %s..%s file %s.%s.hex\n", fd->name, fd->bits, fd->off,
                mprog_step_names[fd->first], mprog_step_names[fd->last], b, fd->name);
    }
    return ferror(fp) ? -1 : 0;
}

static int svh_file(FILE *fp, const vec_region *v, const char *prefix)
{
    char u[32];
    fprintf(fp, "// pnsim vectors gen --unit region: localparams of %s.map\n", base_of(prefix));
    fprintf(fp, "localparam integer RV_R = %d;\nlocalparam integer RV_NPE = %d;\n", v->R, v->npe);
    fprintf(fp, "localparam integer RV_REGION = %d;\nlocalparam integer RV_X0 = %d;\nlocalparam integer RV_Y0 = %d;\n",
            v->region, v->x0, v->y0);
    fprintf(fp, "localparam integer RV_NIMG = %d;\nlocalparam integer RV_NTRI = %d;\n", v->nimg, v->nimg - 4);
    fprintf(fp, "localparam integer RV_MEM_BITS = %d;\n", v->map.memory_bits);
    for (int k = 0; k < v->nimg; k++) {
        upper(v->img[k].name, u, sizeof u);
        fprintf(fp, "localparam integer RV_IMG_%s = %d;\n", u, k);
    }
    for (int f = 0; f < v->nf; f++) {
        upper(v->f[f].name, u, sizeof u);
        fprintf(fp, "localparam integer RV_%s_BITS = %d;\n", u, v->f[f].bits);
        if (v->f[f].off >= 0) fprintf(fp, "localparam integer RV_%s_OFF = %d;\n", u, v->f[f].off);
    }
    return ferror(fp) ? -1 : 0;
}

typedef int (*writer)(FILE *, const vec_region *, int, const char *);

/* The outset keeps path pointers: every path lives in v->paths. */
static int put_file(outset *os, const char *path, int (*w)(FILE *, const vec_region *, const char *),
                    const vec_region *v, const char *prefix, int f, writer wf)
{
    const char *t = outset_add(os, path);
    if (!t) return PN_EXIT_USAGE;
    FILE *fp = fopen(t, "wb");
    if (!fp) return err_usage("cannot write %s: %s", path, strerror(errno));
    int bad = w ? w(fp, v, prefix) : wf(fp, v, f, prefix);
    if (fclose(fp) || bad) return err_usage("cannot write %s: write error", path);
    return 0;
}

int vec_region_write(vec_region *v, const pn_config *cfg, const pnc_host *h, const cmdbuf *one,
                     const char *prefix, outset *os)
{
    free(v->paths);
    if (!(v->paths = malloc((size_t)(v->nf + 3) * sizeof *v->paths))) return err_usage("out of memory");
    char(*path)[AFILE_PATH_MAX] = v->paths;
    for (int i = 0; i < v->nf + 3; i++) {
        int r = i == 0   ? snprintf(path[i], AFILE_PATH_MAX, "%s.pnc", prefix)
                : i == 1 ? snprintf(path[i], AFILE_PATH_MAX, "%s.map", prefix)
                : i == 2 ? snprintf(path[i], AFILE_PATH_MAX, "%s.svh", prefix)
                         : snprintf(path[i], AFILE_PATH_MAX, "%s.%s.hex", prefix, v->f[i - 3].name);
        if (r < 0 || r >= AFILE_PATH_MAX) return err_usage("cannot write %s...: path too long", prefix);
    }
    const char *t = outset_add(os, path[0]);
    if (!t) return PN_EXIT_USAGE;
    FILE *fp = fopen(t, "wb");
    if (!fp) return err_usage("cannot write %s: %s", path[0], strerror(errno));
    int bad = pnc_write(fp, cfg, h, one);
    if (fclose(fp) || bad) return err_usage("cannot write %s: write error", path[0]);
    if (put_file(os, path[1], map_file, v, prefix, 0, NULL)) return PN_EXIT_USAGE;
    if (put_file(os, path[2], svh_file, v, prefix, 0, NULL)) return PN_EXIT_USAGE;
    for (int f = 0; f < v->nf; f++)
        if (put_file(os, path[3 + f], NULL, v, prefix, f, hex_file)) return PN_EXIT_USAGE;
    return 0;
}

/* ---- verification ---- */

int vec_region_is_map(const char *path)
{
    FILE *fp = fopen(path, "rb");
    char b[16] = "";
    int ok = fp && fread(b, 1, 15, fp) == 15 && !memcmp(b, "pnsim-region 1\n", 15);
    if (fp) fclose(fp);
    return ok;
}

typedef struct rmap {
    char stream[1024];
    int region, x0, y0, R, nimg, nf;
    struct { char name[16], file[1024]; int bits, off; } f[VEC_REGION_MAXF];
} rmap;

/* name in the folder of path (names in a map are file names). */
static void beside(const char *path, const char *name, char *out, size_t n)
{
    const char *slash = strrchr(path, '/');
    size_t d = slash ? (size_t)(slash - path + 1) : 0, k = strlen(name);
    if (d + k + 1 > n) d = k = 0;
    memcpy(out, path, d);
    memcpy(out + d, name, k);
    out[d + k] = 0;
}

static int read_map(const char *path, rmap *m)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) return err_usage("cannot read %s: %s", path, strerror(errno));
    char line[2200];
    int ln = 0, rc = 0, k, nimg = 0, nf = 0;
    memset(m, 0, sizeof *m);
    while (!rc && fgets(line, sizeof line, fp)) {
        ln++;
        char a[1100], b[64], c[64], d[64];
        int x, y, z;
        line[strcspn(line, "\n")] = 0;
        if (ln == 1) { if (strcmp(line, "pnsim-region 1")) rc = err_usage("%s:1: not a region map", path); continue; }
        if (sscanf(line, "stream %1023s", m->stream) == 1) continue;
        if (sscanf(line, "region %d x0 %d y0 %d r %d", &m->region, &m->x0, &m->y0, &m->R) == 4) continue;
        if (sscanf(line, "images %d", &m->nimg) == 1 && m->nimg > 0 && m->nimg <= (1 << 24)) continue;
        if (sscanf(line, "image %d %63s step %63s word %d", &k, b, c, &x) == 4 && k == nimg && k < m->nimg) {
            nimg++; /* the names are the writer's comments: the replay names its own */
            continue;
        }
        if (sscanf(line, "fields %d", &m->nf) == 1 && m->nf > 0 && m->nf <= VEC_REGION_MAXF) continue;
        if (sscanf(line, "field %63s bits %d off %d live %63s file %1023s", b, &y, &z, d, a) == 5 && nf < m->nf) {
            snprintf(m->f[nf].name, 16, "%.15s", b);
            m->f[nf].bits = y;
            m->f[nf].off = z;
            beside(path, a, m->f[nf].file, sizeof m->f[nf].file);
            nf++;
            continue;
        }
        rc = err_usage("%s:%d: not a region map line: '%.60s'", path, ln, line);
    }
    fclose(fp);
    if (!rc && (!m->stream[0] || !m->R || nimg != m->nimg || nf != m->nf || !nf))
        rc = err_usage("%s: incomplete region map (stream, region, images, fields)", path);
    if (!rc) {
        char s[sizeof m->stream];
        memcpy(s, m->stream, sizeof s);
        beside(path, s, m->stream, sizeof m->stream);
    }
    return rc;
}

/* A field file's words in $readmemh syntax (// comments, @address,
 * white space): nd hex digits or x digits each; the line of every word. */
static int read_words(const char *path, int bits, size_t nwant, pn_u128 *val, uint8_t *def, uint32_t *line)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) return err_usage("cannot read %s: %s", path, strerror(errno));
    int nd = (bits + 3) / 4, ln = 1, c, rc = 0;
    size_t at = 0, got = 0;
    char tok[80];
    for (c = fgetc(fp); c != EOF && !rc;) {
        if (c == '\n') { ln++; c = fgetc(fp); continue; }
        if (isspace(c)) { c = fgetc(fp); continue; }
        if (c == '/') {
            if ((c = fgetc(fp)) != '/') { rc = err_usage("%s:%d: '/' that starts no // comment", path, ln); break; }
            while (c != EOF && c != '\n') c = fgetc(fp);
            continue;
        }
        size_t n = 0;
        while (c != EOF && !isspace(c) && c != '/') {
            if (n + 1 < sizeof tok) tok[n++] = (char)c;
            c = fgetc(fp);
        }
        tok[n] = 0;
        if (tok[0] == '@') {
            char *e;
            unsigned long long a = strtoull(tok + 1, &e, 16);
            if (!tok[1] || *e || a > nwant) { rc = err_usage("%s:%d: bad address '%s'", path, ln, tok); break; }
            at = (size_t)a;
            continue;
        }
        if (at >= nwant) { rc = err_usage("%s:%d: more than %zu words", path, ln, nwant); break; }
        int xs = 0, bad = (int)n > nd || n == 0;
        pn_u128 v = 0;
        for (size_t i = 0; i < n && !bad; i++) {
            int d = tolower((unsigned char)tok[i]);
            if (d == 'x' || d == 'z') xs++;
            else if (isxdigit(d)) v = v << 4 | (pn_u128)(d <= '9' ? d - '0' : d - 'a' + 10);
            else bad = 1;
        }
        if (bad || v > pn_mask(bits))
            { rc = err_usage("%s:%d: '%.40s' is not a %d-bit hex word", path, ln, tok, bits); break; }
        val[at] = v;
        def[at] = xs == 0;
        line[at] = (uint32_t)ln;
        at++;
        got++;
    }
    fclose(fp);
    if (!rc && got != nwant) rc = err_usage("%s: %zu words, the map says %zu", path, got, nwant);
    return rc;
}

int vec_region_verify(const char *mapfile, const char *ignore, uint64_t max_errors, uint64_t *checked,
                      uint64_t *mismatches)
{
    rmap *m = calloc(1, sizeof *m);
    if (!m) return err_usage("out of memory");
    int rc = read_map(mapfile, m);
    pnc_file pf;
    memset(&pf, 0, sizeof pf);
    vec_region v;
    memset(&v, 0, sizeof v);
    char msg[1200], why[1400];
    if (!rc) rc = pnc_read(m->stream, &pf);
    if (!rc && render_check(&pf.cfg, msg, sizeof msg)) rc = err_usage("%s: CONFIG section: %s", m->stream, msg);
    if (!rc && vec_region_run(&pf.cfg, &pf.cb, 1, &v, msg, sizeof msg)) {
        pnc_where(&pf, msg, why, sizeof why);
        rc = err_usage("%s: %s", m->stream, why);
    }
    if (!rc && (v.region != m->region || v.R != m->R || v.nimg != m->nimg || v.nf != m->nf))
        rc = err_usage("%s: the map (region %d, R %d, %d images, %d fields) is not that of its stream (region %d, R %d, "
                       "%d images, %d fields)", mapfile, m->region, m->R, m->nimg, m->nf, v.region, v.R, v.nimg, v.nf);
    for (int f = 0; !rc && f < v.nf; f++)
        if (strcmp(m->f[f].name, v.f[f].name) || m->f[f].bits != v.f[f].bits || m->f[f].off != v.f[f].off)
            rc = err_usage("%s: field %d is %s:%d at %d in the map, %s:%d at %d in the stream's configuration", mapfile,
                           f, m->f[f].name, m->f[f].bits, m->f[f].off, v.f[f].name, v.f[f].bits, v.f[f].off);
    /* --ignore names fields of the map */
    uint8_t skip[VEC_REGION_MAXF] = {0};
    if (!rc && ignore) {
        char list[1024];
        snprintf(list, sizeof list, "%s", ignore);
        char *save = NULL;
        for (char *t = strtok_r(list, ",", &save); t && !rc; t = strtok_r(NULL, ",", &save)) {
            int k = 0;
            while (k < v.nf && strcmp(v.f[k].name, t)) k++;
            if (k == v.nf) rc = err_usage("vectors verify: --ignore %s: the region map has no field named '%s'", t, t);
            else skip[k] = 1;
        }
    }
    size_t nw = (size_t)v.nimg * (size_t)v.npe;
    pn_u128 *val = rc ? NULL : malloc(nw * sizeof *val);
    uint8_t *def = rc ? NULL : malloc(nw);
    uint32_t *line = rc ? NULL : malloc(nw * sizeof *line);
    if (!rc && (!val || !def || !line)) rc = err_usage("out of memory");
    *checked = *mismatches = 0;
    for (int f = 0; !rc && f < v.nf; f++) {
        if (skip[f]) continue;
        if ((rc = read_words(m->f[f].file, v.f[f].bits, nw, val, def, line))) break;
        int nd = (v.f[f].bits + 3) / 4;
        for (int k = 0; k < v.nimg; k++)
            for (int p = 0; p < v.npe; p++) {
                pn_u128 want;
                size_t i = (size_t)k * (size_t)v.npe + (size_t)p;
                if (!vec_region_word(&v, f, k, p, &want)) continue;
                ++*checked;
                if (def[i] && val[i] == want) continue;
                if (++*mismatches > max_errors) continue;
                char g[40], e[40];
                if (def[i]) vec_put_hex(g, val[i], nd); else memset(g, 'x', (size_t)nd);
                vec_put_hex(e, want, nd);
                g[nd] = e[nd] = 0;
                printf("%s:%u: image %s, processor %d (x %d, y %d): got %s expected %s\n", m->f[f].file, line[i],
                       v.img[k].name, p, p % v.R, p / v.R, g, e);
            }
    }
    free(val);
    free(def);
    free(line);
    vec_region_free(&v);
    pnc_free(&pf);
    free(m);
    return rc ? rc : *mismatches ? 1 : 0;
}
