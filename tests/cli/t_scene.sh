# Any model, any view, end to end: scene files (data/scenes), camera, up
# axis, light and material options on ref and render, the provenance in
# images and stats (a frame redrawn from its stats.txt is the same file),
# and bad input (exit 2, one line, nothing written).
. "$(dirname "$0")/lib.sh"

not() { ! "$@"; }
REPO=$(cd "$(dirname "$0")/../.." && pwd)
SCENES=$REPO/data/scenes
BPT=$REPO/data/teapot.bpt
has() { LC_ALL=C grep -qaF -- "$2" "$1"; }

check help-ref 0 "$PNSIM" ref --help
for o in --scene-file --up --camera --eye --fov --ortho --fit --light --light-dir --material; do
    assert "help-$o" grep -q -- "$o" "$OUT"
done

# every shipped scene file is the built-in scene, from any folder
mkdir -p elsewhere
# (all of them: test_scenefile.c; here two, through the command line)
for f in teapot_spout:"teapot --view spout" square_bump:"square --variant bump"; do
    n=${f%%:*}
    check "file-$n" 0 "$PNSIM" ref --scene-file "$SCENES/$n.ini" --size 48x40 -o "elsewhere/$n.png" --exr "elsewhere/$n.exr"
    # shellcheck disable=SC2086
    check "builtin-$n" 0 "$PNSIM" ref --scene ${f#*:} --size 48x40 -o "b$n.png" --exr "b$n.exr"
    assert "same-png-$n" same_pixels "elsewhere/$n.png" "b$n.png"
    assert "same-exr-$n" same_pixels "elsewhere/$n.exr" "b$n.exr"
done

# provenance: the images carry the command and the resolved scene; no date
R="--size 48x48 --set machine.region=16"
check render-stats 0 "$PNSIM" render --scene teapot $R -o a.png --exr a.exr --stats s.txt
for img in a.png a.exr; do
    assert "meta-command-$img" has "$img" "pnsim render --scene teapot --size 48x48"
    assert "meta-scene-$img" has "$img" "eye = 5.908723891513106, -10.642511782856282, 6.3198857144068565"
    assert "meta-config-$img" has "$img" "region = 16"
    assert "meta-software-$img" has "$img" "pnsim 0."
done
assert exr-no-1970 not has a.exr 1970
check ref-meta 0 "$PNSIM" ref --scene blob --size 32x32 -o r.png --exr r.exr
assert ref-meta-scene has r.exr "model = blob"
assert ref-meta-mode has r.png "reference, exact normals"
assert stats-scene grep -q '^# resolved scene$' s.txt
assert stats-json-scene grep -q '"eye": "5.908723891513106, -10.642511782856282, 6.3198857144068565"' s.txt.json
# redrawn from its stats.txt: the same frame and the same stats
sed -n '/^# resolved scene$/,$p' s.txt > redraw.ini
check redraw 0 "$PNSIM" render --scene-file redraw.ini -o a2.png --exr a2.exr --stats s2.txt
assert redraw-png same_pixels a.png a2.png
assert redraw-exr same_pixels a.exr a2.exr
# the same statistics; the redraw's camera is an eye, not the named view
assert redraw-stats cmp -s <(grep -v '^view ' s.txt) <(grep -v '^view ' s2.txt)
assert redraw-view-custom grep -q '^view  *custom  *#' s2.txt

# command-line options over the file's keys, wherever they stand
printf '[scene]\nmodel = teapot\nsize = 40x30\n[camera]\nfov = 40\n[normal]\nbits = 18\n' > f40.ini
check over-file 0 "$PNSIM" render --fov 20 --set normal.bits=19 --scene-file f40.ini -o o.png --stats o.txt \
    --set machine.region=16
assert over-fov grep -q '^fov = 20$' o.txt
assert over-set grep -q '^bits = 19$' o.txt
assert file-size grep -q '^size = 40x30$' o.txt
check file-config 0 "$PNSIM" render --scene-file f40.ini -o o.png --stats o.txt --set machine.region=16
assert file-bits grep -q '^bits = 18$' o.txt

# the y-up model with --up y is the z-up one, pixel for pixel, on the
# machine (the reference, and --fit read back from the pixels: t_view.sh)
awk 'NF == 3 { printf "%s %s %s\n", $1, $3, ($2 ~ /^-/ ? substr($2, 2) : "-" $2); next } { print }' "$BPT" > yup.bpt
check up-y-machine 0 "$PNSIM" render --scene bpt:yup.bpt --up y $R -o ym.png
check up-z-machine 0 "$PNSIM" render --scene "bpt:$BPT" $R -o zm.png
assert up-same-machine same_pixels ym.png zm.png

# lights and materials
check headlight 0 "$PNSIM" render --scene teapot --light headlight $R -o h.png --stats h.txt
check light-angle 0 "$PNSIM" ref --scene teapot --light 40,30 --size 48x48 -o la.png
check light-dir 0 "$PNSIM" ref --scene teapot --light-dir 1,2,3 --size 48x48 -o ld.png
assert light-changes other_pixels h.png a.png
check mirror 0 "$PNSIM" render --scene teapot --material mirror $R -o mi.png --stats mi.txt
assert mirror-env-on grep -q '^on = yes$' mi.txt
printf '[material]\npreset = matte\nspecular = 0.5, 0.5, 0.5\nshininess = 20\n' > mat.ini
check material-file 0 "$PNSIM" ref --scene blob --material mat.ini --size 32x32 -o mf.png
# six frames of above as the cube map's faces
F=h.png,a.png,la.png,ld.png,mi.png,mf.png
check envmap-mirror 0 "$PNSIM" ref --scene teapot --material mirror --envmap $F --size 48x48 -o em.png
check envmap-plastic 0 "$PNSIM" ref --scene teapot --envmap $F --size 48x48 -o ep.png
check plain 0 "$PNSIM" ref --scene teapot --size 48x48 -o pl.png
assert envmap-visible-on-mirror other_pixels em.png pl.png
assert envmap-invisible-on-plastic same_pixels ep.png pl.png

printf '[scene]\nmodel = missing.bpt\n' > nomodel.ini
mkdir -p sub && rm -f sub/* && cd sub || exit 1
bad eye-at-target "$PNSIM" ref --scene teapot --eye 1,2,3 --at 1,2,3 -o x.png
assert eye-at-target-msg grep -q 'eye is at the target' "$ERR"
bad fov-0 "$PNSIM" ref --scene teapot --fov 0 -o x.png
bad fov-180 "$PNSIM" render --scene teapot --fov 180 -o x.png
bad unknown-material "$PNSIM" ref --scene teapot --material gold -o x.png
assert unknown-material-msg grep -q "unknown material 'gold'" "$ERR"
bad missing-model "$PNSIM" ref --scene-file ../nomodel.ini -o x.png
assert missing-model-msg grep -q '^pnsim: ../nomodel.ini:2: scene.model: cannot read ../missing.bpt' "$ERR"
bad missing-model-render "$PNSIM" render --scene-file ../nomodel.ini -o x.png --stats x.txt
bad camera-and-eye "$PNSIM" ref --scene teapot --camera 10,20 --eye 1,2,3 -o x.png
assert camera-and-eye-msg grep -q -- '--camera and --eye both place the camera' "$ERR"
bad two-lights "$PNSIM" ref --scene teapot --light 10,20 --light-dir 1,2,3 -o x.png
bad fov-and-ortho "$PNSIM" ref --scene teapot --fov 20 --ortho -o x.png
bad up-w "$PNSIM" ref --scene teapot --up w -o x.png
bad el-100 "$PNSIM" ref --scene teapot --camera 10,100 -o x.png
bad at-alone "$PNSIM" ref --scene teapot --at 1,2,3 -o x.png
bad light-behind "$PNSIM" render --scene teapot --light 180,0 -o x.png
bad no-scene-file "$PNSIM" ref --scene-file ../nosuch.ini -o x.png
bad scene-file-bad-config "$PNSIM" render --scene-file ../f40.ini --set normal.bits=40 -o x.png
