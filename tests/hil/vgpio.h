/* vgpio.h — the virtual GPIO chip of the tests: its state, kept in a file
 * that every process of a session maps (named by $PNSIM_VGPIO), as the
 * kernel keeps one chip for all processes.  vgpio_shim.c (LD_PRELOAD)
 * serves the GPIO character device from it; vgpio.c creates it.
 *
 * The device on the lines is hil_dev (sim/hil/hil_dev.h): every rising
 * CLK edge written through GPIOHANDLE_SET_LINE_VALUES_IOCTL clocks it.
 * Faults: a line stuck at 0 or 1 (both the host and the device see the
 * forced level), a slow device (DONE late), a dead device (no DONE), and
 * any miswiring by giving the device its own pin map.  With a bridge
 * the device is the Verilog adapter and unit in Icarus (vgpio_bridge.h).
 */
#ifndef VGPIO_H
#define VGPIO_H

#include <stdint.h>
#include "hil/hil_dev.h"

#define VGPIO_MAGIC 0x4f49504756534e50ull /* "PNSVGPIO" */
#define VGPIO_VERSION 2
#define VGPIO_MAX_LINES 256
#define VGPIO_MAJOR 254
#define VGPIO_ENV "PNSIM_VGPIO"

typedef struct vgpio_line {
    uint8_t used, out, active_low;
    uint32_t flags;          /* the request's GPIOHANDLE_REQUEST_* flags */
    int32_t pid;             /* owner */
    uint32_t handle;
    char name[32], consumer[32];
} vgpio_line;

typedef struct vgpio_state {
    uint64_t magic;
    uint32_t version, size;
    int chip_num, nlines;
    char label[32];
    int8_t stuck[VGPIO_MAX_LINES];   /* -1 none, else the forced level */
    uint32_t next_handle;
    uint64_t requests, releases, reclaims, sets, gets;
    uint8_t lv[VGPIO_MAX_LINES];     /* physical levels */
    vgpio_line line[VGPIO_MAX_LINES];
    hil_dev dev;
    char bridge[256];                /* the device in Icarus (vgpio_bridge.h), or "" */
} vgpio_state;

#endif
