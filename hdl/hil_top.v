// hil_top.v — a unit behind the GPIO protocol of pnsim hil (docs/hil.md):
// hil_adapter around isqrt, idiv or imul, the top to synthesize for an FPGA
// (its ports are the pins of the pin map) and the device of the Icarus
// co-simulation (tests/hdl/tb_hil.v).
//
// Words as pnsim hil packs them (sim/hil/hil_word.h):
//   UNIT "sqrt"  DIN {x}     W bits     DOUT {q, r}      ceil(W/2) + ceil(W/2)+1
//   UNIT "div"   DIN {a, b}  2W bits    DOUT {q, r, dz}  (W+F) + W + 1
//                                       (DZ_LINE 1: {q, r}, dz on flag)
//   UNIT "mul"   DIN {a, b}  2W bits    DOUT {p}         2W
// Parameters are the unit's (WIDTH, FRAC, RADIX, SIGNED as in hdl/README.md)
// and the map's [mode] din / dout (1 serial, 0 parallel).  flag is 0 unless
// DZ_LINE.  A map with reset = never needs a device that powers up reset:
// these registers have no initial values.
module hil_top #(
    parameter UNIT        = "sqrt",  // "sqrt" | "div" | "mul"
    parameter WIDTH       = 32,
    parameter FRAC        = 0,       // div only
    parameter RADIX       = 2,
    parameter SIGNED      = 0,       // mul only
    parameter DIN_SERIAL  = 1,
    parameter DOUT_SERIAL = 1,
    parameter DZ_LINE     = 0        // div: dz on its own line
) (clk, rst, start, load, din, done, dout, flag);
    localparam SQRT = UNIT == "sqrt", DIV = UNIT == "div";
    localparam HALF = (WIDTH + 1) / 2;
    localparam IN_BITS  = SQRT ? WIDTH : 2 * WIDTH;
    localparam OUT_BITS = SQRT ? 2 * HALF + 1 : DIV ? 2 * WIDTH + FRAC + (DZ_LINE ? 0 : 1) : 2 * WIDTH;
    localparam NFLAG    = DIV && DZ_LINE ? 1 : 0;

    input  wire                                    clk, rst, start, load;
    input  wire [(DIN_SERIAL ? 1 : IN_BITS)-1:0]   din;
    output wire                                    done;
    output wire [(DOUT_SERIAL ? 1 : OUT_BITS)-1:0] dout;
    output wire                                    flag;

    wire               u_rst, u_start, u_done;
    wire [IN_BITS-1:0] u_in;
    wire [OUT_BITS-1:0] u_out;
    wire               u_flag;

    hil_adapter #(.IN_BITS(IN_BITS), .OUT_BITS(OUT_BITS), .NFLAG(NFLAG),
                  .DIN_SERIAL(DIN_SERIAL), .DOUT_SERIAL(DOUT_SERIAL)) adapter (
        .clk(clk), .rst(rst), .start(start), .load(load), .din(din),
        .done(done), .dout(dout), .flag(flag),
        .u_rst(u_rst), .u_start(u_start), .u_in(u_in), .u_done(u_done), .u_out(u_out), .u_flag(u_flag));

    generate
        if (SQRT) begin : g_sqrt
            wire [HALF-1:0] q;
            wire [HALF:0]   r;
            isqrt #(.WIDTH(WIDTH), .RADIX(RADIX)) unit (
                .clk(clk), .rst(u_rst), .start(u_start), .x_i(u_in), .done(u_done), .q_o(q), .r_o(r));
            assign u_out = {q, r};
            assign u_flag = 1'b0;
        end else if (DIV) begin : g_div
            wire [WIDTH+FRAC-1:0] q;
            wire [WIDTH-1:0]      r;
            wire                  dz;
            idiv #(.WIDTH(WIDTH), .FRAC(FRAC), .RADIX(RADIX)) unit (
                .clk(clk), .rst(u_rst), .start(u_start), .a_i(u_in[2*WIDTH-1:WIDTH]), .b_i(u_in[WIDTH-1:0]),
                .done(u_done), .q_o(q), .r_o(r), .dz_o(dz));
            if (DZ_LINE) begin : g_line
                assign u_out = {q, r};
                assign u_flag = dz;
            end else begin : g_word
                assign u_out = {q, r, dz};
                assign u_flag = 1'b0;
            end
        end else begin : g_mul
            wire [2*WIDTH-1:0] p;
            imul #(.WIDTH(WIDTH), .SIGNED(SIGNED), .RADIX(RADIX)) unit (
                .clk(clk), .rst(u_rst), .start(u_start), .a_i(u_in[2*WIDTH-1:WIDTH]), .b_i(u_in[WIDTH-1:0]),
                .done(u_done), .p_o(p));
            assign u_out = p;
            assign u_flag = 1'b0;
        end
    endgenerate
endmodule
