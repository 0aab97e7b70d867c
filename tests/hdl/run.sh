#!/bin/bash
# tests/hdl/run.sh PNSIM [NAME...|extras|hil] — the HDL part of make test
# (NAME...: only those cases; extras: only the corruption, waveform, lint
# and hil checks; hil: only the co-simulation of hil_cosim.sh).
#
# Every case generates a readmemh vector file with `pnsim vectors gen`,
# compiles its unit's testbench with Icarus (the .svh included as is) and
# runs it; the testbench checks every output and the cycle count.  Then:
# the golden files of vectors/ (regenerated from their own headers, which
# t_vectors.sh holds byte-identical), testbenches that must fail on a
# corrupted vector, the isqrt waveform against the C model's, lint of
# the RTL as Verilog-2005, and the GPIO protocol adapter played by pnsim hil
# through the virtual chip (hil_cosim.sh).  Prints one line per case, then
# "hdl: N passed, N failed"; exit 1 if any failed.  JOBS cases at a time.
set -u
if [ "${1:-}" = --one ]; then shift; one=1; else one=0; fi
PNSIM=$(realpath "$1"); shift
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
HDLTOOLS=$(realpath "${HDLTOOLS:-$root/build/tests/hdl}")   # modelvec, vcdcmp
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}

# name  testbench  vectors gen arguments.  Sized to keep the whole run
# under two minutes on two cores (Icarus runs ~300k unit clocks/s).
CASES='
sqrt_w16_r2_exh     isqrt  --unit sqrt --width 16 --radix 2 --set exhaustive
sqrt_w16_r4_exh     isqrt  --unit sqrt --width 16 --radix 4 --set exhaustive
sqrt_w13_r4_exh     isqrt  --unit sqrt --width 13 --radix 4 --set exhaustive
sqrt_w32_r2_corner  isqrt  --unit sqrt --width 32 --radix 2 --set corner
sqrt_w32_r4_corner  isqrt  --unit sqrt --width 32 --radix 4 --set corner
sqrt_w32_r2_random  isqrt  --unit sqrt --width 32 --radix 2 --set random --count 5000 --seed 11
sqrt_w64_r2_corner  isqrt  --unit sqrt --width 64 --radix 2 --set corner
sqrt_w64_r4_corner  isqrt  --unit sqrt --width 64 --radix 4 --set corner
sqrt_w64_r4_random  isqrt  --unit sqrt --width 64 --radix 4 --set random --count 5000 --seed 12
sqrt_w128_r2_corner isqrt  --unit sqrt --width 128 --radix 2 --set corner
sqrt_w128_r4_corner isqrt  --unit sqrt --width 128 --radix 4 --set corner
sqrt_w128_r2_random isqrt  --unit sqrt --width 128 --radix 2 --set random --count 2000 --seed 13
sqrt_w33_r4_corner  isqrt  --unit sqrt --width 33 --radix 4 --set corner
sqrt_w127_r4_random isqrt  --unit sqrt --width 127 --radix 4 --set random --count 1000 --seed 14
div_w32_f0_r2_corner   idiv --unit div --width 32 --frac 0 --radix 2 --set corner
div_w32_f16_r4_corner  idiv --unit div --width 32 --frac 16 --radix 4 --set corner
div_w32_f16_r2_random  idiv --unit div --width 32 --frac 16 --radix 2 --set random --count 3000 --seed 21
div_w32_f0_r4_random   idiv --unit div --width 32 --frac 0 --radix 4 --set random --count 3000 --seed 22
div_w64_f0_r4_random   idiv --unit div --width 64 --frac 0 --radix 4 --set random --count 3000 --seed 25
div_w64_f32_r4_corner  idiv --unit div --width 64 --frac 32 --radix 4 --set corner
div_w64_f32_r2_random  idiv --unit div --width 64 --frac 32 --radix 2 --set random --count 3000 --seed 23
div_w64_f0_r2_random   idiv --unit div --width 64 --frac 0 --radix 2 --set random --count 3000 --seed 24
div_w7_f3_r2_exh       idiv --unit div --width 7 --frac 3 --radix 2 --set exhaustive
div_w6_f3_r4_exh       idiv --unit div --width 6 --frac 3 --radix 4 --set exhaustive
mul_w8_s_r2_exh        imul --unit mul --width 8 --signed --radix 2 --set exhaustive
mul_w8_u_r4_exh        imul --unit mul --width 8 --radix 4 --set exhaustive
mul_w7_u_r4_exh        imul --unit mul --width 7 --radix 4 --set exhaustive
mul_w32_s_r4_corner    imul --unit mul --width 32 --signed --radix 4 --set corner
mul_w32_u_r2_corner    imul --unit mul --width 32 --radix 2 --set corner
mul_w32_s_r2_random    imul --unit mul --width 32 --signed --radix 2 --set random --count 3000 --seed 31
mul_w64_s_r4_corner    imul --unit mul --width 64 --signed --radix 4 --set corner
mul_w64_u_r4_random    imul --unit mul --width 64 --radix 4 --set random --count 3000 --seed 34
mul_w64_s_r2_random    imul --unit mul --width 64 --signed --radix 2 --set random --count 3000 --seed 32
mul_w64_u_r2_random    imul --unit mul --width 64 --radix 2 --set random --count 3000 --seed 33
pee_w48_d1_corner      pee_xchain --unit pee --part cell --deg 1 --width 48 --r 128 --set corner
pee_w48_d1_random      pee_xchain --unit pee --part cell --deg 1 --width 48 --r 128 --set random --count 100 --seed 41
pee_w64_d2_random      pee_xchain --unit pee --part cell --deg 2 --width 64 --r 128 --set random --count 100 --seed 42
pee_w64_d3_corner      pee_xchain --unit pee --part cell --deg 3 --width 64 --r 128 --set corner
pee_w96_d5_random      pee_xchain --unit pee --part cell --deg 5 --width 96 --r 128 --set random --count 100 --seed 44
pee_w96_d9_corner      pee_xchain --unit pee --part cell --deg 9 --width 96 --r 128 --set corner
pee_w96_d9_random      pee_xchain --unit pee --part cell --deg 9 --width 96 --r 128 --set random --count 200 --seed 45
pee_w64_d9_random      pee_xchain --unit pee --part cell --deg 9 --width 64 --r 128 --set random --count 100 --seed 46
pee_w128_d16_random    pee_xchain --unit pee --part cell --deg 16 --width 128 --r 32 --set random --count 100 --seed 47
pee_w7_d0_exh          pee_xchain --unit pee --part cell --deg 0 --width 7 --r 4 --set exhaustive
pee_w128_d16_r512      pee_xchain --unit pee --part cell --deg 16 --width 128 --r 512 --set random --count 20 --seed 49
pee_rows_w96_d9        pee_xchain @modelvec pee 96 9 128 2 45
renorm_nb20_f16_r2_corner  renorm --unit renorm --nb 20 --frac 16 --mode divide --mul-radix 2 --sqrt-radix 2 --div-radix 2 --set corner
renorm_nb20_f16_r2_random  renorm --unit renorm --nb 20 --frac 16 --mode divide --mul-radix 2 --sqrt-radix 2 --div-radix 2 --set random --count 400 --seed 51
renorm_nb24_f16_r4_random  renorm --unit renorm --nb 24 --frac 16 --mode divide --mul-radix 4 --sqrt-radix 4 --div-radix 4 --set random --count 400 --seed 52
renorm_nb32_f30_r4_corner  renorm --unit renorm --nb 32 --frac 30 --mode divide --mul-radix 4 --sqrt-radix 4 --div-radix 4 --set corner
renorm_nb4_f4_mixed_corner renorm --unit renorm --nb 4 --frac 4 --mode divide --mul-radix 4 --sqrt-radix 2 --div-radix 4 --set corner
renorm_nb17_f9_mixed_random renorm --unit renorm --nb 17 --frac 9 --mode divide --mul-radix 2 --sqrt-radix 4 --div-radix 2 --set random --count 300 --seed 53
'

