/* fuzz_ini — machine configuration files (INI): config_load_file over
 * the defaults, then the one validation every command runs. */
#include "fuzz.h"
#include "config/config.h"
#include "render/render.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pn_config c;
    config_defaults(&c);
    fz_begin();
    int rc = config_load_file(&c, fz_path(data, size));
    fz_contract(rc, fz_end(), "config_load_file");
    char msg[1100];
    if (!rc && render_check(&c, msg, sizeof msg) && !msg[0]) fz_fail("render_check refused without a reason");
    return 0;
}
