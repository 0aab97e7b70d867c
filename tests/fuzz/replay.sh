#!/bin/bash
# make test's corpus replay: every file of tests/fuzz/corpus/T through
# the ASan+UBSan build of target T, under a time limit.
#   bash tests/fuzz/replay.sh SECONDS BINDIR TARGET...
set -u
limit=$1 bin=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
for t in "$@"; do
    if [ ! -d "$here/corpus/$t" ]; then echo "FAIL replay $t: no corpus tests/fuzz/corpus/$t"; exit 1; fi
    timeout -k 10 "$limit" "$bin/replay_$t" "$here/corpus/$t"
    rc=$?
    if [ $rc -ne 0 ]; then echo "FAIL replay $t: exit status $rc"; exit 1; fi
done
