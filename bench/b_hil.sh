#!/bin/bash
# pnsim hil throughput: vectors and clocks per second through the real
# libgpiod on the virtual chip (tests/hil: every line change is an ioctl
# into the shim, which clocks the unit), with --emulate (no GPIO), and
# through the shim to the Verilog adapter and unit in Icarus (hdl/hil_top.v
# via tests/hil/vgpio_bridge.h: a pipe round trip per clock; 1,000 vectors).
# Prints figures only.  $1 is the pnsim binary.
set -eu
PNSIM=$1
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SHIM=$ROOT/build/tests/hil/libvgpio.so
VG=$ROOT/build/tests/hil/vgpio
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export PNSIM_VGPIO=$tmp/chip
cat > "$tmp/par.ini" <<'MAP'
[pins]
clk = 0
rst = 1
start = 2
done = 3
din = 8-39
dout = 40-71
MAP
"$PNSIM" vectors gen --unit sqrt --width 32 --set random --count 10000 -o "$tmp/sqrt.vec" >/dev/null
"$PNSIM" vectors gen --unit mul --width 16 --set random --count 10000 -o "$tmp/mul.vec" >/dev/null
for u in sqrt mul; do awk '/^\/\/ count:/ { next } /^\/\// || n++ < 1000' "$tmp/$u.vec" > "$tmp/${u}1k.vec"; done

# label, map, vectors, extra pnsim options: pnsim's own throughput line
one() {
    local label=$1 map=$2 vec=$3; shift 3
    local line
    if [ "$label" = emulated ]; then
        line=$("$PNSIM" hil --emulate --pins "$map" --vectors "$vec" "$@" | tail -1)
    elif [ "$label" = icarus ]; then
        "$VG" init "$PNSIM_VGPIO" --lines 80 --pins "$map" --like "$vec" --bridge "$tmp/br"
        iverilog -g2012 -DBRIDGE_VH="\"$tmp/br.vh\"" -s tb -o "$tmp/b.vvp" "$ROOT/tests/hdl/tb_hil.v" "$ROOT"/hdl/*.v
        vvp -n "$tmp/b.vvp" +bridge="$tmp/br" >/dev/null &
        line=$(LD_PRELOAD=$SHIM "$PNSIM" hil --chip gpiochip0 --pins "$map" --vectors "$vec" "$@" | tail -1)
        wait
    else
        "$VG" init "$PNSIM_VGPIO" --lines 80 --pins "$map" --like "$vec"
        line=$(LD_PRELOAD=$SHIM "$PNSIM" hil --chip gpiochip0 --pins "$map" --vectors "$vec" "$@" | tail -1)
    fi
    echo "hil: $label $(basename "$map") $(basename "$vec"): ${line#hil: }"
}
for port in libgpiod emulated; do
    one $port "$ROOT/docs/hil-pins.ini" "$tmp/sqrt.vec"   # serial, sqrt W = 32: 81 clocks a vector
    one $port "$tmp/par.ini" "$tmp/mul.vec"               # parallel, mul W = 16: 17 clocks a vector
done
one icarus "$ROOT/docs/hil-pins.ini" "$tmp/sqrt1k.vec"
one icarus "$tmp/par.ini" "$tmp/mul1k.vec"
