#!/bin/bash
# Test-vector speed: generation (fast twin) and verification (clocked
# model) throughput, per unit; and one trace.  Prints figures only.
# $1 is the pnsim binary.  Rates are per second of CPU (one core; the
# commands are single-threaded), net of the process start-up measured
# first, and per wall second as seen.
set -eu
PNSIM=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# label, vectors, command...
timed() {
    local label=$1 n=$2; shift 2
    local TIMEFORMAT='%R %U %S' t
    t=$( { time "$@" >/dev/null 2>"$tmp/err"; } 2>&1 ) || { echo "vectors: $label failed: $(cat "$tmp/err")"; exit 1; }
    awk -v l="$label" -v n="$n" -v t="$t" -v s="$startup" 'BEGIN { split(t, x, " ");
        cpu = x[2] + x[3]; net = cpu - s; r = net > 0 ? n / net / 1e6 : 0;
        printf "vectors: %-42s %9d vectors %6.2f s wall %6.2f s cpu %7.3f M/s cpu net of start-up %6.2f M/s wall\n",
               l, n, x[1], cpu, r, n / x[1] / 1e6 }'
}

# process start-up alone (dynamic loading of the linked libraries), CPU, best of 3
startup=9
for i in 1 2 3; do
    TIMEFORMAT='%U %S'
    s=$( { time "$PNSIM" --version >/dev/null; } 2>&1 )
    startup=$(awk -v a="$startup" -v b="$s" 'BEGIN { split(b, x, " "); c = x[1] + x[2]; print (c < a ? c : a) }')
done
echo "vectors: process start-up (pnsim --version, CPU, best of 3) $startup s"

run() { # label, count, gen args...
    local label=$1 n=$2; shift 2
    timed "gen $label" "$n" "$PNSIM" vectors gen "$@" -o "$tmp/v.vec"
    timed "verify $label (clocked)" "$n" "$PNSIM" vectors verify "$tmp/v.vec"
    rm -f "$tmp/v.vec"
}
run "random sqrt w32" 10000000 --unit sqrt --width 32 --set random --count 10000000
run "exhaustive sqrt w24" 16777216 --unit sqrt --width 24 --set exhaustive
run "random div w32 f32" 4000000 --unit div --width 32 --frac 32 --set random --count 4000000
run "random mul w64 signed" 4000000 --unit mul --width 64 --signed --set random --count 4000000
run "random fx (the normal store)" 2000000 --unit fx --set random --count 2000000
run "random renorm (machine)" 1000000 --unit renorm --set random --count 1000000
run "random light (machine, env)" 100000 --unit light --set random --count 100000
run "random envmap (machine)" 1000000 --unit envmap --set random --count 1000000
run "random pee cell (d9 w96 r128)" 20000 --unit pee --part cell --set random --count 20000
run "random pee array (d9 w96 r128)" 1280 --unit pee --set random --count 1280
timed "gen readmemh random renorm" 1000000 "$PNSIM" vectors gen --unit renorm --set random --count 1000000 \
    --format readmemh -o "$tmp/r.hex"
timed "verify readmemh random renorm" 1000000 "$PNSIM" vectors verify "$tmp/r.hex"
TIMEFORMAT='%R %U %S'
"$PNSIM" trace --unit light ux=0x10000 cov=1 lz=0x4000 hz=0x4000 vz=0x4000 exp=50 -o "$tmp/t.vcd" >/dev/null
t=$( { time "$PNSIM" trace --unit pee a0=1 a1=1 a2=1 -o "$tmp/p.vcd" >/dev/null; } 2>&1 )
echo "vectors: trace light (machine): $(wc -c < "$tmp/t.vcd") bytes; trace pee array d9 w96 r128: $(wc -c < "$tmp/p.vcd") bytes in $t s (wall user sys)"
