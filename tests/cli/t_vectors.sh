# pnsim vectors gen / verify, and pnsim demo: bad input, round trips,
# determinism, mismatch reports, and the golden files in vectors/.
here=$(dirname "$0")
. "$here/lib.sh"
GOLD=$(realpath "$here/../../vectors")
V="$PNSIM vectors"
differ() { ! cmp -s "$1" "$2"; }

# ---- bad input: exit 2, one line, no file left ----
bad gen-unknown-unit   $V gen --unit cbrt --width 8 --set corner -o f.vec
bad gen-no-unit        $V gen --width 8 --set corner -o f.vec
bad gen-no-width       $V gen --unit sqrt --set corner -o f.vec
bad gen-no-set         $V gen --unit sqrt --width 8 -o f.vec
bad gen-no-output      $V gen --unit sqrt --width 8 --set corner
bad gen-unknown-set    $V gen --unit sqrt --width 8 --set all -o f.vec
bad gen-sqrt-width-1   $V gen --unit sqrt --width 1 --set corner -o f.vec
bad gen-sqrt-width-129 $V gen --unit sqrt --width 129 --set corner -o f.vec
bad gen-div-width-0    $V gen --unit div --width 0 --set corner -o f.vec
bad gen-div-width-65   $V gen --unit div --width 65 --set corner -o f.vec
bad gen-mul-width-65   $V gen --unit mul --width 65 --set corner -o f.vec
bad gen-div-frac-65    $V gen --unit div --width 8 --frac 65 --set corner -o f.vec
bad gen-sqrt-frac      $V gen --unit sqrt --width 8 --frac 2 --set corner -o f.vec
bad gen-div-signed     $V gen --unit div --width 8 --signed --set corner -o f.vec
bad gen-radix-3        $V gen --unit sqrt --width 8 --radix 3 --set corner -o f.vec
bad gen-exh-sqrt-33    $V gen --unit sqrt --width 33 --set exhaustive -o f.vec
bad gen-exh-div-17     $V gen --unit div --width 17 --set exhaustive -o f.vec
bad gen-count-0        $V gen --unit sqrt --width 8 --set random --count 0 -o f.vec
bad gen-count-corner   $V gen --unit sqrt --width 8 --set corner --count 5 -o f.vec
bad gen-unknown-opt    $V gen --unit sqrt --width 8 --set corner --depth 3 -o f.vec
bad gen-no-folder      $V gen --unit sqrt --width 8 --set corner -o no/such/folder/f.vec
# the units' own parameters: one the unit lacks, out of range, misspelt
bad gen-param-lacks    $V gen --unit sqrt --width 8 --qmode RND --set corner -o f.vec
bad gen-param-lacks-fx $V gen --unit fx --radix 2 --set corner -o f.vec
bad gen-param-lacks-pe $V gen --unit pee --nb 8 --set corner -o f.vec
bad gen-fx-qmode       $V gen --unit fx --qmode ROUND --set corner -o f.vec
bad gen-fx-width       $V gen --unit fx --width 129 --set corner -o f.vec
bad gen-fx-unsigned128 $V gen --unit fx --no-in-signed --in-width 128 --set corner -o f.vec
bad gen-renorm-nb      $V gen --unit renorm --nb 33 --set corner -o f.vec
bad gen-renorm-radix   $V gen --unit renorm --sqrt-radix 3 --set corner -o f.vec
bad gen-renorm-mode    $V gen --unit renorm --mode fast --set corner -o f.vec
bad gen-light-frac     $V gen --unit light --frac 7 --set corner -o f.vec
bad gen-light-size     $V gen --unit light --env-size 2000 --set corner -o f.vec
bad gen-light-exh      $V gen --unit light --set exhaustive -o f.vec
bad gen-envmap-exh     $V gen --unit envmap --set exhaustive -o f.vec
bad gen-pee-deg        $V gen --unit pee --deg 17 --set corner -o f.vec
bad gen-pee-part       $V gen --unit pee --part row --set corner -o f.vec
bad gen-pee-exh        $V gen --unit pee --set exhaustive -o f.vec
bad gen-renorm-exh     $V gen --unit renorm --nb 11 --set exhaustive -o f.vec
bad gen-flag-value     $V gen --unit light --env=1 --set corner -o f.vec
# the configuration the parameters default to
bad gen-config-key     $V gen --unit renorm --set renorm.fast=1 --set corner -o f.vec
bad gen-config-range   $V gen --unit renorm --set normal.bits=40 --set corner -o f.vec
bad gen-config-file    $V gen --unit renorm --config missing.ini --set corner -o f.vec
mkdir adir
bad gen-onto-folder    $V gen --unit sqrt --width 8 --set corner -o adir
bad vectors-no-sub     $V
bad verify-no-file     $V verify
bad verify-missing     $V verify nonexistent.vec
bad verify-folder      $V verify adir
bad verify-errors-nan  $V verify "$GOLD/sqrt_w32_r2_corner.vec" --errors many
assert gen-left-nothing [ -z "$(ls -A | grep -v '^\.out$\|^\.err$\|^\.log$\|^adir$')" ]

