/* Sweeps: the grid and its row order, auto keys, the CSV, the journal, and
 * rows that are bit for bit what pnsim render gives (frames, streams and
 * statistics), whatever the thread count. */
#include "tu.h"
#include "config/autokey.h"
#include "config/config.h"
#include "render/render.h"
#include "setup/setup.h"
#include "sweep/context.h"
#include "sweep/cost.h"
#include "sweep/grid.h"
#include "sweep/journal.h"
#include "sweep/rows.h"
#include "sweep/runner.h"
#include "util/err.h"
#include <fcntl.h>

static int add_quiet(grid *g, const char *name, const char *spec)
{
    tu_capture_begin();
    int rc = grid_add(g, name, spec);
    const char *err = tu_capture_end();
    if (rc) tu_one_line(err, "");
    return rc;
}

static void test_grid_specs(void **st)
{
    (void)st;
    grid g;
    grid_init(&g);
    assert_int_equal(grid_add(&g, "normal.bits", "8..12"), 0);
    assert_int_equal(grid_add(&g, "shade.frac", "10..16:3"), 0);
    assert_int_equal(grid_add(&g, "renorm.mode", "divide,reciprocal"), 0);
    assert_int_equal(grid_add(&g, "machine.clock_mhz", "40..41:0.5"), 0);
    assert_int_equal(grid_add(&g, "view", "default,spout"), 0);
    assert_int_equal(grid_add(&g, "normals", "exact,linear,poly:3"), 0);
    assert_int_equal(g.ax[0].n, 5);
    assert_string_equal(g.ax[0].val[4], "12");
    assert_int_equal(g.ax[1].n, 3); /* 10 13 16 */
    assert_string_equal(g.ax[1].val[2], "16");
    assert_string_equal(g.ax[3].val[1], "40.5");
    assert_int_equal(grid_finish(&g), 0);
    assert_int_equal(g.nrows, 2LL * 3 * 5 * 3 * 2 * 3);
    assert_int_equal(grid_rows_per_context(&g), 5 * 3 * 2 * 3);
    /* nested-loop order: scene axes outermost, the last --grid fastest */
    int sc[GRID_NSCENE], ix[GRID_MAX_AXES];
    grid_digits(&g, 0, sc, ix);
    for (int a = 0; a < 4; a++) assert_int_equal(ix[a], 0);
    grid_digits(&g, 1, sc, ix);
    assert_int_equal(ix[3], 1);
    assert_int_equal(ix[2], 0);
    grid_digits(&g, 3 * 5 * 2 * 3, sc, ix); /* the next normal mode */
    assert_int_equal(sc[GRID_NORMALS], 1);
    assert_int_equal(sc[GRID_VIEW], 0);
    grid_digits(&g, g.nrows - 1, sc, ix);
    assert_int_equal(sc[GRID_VIEW], 1);
    assert_int_equal(sc[GRID_NORMALS], 2);
    assert_int_equal(ix[0], 4);
    assert_int_equal(ix[3], 2);
    grid_free(&g);

    /* bad specs: exit 2, one line */
    static const char *const bad[][2] = {
        {"normal.nosuch", "1,2"}, {"normal.bits", ""},     {"normal.bits", "12..8"}, {"normal.bits", "8..12:0"},
        {"normal.bits", "8..40"}, {"normal.bits", "8,,9"}, {"normal.bits", "8,9,8"}, {"normal.qmode", "TRN..RND"},
        {"normal.bits", "a..b"},  {"renorm.mode", "fast"}, {"tess", "0"},          {"size", "64"},
        {"normals", "cubic"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        grid_init(&g);
        assert_int_equal(add_quiet(&g, bad[i][0], bad[i][1]), PN_EXIT_USAGE);
        grid_free(&g);
    }
    grid_init(&g);
    assert_int_equal(grid_add(&g, "normal.bits", "8"), 0);
    assert_int_equal(add_quiet(&g, "normal.bits", "9"), PN_EXIT_USAGE); /* twice */
    grid_free(&g);
}

static void test_csv(void **st)
{
    (void)st;
    char *v[] = {"1", "a,b", "say \"hi\"", "", "x\ny"};
    char *line = rows_encode(v, 5);
    assert_string_equal(line, "1,\"a,b\",\"say \"\"hi\"\"\",,\"x\ny\"\n");
    /* a record round-trips, a quoted LF included */
    char **f;
    int n;
    line[strlen(line) - 1] = 0;
    assert_int_equal(rows_decode(line, &f, &n), 0);
    assert_int_equal(n, 5);
    for (int i = 0; i < 5; i++) assert_string_equal(f[i], v[i]);
    rows_fields_free(f, n);
    static const char *const bad[] = {"a,\"b", "a,\"b\"c", "a,b\"c", "a\rb", "a\nb", "a,b\n"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) TU_CHECK(rows_decode(bad[i], &f, &n) == -1, "%zu", i);
    assert_int_equal(rows_decode("", &f, &n), 0); /* one empty field */
    assert_int_equal(n, 1);
    rows_fields_free(f, n);
    free(line);
    /* the whole-file reader: records, not lines; a NUL, a cut-short or a
     * short record is named by its record number */
    static const char good[] = "row,reason\n0,\"two\nlines\"\n1,\n";
    rows_table t;
    assert_int_equal(rows_parse(good, sizeof good - 1, "g.csv", &t), 0);
    assert_int_equal(t.ncol, 2);
    assert_int_equal(t.nrow, 2);
    assert_string_equal(t.row[0][1], "two\nlines");
    assert_string_equal(t.line[0], "0,\"two\nlines\"\n");
    assert_string_equal(t.row[1][1], "");
    rows_table_free(&t);
#define BT(s, m) {s, sizeof s - 1, m}
    static const struct { const char *buf; size_t len; const char *msg; } bt[] = {
        BT("", "g.csv: empty file"),
        BT("row,reason\n0,x", "g.csv:2: record does not end"),
        BT("row,reason\n0,\"x\n", "g.csv:2: record does not end"),
        BT("row,reason\n0\n", "g.csv:2: 1 fields, the header has 2"),
        BT("row,reason\n0,a\0b\n", "g.csv:2: malformed"),
        BT("row,\"re\"ason\n", "g.csv:1: malformed"),
    };
#undef BT
    for (size_t i = 0; i < sizeof bt / sizeof bt[0]; i++) {
        tu_capture_begin();
        TU_CHECK(rows_parse(bt[i].buf, bt[i].len, "g.csv", &t) == PN_EXIT_USAGE, "%zu", i);
        tu_one_line(tu_capture_end(), bt[i].msg);
        assert_null(t.row);
        assert_null(t.head);
    }
    /* the columns are render --stats' names */
    rows_cols c;
    assert_int_equal(rows_columns(&c), 0);
    static const char *const need[] = {"row", "status", "reason", "scene", "view", "size", "normals", "normal.bits",
                                       "renorm.frac", "angle.max", "angle.mean", "angle.p99", "angle.p99_9",
                                       "color.max", "color.mean", "color.psnr_db", "color.over_1",
                                       "coverage.mismatch", "pixels.excluded", "overflow.pee.edge",
                                       "saturate.store.normal", "frame.cycles", "phase.renorm.cycles",
                                       "frame.time_s", "hw.pee.normal.adder_bits", "hw.pee.edge.reg_bits",
                                       "hw.pe.memory_bits_used", "hw.renorm.latency", "stream.words"};
    for (size_t i = 0; i < sizeof need / sizeof need[0]; i++) TU_CHECK(rows_find(&c, need[i]) >= 0, "%s", need[i]);
    assert_true(rows_find(&c, "region.0.cycles") < 0); /* varies with the grid: not a column */
    rows_cols_free(&c);
}

static void test_auto_keys(void **st)
{
    (void)st;
    pn_config c;
    config_defaults(&c);
    assert_int_equal(config_set(&c, "renorm.frac=auto"), 0);
    assert_int_equal(config_set(&c, "machine.pe_memory_bits=auto"), 0);
    assert_int_equal(config_set(&c, "normal.width=auto"), 0);
    assert_int_equal(config_set(&c, "shade.frac=auto"), 0);
    tu_capture_begin();
    assert_int_equal(config_set(&c, "normal.qmode=auto"), PN_EXIT_USAGE); /* no rule */
    tu_one_line(tu_capture_end(), "auto");
    for (int nb = 12; nb <= 32; nb += 4) {
        char s[64];
        snprintf(s, sizeof s, "normal.bits=%d", nb);
        assert_int_equal(config_set(&c, s), 0);
        pn_config r = c;
        assert_int_equal(autokey_resolve(&r), 0);
        assert_int_equal(r.unit_frac, nb - 2);
        assert_int_equal(r.normal_width, nb + 53); /* degree 9 over 128 x 128: fdiff_guard_bits */
        assert_int_equal(r.shade_frac, nb - 4 < 14 ? nb - 4 : 14);
        char msg[512];
        assert_int_equal(render_check(&r, msg, sizeof msg), 0);
        /* the least memory that fits: one bit less does not */
        r.pe_memory_bits--;
        assert_int_not_equal(render_check(&r, msg, sizeof msg), 0);
        assert_non_null(strstr(msg, "does not fit"));
    }
    /* a concrete value clears the mark */
    assert_int_equal(config_set(&c, "renorm.frac=12"), 0);
    pn_config r = c;
    assert_int_equal(autokey_resolve(&r), 0);
    assert_int_equal(r.unit_frac, 12);
    /* a derived value out of its key's range is refused, naming the key:
     * below 12 bits no lighting format fits in place (shade.frac >= 8) */
    assert_int_equal(config_set(&c, "normal.bits=11"), 0);
    r = c;
    tu_capture_begin();
    assert_int_equal(autokey_resolve(&r), PN_EXIT_USAGE);
    tu_one_line(tu_capture_end(), "shade.frac=auto");
    assert_int_equal(config_set(&c, "shade.frac=12"), 0);
    assert_int_equal(config_set(&c, "normal.bits=4"), 0);
    assert_int_equal(config_set(&c, "renorm.frac=auto"), 0);
    r = c;
    tu_capture_begin();
    assert_int_equal(autokey_resolve(&r), PN_EXIT_USAGE);
    tu_one_line(tu_capture_end(), "renorm.frac=auto");
}

/* ---- rows against pnsim render -------------------------------------------- */

static context ctx;

static int ctx_setup(void **st)
{
    (void)st;
    const char *v[GRID_NSCENE] = {"teapot", "", "", "", "64x64", ""};
    return context_open(&ctx, v, NULL, 2) || context_regions(&ctx, 32, 2) || tu_scratch_make();
}

static int ctx_teardown(void **st)
{
    (void)st;
    context_close(&ctx);
    tu_scratch_remove();
    return 0;
}

static void frames_equal(const render_result *a, const render_result *b)
{
    size_t np = (size_t)a->f.w * a->f.h;
    assert_int_equal(a->f.w, b->f.w);
    assert_memory_equal(a->f.rgb, b->f.rgb, 3 * np);
    assert_memory_equal(a->f.n, b->f.n, 3 * np * sizeof(float));
    assert_memory_equal(a->f.surf, b->f.surf, np * sizeof(int));
    assert_int_equal(a->stream_words, b->stream_words);
    assert_memory_equal(a->ms.cycles, b->ms.cycles, sizeof a->ms.cycles);
}

static void stats_equal(const render_result *a, const render_result *b, const pn_config *c, const setup_opts *o)
{
    stats x = {0}, y = {0};
    render_stats(a, c, o, &x);
    render_stats(b, c, o, &y);
    assert_int_equal(x.n, y.n);
    for (int i = 0; i < x.n; i++) {
        assert_string_equal(x.l[i].name, y.l[i].name);
        TU_CHECK(!strcmp(x.l[i].value, y.l[i].value), "%s: %s vs %s", x.l[i].name, x.l[i].value, y.l[i].value);
    }
    stats_free(&x);
    stats_free(&y);
}

static const char *const configs[] = {
    "",
    "normal.bits=16 renorm.frac=auto shade.frac=11 machine.pe_memory_bits=auto",
    "normal.width=40 edge.width=30",
    "machine.region=16 renorm.mode=reciprocal renorm.div_radix=4",
};

static void apply(pn_config *c, const char *sets)
{
    char buf[256], *save = NULL;
    snprintf(buf, sizeof buf, "%s", sets);
    for (char *t = strtok_r(buf, " ", &save); t; t = strtok_r(NULL, " ", &save)) assert_int_equal(config_set(c, t), 0);
}

static void test_rows_are_render(void **st)
{
    (void)st;
    for (size_t i = 0; i < sizeof configs / sizeof configs[0]; i++) {
        pn_config c, d;
        config_defaults(&c);
        config_set(&c, "machine.region=32");
        apply(&c, configs[i]);
        d = c;
        render_result a, b;
        render_cmp ca, cb;
        char why[512];
        assert_int_equal(context_eval(&ctx, &c, &a, &ca, why, sizeof why), 0);
        /* what pnsim render does: the whole setup, the machine, --ref */
        assert_int_equal(autokey_resolve(&d), 0);
        assert_int_equal(render_run(&ctx.s, &ctx.m, &d, &ctx.so, 0, 3, &b), 0);
        assert_int_equal(render_compare(&ctx.s, &ctx.m, &ctx.so, &b, &cb, NULL, NULL), 0);
        frames_equal(&a, &b);
        stats_equal(&a, &b, &d, &ctx.so);
        assert_memory_equal(&ca.cs, &cb.cs, sizeof ca.cs);
        render_result_free(&a);
        render_result_free(&b);
    }
}

/* The kept differences give the stream setup_frame gives, word for word. */
static void test_cached_stream(void **st)
{
    (void)st;
    for (size_t i = 0; i < sizeof configs / sizeof configs[0]; i++) {
        pn_config c;
        config_defaults(&c);
        config_set(&c, "machine.region=32");
        apply(&c, configs[i]);
        assert_int_equal(autokey_resolve(&c), 0);
        cmdbuf a, b;
        setup_stats sa, sb;
        assert_int_equal(setup_quant(ctx.ex, &c, 1, &a, &sa), 0);
        setup_opts o = ctx.so;
        o.threads = 2;
        assert_int_equal(setup_frame(&ctx.s, &ctx.m, &c, &o, &b, &sb), 0);
        assert_int_equal(a.n, b.n);
        assert_memory_equal(a.w, b.w, a.n * sizeof *a.w);
        assert_int_equal(a.nexact, b.nexact);
        assert_memory_equal(a.exact, b.exact, a.nexact * sizeof *a.exact);
        assert_true(sa.drift_meas_max_lsb == sb.drift_meas_max_lsb);
        assert_true(sa.drift_meas_max_lsb <= sa.drift_max_lsb); /* measured within the bound */
        cmdbuf_free(&a);
        cmdbuf_free(&b);
    }
}

/* A refused configuration is a row with the reason, not an abort. */
static void test_infeasible_row(void **st)
{
    (void)st;
    rows_cols cols;
    assert_int_equal(rows_columns(&cols), 0);
    pn_config c;
    config_defaults(&c);
    config_set(&c, "machine.region=32");
    config_set(&c, "shade.frac=16"); /* 224 bits > 208 */
    char **v = context_row(&ctx, &cols, 7, &c);
    assert_non_null(v);
    assert_string_equal(v[ROWS_ROW], "7");
    assert_string_equal(v[ROWS_STATUS], "infeasible");
    assert_non_null(strstr(v[ROWS_REASON], "does not fit"));
    assert_string_equal(v[rows_find(&cols, "angle.max")], "");
    assert_string_equal(v[rows_find(&cols, "shade.frac")], "16");
    assert_string_equal(v[rows_find(&cols, "scene")], "teapot");
    rows_fields_free(v, cols.n);
    rows_cols_free(&cols);
}

typedef struct collect {
    const rows_cols *cols;
    char *line[8];
} collect;

static const context *make8(void *x, long long i, long long *row, pn_config *c)
{
    (void)x;
    *row = i;
    config_defaults(c);
    config_set(c, "machine.region=32");
    char s[64];
    snprintf(s, sizeof s, "normal.bits=%lld", 12 + i);
    config_set(c, s);
    config_set(c, "renorm.frac=auto");
    config_set(c, "machine.pe_memory_bits=auto");
    return &ctx;
}

static int keep8(void *x, long long i, long long row, char **v)
{
    (void)row;
    collect *c = x;
    c->line[i] = rows_encode(v, c->cols->n);
    rows_fields_free(v, c->cols->n);
    return 0;
}

static void test_threads(void **st)
{
    (void)st;
    rows_cols cols;
    assert_int_equal(rows_columns(&cols), 0);
    collect a = {&cols, {0}}, b = {&cols, {0}};
    int n = (int)tu_iters(8, 4);
    assert_int_equal(runner_eval(&cols, n, 1, make8, keep8, &a), 0);
    assert_int_equal(runner_eval(&cols, n, 3, make8, keep8, &b), 0);
    for (int i = 0; i < n; i++) {
        assert_string_equal(a.line[i], b.line[i]);
        free(a.line[i]);
        free(b.line[i]);
    }
    rows_cols_free(&cols);
}

/* Cells from the shipped area table: present for a family it has, growing
 * with the widths, empty for one it lacks. */
static void test_cost(void **st)
{
    (void)st;
    pn_config c;
    config_defaults(&c);
    char a[COST_NCOL][32], b[COST_NCOL][32];
    cost_values(&c, a);
    TU_CHECK(strcmp(cost_table_id(), "none"), "docs/area.csv not read");
    for (int k = 0; k < COST_NCOL; k++) TU_CHECK(*a[k], "%s empty at the defaults", cost_names[k]);
    c.normal_bits = 24;
    c.normal_width = 112;
    cost_values(&c, b);
    for (int k = 0; k < COST_NCOL; k++) TU_CHECK(atof(b[k]) > atof(a[k]), "%s: %s !> %s", cost_names[k], b[k], a[k]);
    c.unit_frac = 14; /* the table has renorm at frac 16 only */
    cost_values(&c, b);
    assert_string_equal(b[1], "");
    assert_string_equal(b[2], "");
    assert_true(*b[0]);
    rows_cols cols;
    assert_int_equal(rows_columns(&cols), 0);
    assert_int_equal(rows_find(&cols, "area_cells"), cols.n - 1);
    rows_cols_free(&cols);
}

/* ---- the journal ------------------------------------------------------------ */

static void test_journal(void **st)
{
    (void)st;
    const char *p = tu_path("j.journal");
    journal j;
    assert_int_equal(journal_open(&j, p, "abc shard 0/1"), 0);
    assert_int_equal(journal_append(&j, 0, "0,ok,x\n"), 0);
    assert_int_equal(journal_append(&j, 2, "2,ok,\"a,b\"\n"), 0);
    /* a second sweep on the same output is refused while this one runs */
    journal k;
    tu_capture_begin();
    assert_int_equal(journal_open(&k, p, "abc shard 0/1"), PN_EXIT_USAGE);
    tu_one_line(tu_capture_end(), "in use");
    journal_close(&j, 0);
    /* a torn tail (a crash mid-write) and a corrupted line end the journal */
    FILE *f = fopen(p, "a");
    fputs("00000000 3,ok,y\n", f); /* wrong check */
    fputs("12345678 4,o", f);      /* cut short */
    fclose(f);
    assert_int_equal(journal_open(&j, p, "abc shard 0/1"), 0);
    assert_int_equal(j.n, 2);
    assert_int_equal(j.row[1], 2);
    assert_string_equal(j.line[1], "2,ok,\"a,b\"\n");
    assert_int_equal(journal_append(&j, 5, "5,ok,\n"), 0);
    journal_close(&j, 0);
    assert_int_equal(journal_open(&j, p, "abc shard 0/1"), 0);
    assert_int_equal(j.n, 3); /* the torn lines were cut off, the new row follows */
    assert_int_equal(j.row[2], 5);
    journal_close(&j, 0);
    /* another sweep's journal is refused, and left alone */
    tu_capture_begin();
    assert_int_equal(journal_open(&j, p, "abd shard 0/1"), PN_EXIT_USAGE);
    tu_one_line(tu_capture_end(), "different sweep");
    assert_int_equal(journal_open(&j, p, "abc shard 0/1"), 0);
    assert_int_equal(j.n, 3);
    journal_close(&j, 1);
    assert_int_equal(access(p, F_OK), -1);
    /* the reader alone, on text: a record with a quoted LF is one row; a
     * torn record ends the valid part where it starts */
    static const char txt[] = "# pnsim sweep journal 1 id\n"
                              "919ddbf8 0,\"a\nb\"\n"
                              "2a9f5ec9 1,ok,\"x"; /* cut inside its quotes */
    journal_init(&j);
    long long good = journal_parse(&j, txt, sizeof txt - 1, "id");
    assert_int_equal(good, (long long)strlen("# pnsim sweep journal 1 id\n919ddbf8 0,\"a\nb\"\n"));
    assert_int_equal(j.n, 1);
    assert_string_equal(j.line[0], "0,\"a\nb\"\n");
    journal_close(&j, 0);
    journal_init(&j);
    assert_int_equal(journal_parse(&j, txt, 10, "id"), 0); /* a header cut short: begin again */
    tu_capture_begin();
    assert_int_equal(journal_parse(&j, txt, sizeof txt - 1, "ie"), -1);
    tu_one_line(tu_capture_end(), "different sweep");
    journal_close(&j, 0);
}

int main(void)
{
    setenv("PNSIM_AREA", "docs/area.csv", 1); /* tests run from the top of the tree */
    const struct CMUnitTest plain[] = {
        cmocka_unit_test(test_grid_specs),
        cmocka_unit_test(test_csv),
        cmocka_unit_test(test_auto_keys),
        cmocka_unit_test(test_cost),
    };
    const struct CMUnitTest frames[] = {
        cmocka_unit_test(test_rows_are_render), cmocka_unit_test(test_cached_stream),
        cmocka_unit_test(test_infeasible_row),  cmocka_unit_test(test_threads),
        cmocka_unit_test(test_journal),
    };
    int rc = cmocka_run_group_tests(plain, NULL, NULL);
    return rc | cmocka_run_group_tests(frames, ctx_setup, ctx_teardown);
}
