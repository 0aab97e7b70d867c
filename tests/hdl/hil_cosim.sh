#!/bin/bash
# tests/hdl/hil_cosim.sh PNSIM — the Verilog protocol adapter (hdl/hil_top.v:
# hil_adapter around a unit) in Icarus as the device behind the virtual GPIO
# chip, played by the real `pnsim hil --chip` through the real libgpiod and
# the shim (tests/hil/vgpio_bridge.h: every line change goes through a pipe
# to tests/hdl/tb_hil.v).  Serial and parallel, sqrt W = 32 and mul W = 16,
# div with dz on its own line and active-low lines, and with dz in the
# word; the device's clock
# count against the host's; a miswired device and a host breaking the
# protocol's timing must fail.  Prints "ok NAME: ..." or "FAIL NAME: ...".
set -u
PNSIM=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
HIL=$(realpath "${HILTOOLS:-$root/build/tests/hil}")   # libvgpio.so, vgpio
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cd "$W" || exit 1

# the testbench for a bridge D/br (its parameters in D/br.vh)
tb_build() { iverilog -g2012 -Wall -Wno-timescale -DBRIDGE_VH="\"$1/br.vh\"" -s tb -o "$1/b.vvp" \
                 "$here/tb_hil.v" "$root"/hdl/*.v >"$1/cc.log" 2>&1; }

# reap PID: the simulator's status once its host closed the pipe; one
# whose host never drove the lines still waits in open() (vvp catches
# SIGTERM, and resumes waiting), so it is killed
reap() {
    local i; for i in $(seq 50); do kill -0 "$1" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$1" 2>/dev/null
    wait "$1"
}

# play NAME MAP VEC LINES [pnsim hil options]: the device in Icarus, the
# host pnsim; leaves D=$W/NAME with hil.out (pnsim), tb.log, rc, trc
play() {
    local name=$1 map=$2 vec=$3 lines=$4; shift 4
    D=$W/$name; mkdir -p "$D"
    export PNSIM_VGPIO=$D/chip
    if ! "$HIL/vgpio" init "$D/chip" --like "$vec" --pins "$map" --lines "$lines" --bridge "$D/br" >"$D/init.log" 2>&1; then
        echo "FAIL $name: vgpio init: $(head -1 "$D/init.log")"; return 1; fi
    if ! tb_build "$D"; then echo "FAIL $name: iverilog: $(head -2 "$D/cc.log" | tr '\n' ' ')"; return 1; fi
    vvp -n "$D/b.vvp" +bridge="$D/br" >"$D/tb.log" 2>&1 &
    local vpid=$!
    LD_PRELOAD=$HIL/libvgpio.so timeout 120 "$PNSIM" hil --chip gpiochip0 --pins "${HOSTMAP:-$map}" \
        --vectors "$vec" "$@" >"$D/hil.out" 2>&1
    rc=$?
    reap $vpid; trc=$?
    return 0
}

# pass NAME MAP VEC LINES COUNT: every vector matches, and the device saw
# as many rising edges as the host gave
pass() {
    local name=$1 count=$5
    play "$1" "$2" "$3" "$4" || return
    local clocks edges
    clocks=$(sed -n 's/^hil: .* vectors\/s; \([0-9]*\) clocks.*/\1/p' "$D/hil.out")
    edges=$(sed -n 's/^tb hil: \([0-9]*\) rising edges.*/\1/p' "$D/tb.log")
    if [ $rc -ne 0 ] || ! grep -q ": $count vectors match the device on gpiochip0" "$D/hil.out"; then
        echo "FAIL $name: pnsim hil exit $rc: $(grep -m3 -v '^$' "$D/hil.out" | tr '\n' ' ') | $(tail -2 "$D/tb.log" | tr '\n' ' ')"
    elif [ $trc -ne 0 ] || [ -z "$edges" ] || [ "$edges" != "$clocks" ]; then
        echo "FAIL $name: testbench exit $trc, $edges edges for the host's $clocks clocks: $(grep -m2 FAIL "$D/tb.log" | tr '\n' ' ')"
    else
        echo "ok $name: $count vectors match, $edges clocks on both sides ($(sed -n 's/^hil: .*: \([0-9]* vectors\/s\).*/\1/p' "$D/hil.out"))"
    fi
}

