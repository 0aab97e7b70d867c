#!/bin/bash
# Test-vector speed: generation (fast twin) and verification (clocked
# model) throughput.  Prints figures only.  $1 is the pnsim binary.
set -eu
PNSIM=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

now() { date +%s.%N; }
# label, vectors, command...: prints seconds and vectors per second
timed() {
    local label=$1 n=$2; shift 2
    local t0 t1
    t0=$(now)
    "$@" >/dev/null
    t1=$(now)
    awk -v l="$label" -v n="$n" -v a="$t0" -v b="$t1" \
        'BEGIN { s = b - a; printf "vectors: %-44s %9d vectors %7.3f s %6.2f M vectors/s\n", l, n, s, n / s / 1e6 }'
}

timed "gen random sqrt w32 (10M)" 10000000 \
    "$PNSIM" vectors gen --unit sqrt --width 32 --set random --count 10000000 -o "$tmp/r.vec"
timed "verify random sqrt w32 (10M, clocked)" 10000000 "$PNSIM" vectors verify "$tmp/r.vec"
rm -f "$tmp/r.vec"
timed "gen exhaustive sqrt w24" 16777216 \
    "$PNSIM" vectors gen --unit sqrt --width 24 --set exhaustive -o "$tmp/e.vec"
timed "verify exhaustive sqrt w24 (clocked)" 16777216 "$PNSIM" vectors verify "$tmp/e.vec"
rm -f "$tmp/e.vec"
timed "gen random div w32 f32 (1M)" 1000000 \
    "$PNSIM" vectors gen --unit div --width 32 --frac 32 --set random --count 1000000 -o "$tmp/d.vec"
timed "verify random div w32 f32 (1M, clocked)" 1000000 "$PNSIM" vectors verify "$tmp/d.vec"
rm -f "$tmp/d.vec"
timed "gen random mul w64 signed (1M)" 1000000 \
    "$PNSIM" vectors gen --unit mul --width 64 --signed --set random --count 1000000 -o "$tmp/m.vec"
timed "verify random mul w64 signed (1M, clocked)" 1000000 "$PNSIM" vectors verify "$tmp/m.vec"
