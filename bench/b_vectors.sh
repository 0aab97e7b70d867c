#!/bin/bash
# Test-vector speed: generation (fast twin) and verification (clocked
# model) throughput.  Prints figures only.  $1 is the pnsim binary.
set -eu
PNSIM=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# label, vectors, command...: wall and CPU seconds, vectors per wall second,
# and per second of work (wall less the process start-up measured first)
timed() {
    local label=$1 n=$2; shift 2
    local TIMEFORMAT='%R %U %S' t
    t=$( { time "$@" >/dev/null 2>"$tmp/err"; } 2>&1 ) || { echo "vectors: $label failed: $(cat "$tmp/err")"; exit 1; }
    awk -v l="$label" -v n="$n" -v t="$t" -v s="$startup" 'BEGIN { split(t, x, " ");
        w = x[1] - s; net = w > 0 ? n / w / 1e6 : 0;
        printf "vectors: %-44s %9d vectors %6.2f s (cpu %5.2f s) %6.2f M/s, %6.2f M/s net of start-up\n",
               l, n, x[1], x[2] + x[3], n / x[1] / 1e6, net }'
}

# process start-up alone (dynamic loading of the linked libraries), best of 3
startup=9
for i in 1 2 3; do
    TIMEFORMAT='%R'
    s=$( { time "$PNSIM" --version >/dev/null; } 2>&1 )
    startup=$(awk -v a="$startup" -v b="$s" 'BEGIN { print (b < a ? b : a) }')
done
echo "vectors: process start-up (pnsim --version, best of 3) $startup s"

timed "gen random sqrt w32 (10M)" 10000000 \
    "$PNSIM" vectors gen --unit sqrt --width 32 --set random --count 10000000 -o "$tmp/r.vec"
timed "verify random sqrt w32 (10M, clocked)" 10000000 "$PNSIM" vectors verify "$tmp/r.vec"
rm -f "$tmp/r.vec"
timed "gen exhaustive sqrt w24" 16777216 \
    "$PNSIM" vectors gen --unit sqrt --width 24 --set exhaustive -o "$tmp/e.vec"
timed "verify exhaustive sqrt w24 (clocked)" 16777216 "$PNSIM" vectors verify "$tmp/e.vec"
rm -f "$tmp/e.vec"
timed "gen random div w32 f32 (4M)" 4000000 \
    "$PNSIM" vectors gen --unit div --width 32 --frac 32 --set random --count 4000000 -o "$tmp/d.vec"
timed "verify random div w32 f32 (4M, clocked)" 4000000 "$PNSIM" vectors verify "$tmp/d.vec"
rm -f "$tmp/d.vec"
timed "gen random mul w64 signed (4M)" 4000000 \
    "$PNSIM" vectors gen --unit mul --width 64 --signed --set random --count 4000000 -o "$tmp/m.vec"
timed "verify random mul w64 signed (4M, clocked)" 4000000 "$PNSIM" vectors verify "$tmp/m.vec"
