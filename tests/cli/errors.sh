#!/bin/bash
# make test-errors: docs/errors.md, row by row.  Every table row whose
# input starts with `pnsim` is run in a fresh folder, and its exit status,
# its exact stderr and "no file left behind" are checked, so the table
# cannot drift from the tool.  Every row runs under `ulimit -v`
# (ERR_VMEM_KB): a size or count one past its limit must be refused before
# it allocates.  Setup cells hold code spans: `NAME: TEXT` writes file NAME
# from printf %b TEXT, `SIGINT`/`SIGTERM` sends that signal once the run's
# output temporaries exist.  Fixtures every row sees: a.exr (16x16) and
# b.exr (32x32) from ref, ok.vec (sqrt corner vectors, width 8), adir/.
#   bash tests/cli/errors.sh ./pnsim [JOBS]
#   PN_ERRORS_SHOW=1 also prints what each row gives, PN_ERRORS_TABLE=F
#   reads F instead (both for writing new rows).
set -u
PNSIM=$(realpath "$1")
jobs=${2:-2}
here=$(cd "$(dirname "$0")" && pwd)
TABLE=${PN_ERRORS_TABLE:-$here/../../docs/errors.md}
ERR_VMEM_KB=${ERR_VMEM_KB:-1048576}
. "$here/lib.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 2

fix=$work/fixtures
mkdir -p "$fix/adir"
( cd "$fix" && "$PNSIM" ref --scene teapot --size 16x16 -o a.png --exr a.exr &&
  "$PNSIM" ref --scene teapot --size 32x32 -o b.png --exr b.exr &&
  "$PNSIM" vectors gen --unit sqrt --width 8 --set corner -o ok.vec && rm a.png b.png ) >/dev/null 2>&1 ||
    { echo "FAIL errors: cannot make the fixtures"; exit 1; }

# The rows as 0x1f-separated fields: line, input, setup, message, exit.
# A "\|" inside a cell is a literal "|" (GitHub's table escape).
rows() {
    awk 'BEGIN { bad = 0 }
         /^\| *`pnsim/ {
             s = $0; gsub(/\\\|/, "\x1e", s)
             n = split(s, c, "|")
             if (n != 6) { print "FAIL errors.md:" NR ": not 4 cells" > "/dev/stderr"; bad = 1; next }
             for (i = 2; i <= 5; i++) { gsub(/^ +| +$/, "", c[i]); gsub(/\x1e/, "|", c[i]) }
             printf "%d\x1f%s\x1f%s\x1f%s\x1f%s\n", NR, c[2], c[3], c[4], c[5]
         }
         END { exit bad }' "$TABLE"
}
# the text of a cell's code spans, one per line
spans() { printf '%s' "$1" | grep -o '`[^`]*`' | sed 's/^`//; s/`$//'; }

row() { # line input setup message exit
    local name="errors.md:$1" cmd want_msg want=$5 d sig="" s before after rc pid args
    cmd=$(spans "$2")
    want_msg=$(spans "$4")
    d=$(mktemp -d "$work/row.XXXXXX")
    cd "$d" || return
    cp -r "$fix"/. .
    while IFS= read -r s; do
        case $s in
            "") ;;
            SIGINT|SIGTERM) sig=${s#SIG} ;;
            *:*) printf '%b' "${s#*: }" > "${s%%:*}" ;;
            *) fail "$name" "bad setup span '$s'"; return ;;
        esac
    done <<< "$(spans "$3")"
    before=$(ls -A | sort)
    eval "args=($cmd)"   # the cell's shell words; args[0] is "pnsim"
    if [ -n "$sig" ]; then
        # env undoes the SIG_IGN of INT that background jobs inherit
        ( ulimit -v "$ERR_VMEM_KB"; exec env --default-signal=INT "$PNSIM" "${args[@]:1}" ) > .out 2> .err &
        pid=$!
        for _ in $(seq 400); do ls -A | grep -q '^\..*tmp' && break; sleep 0.025; done
        kill -"$sig" $pid; wait $pid; rc=$?
    else
        ( ulimit -v "$ERR_VMEM_KB"; exec "$PNSIM" "${args[@]:1}" ) > .out 2> .err; rc=$?
    fi
    after=$(ls -A | grep -v '^\.out$\|^\.err$' | sort)
    [ -n "${PN_ERRORS_SHOW:-}" ] && echo "show $name exit $rc: $(cat .err)"
    cd "$work" || return
    if [ "$rc" != "$want" ]; then fail "$name" "$cmd: exit $rc, wanted $want; stderr: $(head -c 300 "$d/.err")"
    elif [ -z "$want_msg" ] && [ -s "$d/.err" ]; then fail "$name" "$cmd: stderr not empty: $(head -c 300 "$d/.err")"
    elif [ -n "$want_msg" ] && { [ "$(cat "$d/.err")" != "$want_msg" ] || [ "$(wc -l < "$d/.err")" != 1 ]; }; then
        fail "$name" "$cmd: stderr '$(head -c 300 "$d/.err")', wanted '$want_msg'"
    elif [ "$before" != "$after" ]; then
        fail "$name" "$cmd left files: $(comm -13 <(echo "$before") <(echo "$after") | tr '\n' ' ')"
    else ok "$name"; fi
    rm -rf "$d"
}

rows > rows.txt || exit 1
for j in $(seq 0 $((jobs - 1))); do
    awk -v j="$j" -v n="$jobs" '(NR - 1) % n == j' rows.txt | while IFS=$'\x1f' read -r l i s m e; do
        row "$l" "$i" "$s" "$m" "$e"
    done > "log.$j" &
done
wait
cat log.* > all.log
nrows=$(wc -l < rows.txt) nran=$(grep -c '^ok \|^FAIL ' all.log)
{
    [ "$nrows" -ge 100 ] && ok errors-table-rows || fail errors-table-rows "only $nrows rows"
    [ "$nran" -eq "$nrows" ] && ok errors-every-row-ran || fail errors-every-row-ran "$nran of $nrows"
    # every command pnsim --help lists has rows of its own
    for c in $("$PNSIM" --help | awk '/^  [a-z]+ / {print $1}'); do
        grep -q "^| *\`pnsim $c\b" "$TABLE" && ok "errors-covers-$c" || fail "errors-covers-$c" "no row for pnsim $c"
    done
} >> all.log
grep '^show \|^FAIL ' all.log
p=$(grep -c '^ok ' all.log); f=$(grep -c '^FAIL ' all.log)
echo "errors: $p passed, $f failed (docs/errors.md)"
[ "$f" -eq 0 ]
