/* Messages quote input safely: err_escape byte by byte, and the messages
 * of the parsers (BPT, INI configuration, --set, vector files) when the
 * input holds control bytes, ANSI escapes and malformed UTF-8. */
#include "tu.h"
#include "config/config.h"
#include "geom/bpt.h"
#include "util/err.h"

static void esc_is(const char *in, size_t len, const char *want)
{
    char out[256];
    size_t n = err_escape(out, sizeof out, in, len);
    TU_CHECK(!strcmp(out, want), "escape of [%.*s]: got [%s], want [%s]", (int)len, in, out, want);
    TU_CHECK(n == strlen(want), "escape of [%s]: length %zu, want %zu", want, n, strlen(want));
}
#define ESC(lit, want) esc_is(lit, sizeof lit - 1, want)

static void test_escape_bytes(void **st)
{
    (void)st;
    ESC("plain text: 1..3 'x' \\ ~", "plain text: 1..3 'x' \\ ~");
    ESC("a\fb", "a\\x0cb");
    ESC("\x1b[31mred\x1b[0m", "\\x1b[31mred\\x1b[0m");
    ESC("t\tn\nr\r", "t\\tn\\nr\\r");
    ESC("\x7f\x01", "\\x7f\\x01");
    esc_is("a\0b", 3, "a\\x00b");
    /* printable UTF-8 stays: e-acute, the minus sign, an emoji */
    ESC("caf\xc3\xa9 \xe2\x88\x92 \xf0\x9f\x99\x82", "caf\xc3\xa9 \xe2\x88\x92 \xf0\x9f\x99\x82");
    /* C1 controls (U+009B is CSI), 8-bit CSI, overlong, surrogate, cut short, beyond U+10FFFF */
    ESC("\xc2\x9b" "2J", "\\xc2\\x9b2J");
    ESC("\x9b" "2J", "\\x9b2J");
    ESC("\xc0\xaf", "\\xc0\\xaf");
    ESC("\xe0\x80\xaf", "\\xe0\\x80\\xaf");
    ESC("\xed\xa0\x80", "\\xed\\xa0\\x80");
    ESC("\xe2\x88", "\\xe2\\x88");
    ESC("\xf4\x90\x80\x80", "\\xf4\\x90\\x80\\x80");
    ESC("\xc3" "A", "\\xc3A");
}

static void test_escape_truncates(void **st)
{
    (void)st;
    char out[6];
    size_t n = err_escape(out, sizeof out, "ab\x1b" "cd", 5);
    assert_int_equal(n, 8); /* "ab\x1bcd" */
    assert_string_equal(out, "ab\\x1");
    n = err_escape(out, 0, "abc", 3);
    assert_int_equal(n, 3);
}

/* Every byte of the captured message is printable ASCII but its newline. */
static void printable(const char *msg)
{
    size_t n = strlen(msg);
    for (size_t i = 0; i + 1 < n; i++)
        TU_CHECK(msg[i] >= 0x20 && msg[i] < 0x7f, "raw byte 0x%02x at %zu of [%s]", (unsigned char)msg[i], i, msg);
}

static void test_bpt_message(void **st)
{
    (void)st;
    bezier_patch *pp;
    int n;
    /* the mutation fuzz finding of issue 14: a form feed echoed raw */
    FILE *f = tu_text_file("1\n3\f3\n");
    tu_capture_begin();
    int rc = bpt_read_stream(f, "ff.bpt", &pp, &n);
    const char *msg = tu_capture_end();
    fclose(f);
    assert_int_equal(rc, 2);
    tu_one_line(msg, "ff.bpt:2: expected the degrees 'du dv' of patch 1 of 1 (integers 1..7), got '3\\x0c3'");
    printable(msg);
    f = tu_text_file("\x1b]0;owned\x07\x1b[2J\n");
    tu_capture_begin();
    rc = bpt_read_stream(f, "\x1b[31mred.bpt", &pp, &n);
    msg = tu_capture_end();
    fclose(f);
    assert_int_equal(rc, 2);
    tu_one_line(msg, "\\x1b[31mred.bpt:1: expected the patch count (an integer 1..1000000), got "
                     "'\\x1b]0;owned\\x07\\x1b[2J'");
    printable(msg);
}

static void test_config_messages(void **st)
{
    (void)st;
    pn_config c;
    config_defaults(&c);
    tu_capture_begin();
    int rc = config_set(&c, "normal.bits=1\x1b[8m");
    const char *msg = tu_capture_end();
    assert_int_equal(rc, 2);
    tu_one_line(msg, "normal.bits: '1\\x1b[8m' is not an integer in 4..32");
    tu_capture_begin();
    rc = config_set(&c, "norm\ral.bits=1");
    msg = tu_capture_end();
    assert_int_equal(rc, 2);
    tu_one_line(msg, "unknown configuration key 'norm\\ral.bits'");
    printable(msg);
    char path[] = "/tmp/pnsim_test_err_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    static const char ini[] = "[machine]\nregion = 3\x9b" "2J\n";
    assert_int_equal(write(fd, ini, sizeof ini - 1), (ssize_t)(sizeof ini - 1));
    close(fd);
    tu_capture_begin();
    rc = config_load_file(&c, path);
    msg = tu_capture_end();
    unlink(path);
    assert_int_equal(rc, 2);
    tu_one_line(msg, ":2: machine.region: '3\\x9b2J' is not an integer in 4..512");
    printable(msg);
}

static void test_vector_message(void **st)
{
    (void)st;
    FILE *f = tu_text_file("// pnsim-vectors 2\n// \x1b[1munit: sqrt\n");
    char err[512];
    vec_reader *r = vec_reader_open(f, "v.vec", err, sizeof err);
    fclose(f);
    assert_null(r);
    tu_capture_begin();
    err_msg("%s", err);
    const char *msg = tu_capture_end();
    tu_one_line(msg, "v.vec:2: unknown header '\\x1b[1munit: sqrt'");
    printable(msg);
}

int main(void)
{
    const struct CMUnitTest t[] = {
        cmocka_unit_test(test_escape_bytes), cmocka_unit_test(test_escape_truncates),
        cmocka_unit_test(test_bpt_message),  cmocka_unit_test(test_config_messages),
        cmocka_unit_test(test_vector_message),
    };
    return cmocka_run_group_tests(t, NULL, NULL);
}
