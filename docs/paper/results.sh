# results.sh — RESULTS.md from the outputs of one paper.sh run (sourced by
# paper.sh, which has the run's variables and the commands in CMD; writes
# Markdown to stdout).  Every number below is read from a file that run
# wrote, and printed with the command that wrote it.
D="$OUT/data"
rel=$(realpath --relative-to="$(dirname "$RES")" "$IMG")
cmd() { printf '    %s\n' "${CMD[$1]}"; }            # a job's command, indented as code
ang() { r3 "$(val "$1" "angle.$2")"; }               # an angle statistic of a compare output
mang() { r3 "$(cval "$1" "angle.$2")"; }             # the same from render --ref
hv() { awk -v f="$1" -v k="$2" '$1 == f && $2 == "components" { for (i = 2; i < NF; i++) if ($i == k) { print $(i + 1); exit } }' "$D/highlight.txt"; }
et() { awk -v g="$2" -v m="$3" -v k="$4" '$1 == "errtable" && $3 == g && $7 == m { for (i = 2; i < NF; i++) if ($i == k) { print $(i + 1); exit } }' "$D/err_$1.txt"; }
rf() { awk -v f="$1" -v face="$2" -v k="$3" '$1 == f && $2 == "reflect" && $3 == face { for (i = 4; i < NF; i++) if ($i == k) { print $(i + 1); exit } }' "$D/highlight.txt"; }
isl() { local c; c=$(rf "$1" "$2" components); echo "$c ($(rf "$1" "$2" sizes | awk -F, '{ s = NF < 2 ? "-" : $2; for (i = 3; i <= NF; i++) s = s ", " $i; print s }'))"; }  # components (the islands' sizes)
nr() { awk -v k="nearcurve.k$2" -v f="$3" '$1 == k { for (i = 2; i < NF; i++) if ($i == f) { print $(i + 1); exit } }' "$1"; }
version=$("$PN" --version)

cat <<EOF
# Reproducing the paper: results

