#!/bin/bash
# make test-det: the same bits from every build and thread count.  A small
# frame on the machine (PNG, EXR, stats), the reference frame and a vector
# set are made by the -O2 build at 1 thread and compared (below) with
# the -O0 build, the ASan+UBSan build and the -O2 build at 2 and 8 threads;
# the -O0 build verifies every golden vector file (vectors/).
#   bash tests/determinism.sh O2_PNSIM O0_PNSIM SAN_PNSIM
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
O2=$(realpath "$1") O0=$(realpath "$2") SANB=$(realpath "$3")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 2
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=0
jobs() { # DIR PNSIM THREADS: the outputs compared
    mkdir -p "$1" && cd "$1" || exit 2
    "$2" render --scene teapot --size 48x48 --threads "$3" -o r.png --exr r.exr --stats r.txt >/dev/null &&
    "$2" render --scene blob --tess 6 --normals poly:3 --size 32x32 --threads "$3" --clocked -o c.png --stats c.txt >/dev/null &&
    "$2" ref --scene teapot --size 48x48 --threads "$3" -o f.png --exr f.exr >/dev/null &&
    "$2" vectors gen --unit renorm --set random --count 300 -o n.vec >/dev/null &&
    "$2" vectors gen --unit pee --set random --count 200 -o p.vec >/dev/null
    local rc=$?
    cd "$work" || exit 2
    return $rc
}
# Images carry the command line as provenance (it names --threads), so
# they are held to the same pixels and channels (compare --exact), JSON
# to the same content but for its "command" line; every other file to
# the same bytes.
differs() { # A B: 0 if B differs from A as above
    case $1 in
    *.png|*.exr) ! "$O2" compare --exact "$1" "$2" >/dev/null 2>&1 ;;
    *.json) [ "$(grep -v '^  "command": ' "$1")" != "$(grep -v '^  "command": ' "$2")" ] ;;
    *) ! cmp -s "$1" "$2" ;;
    esac
}
same() { # NAME DIR: DIR's files equal base's
    if ! jobs "$2" "$3" "$4"; then echo "FAIL det-$1: a job failed"; failed=1; return; fi
    local f bad=""
    for f in base/*; do
        [ -e "$2/${f#base/}" ] || { bad="$bad ${f#base/}(missing)"; continue; }
        differs "$f" "$2/${f#base/}" && bad="$bad ${f#base/}"
    done
    if [ -z "$bad" ]; then echo "ok det-$1"
    else echo "FAIL det-$1: differs from -O2 at 1 thread:$bad"; failed=1; fi
}
jobs base "$O2" 1 || { echo "FAIL det: the -O2 jobs failed"; exit 1; }
same O2-2-threads t2 "$O2" 2
same O2-8-threads t8 "$O2" 8
same O0 o0 "$O0" 1
same O0-8-threads o0t8 "$O0" 8
same asan-ubsan san "$SANB" 2
# the committed golden vectors: the -O0 build computes every answer in them
for g in "$here"/vectors/*.vec "$here"/vectors/*.hex; do
    if "$O0" vectors verify "$g" >/dev/null 2>&1; then echo "ok det-O0-verify-$(basename "$g")"
    else echo "FAIL det-O0-verify-$(basename "$g"): the -O0 build disagrees with the golden file"; failed=1; fi
done
exit $failed
