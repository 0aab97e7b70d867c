# Any model, any view, read back from the pixels: the issue's new user
# with a y-up bicubic model that is not the teapot (data/vase.bpt).  The
# images are read with oiiotool (--dumpdata): the model stands up and is
# lit with --up y, --fit fills about 80% of the frame wherever the model
# is and however big, a headlight leaves no facing pixel darker than
# ambient plus diffuse, and the metadata alone redraws a frame bit for bit.
. "$(dirname "$0")/lib.sh"

REPO=$(cd "$(dirname "$0")/../.." && pwd)
VASE=$REPO/data/vase.bpt
if ! command -v oiiotool >/dev/null; then fail oiiotool "not installed (make deps)"; exit 0; fi

# measure FILE [awk -v vx= -v vy= -v vz=]: four numbers from FILE's
# pixels (channels looked up by name), over its covered pixels:
#   fill   the largest of |x - W/2| / (W/2) and |y - H/2| / (H/2) over
#          covered pixel centres (0 = nothing covered)
#   lit    the fraction whose red is above the plastic's ambient red
#          (0.12) by more than 8 steps
#   dark   of those facing the viewer V (vx, vy, vz), the count darker in
#          any channel than ambient + diffuse N.V (the plastic's, clamped
#          to 1) less 2 steps
#   faces  the count facing V
measure() {
    local f=$1; shift
    oiiotool --info -v --dumpdata "$f" | awk -v vx=0 -v vy=0 -v vz=0 "$@" '
        /^ *channel list:/ { sub(/^ *channel list: */, ""); n = split($0, c, /, /)
                             for (i = 1; i <= n; i++) ch[c[i]] = i + 3 }
        !w && match($0, /: +[0-9]+ x +[0-9]+,/) {
            split(substr($0, RSTART + 1, RLENGTH - 2), d, / *x */); w = d[1] + 0; h = d[2] + 0 }
        / Pixel \(/ {
            gsub(/[(),:]/, " "); x = $2; y = $3
            if ($(ch["A"]) < 0.5) next
            cov++
            ex = (x + 0.5 - w / 2) / (w / 2); ey = (y + 0.5 - h / 2) / (h / 2)
            if (ex < 0) ex = -ex; if (ey < 0) ey = -ey
            if (ex > fill) fill = ex; if (ey > fill) fill = ey
            if ($(ch["R"]) > 0.12 + 8 / 255) lit++
            nv = $(ch["N.X"]) * vx + $(ch["N.Y"]) * vy + $(ch["N.Z"]) * vz
            if (nv <= 0) next
            face++
            if ($(ch["R"]) < min1(0.12 + 0.70 * nv) - 2 / 255 || $(ch["G"]) < min1(0.03 + 0.16 * nv) - 2 / 255 \
                || $(ch["B"]) < min1(0.02 + 0.10 * nv) - 2 / 255) dark++
        }
        function min1(v) { return v < 1 ? v : 1 }
        END { printf "%.4f %.4f %d %d\n", fill, cov ? lit / cov : 0, dark, face }'
}
between() { awk -v v="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(v >= lo && v <= hi) }'; }
# the camera's V = normalize(eye - at) from a stats file's resolved scene
view_dir() {
    awk -F' = ' '$1 == "eye" || $1 == "at" { split($2, p, /, /); for (i = 1; i <= 3; i++) v[$1, i] = p[i] }
        END { for (i = 1; i <= 3; i++) { d[i] = v["eye", i] - v["at", i]; l += d[i] * d[i] }
              l = sqrt(l); printf "-v vx=%.17g -v vy=%.17g -v vz=%.17g\n", d[1] / l, d[2] / l, d[3] / l }' "$1"
}
# an image's text attributes (template: "{TOP.'pnsim:config'}", ...),
# escaped newlines restored
attrs() { oiiotool -i "$1" --echo "$2" | sed 's/\\n/\n/g'; }

# the shipped model is what its generator writes
assert vase-generator sh -c "sh '$REPO/data/vase.sh' | cmp -s - '$VASE'"

# a headlight on the machine, over the scene file's own light: no pixel
# facing the viewer darker than ambient + diffuse N.V
R="--size 64x64 --set machine.region=16"
# shellcheck disable=SC2086
check headlight 0 "$PNSIM" render --scene-file "$REPO/data/scenes/vase.ini" --light headlight $R -o h.png --exr h.exr \
    --stats h.txt
V=$(view_dir h.txt)
# shellcheck disable=SC2086
set -- $(measure h.exr $V)
assert "headlight-no-dark-pixel ($3 of $4)" [ "$3" -eq 0 ]
assert "headlight-faces-counted ($4)" [ "$4" -gt 1000 ]

# a sweep's rows are of the same frame: the scene file and the camera,
# light and material options hold for every row
# shellcheck disable=SC2086
check sweep-options 0 "$PNSIM" sweep --scene-file "$REPO/data/scenes/vase.ini" --light headlight $R --quiet -o sw.csv
row=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[i] = $i; next }
    { for (i = 1; i <= NF; i++) print h[i], $i }' sw.csv)
same=0; differ=""
while read -r k v; do
    w=$(awk -v k="$k" '/^# resolved / { exit } $1 == k { print $2 }' h.txt)
    [ -z "$w" ] && continue
    if [ "$w" = "$v" ]; then same=$((same + 1)); else differ="$differ $k"; fi
done <<< "$row"
assert "sweep-row-is-the-render ($same columns${differ:+, differ:$differ})" [ "$same" -gt 50 -a -z "$differ" ]
# its sidecar records each context's resolved scene: it redraws the frame
sed -n '/"resolved_scene": "/{s/.*"resolved_scene": "//;s/",\{0,1\}$//;s/\\n/\n/g;p}' sw.csv.json > sw.ini
check sweep-resolved-redraws 0 "$PNSIM" render --scene-file sw.ini $R -o sw.png
assert sweep-resolved-same same_pixels sw.png h.png
bad sweep-camera-and-view "$PNSIM" sweep --scene teapot --view default,spout --camera 10,20 -o bad.csv

# the new user: the y-up vase as given lies on its side; --up y stands it
# up: the frame of the same model turned to z-up in the file, lit, framed
awk 'NF == 3 { printf "%s %s %s\n", $1, ($3 ~ /^-/ ? substr($3, 2) : ($3 == "0" ? "0" : "-" $3)), $2; next } { print }' \
    "$VASE" > vz.bpt
check vase-as-given 0 "$PNSIM" ref --scene "bpt:$VASE" --size 96x72 -o v0.png --exr v0.exr
check vase-up-y 0 "$PNSIM" ref --scene "bpt:$VASE" --up y --size 96x72 -o vy.png --exr vy.exr
check vase-z-up 0 "$PNSIM" ref --scene bpt:vz.bpt --size 96x72 -o vz.png --exr vz.exr
assert vase-up-is-z-up same_pixels vy.exr vz.exr
assert vase-up-matters other_pixels v0.exr vy.exr
# the same view direction as the headlight frame (orbit -62, 22), its own light
# shellcheck disable=SC2086
set -- $(measure vy.exr $V)
assert "vase-fit-80% ($1)" between "$1" 0.74 0.81
assert "vase-lit ($2)" between "$2" 0.7 1
assert "side-light-has-dark-pixels ($3 of $4)" [ "$3" -gt 100 ]
# the measure can fail: lit from below, the same vase is mostly dark
check vase-below 0 "$PNSIM" ref --scene "bpt:$VASE" --up y --light-dir 0,0,-1 --size 96x72 -o vb.png --exr vb.exr
set -- $(measure vb.exr)
assert "vase-below-dark ($2)" between "$2" 0 0.45

# --fit frames a model far from the origin, tiny or huge, and orthographic
awk 'NF == 3 { printf "%.17g %.17g %.17g\n", $1 * 1e-3 + 5000, $2 * 1e-3 - 300, $3 * 1e-3 + 2; next } { print }' \
    "$VASE" > tiny.bpt
awk 'NF == 3 { printf "%.17g %.17g %.17g\n", $1 * 1e4 - 3e4, $2 * 1e4, $3 * 1e4; next } { print }' "$VASE" > huge.bpt
check fit-tiny 0 "$PNSIM" ref --scene bpt:tiny.bpt --up y --size 64x96 -o ft.png --exr ft.exr
check fit-huge 0 "$PNSIM" ref --scene bpt:huge.bpt --up y --camera 150,-40 --size 128x64 -o fh.png --exr fh.exr
check fit-ortho 0 "$PNSIM" ref --scene bpt:huge.bpt --up y --ortho --camera 30,60 --size 96x96 -o fo.png --exr fo.exr
check fit-teapot 0 "$PNSIM" ref --scene teapot --fit --camera 200,-30 --ortho --size 64x48 -o fp.png --exr fp.exr
for f in ft fh fo fp; do
    set -- $(measure $f.exr)
    assert "fit-80%-$f ($1)" between "$1" 0.72 0.81
done

# the image's metadata alone redraws the frame, machine and reference;
# and carries no date (the same command gives the same file)
attrs h.png "{TOP.'pnsim:resolved_scene'}{TOP.'pnsim:config'}" > again.ini
check redraw-from-png 0 "$PNSIM" render --scene-file again.ini -o h2.png --exr h2.exr
assert redraw-png-same same_pixels h.png h2.png
assert redraw-exr-same same_pixels h.exr h2.exr
attrs vy.exr "{TOP.'pnsim:resolved_scene'}" > again_ref.ini
check redraw-ref 0 "$PNSIM" ref --scene-file again_ref.ini -o vy2.png --exr vy2.exr
assert redraw-ref-same same_pixels vy.exr vy2.exr
oiiotool --info -v h.png h.exr vy.png vy.exr > meta.txt
assert meta-scene [ "$(grep -c '^ *pnsim:resolved_scene: "\[scene\]' meta.txt)" -eq 4 ]
assert meta-up [ "$(grep -c '^up = y' meta.txt)" -eq 4 ]
assert meta-no-date sh -c "! grep -qi 'date\|1970' meta.txt"
assert png-no-time-chunk sh -c "! grep -qa tIME h.png vy.png"