# a failed gen leaves an existing file alone
echo keep > old.vec
bad gen-keeps-old      $V gen --unit sqrt --width 1 --set corner -o old.vec
assert gen-old-intact [ "$(cat old.vec)" = keep ]
rm -f old.vec

check help-gen 0 $V gen --help
check help-verify 0 $V verify --help

# ---- round trips: generate with the twin, verify with the clocked model ----
# (one per unit, radix and signedness, at varied widths and sets; the unit
# tests do many more through the same code)
rt() { # name, gen args...
    local name=$1; shift
    check "gen-$name" 0 $V gen "$@" -o rt.vec && check "verify-$name" 0 $V verify rt.vec
    rm -f rt.vec
}
rt sqrt-w128-r2-random --unit sqrt --width 128 --radix 2 --set random --count 2000
rt sqrt-w17-r4-corner  --unit sqrt --width 17 --radix 4 --set corner
rt div-w64-f64-r2-random --unit div --width 64 --frac 64 --radix 2 --set random --count 2000
rt div-w12-f5-r4-corner  --unit div --width 12 --frac 5 --radix 4 --set corner
rt mul-w64-r2-random   --unit mul --width 64 --radix 2 --set random --count 2000
rt mul-w13-r4-corner   --unit mul --width 13 --radix 4 --set corner
rt mul-w13-s-r2-corner --unit mul --width 13 --signed --radix 2 --set corner
rt mul-w64-s-r4-random --unit mul --width 64 --signed --radix 4 --set random --count 2000
rt sqrt-w12-r4-exhaustive --unit sqrt --width 12 --radix 4 --set exhaustive
rt div-w6-f2-r2-exhaustive --unit div --width 6 --frac 2 --set exhaustive
rt mul-w6-s-r4-exhaustive --unit mul --width 6 --signed --radix 4 --set exhaustive
check gen-exh-count 0 $V gen --unit sqrt --width 12 --set exhaustive -o e.vec
assert exh-4096-lines [ "$(grep -vc '^//' e.vec)" = 4096 ]
assert exh-last-line [ "$(tail -n 1 e.vec)" = "fff 3f 7e 0006" ]
rm -f e.vec

# ---- format details ----
check gen-fmt 0 $V gen --unit div --width 16 --frac 8 --set random -o d.vec
assert fmt-header [ "$(head -n 8 d.vec)" = "$(printf '%s\n' '// pnsim-vectors 2' '// unit: div' \
    '// params: width=16 frac=8 radix=2 signed=0' '// set: random' '// seed: 1' '// count: 10000' \
    '// inputs: a:16 b:16' '// outputs: q:24 r:16 dz:1 cycles:16')" ]
