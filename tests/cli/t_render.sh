# pnsim render and pnsim config, end to end: outputs, stats, the reference
# comparison, clocked == twin, and bad input (exit 2, one line, no files).
. "$(dirname "$0")/lib.sh"

png_sig() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }
has_ch() { LC_ALL=C grep -qaP "\\x00\Q$2\E\\x00\\x02\\x00\\x00\\x00" "$1"; }
stat_of() { awk -v k="$2" '$1 == k { print $2 }' "$1"; }

check help 0 "$PNSIM" render --help
assert help-text grep -q -- '--stats' "$OUT"
check top-help 0 "$PNSIM" --help
assert top-help-demo grep -q '^  demo .*(make demo)$' "$OUT"
check version 0 "$PNSIM" --version
assert version-text grep -q '^pnsim [0-9]' "$OUT"
bad no-command "$PNSIM"
bad unknown-command "$PNSIM" nosuch

R="--scene teapot --size 64x64 --set machine.region=32"
check render 0 "$PNSIM" render $R -o a.png --exr a.exr --stats s.txt
assert png-written png_sig a.png
for ch in R G B A N.X N.Y N.Z patch; do assert "exr-channel-$ch" has_ch a.exr "$ch"; done
assert summary grep -q '^render: .* cycles: coverage' "$OUT"
assert stats-written [ -s s.txt ] && assert stats-json [ -s s.txt.json ]
assert stats-config grep -q '^region = 32' s.txt
assert stats-json-config grep -q '"region": 32' s.txt.json
for k in frame.cycles phase.coverage.cycles phase.renorm.cycles frame.fps frame.triangles_per_s \
         pe.util_coverage unit.sqrt.busy overflow.pee.normal hw.pee.normal.adder_bits region.3.cycles; do
    assert "stat-$k" [ -n "$(stat_of s.txt $k)" ]
done
# phases add up to the frame
sum=0; for p in coverage depth normals renorm lighting fbwrite; do sum=$((sum + $(stat_of s.txt phase.$p.cycles))); done
assert phases-sum [ "$sum" = "$(stat_of s.txt frame.cycles)" ]
assert no-temp-left [ "$(ls -A | grep -c tmp)" -eq 0 ]

# clocked units and twins: the same files
check clocked 0 "$PNSIM" render $R -o c.png --exr c.exr --stats c.txt --clocked
assert clocked-png same_pixels a.png c.png
assert clocked-exr same_pixels a.exr c.exr
assert clocked-stats cmp -s s.txt c.txt

# the same files for any host thread count
check threads1 0 "$PNSIM" render $R -o t1.png --exr t1.exr --stats t1.txt --threads 1
check threads3 0 "$PNSIM" render $R -o t3.png --exr t3.exr --stats t3.txt --threads 3
assert threads-png same_pixels t1.png t3.png
assert threads-exr same_pixels t1.exr t3.exr
assert threads-stats cmp -s t1.txt t3.txt
assert threads-default same_pixels t1.exr a.exr

# against the reference: render --ref and compare on the files agree
check ref 0 "$PNSIM" render $R -o a.png --exr a.exr --ref --diff d.png --max-angle 0.05 --max-color 4
assert ref-printed grep -q '^compare.angle.max' "$OUT"
assert diff-written png_sig d.png
# the heat map carries its legend (taller than the frame) and takes
# pnsim compare's scales
png_h() { od -An -tu1 -j20 -N4 "$1" | awk '{ print $1*16777216+$2*65536+$3*256+$4 }'; }
assert diff-legend [ "$(png_h d.png)" -gt "$(png_h a.png)" ]
check diff-scale 0 "$PNSIM" render $R -o a2.png --ref --diff d2.png --diff-scale 0.05
assert diff-scale-changes not cmp -s d.png d2.png
check ref-limit 1 "$PNSIM" render $R -o a.png --ref --max-angle 0
check ref-file 0 "$PNSIM" ref --scene teapot --size 64x64 -o r.png --exr r.exr
check compare-files 0 "$PNSIM" compare a.exr r.exr --max-mismatch 0
check linear 0 "$PNSIM" render $R --normals linear -o l.png --ref --max-angle 0.05
check poly 0 "$PNSIM" render --scene blob --size 48x48 --normals poly:3 -o b.png --ref

# configuration
check config-defaults 0 "$PNSIM" config --defaults
assert config-has-memory grep -q '^pe_memory_bits = 208' "$OUT"
"$PNSIM" config --defaults > d.ini
check config-file 0 "$PNSIM" render $R --config d.ini -o e.png
assert config-file-same same_pixels a.png e.png
check config-set 0 "$PNSIM" config --set renorm.mode=reciprocal --json
assert config-json grep -q '"mode": "reciprocal"' "$OUT"
printf '[machine]\nregion = 32\nbogus = 1\n' > bad.ini

# --config files first, then every --set, whatever the order given
printf '[normal]\nbits = 18\n' > b18.ini
check set-after-file 0 "$PNSIM" config --set normal.bits=19 --config b18.ini
assert set-wins-over-later-file grep -q '^bits = 19 ' "$OUT"
check file-alone 0 "$PNSIM" config --config b18.ini
assert file-applies grep -q '^bits = 18 ' "$OUT"
assert constraints-stated grep -q '^#   renorm.frac + 2 <= normal.bits' "$OUT"

