/* mkstream — writes the command stream setup builds for a small frame as
 * little-endian 64-bit words (the cmd fuzz target's input), for the seed
 * corpus (seeds.sh):
 *   mkstream SCENE MODE TESS WxH OUT   on fuzz_cmd's machine (region 8,
 *                                      shade.env_size 2) */
#include "config/config.h"
#include "geom/scene.h"
#include "setup/cmdbuf.h"
#include "setup/setup.h"
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
    if (argc != 6) { fprintf(stderr, "usage: mkstream SCENE MODE TESS WxH OUT\n"); return 2; }
    pn_config cfg;
    config_defaults(&cfg);
    cfg.region = 8;
    cfg.env_size = 2;
    scene s;
    mesh m = {0};
    setup_opts so = {0};
    setup_stats st;
    cmdbuf cb;
    if (scene_load(&s, argv[1], NULL, NULL) || setup_parse_mode(argv[2], &so) ||
        sscanf(argv[4], "%dx%d", &so.w, &so.h) != 2 || mesh_tessellate(&s, atoi(argv[3]), &m))
        return 2;
    so.threads = 1;
    if (setup_frame(&s, &m, &cfg, &so, &cb, &st)) return 2;
    FILE *f = fopen(argv[5], "wb");
    if (!f) return 2;
    for (size_t i = 0; i < cb.n; i++)
        for (int b = 0; b < 8; b++) fputc((int)(cb.w[i] >> (8 * b) & 0xff), f);
    int rc = fclose(f) ? 2 : 0;
    cmdbuf_free(&cb);
    mesh_free(&m);
    scene_free(&s);
    return rc;
}
