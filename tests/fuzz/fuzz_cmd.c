/* fuzz_cmd — command streams, the machine's only input: the input's
 * bytes as little-endian 64-bit words run by mach_run on a small machine
 * (8 x 8 processors, 2 x 2 cube-map texels, the default widths), as a stream read from a file
 * is run (no monitor side band). */
#include "fuzz.h"
#include "config/config.h"
#include "render/render.h"
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static mach_cfg mc;
    if (!mc.region) {
        pn_config c;
        config_defaults(&c);
        c.region = 8;
        c.env_size = 2;
        render_mach_cfg(&c, 0, 1, &mc);
    }
    size_t n = size / 8;
    uint64_t *w = malloc(n ? n * 8 : 1);
    if (!w) fz_fail("out of memory");
    for (size_t i = 0; i < n; i++) {
        uint64_t x = 0;
        for (int b = 7; b >= 0; b--) x = x << 8 | data[8 * i + b];
        w[i] = x;
    }
    mach_frame f;
    mach_stats st;
    char msg[600] = "";
    int rc = mach_run(&mc, w, n, NULL, &f, &st, msg, sizeof msg);
    if (rc && !msg[0]) fz_fail("mach_run refused without a reason");
    if (!rc) {
        if (f.w < 1 || f.h < 1 || !f.rgb) fz_fail("accepted without a frame");
        mach_frame_free(&f);
        mach_stats_free(&st);
    }
    free(w);
    return 0;
}