# sub FILE K: every K-th vector of a golden file (the first kept), without
# its count line
sub() { awk -v k="$2" '/^\/\/ count:/ { next } /^\/\// { print; next } n++ % k == 0' "$1"; }
V=$root/vectors
# parallel maps: DIN on 8.., DOUT after it
printf '[pins]\nclk = 0\nrst = 1\nstart = 2\ndone = 3\ndin = 8-39\ndout = 40-72\n' > sqrt_par.ini
printf '[pins]\nclk = 0\nrst = 1\nstart = 2\ndone = 3\ndin = 8-39\ndout = 40-71\n' > mul_par.ini
# div W = 5, F = 3: DIN parallel, DOUT serial, dz on a line, active-low
# lines (the kernel inverts them on the host, the board on the device),
# reset before every vector
printf '[pins]\nclk = 0\nrst = 1\nstart = 2\ndone = 3\nload = 4\ndin = 8-17\ndout = 18\n[flags]\ndz = 19\n[mode]\ndout = serial\nreset = each\n[line]\nactive_low = rst done dz din\n' > div_mixed.ini
sub "$V/mul_w16_s_r2_corner.vec" 12 > mul_r2.vec   # 300 of 3600
sub "$V/mul_w16_s_r4_corner.vec" 60 > mul_r4.vec   # 60
sub "$V/div_w5_f3_r4_exhaustive.vec" 4 > div.vec   # 256 of 1024, b = 0 among them
sub "$V/mul_w16_s_r2_corner.vec" 72 > mul_short.vec
sub "$V/div_w16_f8_r4_corner.vec" 30 > div16.vec   # 120, dz in the DOUT word
printf '[pins]\nclk = 0\nrst = 1\nstart = 2\ndone = 3\ndin = 8-39\ndout = 40-80\n' > div_par.ini

# the Verilog answers: wired with two DOUT lines swapped, it is named
swapped() {
    sed 's/^dout = 40-71/dout = 40, 42, 41, 43-71/' mul_par.ini > mul_swap.ini
    HOSTMAP=mul_par.ini play mul16_swapped_dout mul_swap.ini mul_short.vec 80
    if [ $rc -eq 1 ] && grep -q "^hil: line 41 (dout\[1\]) and line 42 (dout\[2\]) read each other's bits .*swapped?$" "$D/hil.out"; then
        echo "ok mul16_swapped_dout: $(grep -m1 "swapped" "$D/hil.out")"
    else
        echo "FAIL mul16_swapped_dout: pnsim hil exit $rc: $(grep -m3 -v '^$' "$D/hil.out" | tr '\n' ' ')"
    fi
}

# the testbench holds the host to the protocol: data that changes with a
# rising CLK (here START) is a violation
violation() {
    D=$W/violation; mkdir -p "$D"
    if ! "$HIL/vgpio" init "$D/chip" --like "$V/sqrt_w32_r2_corner.vec" --pins "$root/docs/hil-pins.ini" \
            --bridge "$D/br" >"$D/init.log" 2>&1 || ! tb_build "$D"; then
        echo "FAIL tb_protocol_violation: $(cat "$D/init.log" "$D/cc.log" | head -2 | tr '\n' ' ')"
    else
        vvp -n "$D/b.vvp" +bridge="$D/br" >"$D/tb.log" 2>&1 &
        vpid=$!
        { printf '0100 0\n1100 0\n0000 0\n1010 0\n0000 0\n' >&3; exec 3>&-; cat "$D/br.out" >/dev/null; } 3>"$D/br.in"
        reap $vpid; trc=$?
        if [ $trc -ne 0 ] && grep -q "FAIL line change 4: inputs changed with CLK 0 -> 1" "$D/tb.log"; then
            echo "ok tb_protocol_violation: $(grep -m1 FAIL "$D/tb.log" | sed 's/^tb hil: //')"
        else
            echo "FAIL tb_protocol_violation: testbench exit $trc: $(tail -2 "$D/tb.log" | tr '\n' ' ')"
        fi
    fi
}

# the cases two at a time (JOBS), reported in order
JOBS=${JOBS:-2}
bg() { local name=$1; shift; ( "$@" >"$W/$name.res" ) & [ "$(jobs -rp | wc -l)" -lt "$JOBS" ] || wait -n; }
bg 1 pass sqrt32_r2_serial "$root/docs/hil-pins.ini" "$V/sqrt_w32_r2_corner.vec" 64 124
bg 2 pass sqrt32_r4_parallel sqrt_par.ini "$V/sqrt_w32_r4_corner.vec" 80 124
bg 3 pass mul16_s_r2_parallel mul_par.ini mul_r2.vec 80 300
bg 4 pass mul16_s_r4_serial "$root/docs/hil-pins.ini" mul_r4.vec 64 60
bg 5 pass div5_f3_r4_mixed_dz_line div_mixed.ini div.vec 64 256
bg 6 pass div16_f8_r4_parallel div_par.ini div16.vec 96 120
bg 7 swapped
bg 8 violation
wait
cat "$W"/[1-8].res
