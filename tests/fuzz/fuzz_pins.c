/* fuzz_pins — the pin map of `pnsim hil`: hil_pins_read, then the checks
 * against a 64-line chip and the fields of an 8-bit square-root unit. */
#include "fuzz.h"
#include "hil/hil_pins.h"
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static hil_pins m;
    char msg[600];
    FILE *f = fz_file(data, size);
    msg[0] = 0;
    int rc = hil_pins_read(&m, f, "fuzz.ini", msg, sizeof msg);
    fclose(f);
    if (rc != 0 && rc != -1) fz_fail("hil_pins_read: status %d", rc);
    if (rc && (!msg[0] || strchr(msg, '\n'))) fz_fail("refused without one line: [%s]", msg);
    if (rc) return 0;
    for (int i = 0; i < m.npin; i++)
        if (m.pin[i].off < 0 || m.pin[i].off > HIL_MAX_OFFSET || hil_pins_at(&m, m.pin[i].off) == NULL)
            fz_fail("pin %d: offset %d", i, m.pin[i].off);
    if (hil_pins_check_chip(&m, "chip", 64, msg, sizeof msg) && !msg[0]) fz_fail("chip check without a reason");
    hil_fieldset in = {1, {"x"}, {8}}, out = {1, {"q"}, {4}};
    if (hil_pins_check_fields(&m, &in, &out, "sqrt", msg, sizeof msg) && !msg[0]) fz_fail("field check without a reason");
    return 0;
}
