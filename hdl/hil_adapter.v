// hil_adapter.v — the device side of pnsim hil's GPIO protocol (docs/hil.md)
// around any unit with the clk/rst/start/done interface (models
// sim/hil/hil_dev.c, the adapter of --emulate and of the virtual chip).
//
// Clocking: the host's CLK line is the clock of the adapter and the unit.
// The units have no clock enable, so one host CLK edge must be one unit
// clock; the host changes every other line half a period before a rising
// edge and holds it half a period after, so on an FPGA CLK goes to a
// clock-capable pin (with hysteresis where the pin has it) and no input
// needs a synchronizer.  Outputs come from registers (the unit's and the
// shift register) and are stable half a period before the host reads them.
//
// At each rising CLK edge, with the levels before it:
//   rst            unit reset (done 0, outputs 0); shift registers 0
//   else start     the unit latches u_in (the parallel DIN, or the serial
//                  input register): edge 0
//   else           the unit clocks; done = the unit's done (1 after edge N,
//                  held with the outputs until the next start); with load 1
//                  the input register shifts DIN in at bit 0 (MSB first on
//                  the wire) and the output register shifts one place left
// Serial DOUT shows the top bit of the DOUT word with done, the next bit
// after each load edge: the first load edge after a start copies the
// unit's word shifted by one into the output register, later ones shift
// it (sh says which the pin shows).
//
// Words, as pnsim hil packs them: DIN {a, b} (first field on top), DOUT
// {q, r, ...}; 1-bit flags on lines of their own pass through u_flag.
// Parallel buses: bit i on the i-th bus line.
//
//   DIN serial:   din[0] ──> isr[0]  isr <<= 1 each load edge   u_in = isr
//   DOUT serial:  dout[0] = sh ? osr[OB-1] : u_out[OB-1]
//                 load edge: osr <= (sh ? osr : u_out) << 1, sh <= 1
module hil_adapter #(
    parameter IN_BITS     = 32,  // DIN word, 1..256
    parameter OUT_BITS    = 33,  // DOUT word (flags on their own lines excluded), 1..256
    parameter NFLAG       = 0,   // flag lines, 0..4
    parameter DIN_SERIAL  = 1,   // 1: one DIN line shifted with load; 0: IN_BITS lines
    parameter DOUT_SERIAL = 1    // 1: one DOUT line shifted with load; 0: OUT_BITS lines
) (
    input  wire                                    clk,   // host CLK
    input  wire                                    rst,
    input  wire                                    start,
    input  wire                                    load,
    input  wire [(DIN_SERIAL ? 1 : IN_BITS)-1:0]   din,
    output wire                                    done,
    output wire [(DOUT_SERIAL ? 1 : OUT_BITS)-1:0] dout,
    output wire [(NFLAG > 0 ? NFLAG : 1)-1:0]      flag,
    // the unit, clocked by clk
    output wire                                    u_rst,
    output wire                                    u_start,
    output wire [IN_BITS-1:0]                      u_in,
    input  wire                                    u_done,
    input  wire [OUT_BITS-1:0]                     u_out,
    input  wire [(NFLAG > 0 ? NFLAG : 1)-1:0]      u_flag
);
    assign u_rst   = rst;
    assign u_start = start & ~rst;
    assign done    = u_done;
    assign flag    = NFLAG > 0 ? u_flag : 1'b0;

    wire shift = load & ~rst & ~start;

    generate
        if (DIN_SERIAL) begin : g_sin
            reg [IN_BITS-1:0] isr;
            wire [IN_BITS:0] isr_nx = {isr, din[0]};
            always @(posedge clk)
                if (rst) isr <= 0;
                else if (shift) isr <= isr_nx[IN_BITS-1:0];
            assign u_in = isr;
        end else begin : g_pin
            assign u_in = din;
        end

        if (DOUT_SERIAL) begin : g_sout
            reg [OUT_BITS-1:0] osr;
            reg                sh;
            wire [OUT_BITS-1:0] cur = sh ? osr : u_out;
            wire [OUT_BITS:0]   osr_nx = {cur, 1'b0};
            always @(posedge clk)
                if (rst || start) begin
                    osr <= 0; sh <= 1'b0;
                end else if (shift) begin
                    osr <= osr_nx[OUT_BITS-1:0]; sh <= 1'b1;
                end
            assign dout = cur[OUT_BITS-1];
        end else begin : g_pout
            assign dout = u_out;
        end
    endgenerate
endmodule
