# pnsim sweep, end to end: rows and columns, infeasible rows, render --stats
# as a one-row sweep, one final file however it was made (threads, shards
# merged through GNU parallel, kill -9 and resume), and bad input (exit 2,
# one line, nothing written).
. "$(dirname "$0")/lib.sh"

col() { awk -F, -v c="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i; next } { print $k }' "$1"; }
nrows() { echo $(($(wc -l < "$1") - 1)); }

S="--scene teapot --size 48x48 --set machine.region=16"
G="--grid normal.bits=14..23:3 --grid shade.frac=10,12 --set renorm.frac=auto --set machine.pe_memory_bits=auto"

check help 0 "$PNSIM" sweep --help
assert help-grid grep -q -- '--grid KEY=SPEC' "$OUT"

# normal.bits alone, with the dependent keys auto: every row feasible down
# to 12 bits, where no lighting format (shade.frac >= 8) fits in place
check bits-auto 0 "$PNSIM" sweep $S --grid normal.bits=11..32:3 --set renorm.frac=auto --set shade.frac=auto \
    --set machine.pe_memory_bits=auto -o auto.csv --threads 2
assert auto-rows [ "$(nrows auto.csv)" = 8 ]
assert auto-ok [ "$(col auto.csv status | tr '\n' ' ')" = "infeasible ok ok ok ok ok ok ok " ]
assert auto-reason grep -q '^0,infeasible,"shade.frac=auto gives 7' auto.csv
assert auto-frac [ "$(col auto.csv renorm.frac | tail -n 7 | tr '\n' ' ')" = "12 15 18 21 24 27 30 " ]
assert auto-shade [ "$(col auto.csv shade.frac | tail -n 7 | tr '\n' ' ')" = "10 13 14 14 14 14 14 " ]
assert auto-memory [ "$(col auto.csv machine.pe_memory_bits | tail -n 7 | tr '\n' ' ')" = "$(col auto.csv hw.pe.memory_bits_used | tail -n 7 | tr '\n' ' ')" ]
assert sidecar [ -s auto.csv.json ]
assert sidecar-command grep -q '"command": "pnsim sweep --scene teapot' auto.csv.json
assert sidecar-reference grep -q '"reference": "exact"' auto.csv.json
assert no-journal-left [ ! -e auto.csv.journal ]

# without auto, most widths are refused: rows with the reason, not an abort
check bits-fixed 0 "$PNSIM" sweep $S --grid normal.bits=8..32:6 -o fixed.csv
assert fixed-rows [ "$(nrows fixed.csv)" = 5 ]
assert fixed-infeasible [ "$(col fixed.csv status | grep -c infeasible)" = 4 ]
assert fixed-reason grep -q 'infeasible,.*renorm.frac + 2' fixed.csv

# a row is what render --ref --stats says for the same configuration
check render-one 0 "$PNSIM" render $S --set normal.bits=16 --set shade.frac=11 --set renorm.frac=auto \
    --set machine.pe_memory_bits=auto --ref -o r.png --stats r.txt
check sweep-one 0 "$PNSIM" sweep $S --set normal.bits=16 --set shade.frac=11 --set renorm.frac=auto \
    --set machine.pe_memory_bits=auto -o one.csv
# (the statistics end where the resolved scene and configuration begin)
stat_of() { awk -v k="$2" '/^# resolved / { exit } $1 == k { print $2 }' "$1"; }
same=1
for k in scene view size normals reference frame.cycles stream.words angle.max angle.p99_9 color.max \
         color.psnr_db color.over_1 pixels.excluded overflow.shade hw.pe.memory_bits_used normal.drift_meas_max_lsb; do
    [ "$(stat_of r.txt $k)" = "$(col one.csv $k)" ] || { same=0; echo "differs: $k"; }
done
assert render-is-a-row [ $same = 1 ]

# one final file: any thread count, shards through GNU parallel, resume
check whole 0 "$PNSIM" sweep $S $G -o whole.csv --threads 1
assert whole-rows [ "$(nrows whole.csv)" = 8 ]
assert whole-some-infeasible grep -q ',infeasible,' whole.csv
check threads3 0 "$PNSIM" sweep $S $G -o t3.csv --threads 3
assert threads-same cmp -s whole.csv t3.csv
check parallel 0 parallel --will-cite --halt now,fail=1 "$PNSIM" sweep $S $G --shard {}/2 -o 'part{}.csv' --quiet ::: 0 1
check merge 0 "$PNSIM" sweep merge part1.csv part0.csv -o merged.csv
assert merged-same cmp -s whole.csv merged.csv
assert merged-sidecar-same cmp -s whole.csv.json merged.csv.json
check rerun 0 "$PNSIM" sweep $S $G -o whole.csv
assert rerun-complete grep -q 'is complete' "$OUT"
assert rerun-untouched cmp -s whole.csv t3.csv

# kill -9 mid-run, then the same command resumes to the same bytes
K="--scene teapot --size 64x64 --set machine.region=32 --grid normal.bits=13..32 --grid shade.frac=8,9 --set renorm.frac=auto --set machine.pe_memory_bits=auto"
check uninterrupted 0 "$PNSIM" sweep $K -o u.csv --threads 2
"$PNSIM" sweep $K -o k.csv --threads 2 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do
    [ -f k.csv.journal ] && [ "$(wc -l < k.csv.journal)" -ge 5 ] && break
    sleep 0.05
done
kill -9 $pid; wait $pid 2>/dev/null
assert killed-journal [ -f k.csv.journal ]
assert killed-no-output [ ! -e k.csv ]
done_rows=$(($(wc -l < k.csv.journal) - 1))
assert killed-midway [ "$done_rows" -ge 4 ] && assert killed-before-end [ "$done_rows" -lt 40 ]
printf '0badf00d 99,ok' >> k.csv.journal   # and a torn tail, as a power cut leaves
check resumed 0 "$PNSIM" sweep $K -o k.csv --threads 1
assert resumed-skipped grep -q "from an earlier run" "$OUT"
assert resumed-same cmp -s u.csv k.csv
assert resumed-journal-gone [ ! -e k.csv.journal ]

# bad input: exit 2, one line, before any work, no file
rm -f x.csv x.csv.json
bad no-scene "$PNSIM" sweep --grid normal.bits=8..9 -o x.csv
bad no-output "$PNSIM" sweep $S --grid normal.bits=8..9
bad not-csv "$PNSIM" sweep $S --grid normal.bits=8..9 -o x.txt
bad unknown-key "$PNSIM" sweep $S --grid normal.nosuch=1,2 -o x.csv
bad unknown-metric "$PNSIM" sweep $S --grid normal.bits=8..9 --best angle.nosuch -o x.csv
bad empty-spec "$PNSIM" sweep $S --grid normal.bits= -o x.csv
bad reversed "$PNSIM" sweep $S --grid normal.bits=20..8 -o x.csv
bad out-of-range "$PNSIM" sweep $S --grid normal.bits=8..40 -o x.csv
bad bad-set "$PNSIM" sweep $S --set normal.bits=99 -o x.csv
bad bad-auto "$PNSIM" sweep $S --set normal.qmode=auto -o x.csv
bad bad-shard "$PNSIM" sweep $S --grid normal.bits=8..9 --shard 2/2 -o x.csv
bad bad-view "$PNSIM" sweep $S --view default,nosuch -o x.csv
bad exact-on-blob "$PNSIM" sweep --scene blob --size 32x32 --normals exact -o x.csv
"$PNSIM" sweep $S --grid normal.bits=14,18 --shard 1/2 -o other1.csv --quiet >/dev/null
bad merge-different "$PNSIM" sweep merge part0.csv other1.csv -o x.csv
bad merge-missing "$PNSIM" sweep merge part0.csv -o x.csv
bad merge-twice "$PNSIM" sweep merge part0.csv part0.csv part1.csv -o x.csv
head -n 3 part1.csv > cut1.csv; cp part1.csv.json cut1.csv.json
bad merge-incomplete "$PNSIM" sweep merge part0.csv cut1.csv -o x.csv
cp whole.csv before.csv
bad other-sweep-output "$PNSIM" sweep $S --grid normal.bits=9,10 -o whole.csv
assert other-sweep-untouched cmp -s whole.csv before.csv
check restart 0 "$PNSIM" sweep $S --grid normal.bits=9,10 -o whole.csv --restart
assert restarted [ "$(nrows whole.csv)" = 2 ]

# the optimizer: a winner, a front, every evaluation a row; fxpopt for comparison
O="--scene teapot --size 48x48 --set machine.region=16 --set machine.pe_memory_bits=auto"
check optimize 0 "$PNSIM" sweep optimize $O --knobs normal.bits=8..28,normal.width=16..96,renorm.frac=4..26 \
    --target 'angle.max<=0.05' -o opt.csv --threads 2
assert opt-winner grep -q '^optimize: cheapest meeting angle.max<=0.05' "$OUT"
assert opt-front grep -q '^optimize: Pareto front' "$OUT"
evals=$(awk '/^optimize: [0-9]+ evaluations/ { print $2 }' "$OUT")
assert opt-rows-are-evaluations [ "$(nrows opt.csv)" = "$evals" ]
assert opt-fewer-than-grid [ "$evals" -lt 60 ]
win=$(sed -n 's/^optimize: cheapest meeting [^ ]* on 1 context: \(.*\) (memory_bits.*/\1/p' "$OUT")
# the winner's row is in the CSV, feasible and within the target
winner_ok() {
    awk -F, -v w="$win" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { m = 1; n = split(w, kv, " "); for (j = 1; j <= n; j++) { split(kv[j], p, "="); if ($c[p[1]] != p[2]) m = 0 }
          if (m && $c["status"] == "ok" && $c["angle.max"] <= 0.05) found = 1 }
        END { exit !found }' opt.csv
}
assert opt-winner-meets winner_ok
cp "$OUT" opt.out
check optimize-again 0 "$PNSIM" sweep optimize $O --knobs normal.bits=8..28,normal.width=16..96,renorm.frac=4..26 \
    --target 'angle.max<=0.05' -o opt2.csv --threads 1
assert opt-deterministic cmp -s opt.csv opt2.csv
check fxpopt 0 "$PNSIM" sweep optimize $O --knobs normal.bits=8..28,normal.width=16..96,renorm.frac=4..26 \
    --target 'angle.max<=0.05' -o fx.csv --method fxpopt
assert fxpopt-method grep -q 'method fxpopt' "$OUT"
check impossible 1 "$PNSIM" sweep optimize $O --knobs normal.bits=8..10 --target 'angle.max<=0.0001' -o imp.csv
assert impossible-said grep -q 'nothing within' "$OUT"
bad opt-bad-target "$PNSIM" sweep optimize $O --knobs normal.bits --target 'angle.max<<1' -o x.csv
bad opt-unknown-metric "$PNSIM" sweep optimize $O --knobs normal.bits --target 'angle.nosuch<=1' -o x.csv
bad opt-unknown-knob "$PNSIM" sweep optimize $O --knobs normal.nosuch --target 'angle.max<=1' -o x.csv
bad opt-enum-knob "$PNSIM" sweep optimize $O --knobs normal.qmode --target 'angle.max<=1' -o x.csv
bad opt-reversed "$PNSIM" sweep optimize $O --knobs normal.bits=20..8 --target 'angle.max<=1' -o x.csv
bad opt-bad-cost "$PNSIM" sweep optimize $O --knobs normal.bits --target 'angle.max<=1' --cost area -o x.csv

# plots of a sweep (the PNGs' pixels are checked in test_sweep_plot)
check plot 0 "$PNSIM" plot auto.csv -o plots
assert plot-knob [ -s plots/angle.max_vs_normal.bits.png ]
assert plot-pareto [ -s plots/pareto.png ]
check plot-opt 0 "$PNSIM" plot opt.csv -o oplots --y angle.p99_9 --cost weighted
assert plot-opt-knobs [ -s oplots/angle.p99_9_vs_normal.width.png ]
bad plot-unknown-metric "$PNSIM" plot auto.csv -o plots2 --y angle.nosuch
bad plot-no-csv "$PNSIM" plot nosuch.csv -o plots3
