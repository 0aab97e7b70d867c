/* ini.c — the INI line reader (ini.h). */
#include "util/ini.h"
#include <ctype.h>
#include <errno.h>
#include <string.h>

void ini_open(ini_reader *r, FILE *fp, const char *path)
{
    memset(r, 0, sizeof *r);
    r->fp = fp;
    r->path = path;
}

char *ini_trim(char *s)
{
    while (isspace((unsigned char)*s)) s++;
    char *e = s + strlen(s);
    while (e > s && isspace((unsigned char)e[-1])) *--e = 0;
    return s;
}

int ini_next(ini_reader *r, char *msg, size_t n)
{
    errno = 0;
    while (fgets(r->buf, sizeof r->buf, r->fp)) {
        r->line++;
        snprintf(r->where, sizeof r->where, "%s:%d: ", r->path, r->line);
        if (!strchr(r->buf, '\n') && !feof(r->fp)) {
            snprintf(msg, n, "%sline longer than %zu bytes", r->where, sizeof r->buf - 2);
            return INI_ERR;
        }
        char *h = strpbrk(r->buf, "#;");
        if (h) *h = 0;
        char *s = ini_trim(r->buf);
        if (!*s) continue;
        if (*s == '[') {
            char *e = strchr(s, ']');
            if (!e || e[1]) { snprintf(msg, n, "%sbad section header", r->where); return INI_ERR; }
            *e = 0;
            r->name = ini_trim(s + 1);
            r->value = NULL;
            return INI_SECTION;
        }
        char *eq = strchr(s, '=');
        if (!eq || eq == s) { snprintf(msg, n, "%sexpected key = value", r->where); return INI_ERR; }
        *eq = 0;
        r->name = ini_trim(s);
        r->value = ini_trim(eq + 1);
        if (!*r->name) { snprintf(msg, n, "%sexpected key = value", r->where); return INI_ERR; }
        if (!*r->value) { snprintf(msg, n, "%s%s has no value", r->where, r->name); return INI_ERR; }
        return INI_KEY;
    }
    if (ferror(r->fp)) {
        snprintf(msg, n, "cannot read %s: %s", r->path, strerror(errno ? errno : EIO));
        return INI_ERR;
    }
    return INI_END;
}
