# make paper's script (docs/paper/paper.sh) on a small subset: tiny images,
# Figures 1-3 only, so the script and RESULTS.md's writer cannot rot.
. "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$LIB")/../.." && pwd)
command -v gnuplot >/dev/null || { skip paper-script "gnuplot is missing (make deps)"; exit 0; }

check quick 0 bash "$root/docs/paper/paper.sh" "$PNSIM" paper R.md img --quick --jobs 2 --only fig12,fig3
assert quiet-stderr   [ ! -s "$ERR" ]
assert progress       grep -q '^paper: \[ *[0-9]*\] figures .* figure fig3$' "$OUT"
assert fig3           [ -s paper/fig3.png ]
assert fig3-small     [ -s img/fig3.png ]
assert fig12          sh -c '[ -s img/fig1.png ] && [ -s img/fig2.png ]'
assert flat-panel     [ -s paper/panels/ref_teapot_t3_flat.png ]
assert machine-panel  [ -s paper/panels/mach_teapot_flat.png ]
assert sections       sh -c "grep -q '^## Figure 3: ' R.md && grep -q '^## Figures 1 and 2' R.md"
assert only-those     not grep -q '^## Figure 4: \|^### Table 1' R.md
assert no-unknown     not grep -q '?' R.md
assert images-linked  grep -q '](img/fig3.png)' R.md
# the command printed for Figure 3's difference gives the number printed
cmd=$(grep -m1 '^    pnsim compare ' R.md | sed 's/^    pnsim //')
eval "\"$PNSIM\" $cmd" >again.txt 2>/dev/null
mean=$(awk '$1 == "angle.mean" { print $2 }' again.txt)
shown=$(grep -o 'mean [0-9.]*°, 99th' R.md | head -1 | awk '{ print $2 }' | tr -d '°,')
assert command-reproduces awk -v a="$mean" -v b="$shown" 'BEGIN { exit !(a != "" && b != "" && (a - b) * (a - b) <= (0.01 * b) * (0.01 * b)) }'
# the machine's flat mode matches the reference's flat mode (Figure 3, left)
assert flat-machine   grep -q '^| flat | 0\.' R.md

check bad-part 2 bash "$root/docs/paper/paper.sh" "$PNSIM" p2 R2.md img2 --only fig99
assert bad-part-line  grep -q "unknown part 'fig99'" "$ERR"
assert bad-part-none  [ ! -e R2.md ]

# paper errtable prints what pnsim ref then pnsim compare print
check truth 0 "$PNSIM" ref --scene teapot --size 48x48 --normals true --true-tess 16 -o t.png --exr t.exr
check errtable 0 "$PNSIM" paper errtable --scene teapot --truth t.exr --tess 2,3 --normals linear,flat --size 48x48
assert errtable-rows  [ "$(grep -c '^errtable tess [23] triangles [0-9]* mode \(linear\|flat\) mean ' "$OUT")" -eq 4 ]
et=$(awk '$3 == 2 && $7 == "linear" { print $9 }' "$OUT")
check ref-linear 0 "$PNSIM" ref --scene teapot --size 48x48 --tess 2 --normals linear -o l.png --exr l.exr
check compare-linear 0 "$PNSIM" compare l.exr t.exr
assert errtable-same  awk -v a="$et" -v b="$(awk '$1 == "angle.mean" { print $2 }' "$OUT")" 'BEGIN { exit !(a != "" && (a - b) * (a - b) < 1e-8 * b * b) }'
bad errtable-size "$PNSIM" paper errtable --scene teapot --truth t.exr --tess 2 --size 32x32
bad errtable-true "$PNSIM" paper errtable --scene teapot --truth t.exr --tess 2 --normals true --size 48x48
bad errtable-tess "$PNSIM" paper errtable --scene teapot --truth t.exr --tess 0 --size 48x48
bad errtable-none "$PNSIM" paper errtable --scene teapot --tess 2
bad highlight-none "$PNSIM" paper highlight --scene teapot
bad highlight-file "$PNSIM" paper highlight --scene teapot missing.exr
bad panels-small "$PNSIM" paper panels -o p.png --small p.jpg t.png
check reflect 0 "$PNSIM" paper highlight --scene teapot --reflect t.exr
assert reflect-faces  [ "$(grep -c '^t.exr reflect [-+][XYZ] components ' "$OUT")" -eq 6 ]
