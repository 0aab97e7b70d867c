/* opt.h — one option parser for every pnsim command, so every command
 * takes "--name value", "--name=value", "-o value", "--help", and reports a
 * bad option the same way (one line naming the option, exit 2).
 *
 *   static const opt_def defs[] = {{"width", 1}, {"signed", 0}, {"o", 1}, {0}};
 *   optp p; opt_init(&p, "vectors gen", argc, argv);
 *   for (int k; (k = opt_next(&p, defs)) != OPT_END;) switch (k) { ... }
 */
#ifndef OPT_H
#define OPT_H

typedef struct opt_def {
    const char *name; /* without dashes; one letter means "-x" */
    int has_arg;
} opt_def;

typedef struct optp {
    const char *cmd; /* for messages: "pnsim <cmd>: ..." */
    int argc, i;
    char **argv;
    const char *val; /* the option's value, or the positional argument */
    const char *name;
} optp;

enum { OPT_END = -1, OPT_POS = -2, OPT_ERR = -3, OPT_HELP = -4 };

/* argv[0] is the first word after the command's name. */
void opt_init(optp *p, const char *cmd, int argc, char **argv);
/* Index into defs, or OPT_POS (p->val), OPT_HELP, OPT_END, or OPT_ERR
 * (message already printed). */
int opt_next(optp *p, const opt_def *defs);

/* Value parsers: 0 on success, else print "<cmd>: --opt: ..." and return -1. */
int opt_long(const optp *p, long lo, long hi, long *out);
int opt_u64(const optp *p, unsigned long long *out);
int opt_double(const optp *p, double lo, double hi, double *out);
int opt_size(const optp *p, int maxdim, int *w, int *h); /* "WxH" */
/* 1 if s ends in suffix (ASCII case-insensitive) and is longer than it. */
int opt_has_suffix(const char *s, const char *suffix);
/* "pnsim CMD ARG..." with each argument quoted for a POSIX shell where
 * it needs it; malloc'd (NULL if memory runs out). */
char *opt_cmdline(const char *cmd, int argc, char **argv);
/* Parse a whole decimal string; 0 on success. */
int opt_parse_long(const char *s, long *out);

#endif