assert fmt-default-count [ "$(grep -vc '^//' d.vec)" = 10000 ]
assert fmt-lines [ -z "$(grep -v '^//' d.vec | grep -v '^[0-9a-f]\{4\} [0-9a-f]\{4\} [0-9a-f]\{6\} [0-9a-f]\{4\} [01] 0018$')" ]
# version 1 and readmemh hold the same vectors
check gen-fmt-v1 0 $V gen --unit div --width 16 --frac 8 --set random --format v1 -o d1.vec
assert fmt-v1-header [ "$(head -n 3 d1.vec)" = "$(printf '%s\n' '# pnsim-vectors 1' '# unit: div' \
    '# params: width=16 frac=8 radix=2 signed=0')" ]
assert fmt-v1-same-lines cmp -s <(grep -v '^#' d1.vec) <(grep -v '^//' d.vec)
check gen-fmt-hex 0 $V gen --unit div --width 16 --frac 8 --set random --format readmemh -o d.hex
assert fmt-hex-svh [ -s d.svh ]
assert fmt-hex-header [ "$(head -n 2 d.hex)" = "$(printf '%s\n' '// pnsim-vectors 2' '// format: readmemh')" ]
# a packed word is the fields concatenated: 16+16+24+16+1+16 = 89 bits, 23 digits
assert fmt-hex-words [ -z "$(grep -v '^//' d.hex | grep -v '^[0-9a-f]\{23\}$')" ]
pack() { # the text line's fields as one hex number (bc), first field on top
    local a b q r z c; read -r a b q r z c
    echo "obase=16; ibase=16; (((((${a^^}*2^10+${b^^})*2^18+${q^^})*2^10+${r^^})*2+${z^^})*2^10+${c^^})" | bc
}
l500=$(grep -v '^//' d.vec | sed -n 500p | pack)
w500=$(grep -v '^//' d.hex | sed -n 500p)
assert fmt-hex-packing [ "$(echo "ibase=16; ${l500}" | bc)" = "$(echo "ibase=16; ${w500^^}" | bc)" ]
assert fmt-svh-count grep -qx 'localparam integer VEC_COUNT = 10000;' d.svh
assert fmt-svh-bits grep -qx 'localparam integer VEC_BITS = 89;' d.svh
assert fmt-svh-a grep -qx 'localparam integer VEC_A_OFF = 73;' d.svh
assert fmt-svh-frac grep -qx 'localparam integer VEC_FRAC = 8;' d.svh
check verify-v1 0 $V verify d1.vec
check verify-hex 0 $V verify d.hex
assert verify-hex-says grep -q '10000 vectors match' .out
bad gen-hex-name $V gen --unit div --width 16 --set corner --format readmemh -o d.txt
bad gen-bad-format $V gen --unit div --width 16 --set corner --format v3 -o e.vec
rm -f d.vec d1.vec d.hex d.svh

# ---- determinism: same seed, same bytes; another seed, other bytes ----
u="div --width 20 --frac 7 --radix 4"
check det-a 0 $V gen --unit $u --set random --count 777 --seed 7 -o a.vec
check det-b 0 $V gen --unit $u --set random --count 777 --seed 7 -o b.vec
check det-c 0 $V gen --unit $u --set random --count 777 --seed 8 -o c.vec
assert det-same cmp -s a.vec b.vec
assert det-differs differ a.vec c.vec
assert det-count [ "$(grep -vc '^//' a.vec)" = 777 ]
assert det-seed grep -qx '// seed: 7' a.vec
rm -f a.vec b.vec c.vec
check det-default-seed 0 $V gen --unit sqrt --width 32 --set random --count 50 -o a.vec
check det-seed-1 0 $V gen --unit sqrt --width 32 --set random --count 50 --seed 1 -o b.vec
assert det-default-is-1 cmp -s a.vec b.vec
rm -f a.vec b.vec

