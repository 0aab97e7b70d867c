#include "sweep/cost.h"
#include "pee.h"
#include "report/area.h"
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

const char *const cost_names[COST_NCOL] = {"hw.area.pee_cells", "hw.area.renorm_cells", "area_cells"};

static area_table *table;
static char table_id[4200] = "none";
static pthread_once_t once = PTHREAD_ONCE_INIT;

/* docs/area.csv beside the executable (the top of the tree), or PNSIM_AREA. */
static void load(void)
{
    char path[4096], err[256];
    const char *env = getenv("PNSIM_AREA");
    if (env) {
        snprintf(path, sizeof path, "%s", env);
    } else {
        ssize_t n = readlink("/proc/self/exe", path, sizeof path - 32);
        if (n <= 0) return;
        path[n] = 0;
        char *slash = strrchr(path, '/');
        if (!slash) return;
        strcpy(slash + 1, "docs/area.csv");
    }
    if (!(table = area_load(path, err, sizeof err))) return;
    FILE *f = fopen(path, "rb");
    uint64_t h = 14695981039346656037ull;
    for (int c; f && (c = fgetc(f)) != EOF;) h = (h ^ (unsigned char)c) * 1099511628211ull;
    if (f) fclose(f);
    snprintf(table_id, sizeof table_id, "%s %016llx", path, (unsigned long long)h);
}

const char *cost_table_id(void)
{
    pthread_once(&once, load);
    return table_id;
}

/* One evaluator's cells, or NAN. */
static double evaluator(int deg, int width, int region)
{
    char params[32];
    snprintf(params, sizeof params, "deg=%d", deg);
    double chain = area_cells(table, "pee_xchain", width, params);
    pee_cfg c = {deg, width, region};
    return chain < 0 ? NAN : chain * (double)pee_adders(&c) / deg;
}

void cost_values(const pn_config *cfg, char v[COST_NCOL][32])
{
    pthread_once(&once, load);
    double pee = NAN, ren = NAN;
    if (table) {
        pee = evaluator(1, cfg->edge_width, cfg->region) + evaluator(1, cfg->depth_width, cfg->region) +
              evaluator(cfg->max_degree, cfg->normal_width, cfg->region);
        if (cfg->sqrt_radix == cfg->div_radix && cfg->div_radix == cfg->mul_radix) {
            char params[48];
            snprintf(params, sizeof params, "radix=%d frac=%d", cfg->div_radix, cfg->unit_frac);
            double c = area_cells(table, "renorm", cfg->normal_bits, params);
            ren = c < 0 ? NAN : c;
        }
    }
    double all = pee + (double)cfg->region * cfg->region * ren;
    const double x[COST_NCOL] = {pee, ren, all};
    for (int k = 0; k < COST_NCOL; k++) {
        if (isnan(x[k])) v[k][0] = 0;
        else snprintf(v[k], 32, "%.6g", x[k]);
    }
}
