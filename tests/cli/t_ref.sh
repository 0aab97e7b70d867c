# pnsim ref, end to end: PNG / EXR / curvature outputs, determinism over
# thread counts, and bad input (exit 2, one line, nothing written).
. "$(dirname "$0")/lib.sh"

png_sig() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }
exr_sig() { [ "$(head -c 4 "$1" | od -An -tx1 | tr -d ' \n')" = 762f3101 ]; }

check help 0 "$PNSIM" ref --help
assert help-text grep -q -- '--normals' "$OUT"

check teapot 0 "$PNSIM" ref --scene teapot --size 64x48 --tess 2 -o a.png --exr a.exr
assert png-written png_sig a.png
assert exr-written exr_sig a.exr
assert summary grep -q '^ref: .* pixels covered' "$OUT"
# a channel-list entry: the name, NUL, then pixel type FLOAT (2, 32-bit LE)
has_ch() { LC_ALL=C grep -qaP "\\x00\Q$2\E\\x00\\x02\\x00\\x00\\x00" "$1"; }
for ch in R G B A N.X N.Y N.Z u v patch; do
    assert "exr-channel-$ch" has_ch a.exr "$ch"
done
assert exr-no-K not has_ch a.exr K
assert no-temp-left [ "$(ls -A | grep -c tmp)" -eq 0 ]

# The same image for any thread count, and the same EXR as compared.
check threads1 0 "$PNSIM" ref --scene teapot --size 64x48 --tess 2 -o b.png --exr b.exr --threads 1
check threads3 0 "$PNSIM" ref --scene teapot --size 64x48 --tess 2 -o c.png --exr c.exr --threads 3
assert threads-png-same same_pixels b.png c.png
assert threads-png-same-default same_pixels a.png b.png
check self-compare 0 "$PNSIM" compare b.exr c.exr --max-angle 0 --max-color 0 --max-mismatch 0

# Every normal mode renders; linear differs from exact.
check linear 0 "$PNSIM" ref --scene teapot --size 64x48 --tess 2 --normals linear -o l.png --exr l.exr
check true 0 "$PNSIM" ref --scene teapot --size 64x48 --normals true --true-tess 16 -o t.png --exr t.exr
assert linear-differs other_pixels l.png a.png
check linear-vs-param 1 "$PNSIM" compare l.exr a.exr --max-angle 0.5
check persp-uv 0 "$PNSIM" ref --scene teapot --size 64x48 --tess 2 --persp-uv -o p.png

# Curvature: the extra channel and the map beside the PNG.
check curvature 0 "$PNSIM" ref --scene teapot --size 64x48 --tess 2 --aov curvature -o k.png --exr k.exr
assert curv-png png_sig k.curv.png
assert curv-channel has_ch k.exr K
check spout 0 "$PNSIM" ref --scene teapot --view spout --size 48x48 -o s.png
check square 0 "$PNSIM" ref --scene square --variant bump --size 48x48 -o q.png
check blob 0 "$PNSIM" ref --scene blob --size 48x48 --tess 6 -o o.png
assert blob-png png_sig o.png

mkdir -p sub && rm -f sub/* && cd sub || exit 1
bad no-scene "$PNSIM" ref -o x.png
bad no-output "$PNSIM" ref --scene teapot
bad png-ext "$PNSIM" ref --scene teapot -o x.jpg
bad exr-ext "$PNSIM" ref --scene teapot -o x.png --exr x.png
bad normals "$PNSIM" ref --scene teapot -o x.png --normals phong
bad aov "$PNSIM" ref --scene teapot -o x.png --aov depth
bad size "$PNSIM" ref --scene teapot -o x.png --size 0x10
bad size-form "$PNSIM" ref --scene teapot -o x.png --size 64
bad tess "$PNSIM" ref --scene teapot -o x.png --tess 0
bad threads "$PNSIM" ref --scene teapot -o x.png --threads 0
bad unknown-scene "$PNSIM" ref --scene kettle -o x.png
bad unknown-view "$PNSIM" ref --scene teapot --view lid -o x.png
bad bad-variant "$PNSIM" ref --scene square --variant flat -o x.png
bad unknown-option "$PNSIM" ref --scene teapot -o x.png --fast
bad positional "$PNSIM" ref --scene teapot -o x.png extra
bad missing-value "$PNSIM" ref --scene teapot -o
bad unwritable "$PNSIM" ref --scene teapot --size 16x16 -o /nonexistent/dir/x.png
# all or nothing: a good PNG path with an unwritable EXR leaves no PNG
bad unwritable-exr "$PNSIM" ref --scene teapot --size 16x16 -o x.png --exr /nonexistent/dir/x.exr
bad bpt-missing "$PNSIM" ref --scene bpt:/nonexistent.bpt -o x.png

# six face images instead of the procedural box: read through OpenImageIO
for i in 1 2 3 4 5 6; do "$PNSIM" ref --scene square --variant bump --size 8x8 -o face$i.png >/dev/null; done
F=face1.png,face2.png,face3.png,face4.png,face5.png,face6.png
check envmap-images 0 "$PNSIM" ref --scene blob --size 48x48 -o env.png --envmap $F
check envmap-procedural 0 "$PNSIM" ref --scene blob --size 48x48 -o box.png
assert envmap-changes-image other_pixels env.png box.png
check envmap-render 0 "$PNSIM" render --scene blob --size 48x48 -o envm.png --envmap $F
bad envmap-five "$PNSIM" ref --scene blob --size 48x48 -o e2.png --envmap face1.png,face2.png,face3.png,face4.png,face5.png
bad envmap-empty "$PNSIM" ref --scene blob --size 48x48 -o e2.png --envmap $F,
bad envmap-missing "$PNSIM" ref --scene blob --size 48x48 -o e2.png --envmap face1.png,face2.png,face3.png,face4.png,face5.png,nosuch.png
