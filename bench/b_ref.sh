#!/bin/bash
# Reference renderer speed: wall time of the teapot at 504 triangles,
# 512x512, exact normals (best of 5), the process start-up alone
# (pnsim --version: loading OpenImageIO and its libraries), the renderer's
# own time from --time, and the other modes.  Prints figures only.
# $1 is the pnsim binary.
set -eu
PNSIM=$1
. "$(dirname "$0")/lib.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
best() {
    local label=$1 runs=$2; shift 2
    local b=""
    for _ in $(seq "$runs"); do
        local t0 t1
        t0=$(now); "$@" >/dev/null; t1=$(now)
        b=$(awk -v a="$t0" -v c="$t1" -v b="$b" 'BEGIN { s = c - a; print (b == "" || s < b) ? s : b }')
    done
    printf "ref: %-56s %7.3f s wall (best of %d)\n" "$label" "$b" "$runs"
}
# In-process phase: the "tessellate+render" figure of --time, best of N.
inproc() {
    local label=$1 runs=$2; shift 2
    printf "ref: %-56s %7.3f s in-process (best of %d)\n" "$label" "$(ref_phase tessellate+render "$runs" "$@")" "$runs"
}
T="$PNSIM ref --scene teapot --tess 3 --size 512x512"
best "teapot g=3 512x512 exact -o PNG" 5 $T --normals exact -o "$tmp/p.png"
best "process start-up alone (pnsim --version)" 5 "$PNSIM" --version
inproc "teapot g=3 512x512 exact: tessellate+render" 5 $T --normals exact -o "$tmp/p.png"
inproc "  the same, --threads 1" 5 $T --normals exact --threads 1 -o "$tmp/p.png"
inproc "teapot g=3 512x512 linear: tessellate+render" 3 $T --normals linear -o "$tmp/l.png"
inproc "teapot 512x512 true (g=64): tessellate+render" 3 $T --normals true -o "$tmp/t.png"
best "teapot g=3 512x512 exact -o PNG --exr EXR" 3 $T --normals exact -o "$tmp/p.png" --exr "$tmp/p.exr"
