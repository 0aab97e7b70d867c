# The formats really load in Verilog: Icarus Verilog reads a version-2 file
# and the readmemh file of the same set with $readmemh, the testbench
# `includes the .svh and takes every field of every vector from the packed
# word (mem[i][VEC_X_OFF +: VEC_X_BITS]) and from the text (one field per
# word); they must agree, the count must match, and known vectors hold.
here=$(dirname "$0")
. "$here/lib.sh"
V="$PNSIM vectors"

# tb NAME KNOWN: a testbench for NAME.vec / NAME.hex / NAME.svh; KNOWN is
# more Verilog checks (bad = bad + 1 on failure) on mem[]
tb() {
    local name=$1 known=$2 fields nf i=0
    fields=$(sed -n 's,^// \(inputs\|outputs\): ,,p' "$name.vec" | tr ' ' '\n' | sed 's/:.*//')
    nf=$(echo "$fields" | wc -l)
    {
        echo "module tb;"
        echo "\`include \"$name.svh\""
        echo "localparam integer NF = $nf;"
        echo "reg [VEC_BITS-1:0] mem [0:VEC_COUNT-1];"
        echo "reg [127:0] txt [0:VEC_COUNT*NF-1];"
        echo "integer i, bad;"
        echo "initial begin"
        echo "  \$readmemh(\"$name.hex\", mem);"
        echo "  \$readmemh(\"$name.vec\", txt);"
        echo "  bad = 0;"
        echo "  for (i = 0; i < VEC_COUNT; i = i + 1) begin"
        for f in $fields; do
            F=${f^^}
            echo "    if (mem[i][VEC_${F}_OFF +: VEC_${F}_BITS] !== txt[i*NF+$i][VEC_${F}_BITS-1:0]) bad = bad + 1;"
            i=$((i + 1))
        done
        echo "  end"
        echo "  if (^mem[VEC_COUNT-1] === 1'bx || ^txt[VEC_COUNT*NF-1] === 1'bx) bad = bad + 1000000;"
        echo "  $known"
        echo "  \$display(\"count %0d bits %0d bad %0d\", VEC_COUNT, VEC_BITS, bad);"
        echo "  \$finish;"
        echo "end"
        echo "endmodule"
    } > tb.v
}

run_tb() { # name, expected count
    local name=$1 count=$2
    check "iverilog-$name" 0 iverilog -g2012 -o tb.vvp tb.v &&
    check "vvp-$name" 0 vvp -n tb.vvp &&
    assert "vvp-$name-agrees" grep -qx "count $count bits [0-9]* bad 0" .out
    assert "vvp-$name-count-is-lines" [ "$(grep -vc '^//' "$name.hex")" = "$count" ]
    rm -f tb.v tb.vvp
}

# div: the corner set, W = 16, F = 8 (vector 0 is 0/0: q all ones, dz)
check gen-d-v2 0 $V gen --unit div --width 16 --frac 8 --set corner -o d.vec
check gen-d-hex 0 $V gen --unit div --width 16 --frac 8 --set corner --format readmemh -o d.hex
tb d "if (VEC_WIDTH != 16 || VEC_FRAC != 8 || VEC_RADIX != 2 || VEC_SIGNED != 0) bad = bad + 100;
  if (mem[0][VEC_Q_OFF +: VEC_Q_BITS] !== 24'hffffff || mem[0][VEC_DZ_OFF] !== 1'b1) bad = bad + 100;
  if (mem[1][VEC_B_OFF +: VEC_B_BITS] !== 16'h0001 || mem[1][VEC_CYCLES_OFF +: VEC_CYCLES_BITS] !== 16'd24) bad = bad + 100;
  if (VEC_A_OFF != VEC_BITS - 16 || VEC_CYCLES_OFF != 0) bad = bad + 100;"
run_tb d 3600

# light with the environment: a word over 500 bits, enumerated and flag fields
check gen-l-v2 0 $V gen --unit light --set random --count 300 -o l.vec
check gen-l-hex 0 $V gen --unit light --set random --count 300 --format readmemh -o l.hex
tb l "if (VEC_ENV != 1 || VEC_FRAC != 14 || VEC_EXP_BITS != 16 || VEC_TEX_BITS != 24) bad = bad + 100;"
run_tb l 300

# the whole evaluator, one row per vector: a word of thousands of bits
check gen-p-v2 0 $V gen --unit pee --deg 4 --width 40 --r 32 --set random --count 64 -o p.vec
check gen-p-hex 0 $V gen --unit pee --deg 4 --width 40 --r 32 --set random --count 64 --format readmemh -o p.hex
tb p "if (VEC_PART != 1 || VEC_R != 32 || VEC_V31_BITS != 40) bad = bad + 100;
  for (i = 0; i < VEC_COUNT; i = i + 1) if (mem[i][VEC_Y_OFF +: VEC_Y_BITS] !== i % 32) bad = bad + 1;"
run_tb p 64

# a readmemh of an enumerated parameter: the .svh gives the value's number
check gen-fx-hex 0 $V gen --unit fx --in-width 8 --in-frac 3 --width 4 --qmode RND_CONV --omode SAT --set exhaustive --format readmemh -o f.hex
assert svh-enum grep -qx 'localparam integer VEC_QMODE = 4; // RND_CONV' f.svh
assert svh-enum-o grep -qx 'localparam integer VEC_OMODE = 1; // SAT' f.svh
rm -f d.* l.* p.* f.*
