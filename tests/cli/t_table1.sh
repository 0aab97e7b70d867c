# pnsim table1: the paper's Table 1 beside the degrees verified exactly.
. "$(dirname "$0")/lib.sh"

check help 0 "$PNSIM" table1 --help
assert help-text grep -q 'usage: pnsim table1' "$OUT"

check table 0 "$PNSIM" table1
assert tri-right      sh -c "grep '^Bezier triangles ' $OUT | grep -q '2n - 2  *2n - 2  *right'"
assert rtri-wrong     sh -c "grep '^Rational Bezier triangle ' $OUT | grep -q '3n - 3 .*WRONG (agrees at n = 2 only)'"
assert patch-wrong    sh -c "grep '^Bezier patch ' $OUT | grep -q '(2n - 1) x (2m - 1) .*WRONG'"
assert rpatch-wrong   sh -c "grep '^Rational Bezier patch ' $OUT | grep -q '(3n - 2) x (3m - 2) .*WRONG (agrees at no n)'"
assert screen-degree  grep -q 'total degree 2n + 2m - 3 (bicubic: 9' "$OUT"
assert three-wrong    [ "$(grep -c WRONG "$OUT")" -eq 3 ]

# another seed and range verify the same formulas
check seed 0 "$PNSIM" table1 --seed 7 --max-n 3 --trials 1
assert seed-same      sh -c "grep '^Bezier patch ' $OUT | grep -q '(2n - 1) x (2m - 1)'"

bad max-n-low "$PNSIM" table1 --max-n 1
bad max-n-high "$PNSIM" table1 --max-n 9
bad trials "$PNSIM" table1 --trials 0
bad extra "$PNSIM" table1 extra
bad unknown "$PNSIM" table1 --fast
