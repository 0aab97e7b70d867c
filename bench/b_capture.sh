#!/bin/bash
# Frame capture against a plain render of the same frame (the issue's
# budget: at most 2x): the default teapot 512x512 rendered to a PNG, then
# the same frame's renorm and pee operands captured (--set frame), and the
# blob's envmap operands against its render.  Whole processes, best of 3,
# wall and CPU (user + sys) seconds.  Prints figures.
set -eu
PNSIM=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# best NAME CMD...: best-of-3 wall and CPU of a command
best() {
    local name=$1 w c bw="" bc=""; shift
    for _ in 1 2 3; do
        read -r w c < <( { TIMEFORMAT='%R %U %S'; time "$@" >/dev/null; } 2>&1 | awk '{ print $1, $2 + $3 }')
        bw=$(awk -v a="$w" -v b="$bw" 'BEGIN { print (b == "" || a < b) ? a : b }')
        bc=$(awk -v a="$c" -v b="$bc" 'BEGIN { print (b == "" || a < b) ? a : b }')
    done
    echo "$name $bw $bc"
}
{
    best render-teapot "$PNSIM" render --scene teapot -o "$tmp/a.png"
    best renorm-teapot "$PNSIM" vectors gen --unit renorm --set frame --from-scene teapot -o "$tmp/r.vec"
    best pee-teapot "$PNSIM" vectors gen --unit pee --set frame --from-scene teapot -o "$tmp/p.vec"
    best render-blob "$PNSIM" render --scene blob -o "$tmp/b.png"
    best envmap-blob "$PNSIM" vectors gen --unit envmap --set frame --from-scene blob -o "$tmp/e.vec"
} | awk '{ w[$1] = $2; c[$1] = $3 }
END {
    printf "capture: teapot 512x512 render %.2f s wall %.2f s cpu (best of 3)\n", w["render-teapot"], c["render-teapot"]
    split("renorm-teapot pee-teapot", t, " ")
    for (i = 1; i <= 2; i++)
        printf "capture: %s %.2f s wall %.2f s cpu = %.2fx the render (cpu)\n", t[i], w[t[i]], c[t[i]], c[t[i]] / c["render-teapot"]
    printf "capture: blob render %.2f s cpu, envmap capture %.2f s cpu = %.2fx\n", c["render-blob"], c["envmap-blob"],
           c["envmap-blob"] / c["render-blob"] }'