# ---- one case: generate, compile, simulate ------------------------------
# case NAME TB GEN-ARGS...: prints "ok NAME: ..." or "FAIL NAME: ..."
run_case() {
    local name=$1 tb=$2; shift 2
    local d="$WORK/$name"
    mkdir -p "$d"
    if [ "$1" = @modelvec ]; then   # rows of whole PEE runs (tests/hdl/modelvec.c)
        shift
        if ! "$HDLTOOLS/modelvec" "$@" "$d/v.hex" >"$d/gen.log" 2>&1; then
            echo "FAIL $name: modelvec $*: $(tail -1 "$d/gen.log")"; return 1; fi
    elif ! "$PNSIM" vectors gen "$@" --format readmemh -o "$d/v.hex" >"$d/gen.log" 2>&1; then
        echo "FAIL $name: vectors gen $*: $(tail -1 "$d/gen.log")"; return 1; fi
    tb_run "$name" "$tb" "$d/v" || return 1
    echo "ok $name: $(tail -1 "$d/sim.log" | sed 's/^tb [a-z_]*: [^:]*: //;s/ (outputs and cycles)//') ($(cat "$d/cpu") s cpu)"
}

# tb_run NAME TB BASE: compile tb_TB.v against BASE.svh, run on BASE.hex;
# output in $(dirname BASE)/sim.log; 0 when the testbench passed.
tb_run() {
    local name=$1 tb=$2 base=$3 d
    d=$(dirname "$base")
    if ! iverilog -g2012 -Wall -Wno-timescale -I"$here" -DVEC_SVH="\"$base.svh\"" -s tb \
         -o "$base.vvp" "$here/tb_$tb.v" "$root"/hdl/*.v >"$d/cc.log" 2>&1; then
        echo "FAIL $name: iverilog: $(head -3 "$d/cc.log" | tr '\n' ' ')"; return 1; fi
    local TIMEFORMAT=%U rc
    { time { vvp -n "$base.vvp" +vec="$base.hex" >"$d/sim.log" 2>&1; echo $? >"$d/cpu.rc"; }; } 2>"$d/cpu"
    rc=$(cat "$d/cpu.rc" 2>/dev/null || echo 1)
    grep -q 'vectors match' "$d/sim.log" || rc=1
    if [ $rc -ne 0 ]; then
        [ "${QUIET_FAIL:-0}" = 1 ] || echo "FAIL $name: $(grep -m3 'FAIL\|ERROR\|error' "$d/sim.log" | tr '\n' ' ')"
        return 1
    fi
}

if [ $one = 1 ]; then run_case "$@"; exit $?; fi

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
export PNSIM WORK HDLTOOLS

# ---- the golden files of vectors/, from their headers -------------------
# "// params: width=16 frac=8 radix=2 signed=1" (or "# ", version 1) ->
# --width 16 --frac 8 ...
golden_cases() {
    local f unit params set seed count args
    for f in "$root"/vectors/*.vec; do
        unit=$(sed -n 's,^\(#\|//\) unit: ,,p' "$f")
        case $unit in sqrt) tb=isqrt ;; div) tb=idiv ;; mul) tb=imul ;; *) continue ;; esac
        params=$(sed -n 's,^\(#\|//\) params: ,,p' "$f"); set=$(sed -n 's,^\(#\|//\) set: ,,p' "$f")
        seed=$(sed -n 's,^\(#\|//\) seed: ,,p' "$f"); count=$(sed -n 's,^\(#\|//\) count: ,,p' "$f")
        args="--unit $unit"
        for kv in $params; do
            case $kv in
                signed=1) args="$args --signed" ;;
                signed=0) ;;
                frac=*) [ "$unit" = div ] && args="$args --frac ${kv#*=}" ;;
                *) args="$args --${kv%%=*} ${kv#*=}" ;;
            esac
        done
        args="$args --set $set"
        [ "$set" = random ] && args="$args --count $count --seed $seed"
        echo "golden_$(basename "$f" .vec) $tb $args"
    done
}

pass=0; fail=0
tally() { while IFS= read -r l; do echo "$l"; case $l in ok\ *) pass=$((pass+1)) ;; FAIL\ *) fail=$((fail+1)) ;; esac; done; }

sel() { if [ $# -eq 0 ]; then cat; else grep -E "^($(echo "$@" | tr ' ' '|')) "; fi; }
if [ "${1:-}" != extras ] && [ "${1:-}" != hil ]; then
tally < <( { printf '%s\n' "$CASES"; golden_cases; } | grep -v '^ *$' | sel "$@" |
           xargs -P "$JOBS" -L 1 bash "$0" --one "$PNSIM" )
fi

# ---- the testbench must fail on a corrupted vector -----------------------
# flip BIT of data line K (0-based) of BASE.hex into OUT.hex
flip() {
    awk -v k="$3" -v bit="$4" '
        BEGIN { split("0123456789abcdef", H, ""); for (i = 1; i <= 16; i++) V[H[i]] = i - 1 }
        /^\/\// { print; next }
        { if (n++ == k) { L = length($0); p = L - int(bit / 4); c = V[substr($0, p, 1)];
              m = 2 ^ (bit % 4); c += int(c / m) % 2 ? -m : m; $0 = substr($0, 1, p - 1) H[c + 1] substr($0, p + 1) }
          print }' "$1.hex" > "$2.hex"
    cp "$1.svh" "$2.svh"
}
svh() { sed -n "s/^localparam integer $2 = \([0-9]*\);/\1/p" "$1.svh"; }

must_fail() {   # NAME BASE TB PATTERN...: the testbench fails, saying each PATTERN
    local name=$1 base=$2 tb=$3; shift 3
    if QUIET_FAIL=1 tb_run "$name" "$tb" "$base"; then echo "FAIL $name: testbench passed a corrupted file"; return; fi
    local p
    for p in "$@"; do
        grep -qF -- "$p" "$(dirname "$base")/sim.log" || { echo "FAIL $name: no '$p' in: $(grep -m2 FAIL "$(dirname "$base")/sim.log" | tr '\n' ' ')"; return; }
    done
    echo "ok $name: fails as it must ($(grep -m1 FAIL "$(dirname "$base")/sim.log" | sed 's/^.*FAIL [^:]*:\([0-9]*\):/line \1:/'))"
}

corrupt_tests() {
    local d="$WORK/corrupt" g hdr qoff
    mkdir -p "$d"
    "$PNSIM" vectors gen --unit div --width 16 --frac 8 --radix 2 --set corner --format readmemh -o "$d/g.hex" >/dev/null 2>&1 ||
        { echo "FAIL corrupt: vectors gen"; return; }
    g="$d/g"; hdr=$(grep -c '^//' "$g.hex"); qoff=$(svh "$g" VEC_Q_OFF)
    mkdir -p "$d/q" "$d/c" "$d/t" "$d/s"
    flip "$g" "$d/q/v" 2345 "$qoff";      must_fail corrupt_q "$d/q/v" idiv "v.hex:$((hdr + 2346)):" "q got"
    flip "$g" "$d/c/v" 17 0;              must_fail corrupt_cycles "$d/c/v" idiv "v.hex:$((hdr + 18)):" "cycles got"
    sed '$d' "$g.hex" > "$d/t/v.hex"; cp "$g.svh" "$d/t/v.svh"
    must_fail corrupt_truncated "$d/t/v" idiv "vector lines, the .svh says"
    # an input bit: the unit's answer no longer matches the file's
    flip "$g" "$d/s/v" 999 "$(( $(svh "$g" VEC_B_OFF) + 3 ))"
    must_fail corrupt_operand "$d/s/v" idiv "v.hex:$((hdr + 1000)):"
    # one value in the middle of an x-chain row
    mkdir -p "$d/x"
    "$PNSIM" vectors gen --unit pee --part cell --deg 3 --width 64 --r 128 --set random --count 10 \
        --format readmemh -o "$d/p.hex" >/dev/null 2>&1 || { echo "FAIL corrupt: vectors gen pee"; return; }
    hdr=$(grep -c '^//' "$d/p.hex")
    flip "$d/p" "$d/x/v" 5 "$(( $(svh "$d/p" VEC_V37_OFF) + 40 ))"
    must_fail corrupt_xchain_column "$d/x/v" pee_xchain "v.hex:$((hdr + 6)): column 37 differs"
}

# ---- the isqrt waveform against the C clocked model's ----------------------
# `pnsim trace --vectors F --line L` writes the C model's registers over one
# operation (scope tb.isqrt); the testbench's +vcd waveform has every
# vector of F (scope tb.dut).  tests/hdl/vcdcmp compares the registers by
# name after every rising edge, from vector k's start edge (busy's k-th
# rise) through its idle edge.
vcd_tests() {
    local d="$WORK/vcd" spec
    mkdir -p "$d"
    for spec in "32 2 corner" "32 4 corner" "17 4 random" "128 2 random"; do
        set -- $spec
        local b="$d/s$1r$2" name="vcd_sqrt_w$1_r$2" extra="" n hdr lat k bad=0 lines=0
        [ "$3" = random ] && extra="--count 40 --seed 61"
        lat=$(( $2 == 2 ? ($1 + 1) / 2 : (($1 + 1) / 2 + 1) / 2 ))
        if ! "$PNSIM" vectors gen --unit sqrt --width "$1" --radix "$2" --set "$3" $extra \
                --format readmemh -o "$b.hex" >/dev/null 2>"$d/err" ||
           ! iverilog -g2012 -I"$here" -DVEC_SVH="\"$b.svh\"" -s tb -o "$b.vvp" "$here/tb_isqrt.v" \
                "$root/hdl/isqrt.v" 2>"$d/err" ||
           ! vvp -n "$b.vvp" +vec="$b.hex" +vcd="$b.rtl.vcd" >"$d/sim" 2>&1; then
            echo "FAIL $name: $(cat "$d/err" "$d/sim" 2>/dev/null | head -2 | tr '\n' ' ')"; continue; fi
        n=$(svh "$b" VEC_COUNT); hdr=$(grep -c '^//' "$b.hex")
        for k in 0 1 $((n / 3)) $((2 * n / 3)) $((n - 1)); do
            lines=$((lines + 1))
            if ! "$PNSIM" trace --vectors "$b.hex" --line $((hdr + k + 1)) -o "$b.c$k.vcd" >/dev/null 2>"$d/err" ||
               ! "$HDLTOOLS/vcdcmp" --scope-ref tb.isqrt --scope-dut tb.dut --clock clk --align busy \
                    --dut-nth $((k + 1)) --samples $((lat + 2)) "$b.c$k.vcd" "$b.rtl.vcd" >"$d/cmp" 2>&1; then
                echo "FAIL $name: vector $k (line $((hdr + k + 1))): $(cat "$d/err" "$d/cmp" | head -2 | tr '\n' ' ')"
                bad=1; break
            fi
        done
        [ $bad = 0 ] && echo "ok $name: every register equal at every edge of $lines traced operations ($(sed 's/^vcdcmp: //' "$d/cmp"))"
    done
    # the comparison must see one flipped bit: the lowest bit of q's 5th
    # change in the trace of vector 2n/3 of the W = 32 radix-2 corner set
    local b="$d/s32r2" k
    k=$(( 2 * $(svh "$b" VEC_COUNT) / 3 ))
    awk '/^\$scope/ { sc = $3 } /^\$upscope/ { sc = "" }
         /^\$var/ && sc == "isqrt" && $5 == "q" { id = $4 }
         $1 ~ /^b/ && $2 == id && id != "" && ++n == 5 {
             l = substr($1, length($1), 1); $1 = substr($1, 1, length($1) - 1) (l == "0" ? "1" : "0") }
         { print }' "$b.c$k.vcd" > "$b.bad.vcd"
    if "$HDLTOOLS/vcdcmp" --scope-ref tb.isqrt --scope-dut tb.dut --clock clk --align busy \
            --dut-nth $((k + 1)) --samples 18 "$b.bad.vcd" "$b.rtl.vcd" >"$d/cmp" 2>&1; then
        echo "FAIL vcd_flipped_bit: vcdcmp found no difference"
    elif grep -q "^vcdcmp: q differs at sample" "$d/cmp"; then echo "ok vcd_flipped_bit: $(sed 's/^vcdcmp: //' "$d/cmp")"
    else echo "FAIL vcd_flipped_bit: $(cat "$d/cmp")"; fi
}

# ---- the RTL is Verilog-2005 and lint-clean -------------------------------
lint_tests() {
    local d="$WORK/lint" f m bad=0 n=0 p
    mkdir -p "$d"
    for f in "$root"/hdl/*.v; do
        n=$((n + 1))
        iverilog -g2005 -Wall -o "$d/x" "$root"/hdl/*.v -s "$(basename "$f" .v)" >"$d/log" 2>&1 ||
            { echo "FAIL lint_iverilog2005: $(basename "$f"): $(head -2 "$d/log" | tr '\n' ' ')"; bad=1; }
    done
    # verilator at small, odd and wide parameters (WIDTH: the wide-then-cut
    # wires are deliberate; UNUSED: their cut bits)
    while read -r m p; do
        [ -n "$m" ] || continue
        n=$((n + 1))
        verilator --lint-only -Wall -Wno-WIDTH -Wno-UNUSED -I"$root/hdl" --top-module "$m" \
            $p "$root/hdl/$m.v" >"$d/log" 2>&1 ||
            { echo "FAIL lint_verilator: $m $p: $(grep -m2 '%' "$d/log" | tr '\n' ' ')"; bad=1; }
    done <<'EOF'
isqrt -GWIDTH=2 -GRADIX=2
isqrt -GWIDTH=3 -GRADIX=4
isqrt -GWIDTH=128 -GRADIX=4
idiv -GWIDTH=1 -GFRAC=0 -GRADIX=4
idiv -GWIDTH=64 -GFRAC=64 -GRADIX=2
idiv -GWIDTH=7 -GFRAC=4 -GRADIX=4
imul -GWIDTH=1 -GSIGNED=1 -GRADIX=4
imul -GWIDTH=64 -GSIGNED=0 -GRADIX=4
imul -GWIDTH=33 -GSIGNED=1 -GRADIX=2
pee_xchain -GWIDTH=1 -GDEG=0 -GR=2
pee_xchain -GWIDTH=128 -GDEG=16 -GR=512
renorm -GNB=4 -GFRAC=4 -GMUL_RADIX=4 -GSQRT_RADIX=2 -GDIV_RADIX=4
renorm -GNB=32 -GFRAC=30
hil_adapter -GIN_BITS=1 -GOUT_BITS=1 -GNFLAG=0 -GDIN_SERIAL=1 -GDOUT_SERIAL=1
hil_adapter -GIN_BITS=128 -GOUT_BITS=193 -GNFLAG=4 -GDIN_SERIAL=0 -GDOUT_SERIAL=0
hil_top -GUNIT="sqrt" -GWIDTH=2 -GRADIX=4
hil_top -GUNIT="div" -GWIDTH=64 -GFRAC=64 -GRADIX=4 -GDIN_SERIAL=0 -GDZ_LINE=1
hil_top -GUNIT="mul" -GWIDTH=16 -GSIGNED=1 -GDIN_SERIAL=0 -GDOUT_SERIAL=0
EOF
    [ $bad = 0 ] && echo "ok lint: $n files and parameter sets (iverilog -g2005, verilator -Wall)"
}

if [ $# -eq 0 ] || [ "$1" = extras ]; then
    tally < <(corrupt_tests)
    tally < <(vcd_tests)
    tally < <(lint_tests)
fi
if [ $# -eq 0 ] || [ "$1" = extras ] || [ "$1" = hil ]; then
    tally < <(JOBS=$JOBS bash "$here/hil_cosim.sh" "$PNSIM")
fi

echo "hdl: $pass passed, $fail failed"
[ $fail -eq 0 ]
