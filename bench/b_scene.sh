#!/bin/bash
# Scene building: the "scene" figure of ref --time (keys, model, camera and
# auto-framing, light, material), best of N, for the built-in teapot, its
# shipped scene file, the teapot as a BPT file (auto-framed: 9 x 9 samples
# per patch) and a 32,000-patch BPT (the teapot 1000 times), where framing
# dominates.  Prints figures only.  $1 is the pnsim binary.
set -eu
PNSIM=$1
. "$(dirname "$0")/lib.sh"
REPO=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scene_time() {
    local label=$1 runs=$2; shift 2
    printf "scene: %-54s %9.6f s (best of %d)\n" "$label" "$(ref_phase scene "$runs" "$@")" "$runs"
}
awk 'NR == 1 { n = $1; next } { body = body $0 "\n" } END { print n * 1000; for (i = 0; i < 1000; i++) printf "%s", body }' \
    "$REPO/data/teapot.bpt" > "$tmp/many.bpt"
R="--size 8x8 --tess 1 -o $tmp/x.png"
scene_time "teapot, built in" 5 "$PNSIM" ref --scene teapot $R
scene_time "teapot, data/scenes/teapot.ini" 5 "$PNSIM" ref --scene-file "$REPO/data/scenes/teapot.ini" $R
scene_time "teapot.bpt (32 patches), auto-framed" 5 "$PNSIM" ref --scene "bpt:$REPO/data/teapot.bpt" $R
scene_time "teapot.bpt --up y --camera 30,20 --light headlight" 5 "$PNSIM" ref --scene "bpt:$REPO/data/teapot.bpt" \
    --up y --camera 30,20 --light headlight $R
scene_time "32,000 patches, auto-framed (read + frame)" 3 "$PNSIM" ref --scene "bpt:$tmp/many.bpt" $R