# ---- golden files: verify, and regenerate bit for bit ----
hdr() { sed -n "s,^\(#\|//\) $1: ,,p" "$2"; }
# the gen options a golden file's header names (flags: --k / --no-k)
flags=" signed in_signed env "
genargs() {
    local g=$1 args="--unit $(hdr unit "$1") --set $(hdr set "$1")"
    for kv in $(hdr params "$g"); do
        local k=${kv%=*} v=${kv#*=}
        if [[ $flags == *" $k "* ]]; then
            [ "$v" = 1 ] && args="$args --${k//_/-}" || args="$args --no-${k//_/-}"
        else args="$args --${k//_/-} $v"; fi
    done
    [ "$(hdr set "$g")" = random ] && args="$args --count $(hdr count "$g") --seed $(hdr seed "$g")"
    case $(head -n 1 "$g") in '# '*) args="$args --format v1" ;; esac
    grep -qx '// format: readmemh' "$g" && args="$args --format readmemh"
    echo "$args"
}
ngold=0
for g in "$GOLD"/*.vec "$GOLD"/*.hex; do
    [ -e "$g" ] || continue
    b=$(basename "$g")
    ext=${b##*.}
    check "gold-verify-$b" 0 $V verify "$g"
    mkdir -p regen
    check "gold-regen-$b" 0 $V gen $(genargs "$g") -o "regen/$b"
    assert "gold-same-$b" cmp -s "regen/$b" "$g"
    [ "$ext" = hex ] && assert "gold-same-svh-$b" cmp -s "regen/${b%.hex}.svh" "${g%.hex}.svh"
    rm -rf regen
    ngold=$((ngold + 1))
done
assert gold-files-present [ $ngold -ge 30 ]

# ---- a corrupted copy: one output digit changed => exit 1, the right line ----
G="$GOLD/div_w16_f8_r2_corner.vec"
# line 100: flip the last digit of q (field 3)
awk 'NR == 100 { n = split($0, f, " "); d = substr(f[3], 6, 1); f[3] = substr(f[3], 1, 5) (d == "0" ? "1" : "0");
                 $0 = f[1]; for (i = 2; i <= n; i++) $0 = $0 " " f[i] } { print }' "$G" > bad.vec
check corrupt-exit-1 1 $V verify bad.vec
want_in=$(sed -n 100p "$G" | cut -d' ' -f1-2)
want_exp=$(sed -n 100p "$G" | cut -d' ' -f3-)
want_got=$(sed -n 100p bad.vec | cut -d' ' -f3-)
assert corrupt-line-msg grep -qx "line 100: $want_in => got $want_got expected $want_exp" .out
assert corrupt-count grep -q '1 of 3600 vectors mismatch' .out
# 30 corrupted lines: 20 shown by default, N with --errors N, all counted
awk 'NR > 8 && NR <= 38 { sub(/ 0018$/, " 0019") } { print }' "$G" > many.vec
check errors-default 1 $V verify many.vec
assert errors-default-20 [ "$(grep -c '^line ' .out)" = 20 ]
assert errors-count-30 grep -q '30 of 3600 vectors mismatch' .out
assert errors-first grep -q '^line 9: 0000 0000 => got ffffff 0000 1 0019 expected ffffff 0000 1 0018$' .out
check errors-5 1 $V verify many.vec --errors 5
assert errors-5-lines [ "$(grep -c '^line ' .out)" = 5 ]
check errors-0 1 $V verify --errors 0 many.vec
assert errors-0-lines [ "$(grep -c '^line ' .out)" = 0 ]
rm -f bad.vec many.vec

# every unit's golden: one output digit changed on line 20 => exit 1 on that line
for u in fx_machine_corner pee_cell_d3_w16_r16_corner pee_array_d2_w20_r8_random renorm_machine_random \
         light_machine_random envmap_s5_random; do
    g=$GOLD/$u.vec
    b=$(basename "$g" .vec)
    awk 'NR == 20 { c = substr($NF, length($NF)); $NF = substr($NF, 1, length($NF) - 1) (c == "0" ? "1" : "0") } { print }' "$g" > bad.vec
    check "corrupt-$b" 1 $V verify bad.vec
    assert "corrupt-$b-line" grep -q '^line 20: ' .out
    assert "corrupt-$b-count" grep -q ' 1 of [0-9]* vectors mismatch' .out
done
rm -f bad.vec

# ---- malformed copies: exit 2, FILE:LINE: what ----
S="$GOLD/sqrt_w32_r2_corner.vec"
mal() { # name, line, expected message part, sed script
    local name=$1 line=$2 what=$3; shift 3
    sed "$@" "$S" > m.vec
    bad "mal-$name" $V verify m.vec
    assert "mal-$name-msg" grep -qF "pnsim: m.vec:$line: $what" .err
    rm -f m.vec
}
mal magic        1  "not a pnsim vector file"         -e '1s/.*/# pnsim-vectors 2/'
mal no-unit      8  "missing header line '# unit"     -e '2d'
mal unknown-hdr  4  "unknown header 'colour'"          -e '4s/.*/# colour: blue/'
mal unit         2  "unknown unit 'cbrt'"              -e '2s/sqrt/cbrt/'
mal params       3  "params: width=200 is out of range"        -e '3s/width=32/width=200/'
mal inputs       7  "inputs 'x:31' do not match"       -e '7s/x:32/x:31/'
mal count        6  "count says 125 vectors"           -e '6s/124/125/'
mal fields       20 "3 fields, expected 4"             -e '20s/ [0-9a-f]*$//'
mal digits       21 "field q has 5 hex digits"         -e '21s/ / 0/'
mal nonhex       22 "field r: 'x' is not a lowercase"  -e '22s/ [0-9a-f]/ x/2'
mal wide         9  "field r: 20000 is wider than 17 bits" -e '9s/ 00000 / 20000 /'
# version 2 and readmemh copies
S2="$GOLD/div_w5_f3_r4_exhaustive.vec"
mal2() { # name, line, expected message part, sed script (on the version-2 golden)
    local name=$1 line=$2 what=$3; shift 3
    sed "$@" "$S2" > m.vec
    bad "mal-$name" $V verify m.vec
    assert "mal-$name-msg" grep -qF "pnsim: m.vec:$line: $what" .err
    rm -f m.vec
}
mal2 v2-hash-header  3 "header lines start with '// '"    -e '3s,^// ,# ,'
mal2 v2-after        20 "header line after the vectors"   -e '20s,.*,// set: corner,'
mal2 v2-input-wide   9  "field a: 20 is wider than 5 bits" -e '9s/^00 /20 /'
mal2 v2-count        6  "count says 1024 vectors but the file holds 1023" -e '500d'
check mk-hex 0 $V gen --unit div --width 5 --frac 3 --radix 4 --set exhaustive --format readmemh -o h.hex
rm -f h.svh
malh() { # name, line, expected message part, sed script (on h.hex)
    local name=$1 line=$2 what=$3; shift 3
    sed "$@" h.hex > m.hex
    bad "mal-$name" $V verify m.hex
    assert "mal-$name-msg" grep -qF "pnsim: m.hex:$line: $what" .err
    rm -f m.hex
}
malh hex-format  2  "unknown format 'binary'"          -e '2s/readmemh/binary/'
malh hex-short   30 "word has 9 characters, expected 10" -e '30s/^.//'
malh hex-fields  31 "word: a space"                    -e '31s/^\(...\)./\1 /'
malh hex-digit   33 "word: 'G' is not a lowercase"     -e '33s/^./G/'
check verify-hex-gold 0 $V verify h.hex
assert verify-hex-gold-count grep -q '1024 vectors match' .out
# sqrt W = 8: x:8 q:4 r:5 cycles:16 = 33 bits, so the first of 9 digits is 0 or 1
check mk-hex-33 0 $V gen --unit sqrt --width 8 --set corner --format readmemh -o h.hex
rm -f h.svh
malh hex-wide    12 "word is wider than 33 bits"       -e '12s/^./2/'
rm -f h.hex
head -c -1 "$S" > m.vec
bad mal-truncated $V verify m.vec
assert mal-truncated-msg grep -qF "m.vec:132: the last line has no newline" .err
head -n 8 "$S" > m.vec
bad mal-no-vectors $V verify m.vec
assert mal-no-vectors-msg grep -qF "m.vec:9: no vectors after the header" .err
: > m.vec
bad mal-empty $V verify m.vec
rm -f m.vec

