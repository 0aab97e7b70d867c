/* err.h — the one way pnsim reports bad input: one line on stderr,
 * "pnsim: <what is wrong>", and exit status 2 from the command.
 *
 * Messages quote input (file names, lines of files, option values), so
 * every message passes through err_escape on its way out: a byte a
 * terminal would act on (a control character, an ANSI escape, a stray
 * byte) is shown as \xNN, never written raw. */
#ifndef ERR_H
#define ERR_H

#include <stddef.h>

#define PN_EXIT_OK 0
#define PN_EXIT_FAIL 1  /* a check or comparison failed */
#define PN_EXIT_USAGE 2 /* bad usage or bad input */

/* Print "pnsim: <message>" and return PN_EXIT_USAGE. */
int err_usage(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* Print "pnsim: <message>" (no return-code policy). */
void err_msg(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* The len bytes of s as printable text into dst (n bytes, always
 * terminated when n > 0): printable ASCII and well-formed printable UTF-8
 * are kept; tab, newline and carriage return become \t \n \r; every other
 * byte (C0 and C1 controls, DEL, ESC, malformed UTF-8) becomes \xNN.
 * Returns the length of the whole escaped text (as snprintf does). */
size_t err_escape(char *dst, size_t n, const char *s, size_t len);

/* Until err_capture(NULL, 0), this thread's messages go into buf (the
 * first one, without "pnsim: ", escaped as on stderr) instead of stderr:
 * a sweep turns a refused configuration into a row with the reason. */
void err_capture(char *buf, size_t n);

#endif
