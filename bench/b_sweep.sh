#!/bin/bash
# Sweep speed: 100 configurations of the teapot at 256x256 on 2 threads
# (normal.bits 18..27 x normal.width 60..96, renorm.frac and the memory map
# auto: every row a frame), in one process.  Prints configurations per second and the
# per-row time against one in-process `render --ref` of the same frame
# (setup + machine + reference, best of 3; the aim is <= 0.3x).  Then the
# shell loop a sweep replaces: 10 of those rows as 10 `pnsim render --ref
# --stats` processes, one after another, against the same 10 rows as one
# sweep: wall time per row and what each process pays beyond a sweep row.
set -eu
PNSIM=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
F="--scene teapot --size 256x256"
best=""
for _ in 1 2 3; do
    out=$("$PNSIM" render $F -o "$tmp/a.png" --ref --threads 2)
    s=$(echo "$out" | awk '/^render: wall time:/ { print $5 }')
    m=$(echo "$out" | awk '/^render: wall time:/ { print $8 }')
    r=$(echo "$out" | awk '/^compare: against/ { sub(/.*; reference /, ""); print $1 }')
    t=$(awk -v s="$s" -v m="$m" -v r="$r" 'BEGIN { print s + m + r }')
    best=$(awk -v a="$t" -v b="$best" 'BEGIN { print (b == "" || a < b) ? a : b }')
done
out=$("$PNSIM" sweep $F --grid normal.bits=18..27 --grid normal.width=60..96:4 --set renorm.frac=auto \
      --set machine.pe_memory_bits=auto -o "$tmp/s.csv" --threads 2 --quiet)
rows=$(echo "$out" | sed -n 's/^sweep: \([0-9]*\) rows ([0-9]* infeasible): \([0-9]*\) run in \([0-9.]*\) s.*/\2/p')
secs=$(echo "$out" | sed -n 's/^sweep: \([0-9]*\) rows ([0-9]* infeasible): \([0-9]*\) run in \([0-9.]*\) s.*/\3/p')
awk -v n="$rows" -v t="$secs" -v r="$best" -v load="$(cut -d' ' -f1 /proc/loadavg)" 'BEGIN {
    printf "sweep: %d teapot configurations at 256x256, 2 threads: %.1f s in-process, %.2f configurations/s\n", n, t, n / t
    printf "sweep: per row %.3f s; one in-process render --ref of the frame %.3f s (best of 3): %.2fx (aim 0.3x); load average %s\n", t / n, r, t / n / r, load }'

# the shell loop: one process per row, accuracy read from its stats file
t0=$(date +%s.%N)
for nb in $(seq 18 27); do
    "$PNSIM" render $F --set normal.bits="$nb" --set renorm.frac=auto --set machine.pe_memory_bits=auto \
        -o "$tmp/l.png" --ref --stats "$tmp/l$nb.txt" --threads 2 > /dev/null
    grep -q '^angle.max ' "$tmp/l$nb.txt"
done
t1=$(date +%s.%N)
out=$("$PNSIM" sweep $F --grid normal.bits=18..27 --set renorm.frac=auto --set machine.pe_memory_bits=auto \
      -o "$tmp/l.csv" --threads 2 --quiet)
t2=$(date +%s.%N)
awk -v a="$t0" -v b="$t1" -v c="$t2" -v load="$(cut -d' ' -f1 /proc/loadavg)" 'BEGIN {
    l = (b - a) / 10; s = (c - b) / 10
    printf "sweep: the same 10 rows as a shell loop of render --ref --stats: %.3f s per row (process); as one sweep %.3f s per row (whole command); %.3f s more per process, %.1fx; load average %s\n", l, s, l - s, l / s, load }'
