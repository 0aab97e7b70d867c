/* The area table reader (sim/report/area.c): the shipped docs/area.csv
 * (present, well-formed, cells growing with width) and the lookup and
 * interpolation on small tables with known answers. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "report/area.h"
#include "tu.h"


/* ---- the shipped table ---------------------------------------------------- */

#define SHIPPED "docs/area.csv"

/* Families the cost model needs, and the parameters that pick each. */
static const struct { const char *unit, *params; } needed[] = {
    { "isqrt", "radix=2" },          { "isqrt", "radix=4" },
    { "idiv", "radix=2 frac=0" },    { "idiv", "radix=2 frac=16" },
    { "idiv", "radix=4 frac=0" },    { "idiv", "radix=4 frac=16" },
    { "imul", "radix=2 signed=0" },  { "imul", "radix=2 signed=1" },
    { "imul", "radix=4 signed=0" },  { "imul", "radix=4 signed=1" },
    { "pee_xchain", "deg=1" },       { "pee_xchain", "deg=3" },
    { "pee_xchain", "deg=9" },
    { "renorm", "radix=2 frac=16" }, { "renorm", "radix=4 frac=16" },
};

/* The raw CSV, parsed independently of area.c: unit, the parameter
 * fields as one string, width, and every number. */
typedef struct raw_row { char unit[32], params[64]; int width; double v[16]; } raw_row;

static int raw_load(raw_row *rows, int max, char hdr[][32], int *ncol)
{
    FILE *f = fopen(SHIPPED, "r");
    assert_non_null(f);
    char line[1024];
    int n = 0;
    assert_non_null(fgets(line, sizeof line, f));
    line[strcspn(line, "\n")] = 0;
    *ncol = 0;
    for (char *t = strtok(line, ","); t; t = strtok(NULL, ",")) strcpy(hdr[(*ncol)++], t);
    while (n < max && fgets(line, sizeof line, f)) {
        raw_row *r = &rows[n++];
        memset(r, 0, sizeof *r);
        char *s = line, *fld[32];
        int k = 0;
        line[strcspn(line, "\n")] = 0;
        for (;;) { fld[k++] = s; char *c = strchr(s, ','); if (!c) break; *c = 0; s = c + 1; }
        assert_int_equal(k, *ncol);
        strcpy(r->unit, fld[0]);
        r->width = atoi(fld[1]);
        for (int i = 2; i < 7; i++) { strcat(r->params, fld[i]); strcat(r->params, "/"); }
        for (int i = 7; i < k; i++) r->v[i - 7] = atof(fld[i]);
    }
    fclose(f);
    return n;
}

static int col(char hdr[][32], int ncol, const char *name)
{
    for (int i = 7; i < ncol; i++)
        if (!strcmp(hdr[i], name)) return i - 7;
    fail_msg("no column %s", name);
    return -1;
}

/* The row's parameters as "radix=2 frac=0" (empty fields left out). */
static void row_params(const raw_row *r, char *p, size_t n)
{
    static const char *const pk[] = { "radix", "frac", "signed", "deg", "r" };
    char tmp[64];
    strcpy(tmp, r->params);
    p[0] = 0;
    char *s = tmp;
    for (int i = 0; i < 5; i++) {
        char *sl = strchr(s, '/');
        *sl = 0;
        size_t l = strlen(p);
        if (*s) snprintf(p + l, n - l, "%s%s=%s", l ? " " : "", pk[i], s);
        s = sl + 1;
    }
}

/* Every key=value of want is a word of have. */
static int has_all(const char *have, const char *want)
{
    char w[128], h[140];
    snprintf(w, sizeof w, "%s", want);
    snprintf(h, sizeof h, " %s ", have);
    for (char *t = strtok(w, " "); t; t = strtok(NULL, " ")) {
        char pat[64];
        snprintf(pat, sizeof pat, " %s ", t);
        if (!strstr(h, pat)) return 0;
    }
    return 1;
}

