/* vgpio_bridge.h — the virtual chip's lines wired to a Verilog device in
 * an Icarus process (tests/hdl/tb_hil.v: hdl/hil_top.v, the adapter and a
 * unit) instead of hil_dev, through two named pipes BASE.in and BASE.out.
 *
 * Every change of the lines (each GPIOHANDLE_SET_LINE_VALUES_IOCTL and
 * line request) sends the device's inputs as one line, levels as the
 * device sees them (its own map, active-low inverted), MSB first:
 *   host -> BASE.in    "CRSL DIN\n"        clk rst start load, DIN bus bits
 * and after a rising CLK waits for the device's outputs (registers: they
 * change at no other time):
 *   BASE.out -> host   "D DOUT F\n"        done, DOUT bus bits, the flag
 * ('x' or 'z' from the simulator read as 0; the testbench itself fails
 * on an unknown output after reset).  The process that first drives the
 * lines opens BASE.in, then BASE.out; the simulator opens them in the
 * same order, so neither blocks for ever; it ends when BASE.in closes.
 */
#ifndef VGPIO_BRIDGE_H
#define VGPIO_BRIDGE_H

#include <stddef.h>
#include "vgpio.h"

/* vgpio init --bridge BASE: makes the pipes and BASE.vh, the testbench's
 * parameters (unit, widths, serial or parallel, flag line) from the
 * device's unit and map.  0, or -1 with a message (a unit or flag the
 * Verilog top does not build). */
int vgpio_bridge_init(const char *base, const hil_dev *d, const char *unit, char *msg, size_t n);
/* The lines changed (called with the chip locked): the device sees them;
 * after a rising CLK its answer goes into s->lv.  A simulator that went away ends the process (status 3). */
void vgpio_bridge_update(vgpio_state *s);

#endif
