#include "report/stats.h"
#include "util/afile.h"
#include "util/err.h"
#include "util/ini.h"
#include <errno.h>
#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static stats_line *add(stats *s, const char *name, const char *desc)
{
    if (s->n == s->cap) {
        int cap = s->cap ? 2 * s->cap : 64;
        stats_line *nl = realloc(s->l, sizeof *nl * (size_t)cap);
        if (!nl) return NULL;
        s->l = nl;
        s->cap = cap;
    }
    stats_line *l = &s->l[s->n++];
    snprintf(l->name, sizeof l->name, "%s", name);
    snprintf(l->desc, sizeof l->desc, "%s", desc);
    l->is_text = 0;
    return l;
}

void stats_u64(stats *s, const char *name, unsigned long long v, const char *desc)
{
    stats_line *l = add(s, name, desc);
    if (l) snprintf(l->value, sizeof l->value, "%llu", v);
}

void stats_f(stats *s, const char *name, double v, const char *desc)
{
    stats_line *l = add(s, name, desc);
    if (!l) return;
    if (isfinite(v)) snprintf(l->value, sizeof l->value, "%.6g", v);
    else snprintf(l->value, sizeof l->value, "%s", isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
}

void stats_text(stats *s, const char *name, const char *v, const char *desc)
{
    stats_line *l = add(s, name, desc);
    if (l) { snprintf(l->value, sizeof l->value, "%s", v); l->is_text = 1; }
}

void stats_num(stats *s, const char *name, const char *v, const char *desc)
{
    stats_line *l = add(s, name, desc);
    if (l) snprintf(l->value, sizeof l->value, "%s", v);
}

void stats_free(stats *s)
{
    free(s->l);
    memset(s, 0, sizeof *s);
}

void stats_print(FILE *f, const stats *s, const char *prefix)
{
    int wn = 0, wv = 0;
    for (int i = 0; i < s->n; i++) {
        int a = (int)(strlen(prefix) + strlen(s->l[i].name)), b = (int)strlen(s->l[i].value);
        wn = a > wn ? a : wn;
        if (b <= 24) wv = b > wv ? b : wv; /* a long text (the command line) does not set the column */
    }
    for (int i = 0; i < s->n; i++) {
        int a = (int)(strlen(prefix) + strlen(s->l[i].name));
        fprintf(f, "%s%s%*s  %*s  # %s\n", prefix, s->l[i].name, wn - a, "", wv, s->l[i].value, s->l[i].desc);
    }
}

/* The resolved scene's lines as one JSON object of sections. */
static void scene_json(FILE *j, const char *ini)
{
    json_t *o = json_object(), *sec = NULL;
    FILE *f = fmemopen((void *)ini, strlen(ini), "r");
    if (o && f) {
        ini_reader r;
        ini_open(&r, f, "scene");
        char msg[256];
        for (int t; (t = ini_next(&r, msg, sizeof msg)) > 0;) {
            if (t == INI_SECTION) json_object_set_new(o, r.name, sec = json_object());
            else if (sec) json_object_set_new(sec, r.name, json_string(r.value));
        }
    }
    if (f) fclose(f);
    if (o) json_dumpf(o, j, JSON_INDENT(2) | JSON_PRESERVE_ORDER);
    else fputs("{}", j);
    json_decref(o);
}

int stats_write(const char *txt, const char *json, const stats *s, const pn_config *cfg)
{
    FILE *a = fopen(txt, "w"), *j = a ? fopen(json, "w") : NULL;
    if (!a || !j) {
        int e = errno;
        if (a) fclose(a);
        return err_usage("cannot write %s: %s", afile_shown(a ? json : txt), strerror(e));
    }
    stats_print(a, s, "");
    if (s->scene) fprintf(a, "\n# resolved scene\n%s", s->scene);
    fprintf(a, "\n# resolved configuration\n");
    config_write_ini(a, cfg, 0);
    fprintf(j, "{\n");
    if (s->command) {
        json_t *js = json_string(s->command);
        fprintf(j, "  \"command\": ");
        if (js) json_dumpf(js, j, JSON_ENCODE_ANY);
        json_decref(js);
        fprintf(j, ",\n");
    }
    fprintf(j, "  \"stats\": {");
    for (int i = 0; i < s->n; i++) {
        const char *v = s->l[i].value;
        int num = !s->l[i].is_text && strcmp(v, "inf") && strcmp(v, "-inf") && strcmp(v, "nan");
        fprintf(j, "%s\n    \"%s\": ", i ? "," : "", s->l[i].name);
        if (num) {
            fputs(v, j);
        } else { /* a JSON string, escaped */
            json_t *js = json_string(v);
            if (js) json_dumpf(js, j, JSON_ENCODE_ANY);
            json_decref(js);
        }
    }
    fprintf(j, "\n  },\n");
    if (s->scene) {
        fprintf(j, "  \"scene\": ");
        scene_json(j, s->scene);
        fprintf(j, ",\n");
    }
    fprintf(j, "  \"config\": ");
    config_write_json(j, cfg, "  ");
    fprintf(j, "\n}\n");
    int ba = ferror(a), bj = ferror(j);
    ba |= fclose(a) != 0;
    bj |= fclose(j) != 0;
    return ba || bj ? err_usage("cannot write %s: write error", afile_shown(ba ? txt : json)) : 0;
}