static void test_shipped_well_formed(void **st)
{
    (void)st;
    static raw_row rows[1000];
    char hdr[32][32], err[256];
    int ncol;
    int n = raw_load(rows, 1000, hdr, &ncol);
    static const char *const head[] = { "unit", "width", "radix", "frac", "signed", "deg", "r",
                                        "and", "nand", "or", "nor", "xor", "xnor", "mux", "not",
                                        "other", "flip_flops", "total_cells", "adder_bits", "reg_bits" };
    assert_int_equal(ncol, (int)(sizeof head / sizeof head[0]));
    for (int i = 0; i < ncol; i++) assert_string_equal(hdr[i], head[i]);
    assert_true(n >= 60);
    int ff = col(hdr, ncol, "flip_flops"), tot = col(hdr, ncol, "total_cells");
    int ab = col(hdr, ncol, "adder_bits");
    for (int i = 0; i < n; i++) {
        /* total = gates by type + flip-flops */
        double s = 0;
        for (int k = 0; k <= ff; k++) s += rows[i].v[k];
        assert_true(s == rows[i].v[tot]);
        assert_true(rows[i].v[ff] > 0 && rows[i].v[tot] > rows[i].v[ff]);
        /* within a family, cells, flip-flops and adder bits grow with width */
        for (int j = 0; j < n; j++)
            if (!strcmp(rows[i].unit, rows[j].unit) && !strcmp(rows[i].params, rows[j].params) &&
                rows[j].width > rows[i].width) {
                assert_true(rows[j].v[tot] > rows[i].v[tot]);
                assert_true(rows[j].v[ff] > rows[i].v[ff]);
                assert_true(rows[j].v[ab] > rows[i].v[ab]);
            }
    }
    area_table *t = area_load(SHIPPED, err, sizeof err);
    if (!t) fail_msg("%s", err);
    assert_int_equal(area_rows(t), n);
    /* the reader answers every grid point with the row's own value, and
     * every needed family is there with at least 4 widths */
    for (int i = 0; i < n; i++) {
        char p[128];
        row_params(&rows[i], p, sizeof p);
        double v;
        if (area_value(t, rows[i].unit, rows[i].width, p, "total_cells", &v, err, sizeof err))
            fail_msg("%s %d %s: %s", rows[i].unit, rows[i].width, p, err);
        assert_true(v == rows[i].v[tot]);
    }
    for (size_t k = 0; k < sizeof needed / sizeof needed[0]; k++) {
        int widths = 0;
        for (int i = 0; i < n; i++) {
            char p[128];
            row_params(&rows[i], p, sizeof p);
            if (strcmp(rows[i].unit, needed[k].unit) || !has_all(p, needed[k].params)) continue;
            double v = area_cells(t, needed[k].unit, rows[i].width, needed[k].params);
            assert_true(v == rows[i].v[tot]);
            widths++;
        }
        if (widths < 4) fail_msg("%s %s: %d widths", needed[k].unit, needed[k].params, widths);
    }
    /* between grid points: linear interpolation of the two neighbours */
    double c32 = area_cells(t, "isqrt", 32, "radix=2"), c48 = area_cells(t, "isqrt", 48, "radix=2");
    double c40 = area_cells(t, "isqrt", 40, "radix=2"), c36 = area_cells(t, "isqrt", 36, "radix=2");
    assert_true(c32 > 0 && c48 > c32);
    assert_true(fabs(c40 - (c32 + c48) / 2) < 1e-9);
    assert_true(fabs(c36 - (0.75 * c32 + 0.25 * c48)) < 1e-9);
    /* the machine's widths: renorm at nb = 20 and the 96-bit normal x-chain */
    assert_true(area_cells(t, "renorm", 20, "radix=2 frac=16") > area_cells(t, "renorm", 16, "radix=2 frac=16"));
    assert_true(area_cells(t, "pee_xchain", 96, "deg=9") > area_cells(t, "pee_xchain", 96, "deg=3"));
    area_free(t);
}

/* ---- lookup on small tables ----------------------------------------------- */

static const char *write_csv(const char *name, const char *text)
{
    static char p[512];
    snprintf(p, sizeof p, "%s/%s", tu_scratch_dir(), name);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return p;
}

static const char small[] =
    "unit,width,radix,frac,signed,deg,r,total_cells,flip_flops\n"
    "alu,8,2,0,,,,100,10\n"
    "alu,16,2,0,,,,180,20\n"
    "alu,32,2,0,,,,400,40\n"
    "alu,8,4,0,,,,150,11\n"
    "alu,16,4,0,,,,260,21\n"
    "alu,8,2,8,,,,120,12\n"
    "chain,16,,,,3,128,500,60\n";

