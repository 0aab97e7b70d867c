#!/bin/bash
# make test-valgrind: the user's jobs under valgrind's memcheck, each of
# which must be clean (no invalid access, no use of uninitialised memory,
# no definitely or indirectly lost block): a 64x64 frame on the machine
# (its region workers included) checked against the reference, a vector
# round trip (gen, verify) and a small sweep (its workers).  About 90 s of
# CPU, so not in make test; .ci/run calls it.
#   bash tests/valgrind.sh ./pnsim
set -u
PNSIM=$(realpath "$1")
supp=$(cd "$(dirname "$0")" && pwd)/valgrind.supp
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 2
VG=(valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect
    --suppressions="$supp"
    --show-leak-kinds=definite,indirect --track-origins=yes)
failed=0
run() { # name, wanted exit status, pnsim arguments...
    local name=$1 want=$2; shift 2
    "${VG[@]}" "$PNSIM" "$@" > "$name.out" 2> "$name.err"
    local rc=$?
    if [ $rc -ne "$want" ]; then
        echo "FAIL valgrind $name: exit $rc, wanted $want (99: memcheck found errors)"
        grep -m20 '^==' "$name.err"; failed=1
    else echo "ok valgrind $name"; fi
}
run render 0 render --scene teapot --size 64x64 -o f.png --exr f.exr --stats f.txt --ref --diff d.png
run vectors-gen 0 vectors gen --unit div --width 12 --frac 4 --set random --count 2000 -o d.vec
run vectors-verify 0 vectors verify d.vec
# one wrong answer (a digit of line 20's last field flipped): exit 1, still clean
awk 'NR == 20 { c = substr($NF, length($NF)); $NF = substr($NF, 1, length($NF) - 1) (c == "0" ? "1" : "0") } { print }' d.vec > bad.vec
run vectors-verify-mismatch 1 vectors verify bad.vec
# a small sweep on two worker threads: each worker's contexts, rows and journal
run sweep 0 sweep --scene teapot --size 32x32 --set machine.region=16 --grid normal.bits=12,20 \
    --set renorm.frac=auto --set shade.frac=auto --set machine.pe_memory_bits=auto -o s.csv --threads 2
run bad-input 2 render --scene bpt:bad.vec --size 64x64 -o g.png
exit $failed