Olano and Yoo, *Precision Normals (Beyond Phong)*, reproduced by
\`make paper\` (\`docs/paper/paper.sh\`) with $version. Every number and
image here comes from that run; the command that produced it is given
beside it (run from the repository root; \`paper/\` holds the full-size
panels, every EXR and every command's output). Images are ${S}×${S}
(the copies here are shrunk by $SHRINK). In every figure the top row is
the double-precision reference renderer and the bottom row the modelled
machine, each against the reference in its own mode.

Normal modes: *flat* is the facet's plane normal; *linear* interpolates
the vertex normals (Phong); *parametric* (\`exact\`) is the surface's own
normal at the screen-affine (u,v), as the paper draws it; *true* is the
surface itself, each pixel's ray cast to it by Newton's method
(docs/reference.md §4); *exact-persp* is \`exact\` at the
perspective-correct (u,v) (below). The heat maps carry their scale and
metric in their legends.
${ONLY:+
This run made only the parts $ONLY (\`--only\`).
}
EOF
if want fig12; then
cat <<EOF
## Figures 1 and 2: a curve with a parabolic point

![Figure 1]($rel/fig1.png)
![Figure 2]($rel/fig2.png)

The curve is y = 0.6x + x³/12 (\`sim/paper/curve.h\`); its curvature changes
sign at x = 0, the parabolic point, where the Gauss map turns back. The
polygonalization has $(awk 'NR > 1' "$OUT/curve/poly.dat" | wc -l) vertices. The vertical normal component peaks
at a: x = $(awk '$1 == "a" { print $2 }' "$OUT/curve/events.dat") exactly (n_y = $(awk '$1 == "a" { printf "%.4f", $4 }' "$OUT/curve/events.dat")), where the two
highlights of a half vector just below that direction meet and vanish;
under linear interpolation it peaks at b: x = $(awk '$1 == "b" { print $2 }' "$OUT/curve/events.dat") (n_y = $(awk '$1 == "b" { printf "%.4f", $4 }' "$OUT/curve/events.dat")), a
vertex, where the event then happens instead.

$(cmd "curve (Figures 1-2)")
    gnuplot -e "dir='$o/curve'; out='$o/fig1.png'" docs/paper/fig1.gp
    gnuplot -e "dir='$o/curve'; out='$o/fig2.png'" docs/paper/fig2.gp

EOF
fi
if want fig3; then
cat <<EOF
## Figure 3: the teapot, 504 triangles

![Figure 3]($rel/fig3.png)

Linear against parametric over the same triangles (the right column):
mean $(ang "$D/cmp_f3_ref.txt" mean)°, 99th percentile $(ang "$D/cmp_f3_ref.txt" p99)°,
max $(ang "$D/cmp_f3_ref.txt" max)° on the reference; on the machine mean
$(ang "$D/cmp_f3_mach.txt" mean)°, max $(ang "$D/cmp_f3_mach.txt" max)°. The machine
against the reference in the same mode (the machine's own error):

| mode | max ° | mean ° | colour max (8-bit steps) |
|---|---|---|---|
EOF
for m in flat linear exact; do
    f="$D/mach_teapot_$m.txt"
    echo "| $m | $(mang "$f" max) | $(mang "$f" mean) | $(cval "$f" color.max) |"
done
cat <<EOF

$(cmd "ref teapot_t3_flat")
$(cmd "machine teapot_flat")
$(cmd "compare f3_ref")

The same with \`--normals linear\` and \`exact\`. The figure (every
figure is put together this way, \`paper/\` at full size, the copy here):

$(cmd "figure fig3")

EOF
fi
if want fig4; then
cat <<EOF
## Figure 4: the spout close-up

![Figure 4]($rel/fig4.png)

Against the true surface (ray cast), parametric's mean error on this view
is $(ang "$D/cmp_persp_ref_spout_exact.txt" mean)° (every mode: the exact-persp section). The machine
against the reference in its mode: linear max
$(mang "$D/mach_spout_linear.txt" max)°, exact max $(mang "$D/mach_spout_exact.txt" max)°,
exact-persp max $(mang "$D/mach_spout_exact-persp.txt" max)°.

$(cmd "ref spout_linear")
$(cmd "ref spout_true")
$(cmd "machine spout_exact")
$(cmd "figure fig4")

EOF
fi
if want fig5; then
cat <<EOF
## Figure 5: displacement on a square

![Figure 5]($rel/fig5.png)

True geometry; the displaced coarse vertices (a smooth interpolant between
them); a parametric bump map on one flat square; both. These are not
Bézier patches, so the machine draws them with poly:D (degree 9, the
bicubic evaluator's; degree 4 on the 8192-triangle true geometry, where
degree 9's exact setup takes minutes); against the reference's exact
normals:

| variant | triangles drawn | machine mode | max ° | mean ° |
|---|---|---|---|---|
EOF
for v in true displace bump both; do
    f="$D/mach_square_$v.txt"
    echo "| $v | $(awk '/triangles drawn/ { for (i = 1; i < NF; i++) if ($(i + 1) == "triangles" && $(i + 2) == "drawn,") print $i }' "$f") | $(sqpoly $v) | $(mang "$f" max) | $(mang "$f" mean) |"
done
cat <<EOF

A band-limited bump map over two triangles is no low-degree polynomial,
so there poly:D cannot follow the exact per-pixel normal the reference
evaluates (the bump row): the paper's parametric bump map is the case
that needs the surface's own normal function.
EOF
cat <<EOF

$(cmd "ref square_bump")
$(cmd "machine square_bump")
$(cmd "figure fig5")

EOF
fi
if want fig6; then
cat <<EOF
## Figure 6: the test object in its box

![Figure 6]($rel/fig6.png)

The box is geometry: walls at |x|, |y|, |z| = 2, each showing at each
point the environment's colour in that direction, which is what the cube
map holds (\`pnsim ref --box\`, \`sim/ref/envbox.h\`); the wall facing the
camera (grey, behind the viewer) is removed. The reflections are the
environment map. The machine cannot draw the walls (one material per
frame); it draws the mirror with $POLY, max $(mang "$D/mach_blob_t8_poly.txt" max)°,
mean $(mang "$D/mach_blob_t8_poly.txt" mean)° from the reference's parametric normals.

$(cmd "ref blob in its box")
$(cmd "cube map")
$(cmd "figure fig6")

EOF
fi
if want fig79; then
cat <<EOF
## Figures 7 to 9: the test object at 128, 98 and 72 triangles

EOF
for n in $FIG_BLOB; do
    case $n in 8) k=7 ;; 7) k=8 ;; *) k=9 ;; esac
    echo "![Figure $k]($rel/fig$k.png)"
    echo
done
cat <<EOF
The machine has no parametric mode for a displaced sphere (its normal is
not a polynomial); its closest mode is $POLY, the degree-9 interpolant
of the true normals at the triangle's degree-9 lattice, on the same
evaluator as the bicubic exact mode. Its error:

| triangles | $POLY against parametric: max °, mean ° | $POLY against true: mean °, p99 ° | linear: max ° (its own error) |
|---|---|---|---|
EOF
for n in $FIG_BLOB; do
    f="$D/mach_blob_t${n}_poly.txt"; t="$D/cmp_blob_t${n}_mach_poly_true.txt"
    echo "| $((2 * n * n)) | $(mang "$f" max), $(mang "$f" mean) | $(ang "$t" mean), $(ang "$t" p99) | $(mang "$D/mach_blob_t${n}_linear.txt" max) |"
done
n=$(echo $FIG_BLOB | awk '{ print $NF }')
cat <<EOF

$(cmd "ref blob_t${n}_linear")
$(cmd "machine blob_t${n}_poly")
$(cmd "figure fig9")

EOF
fi
if want err where highlight table1 adds; then
cat <<EOF
## The claims in numbers

EOF
fi
if want err; then
cat <<EOF
### Error against triangle count

Normal error against the true surface (ray cast, \`--true-tess $TT\`) over
the pixels both images cover, in degrees, as \`pnsim compare\` prints it
(coverage mismatches at silhouettes are counted apart, not as error).

![error against triangle count]($rel/err.png)

| scene | triangles | flat mean / p99 / max | linear mean / p99 / max | parametric mean / p99 / max |
|---|---|---|---|---|
EOF
for sc in teapot blob; do
    list=$([ $sc = teapot ] && echo $TEA_G || echo $BLOB_N)
    for g in $list; do
        row="| $sc | $(et $sc $g flat triangles)"
        for m in flat linear exact; do
            row="$row | $(r3 "$(et $sc $g $m mean)") / $(r3 "$(et $sc $g $m p99)") / $(r3 "$(et $sc $g $m max)")"
        done
        echo "$row |"
    done
done
cat <<EOF

$(cmd "ref teapot_true")
$(cmd "error table, teapot")
$(cmd "error table, blob")

\`pnsim paper errtable\` renders the reference at each tessellation and mode
in one process and prints \`pnsim compare\`'s statistics against the true
image (the same numbers as \`pnsim ref ... --exr\` then \`pnsim compare\`).

$(for sc in teapot blob; do awk -v sc=$sc '$1 == "errtable" { v[$3, $7] = $9; if (!seen[$3]++) g[n++] = $3 }
    END { pl = 0; fl = 0; for (i = 0; i < n; i++) { pl += v[g[i], "exact"] < v[g[i], "linear"]; fl += v[g[i], "flat"] > v[g[i], "linear"] }
          printf "%s: parametric'"'"'s mean is below linear'"'"'s at %d of %d counts, flat'"'"'s above linear'"'"'s at %d. ", sc, pl, n, fl }' "$D/err_$sc.txt"; done)
Against the true surface the modes share the coarse mesh's geometric
error (a facet shows the (u,v) of a different surface point than the
surface does there, and front and back meet at silhouettes), which bounds
what normal interpolation can gain and gives the maxima.

EOF
fi
if want where; then
cat <<EOF
### Where the error is

The share of linear's normal-error mass within k pixels of a parabolic
curve (K = 0, from \`--aov curvature\`: a pixel is on a curve where K
changes sign between neighbours of the same patch), against the share of
the area there (\`pnsim paper nearcurve\`, \`sim/paper/nearcurve.h\`). A
ratio above 1 means the error is denser there than on average. Against
parametric over the same triangles (the interpolation error alone, the
curves of the parametric image) and against the true surface (with the
geometric error):

| object | linear against | mean error ° | k = 1 px: mass / area (ratio) | k = 2 | k = 4 | k = 8 |
|---|---|---|---|---|---|---|
EOF
for x in teapot_param teapot_true blob_param blob_true; do
    f="$D/near_$x.txt"
    what=$(echo $x | sed 's/_param/ | parametric/; s/_true/ | true/')
    row="| $what | $(r3 "$(val "$f" nearcurve.error_mean)")"
    for k in 1 2 4 8; do row="$row | $(nr "$f" $k mass) / $(nr "$f" $k area) ($(nr "$f" $k ratio))"; done
    echo "$row |"
done
cat <<EOF

![where the error is]($rel/where.png)

$(cmd "nearcurve blob_param")
$(cmd "figure where")

EOF
fi
if want highlight; then
cat <<EOF
### Highlight components

Connected components (8-connected, at least 4 pixels) of the specular
highlight, the pixels where max(N·H, 0)^e ≥ 0.5 (\`pnsim paper
highlight\`, \`sim/paper/highlight.h\`), testing "the highlight distorts and
eventually splits". The true surface's highlight: $(hv "$o/exr/ref_blob_true.exr" components)
component(s), $(hv "$o/exr/ref_blob_true.exr" pixels) pixels (sizes $(hv "$o/exr/ref_blob_true.exr" sizes)).

| triangles | linear: components (their sizes in pixels) | parametric | machine linear | machine $POLY |
|---|---|---|---|---|
EOF
nt=$(hv "$o/exr/ref_blob_true.exr" components); split=""; same=""
for n in $FIG_BLOB; do
    row="| $((2 * n * n))"
    for x in ref_blob_t${n}_linear ref_blob_t${n}_exact mach_blob_t${n}_linear mach_blob_t${n}_poly; do
        row="$row | $(hv "$o/exr/$x.exr" components) ($(hv "$o/exr/$x.exr" sizes))"
    done
    echo "$row |"
    [ "$(hv "$o/exr/ref_blob_t${n}_linear.exr" components)" != "$nt" ] && split="$split $((2 * n * n))"
    [ "$(hv "$o/exr/ref_blob_t${n}_exact.exr" components)" = "$nt" ] && same="$same $((2 * n * n))"
done
cat <<EOF

Linear's highlight has a different number of components from the true
surface's ($nt) at:${split:- none of these counts}; parametric's has the same
number at:${same:- none}. (A split shows as a second component of
comparable size; the sizes show how the highlight's area distorts.)

The figures are environment-mapped, and their reflection events are the
regions where one cube face is reflected: an island of a face's colour
appears, splits or vanishes where the Gauss map folds. The same count
for the pixels whose mirror direction 2(N·V)N − V falls on a face
(\`--reflect\`, shade.h's face rule), for the three faces with islands on
the true surface: the number of components, and the sizes of all but the
largest (the islands) in pixels:

| face (colour) | true surface | triangles | linear | parametric | machine linear | machine $POLY |
|---|---|---|---|---|---|---|
EOF
for f in "-Z|floor, brown" "+X|side, magenta" "-Y|facing, grey"; do
    fc=${f%%|*}
    for n in $FIG_BLOB; do
        row="| $fc (${f#*|}) | $(isl "$o/exr/ref_blob_true.exr" "$fc") | $((2 * n * n))"
        for x in ref_blob_t${n}_linear ref_blob_t${n}_exact mach_blob_t${n}_linear mach_blob_t${n}_poly; do
            row="$row | $(isl "$o/exr/$x.exr" "$fc")"
        done
        echo "$row |"
    done
done
lost=""
for n in $FIG_BLOB; do
    for fc in -Z +X -Y; do
        t=$(rf "$o/exr/ref_blob_true.exr" "$fc" components); l=$(rf "$o/exr/ref_blob_t${n}_linear.exr" "$fc" components)
        p=$(rf "$o/exr/ref_blob_t${n}_exact.exr" "$fc" components)
        [ "$l" != "$t" ] && lost="$lost $fc at $((2 * n * n)) (linear $l, parametric $p);"
    done
done
cat <<EOF

The counts that differ from the true surface's under linear
interpolation:$([ -n "$lost" ] && echo "${lost%;}." || echo " none.") An island that linear interpolation loses,
or keeps as a sliver, is a reflection event that has moved to a polygon
edge or vanished, as in the paper's Figures 7-9.
EOF
cat <<EOF

$(cmd "highlights")

EOF
fi
if want table1; then
cat <<EOF
### Table 1

\`pnsim table1\` builds every surface type's unnormalized normal exactly
(GMP) from random control points and reads the degrees off its
coefficients (docs/geometry.md §5):

\`\`\`
$(cat "$D/table1.txt")
\`\`\`

EOF
fi
if want adds; then
cat <<EOF
### "Two more additions per component"

The paper counts along iso-parametric curves: cubic interpolation is 3
additions per step, and a bicubic patch's biquintic normal, degree 5 along
an iso-parametric curve, is 5: two more. In screen space, along the
machine's rows, the exact bicubic normal has total degree 9 (Table 1's
last line). The machine's normal evaluator for each mode, at the width
that keeps the forward-differencing drift below one stored LSB over a
region (\`normal.bits\` + \`normal.guard_needed\`), from \`pnsim render
--stats\` (adds per pixel: the evaluator's adders over the R pixels it
delivers per clock, docs/pee.md §4):

| mode | degree along an iso-parametric line (paper) | total degree in screen space | adds per pixel per component | evaluator width (bits) | adder bits | register bits |
|---|---|---|---|---|---|---|
EOF
for d in 1 3 9; do
    f="$D/adds$d.txt"
    m=$([ $d = 1 ] && echo linear || { [ $d = 3 ] && echo poly:3 || echo exact; })
    iso=$([ $d = 9 ] && echo 5 || echo $d)
    w=$(awk '/^\[normal\]/ { s = 1 } s && $1 == "width" { print $3; exit }' "$f")
    R=$(awk '/^\[machine\]/ { s = 1 } s && $1 == "region" { print $3; exit }' "$f")
    ab=$(val "$f" hw.pee.normal.adder_bits)
    echo "| $m | $iso | $(val "$f" tri.normal_degree) | $(awk -v a="$ab" -v w="$w" -v r="$R" 'BEGIN { printf "%.3f", a / w / r }') | $w | $ab | $(val "$f" hw.pee.normal.reg_bits) |"
done
cat <<EOF

$(cmd "evaluator degree 9, width $(awk '/^\[normal\]/ { s = 1 } s && $1 == "width" { print $3; exit }' "$D/adds9.txt")")

So on the machine exact costs $(( $(val "$D/adds9.txt" tri.normal_degree) - $(val "$D/adds3.txt" tri.normal_degree) )) more additions per pixel per component
than cubic interpolation (the paper's count along iso-parametric curves
is 2). The frame's cycles are the same for all three ($(val "$D/adds1.txt" frame.cycles),
$(val "$D/adds3.txt" frame.cycles) and $(val "$D/adds9.txt" frame.cycles) here: the evaluator delivers one pixel per
clock per row whatever its degree); what grows is its adders and width.

EOF
fi
if want persp; then
cat <<EOF
## One step past the paper: exact-persp

The paper evaluates the normal at screen-linear (u,v) and names
perspective-correct texture coordinates as the improvement. With
u = U/W, v = V/W and U, V, W affine in screen space, N(U/W, V/W)·W⁹ is a
polynomial of degree 9 in (X, Y) with N's direction (W > 0), so the
machine draws it with the same evaluator and the same cycles, only other
coefficients (\`--normals exact-persp\`, \`sim/setup/nrmpersp.h\`). Against
\`pnsim ref --normals exact --persp-uv\`: max $(mang "$D/mach_teapot_exact-persp.txt" max)° (default view),
$(mang "$D/mach_spout_exact-persp.txt" max)° (spout); exact against \`--normals exact\`: $(mang "$D/mach_teapot_exact.txt" max)° and
$(mang "$D/mach_spout_exact.txt" max)°. Cycles: $(awk '/ cycles: /{ print $2; exit }' "$D/mach_teapot_exact-persp.txt") and $(awk '/ cycles: /{ print $2; exit }' "$D/mach_teapot_exact.txt").
Against the true surface (ray cast), 504 triangles:

| view | mode | mean ° | p99 ° | max ° |
|---|---|---|---|---|
EOF
for w in teapot spout; do
    vn=$([ $w = teapot ] && echo default || echo spout)
    for x in "ref_${w}_exact|reference, exact (screen-affine uv)" "ref_${w}_persp|reference, exact --persp-uv" \
             "mach_${w}_exact|machine exact" "mach_${w}_exact-persp|machine exact-persp"; do
        f="$D/cmp_persp_${x%%|*}.txt"
        echo "| $vn | ${x#*|} | $(ang "$f" mean) | $(ang "$f" p99) | $(ang "$f" max) |"
    done
done
cat <<EOF

$(for w in teapot spout; do a="$D/cmp_persp_mach_${w}_exact.txt"; b="$D/cmp_persp_mach_${w}_exact-persp.txt"
    awk -v w=$([ $w = teapot ] && echo default || echo spout) -v a="$(val "$a" angle.mean)" -v b="$(val "$b" angle.mean)" \
        'BEGIN { d = a - b; printf "%s view: the machine'"'"'s exact-persp mean is %.3g° %s than exact'"'"'s (%.2g%% of it). ", w, (d > 0 ? d : -d), (d > 0 ? "lower" : "higher"), (d > 0 ? 100 * d / a : -100 * d / a) }'; done)
The rest of the error against the true surface is the coarse mesh's
geometry, which no normal interpolation removes.

$(cmd "machine spout_exact-persp")
$(cmd "compare persp_mach_spout_exact-persp")

EOF
fi
cat <<EOF
## Materials and provenance

* **The teapot can reflect the environment**: its default material
  (plastic) has no reflection term, as in the paper's Figures 3 and 4;
  \`--material mirror\` (docs/geometry.md) gives it one, and the machine's
  lighting program then reads the cube map (lighting 456 → 693 cycles a
  region at 128 × 128: \`pnsim render --scene teapot --size 128x128
  --material mirror -o t.png\`). The mirror figures (6 to 9) use the blob,
  whose material reflects.
* **Provenance metadata**: every PNG and EXR pnsim writes names its
  version, command line, resolved scene and configuration (docs/geometry.md).

The error plot is drawn by gnuplot directly (\`docs/paper/err.gp\`):
\`pnsim plot\` (issue 8) draws sweep CSVs of the machine's knobs, and
this table is the reference against the true surface, not a sweep.

## Reproduce

    make deps && make paper      # writes paper/, docs/img/paper/ and this file

This run: $(( $(date +%s) - t_start )) s wall for $NTOTAL jobs, $J at a time, on $(nproc) cores.

\`docs/paper/paper.sh\` lists every command; \`tests/cli/t_paper.sh\` runs a
small part of it (\`--quick --only fig12,fig3\`) in \`make test\`.
EOF