static void test_lookup(void **st)
{
    (void)st;
    char err[256];
    area_table *t = area_load(write_csv("s.csv", small), err, sizeof err);
    if (!t) fail_msg("%s", err);
    assert_int_equal(area_rows(t), 7);
    double v;
    /* grid points, both columns */
    assert_true(area_cells(t, "alu", 16, "radix=2 frac=0") == 180);
    assert_int_equal(area_value(t, "alu", 32, "radix=2 frac=0", "flip_flops", &v, err, sizeof err), 0);
    assert_true(v == 40);
    /* interpolation: 8..16 and 16..32 are separate segments */
    assert_true(area_cells(t, "alu", 12, "radix=2 frac=0") == 140);
    assert_true(area_cells(t, "alu", 24, "radix=2 frac=0") == 290);
    assert_true(area_cells(t, "alu", 10, "radix=4 frac=0") == 150 + 110.0 * 2 / 8);
    /* extrapolation from the nearest two */
    assert_true(area_cells(t, "alu", 64, "radix=2 frac=0") == 400 + 220.0 * 32 / 16);
    assert_true(area_cells(t, "alu", 4, "radix=2 frac=0") == 100 - 80.0 * 4 / 8);
    /* parameters may be in any order, and a unit without parameters needs none */
    assert_true(area_cells(t, "alu", 16, "frac=0 radix=2") == 180);
    assert_true(area_cells(t, "chain", 16, "") == 500);
    assert_true(area_cells(t, "chain", 16, "deg=3 r=128") == 500);
    assert_true(area_cells(t, "chain", 16, NULL) == 500);
    /* errors */
    struct { const char *unit; int w; const char *p, *col, *want; } bad[] = {
        { "alu", 16, "radix=2", "total_cells", "more than one" },          /* frac 0 and 8 */
        { "alu", 16, "", "total_cells", "more than one" },
        { "alu", 16, "radix=3", "total_cells", "no alu rows" },
        { "fpu", 16, "", "total_cells", "no unit 'fpu'" },
        { "alu", 16, "radix=2 frac=0", "luts", "no column 'luts'" },
        { "alu", 16, "depth=2", "total_cells", "unknown parameter 'depth'" },
        { "alu", 16, "radix", "total_cells", "not key=value" },
        { "alu", 16, "radix=two", "total_cells", "not a non-negative integer" },
        { "alu", 16, "radix=2 radix=2", "total_cells", "given twice" },
        { "alu", 12, "radix=2 frac=8", "total_cells", "1 row, none at width 12" },
        { "chain", 32, "", "total_cells", "1 row, none at width 32" },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err[0] = 0;
        assert_int_equal(area_value(t, bad[i].unit, bad[i].w, bad[i].p, bad[i].col, &v, err, sizeof err), -1);
        if (!strstr(err, bad[i].want)) fail_msg("case %zu: '%s' lacks '%s'", i, err, bad[i].want);
        if (!strcmp(bad[i].col, "total_cells"))
            assert_true(area_cells(t, bad[i].unit, bad[i].w, bad[i].p) == -1);
    }
    area_free(t);
}

static void test_malformed(void **st)
{
    (void)st;
    struct { const char *text, *want; } bad[] = {
        { "", "empty file" },
        { "unit,width,total_cells\n", "no rows" },
        { "width,unit,total_cells\nalu,8,1\n", ":1: the header must begin with unit,width" },
        { "unit,width,total_cells\nalu,8,1\nalu,16\n", ":3: 2 fields, the header has 3" },
        { "unit,width,total_cells\nalu,8,1\nalu,16,1,2\n", ":3: 4 fields, the header has 3" },
        { "unit,width,total_cells\nalu,x,1\n", ":2: width 'x' is not an integer" },
        { "unit,width,total_cells\nalu,0,1\n", ":2: width '0'" },
        { "unit,width,total_cells\nalu,8,many\n", ":2: total_cells 'many' is not a non-negative number" },
        { "unit,width,total_cells\nalu,8,-3\n", ":2: total_cells '-3'" },
        { "unit,width,total_cells\nalu,8,\n", ":2: total_cells ''" },
        { "unit,width,radix,total_cells\nalu,8,r2,1\n", ":2: radix 'r2' is not a non-negative integer" },
        { "unit,width,total_cells\n,8,1\n", ":2: bad unit name" },
        { "unit,width,total_cells\nalu,8,1\nalu,16,2\nalu,8,3\n", ":4: alu width 8 appears twice (line 2)" },
        { "unit,width,total_cells,total_cells\nalu,8,1,1\n", ":1: column total_cells appears twice" },
    };
    char err[256];
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err[0] = 0;
        area_table *t = area_load(write_csv("m.csv", bad[i].text), err, sizeof err);
        assert_null(t);
        if (!strstr(err, bad[i].want)) fail_msg("case %zu: '%s' lacks '%s'", i, err, bad[i].want);
        assert_non_null(strstr(err, "m.csv"));
    }
    /* the same width in two families is fine */
    area_table *t = area_load(write_csv("ok.csv", "unit,width,radix,total_cells\nalu,8,2,1\nalu,8,4,2\n"), err, sizeof err);
    assert_non_null(t);
    assert_true(area_cells(t, "alu", 8, "radix=4") == 2);
    area_free(t);
    char p[512];
    snprintf(p, sizeof p, "%s/missing.csv", tu_scratch_dir());
    assert_null(area_load(p, err, sizeof err));
    assert_non_null(strstr(err, "missing.csv"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_well_formed),
        cmocka_unit_test(test_lookup),
        cmocka_unit_test(test_malformed),
    };
    return cmocka_run_group_tests(tests, tu_scratch_setup, tu_scratch_teardown);
}