# ---- the new units: defaults from the configuration ----
check cfg-renorm 0 $V gen --unit renorm --set normal.bits=14 --set renorm.frac=10 --set renorm.mode=reciprocal \
    --set renorm.sqrt_radix=4 --set corner -o r.vec
assert cfg-renorm-params grep -qx '// params: nb=14 frac=10 mode=reciprocal mul_radix=2 sqrt_radix=4 div_radix=2' r.vec
printf '[normal]\nwidth = 40\nbits = 12\nqmode = RND_CONV\n' > m.ini
check cfg-fx 0 $V gen --unit fx --config m.ini --set corner -o x.vec
assert cfg-fx-params grep -qx '// params: in_width=40 in_frac=28 in_signed=1 width=12 frac=0 signed=1 qmode=RND_CONV omode=SAT' x.vec
check cfg-fx-override 0 $V gen --unit fx --config m.ini --qmode TRN --no-signed --set corner -o x.vec
assert cfg-fx-override-params grep -q 'signed=0 qmode=TRN omode=SAT' x.vec
check cfg-pee 0 $V gen --unit pee --set machine.region=16 --set normal.max_degree=3 --set normal.width=24 \
    --set random --count 32 -o p.vec
assert cfg-pee-params grep -qx '// params: part=array deg=3 width=24 r=16' p.vec
check cfg-radix 0 $V gen --unit div --width 8 --set renorm.div_radix=4 --set corner -o d.vec
assert cfg-radix-params grep -qx '// params: width=8 frac=0 radix=4 signed=0' d.vec
for f in r x p d; do check "cfg-verify-$f" 0 $V verify $f.vec; done
rm -f r.vec x.vec p.vec d.vec m.ini