# config refuses exactly what render refuses, with the same message
for s in normal.bits=8 normal.width=16 shade.frac=16 machine.pe_memory_bits=200; do
    bad "config-refuses-$s" "$PNSIM" config --set "$s"
    cp "$ERR" config.err
    bad "render-refuses-$s" "$PNSIM" render --scene teapot --size 32x32 --set "$s" -o x.png
    assert "same-message-$s" cmp -s config.err "$ERR"
done
rm -f config.err b18.ini

rm -f a.png a.exr
bad no-scene "$PNSIM" render -o x.png
bad no-output "$PNSIM" render --scene teapot
bad zero-size "$PNSIM" render --scene teapot --size 0x64 -o x.png
bad bad-mode "$PNSIM" render --scene teapot --normals cubic -o x.png
bad degree-high "$PNSIM" render --scene teapot --normals poly:10 --size 32x32 -o x.png
bad exact-on-blob "$PNSIM" render --scene blob --normals exact --size 32x32 -o x.png
bad unknown-key "$PNSIM" render --scene teapot --set machine.bogus=1 -o x.png
bad out-of-range "$PNSIM" render --scene teapot --set machine.region=1024 -o x.png
bad bad-ini "$PNSIM" render --scene teapot --config bad.ini -o x.png
bad memory-too-small "$PNSIM" render --scene teapot --size 32x32 --set shade.frac=16 -o x.png
bad degree-too-high-for-config "$PNSIM" render --scene teapot --size 32x32 --set normal.max_degree=4 -o x.png
bad unwritable "$PNSIM" render --scene teapot --size 32x32 -o /nonexistent/x.png
bad unwritable-stats "$PNSIM" render --scene teapot --size 32x32 -o x.png --stats /nonexistent/s.txt
bad diff-without-ref "$PNSIM" render --scene teapot --size 32x32 -o x.png --diff d2.png
bad diff-scale-without-diff "$PNSIM" render --scene teapot --size 32x32 -o x.png --ref --diff-scale 1
bad diff-scale-bad "$PNSIM" render --scene teapot --size 32x32 -o x.png --ref --diff d3.png --diff-scale log:2
bad unknown-scene "$PNSIM" render --scene nosuch -o x.png
bad config-unknown "$PNSIM" config --set nosuch.key=1

# an interrupted run leaves no file: the outputs' temporaries exist from
# the start (claimed before any work), a signal removes them, and the exit
# status is the signal's.  env --default-signal undoes the SIG_IGN of INT
# that background jobs of a script inherit.
mkdir sig && cd sig
for s in TERM INT; do
    env --default-signal=INT "$PNSIM" render --scene teapot --size 1024x1024 -o k.png --exr k.exr \
        --stats k.txt > /dev/null 2>&1 &
    pid=$!
    for i in $(seq 200); do [ "$(ls -A | grep -c tmp)" -eq 4 ] && break; sleep 0.05; done
    assert "sig$s-temporaries-claimed" [ "$(ls -A | grep -c tmp)" -eq 4 ]
    kill -"$s" $pid
    wait $pid
    rc=$?
    assert "sig$s-exit-status" [ $rc -eq $((128 + $(kill -l "$s"))) ]
    assert "sig$s-nothing-left" [ -z "$(ls -A)" ]
done
cd .. && rmdir sig

# write errors name the user's path and the reason, never a temporary
bad unwritable-named "$PNSIM" render --scene teapot --size 32x32 -o /nonexistent/dir/o.png
assert unwritable-reason grep -qx 'pnsim: cannot write /nonexistent/dir/o.png: No such file or directory' "$ERR"
bad unwritable-stats-named "$PNSIM" render --scene teapot --size 32x32 -o x.png --stats /nonexistent/s.txt
assert unwritable-stats-reason grep -qx 'pnsim: cannot write /nonexistent/s.txt: No such file or directory' "$ERR"
mkdir ro && chmod 555 ro
if [ "$(id -u)" != 0 ]; then
    bad readonly-folder "$PNSIM" render --scene teapot --size 32x32 -o ro/x.png
    assert readonly-reason grep -qx 'pnsim: cannot write ro/x.png: Permission denied' "$ERR"
fi
chmod 755 ro && rmdir ro

# one name per normal mode: exact (alias parametric) in render and ref
check render-parametric-alias 0 "$PNSIM" render --scene teapot --size 32x32 --normals parametric -o pa.png
assert render-alias-named grep -q '^render: exact normals' "$OUT"
check render-exact 0 "$PNSIM" render --scene teapot --size 32x32 --normals exact -o pe.png
assert render-alias-same same_pixels pa.png pe.png
check ref-exact 0 "$PNSIM" ref --scene teapot --size 32x32 --normals exact -o ra.png
assert ref-exact-named grep -q 'exact normals' "$OUT"
check ref-parametric-alias 0 "$PNSIM" ref --scene teapot --size 32x32 --normals parametric -o rb.png
assert ref-alias-same same_pixels ra.png rb.png
assert one-region-singular grep -q 'in 1 region$' <("$PNSIM" render --scene teapot --size 32x32 -o pa.png)
rm -f pa.png pe.png ra.png rb.png

# the shipped configuration is exactly the built-in defaults
"$PNSIM" config --defaults > shipped.ini
assert shipped-ini-current cmp -s shipped.ini "$(dirname "$0")/../../docs/machine.ini"
