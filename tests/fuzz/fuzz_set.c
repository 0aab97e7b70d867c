/* fuzz_set — "--set section.key=value" arguments: each line of the input
 * is one argument to config_set (as the command line gives them, without
 * NUL bytes), then the one validation every command runs. */
#include "fuzz.h"
#include "config/config.h"
#include "render/render.h"
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pn_config c;
    config_defaults(&c);
    char *s = (char *)fz_str(data, size);
    for (char *save = NULL, *a = strtok_r(s, "\n", &save); a; a = strtok_r(NULL, "\n", &save)) {
        fz_begin();
        int rc = config_set(&c, a);
        fz_contract(rc, fz_end(), "config_set");
        if (rc) return 0;
    }
    char msg[1100];
    if (render_check(&c, msg, sizeof msg) && !msg[0]) fz_fail("render_check refused without a reason");
    return 0;
}