# ---- verify --ignore and --skip ----
G5="$GOLD/div_w5_f3_r4_exhaustive.vec"
# a device whose quotient for b = 0 is 0 (lines with b = 00)
awk '!/^\/\// && $2 == "00" { $3 = "00" } { print }' "$G5" > dz.vec
check skip-dz-needed 1 $V verify dz.vec
assert skip-dz-needed-count grep -q '32 of 1024 vectors mismatch' .out
check skip-dz 0 $V verify dz.vec --skip dz
assert skip-dz-summary grep -q '992 vectors match the clocked model (.*, 32 skipped (dz = 1))' .out
# a device one clock slower: --ignore cycles
sed '/^\/\//!s/ 0004$/ 0005/' "$G5" > slow.vec
check ignore-needed 1 $V verify slow.vec
check ignore-cycles 0 $V verify slow.vec --ignore cycles
assert ignore-summary grep -q '1024 vectors match .*ignoring cycles' .out
check ignore-two 0 $V verify slow.vec --ignore q --ignore cycles
bad ignore-input   $V verify slow.vec --ignore a
bad ignore-unknown $V verify slow.vec --ignore depth
bad skip-wide      $V verify slow.vec --skip q
bad skip-unknown   $V verify slow.vec --skip zero
bad skip-twice     $V verify slow.vec --skip dz --skip dz
rm -f dz.vec slow.vec

# ---- the demo ----
check demo 0 "$PNSIM" demo --outdir d
assert demo-files [ "$(ls d/vectors/*.vec | wc -l)" -ge 6 ]
assert demo-says-paths grep -q 'd/vectors/sqrt_w32_r2_corner.vec' .out
assert demo-trace grep -q 'partial root' .out
assert demo-passed grep -q 'all checks passed' .out
check demo-verify 0 $V verify d/vectors/mul_w16_s_r2_random.vec
rm -rf d
echo x > notadir
bad demo-bad-outdir "$PNSIM" demo --outdir notadir
bad demo-bad-opt "$PNSIM" demo --colour
rm -f notadir
check demo-help 0 "$PNSIM" demo --help
