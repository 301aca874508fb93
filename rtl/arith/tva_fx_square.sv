// tva_fx_square.sv - exact square of a signed W-bit pattern on 18x18 multipliers (combinational).
//
// y = a * a, all 2W bits, equal to the signed product `a * a` for every input. The square goes
// through the magnitude m = |a| (W bits unsigned, so that -2^(W-1) is exact) split into limbs of
// LimbW bits: m = h 2^LimbW + l, m^2 = l^2 + 2 h l 2^LimbW + h^2 2^(2 LimbW). l^2 is one
// unsigned LimbW x LimbW product (one 18x18 multiplier of a Stratix III DSP block, which takes
// the sign per operand); h l and h^2 are products when h has more than SmallW bits, else
// shift-and-add in logic (a high limb of 1 to 4 bits costs a few adders, not a multiplier).
// A signed W x W product of 19 to 36 bits would take Stratix III's 36x36 mode (four 18x18
// multipliers): here a 19- to 22-bit square takes one, a 23- to 36-bit square three.
`default_nettype none

module tva_fx_square #(
  parameter int W      = 2,
  parameter int LimbW  = tva_cfg_pkg::LimbW,
  parameter int SmallW = 4
) (
  input  logic [W-1:0]   a_i,
  output logic [2*W-1:0] y_o
);
  localparam int HW = (W > LimbW) ? W - LimbW : 1;  // high limb width (1 when unused)
  if (W > 2 * LimbW) begin : g_bad_width
    $error("tva_fx_square: at most two limbs (W <= 2 LimbW)");
  end

  logic [W-1:0] m;
  assign m = a_i[W-1] ? W'(-$signed(a_i)) : a_i;

  if (W <= LimbW) begin : g_one_limb
    assign y_o = (2*W)'(m * m);
  end else begin : g_two_limbs
    logic [LimbW-1:0] l;
    logic [HW-1:0] h;
    logic [2*LimbW-1:0] ll;
    logic [HW+LimbW-1:0] hl;
    logic [2*HW-1:0] hh;
    assign l = m[LimbW-1:0];
    assign h = m[W-1:LimbW];
    assign ll = l * l;
    if (HW > SmallW) begin : g_mul
      assign hl = h * l;
      assign hh = h * h;
    end else begin : g_shift_add
      always_comb begin
        hl = '0;
        hh = '0;
        for (int k = 0; k < HW; k++) begin
          if (h[k]) begin
            hl = hl + ((HW+LimbW)'(l) << k);
            hh = hh + ((2*HW)'(h) << k);
          end
        end
      end
    end
    assign y_o = (2*W)'(ll) + ((2*W)'(hl) << (LimbW + 1)) + ((2*W)'(hh) << (2 * LimbW));
  end
endmodule

`default_nettype wire
