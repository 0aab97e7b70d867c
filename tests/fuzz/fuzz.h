/* fuzz.h — what every fuzz target shares (tests/fuzz/fuzz_*.c).
 *
 * A target defines LLVMFuzzerTestOneInput and calls one of pnsim's real
 * parsing entry points on the input.  It is built two ways: with
 * libFuzzer (make fuzz, clang -fsanitize=fuzzer,address,undefined) and
 * with replay.c's main as a plain ASan+UBSan binary that runs the corpus
 * files (make test).  Beyond what the sanitizers catch, a target aborts
 * when the error contract breaks: a refused input gives exactly one
 * printable "pnsim: " line, an accepted one none.
 */
#ifndef FUZZ_H
#define FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The input as a file: a path that opens it (an in-memory file behind
 * /proc/self/fd), rewritten for each input. */
const char *fz_path(const uint8_t *data, size_t size);
/* The input as an open stream (the file of fz_path); close it. */
FILE *fz_file(const uint8_t *data, size_t size);
/* The input as a string (NUL bytes end it early, as on a command line). */
const char *fz_str(const uint8_t *data, size_t size);

/* Collects what the code under test writes to stderr until fz_end. */
void fz_begin(void);
/* The collected text ("" if none); valid until the next fz_begin. */
const char *fz_end(void);

/* The error contract: rc 0 and no message, or rc 2 and one message
 * line "pnsim: ..." with no byte a terminal acts on.  Aborts otherwise. */
void fz_contract(int rc, const char *msg, const char *what);
/* Aborts with a note naming the broken expectation. */
void fz_fail(const char *fmt, ...) __attribute__((format(printf, 1, 2), noreturn));

#endif
