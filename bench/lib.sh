# Helpers for the benchmarks; sourced by bench/b_*.sh.
# ref_phase FIELD RUNS cmd...   the best of RUNS runs of one figure of
#                               `pnsim ref --time` (its "ref: time:" line,
#                               "FIELD SECONDS"); cmd gets --time appended
ref_phase() {
    local field=$1 runs=$2; shift 2
    local b=""
    for _ in $(seq "$runs"); do
        local s
        s=$("$@" --time | awk -v f="$field" '/^ref: time:/ { for (i = 1; i <= NF; i++) if ($i == f) print $(i + 1) }')
        b=$(awk -v s="$s" -v b="$b" 'BEGIN { print (b == "" || s < b) ? s : b }')
    done
    echo "$b"
}
