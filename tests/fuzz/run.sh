#!/bin/bash
# make fuzz: runs each libFuzzer target for SECONDS on a working copy of
# its corpus (build/fuzz/work/T, seeded from tests/fuzz/corpus/T, never
# written back), then prints executions per second, coverage (edges) and
# new inputs per target.  A crash, leak, timeout or sanitizer report is
# kept in build/fuzz/crash/T/ and fails the run: copy it into the corpus
# as a regression file once it is fixed.
#   bash tests/fuzz/run.sh FUZZDIR SECONDS TARGET...
set -u
dir=$1 secs=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
failed=0
printf '%-8s %10s %8s %8s %7s %s\n' target execs exec/s edges corpus result > "$dir/summary.txt"
for t in "$@"; do
    work=$dir/work/$t crash=$dir/crash/$t
    mkdir -p "$work" "$crash"
    dict=(); [ -f "$here/$t.dict" ] && dict=(-dict="$here/$t.dict")
    log=$dir/$t.log
    echo "== fuzz $t for $secs s"
    # -timeout: one input may take at most 10 s (a hang); -rss_limit_mb: a
    # size the input asks for beyond its documented limit shows as an OOM
    "$dir/fuzz_$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=1024 -malloc_limit_mb=512 \
        -max_len=8192 -print_final_stats=1 -artifact_prefix="$crash/" "${dict[@]}" \
        "$work" "$here/corpus/$t" > "$log" 2>&1
    rc=$?
    execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$log")
    eps=$(awk '/stat::average_exec_per_sec/ {print $2}' "$log")
    edges=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | awk '{print $2}')
    ncorp=$(ls "$work" | wc -l)
    res=ok
    if [ $rc -ne 0 ]; then res="FAIL (exit $rc; $(ls "$crash" | head -3 | tr '\n' ' '))"; failed=1
        grep -m1 -A12 'ERROR: \|==ERROR\|fuzz: \|runtime error' "$log"; fi
    printf '%-8s %10s %8s %8s %7s %s\n' "$t" "${execs:-?}" "${eps:-?}" "${edges:-?}" "$ncorp" "$res" >> "$dir/summary.txt"
done
cat "$dir/summary.txt"
exit $failed
