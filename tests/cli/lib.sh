# Helpers for CLI tests; sourced by each t_*.sh, run in a scratch folder.
# check NAME EXPECTED_EXIT cmd...   runs cmd, keeps stdout/stderr in $OUT/$ERR
# bad NAME cmd...                   expects exit 2, exactly one stderr line
#                                   starting "pnsim:", and no new files
OUT=.out; ERR=.err
ok()   { echo "ok $1"; }
fail() { echo "FAIL $1: $2"; }
check() {
    local name=$1 want=$2; shift 2
    "$@" >"$OUT" 2>"$ERR"; local rc=$?
    if [ $rc -eq "$want" ]; then ok "$name"; return 0; fi
    fail "$name" "exit $rc, wanted $want; stderr: $(head -c 300 "$ERR")"; return 1
}
bad() {
    local name=$1; shift
    local before after
    before=$(ls -A | grep -v '^\.out$\|^\.err$' | sort)
    "$@" >"$OUT" 2>"$ERR"; local rc=$?
    after=$(ls -A | grep -v '^\.out$\|^\.err$' | sort)
    local lines; lines=$(wc -l <"$ERR")
    if [ $rc -ne 2 ]; then fail "$name" "exit $rc, wanted 2"; return 1; fi
    if [ "$lines" -ne 1 ] || ! grep -q '^pnsim: ' "$ERR"; then
        fail "$name" "stderr is not one 'pnsim:' line: $(head -c 300 "$ERR")"; return 1; fi
    if [ "$before" != "$after" ]; then fail "$name" "left files: $(comm -13 <(echo "$before") <(echo "$after") | tr '\n' ' ')"; return 1; fi
    ok "$name"
}
# skip NAME REASON                  a check that cannot run here: reported
#                                   with its reason, counted as neither
skip() { echo "skip $1: $2"; }
# assert NAME test-expression...    e.g. assert size [ -s f ]
assert() { local name=$1; shift; if "$@"; then ok "$name"; else fail "$name" "assertion failed: $*"; fi; }
# not cmd...                        succeeds when cmd fails (for assert)
not() { ! "$@"; }
# same_pixels A B                   two images (PNG or EXR) hold the same
#                                   pixels bit for bit, whatever their
#                                   metadata (which names the command line)
same_pixels() { "$PNSIM" compare --exact "$1" "$2" >/dev/null 2>&1; }
# other_pixels A B                  both read, and their pixels differ
other_pixels() { "$PNSIM" compare --exact "$1" "$2" >/dev/null 2>&1; [ $? -eq 1 ]; }
