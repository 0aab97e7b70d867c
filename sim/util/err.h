/* err.h — the one way pnsim reports bad input: one line on stderr,
 * "pnsim: <what is wrong>", and exit status 2 from the command. */
#ifndef ERR_H
#define ERR_H

#define PN_EXIT_OK 0
#define PN_EXIT_FAIL 1  /* a check or comparison failed */
#define PN_EXIT_USAGE 2 /* bad usage or bad input */

/* Print "pnsim: <message>" and return PN_EXIT_USAGE. */
int err_usage(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* Print "pnsim: <message>" (no return-code policy). */
void err_msg(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* Until err_capture(NULL, 0), this thread's messages go into buf (the
 * first one, without "pnsim: ") instead of stderr: a sweep turns a refused
 * configuration into a row with the reason. */
#include <stddef.h>
void err_capture(char *buf, size_t n);

#endif
