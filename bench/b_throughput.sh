#!/bin/bash
# The modelled machine's throughput (docs/machine.md, throughput model):
# Pixel-Planes 5's configuration (docs/pxpl5.ini) at its 1280 x 1024 frame
# buffer, linear and exact normals, the teapot and a screen of small
# triangles; modelled triangles per second from the stats (deterministic:
# model figures, not host timings).  $1 is the pnsim binary.
set -eu
PNSIM=$1
ini=$(dirname "$0")/../docs/pxpl5.ini
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() {
    local label=$1; shift
    "$PNSIM" render "$@" --size 1280x1024 --config "$ini" -o "$tmp/f.png" --stats "$tmp/s.txt" >/dev/null
    awk -v l="$label" '$1 == "tri.drawn" { t = $2 } $1 == "tri.commands" { c = $2 } $1 == "frame.time_s" { s = $2 }
        $1 == "frame.triangles_per_s" { r = $2 } END {
        printf "throughput: pxpl5 %-34s %6d triangles %6d TRIs %7.1f ms %9.0f triangles/s\n", l, t, c, s * 1e3, r }' "$tmp/s.txt"
}
run "square tess 192 linear" --scene square --tess 192 --normals linear
run "teapot tess 32 linear" --scene teapot --tess 32 --normals linear
run "teapot tess 8 linear" --scene teapot --tess 8 --normals linear
run "teapot tess 8 exact" --scene teapot --tess 8 --normals exact
run "teapot tess 16 exact" --scene teapot --tess 16 --normals exact
run "teapot tess 8 exact, bus 32 bits" --scene teapot --tess 8 --normals exact --set machine.bus_bits=32
