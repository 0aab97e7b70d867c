// tb_hil.v — hdl/hil_top.v (the GPIO protocol adapter and a unit) as the
// device behind the virtual GPIO chip: pnsim hil drives its pins through
// the real libgpiod and the shim, which passes every line change through
// two named pipes (tests/hil/vgpio_bridge.h).
//   vgpio init STATE --like F.vec --pins MAP --bridge B     (writes B.vh)
//   iverilog -g2012 -DBRIDGE_VH='"B.vh"' -s tb -o b.vvp tests/hdl/tb_hil.v hdl/*.v
//   vvp -n b.vvp +bridge=B &   then pnsim hil --chip ... under the shim
// Per line change: apply the host's levels (data first, then CLK); after a
// rising CLK reply with done, dout and flag.  It holds the host to the
// protocol: no input changes in the line change that raises CLK (the edge
// samples levels an earlier change set: setup), and after the first reset
// no output is unknown.
// Ends when the host closes the pipe: "tb hil: E rising edges, U line
// changes", exit 1 ($fatal) on a violation.
`timescale 1ns/1ps
module tb;
`include `BRIDGE_VH
    reg clk = 1'b0, rst = 1'b0, start = 1'b0, load = 1'b0;
    reg [BR_DIN_W-1:0] din = 0;
    wire done, flag;
    wire [BR_DOUT_W-1:0] dout;

    hil_top #(.UNIT(BR_UNIT), .WIDTH(BR_WIDTH), .FRAC(BR_FRAC), .RADIX(BR_RADIX), .SIGNED(BR_SIGNED),
              .DIN_SERIAL(BR_DIN_SERIAL), .DOUT_SERIAL(BR_DOUT_SERIAL), .DZ_LINE(BR_DZ_LINE)) dut (
        .clk(clk), .rst(rst), .start(start), .load(load), .din(din), .done(done), .dout(dout), .flag(flag));

    reg [8*1024-1:0] base;
    reg [3:0] ctl;                 // clk rst start load, as sent
    reg [BR_DIN_W-1:0] d;
    reg [8*(BR_DIN_W+8)-1:0] line;
    integer fi, fo, n, edges, changes, bad, reset_seen, rose;

    initial begin
        if (!$value$plusargs("bridge=%s", base)) $fatal(1, "tb hil: no +bridge=BASE");
        fi = $fopen({base, ".in"}, "r");
        fo = $fopen({base, ".out"}, "w");
        if (fi == 0 || fo == 0) $fatal(1, "tb hil: cannot open %0s.in / .out", base);
        edges = 0; changes = 0; bad = 0; reset_seen = 0;
        // $fgets returns at the newline ($fscanf's "\n" would wait for more)
        n = $fgets(line, fi) > 0 ? $sscanf(line, "%b %b", ctl, d) : 0;
        while (n == 2) begin
            changes = changes + 1;
            if (ctl[3] && !clk && {ctl[2:0], d} !== {rst, start, load, din}) begin
                if (bad < 5)
                    $display("tb hil: FAIL line change %0d: inputs changed with CLK %b -> %b (rst %b start %b load %b din %h -> %b %b %b %h)",
                             changes, clk, ctl[3], rst, start, load, din, ctl[2], ctl[1], ctl[0], d);
                bad = bad + 1;
            end
            {rst, start, load} = ctl[2:0]; din = d;
            #1;
            rose = ctl[3] && !clk;
            if (rose) begin
                edges = edges + 1;
                if (rst) reset_seen = 1;
            end
            clk = ctl[3];
            #1;
            if (reset_seen && ^{done, dout, flag} === 1'bx) begin
                if (bad < 5) $display("tb hil: FAIL line change %0d: an unknown output after reset (done %b dout %b flag %b)",
                                      changes, done, dout, flag);
                bad = bad + 1;
            end
            if (rose) begin
                $fdisplay(fo, "%b %b %b", done, dout, flag);
                $fflush(fo);
            end
            n = $fgets(line, fi) > 0 ? $sscanf(line, "%b %b", ctl, d) : 0;
        end
        $display("tb hil: %0d rising edges, %0d line changes", edges, changes);
        if (bad) $fatal(1, "tb hil: FAIL %0d protocol violations", bad);
        $finish;
    end
endmodule
