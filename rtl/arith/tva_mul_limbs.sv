// tva_mul_limbs.sv - exact product of an A-bit factor (at most LimbW bits) and a B-bit factor of
// any width on LimbW x LimbW multipliers (combinational).
//
// y = a * b, AW + BW bits, equal to the ac_fixed product of the two patterns (signed if either
// is; an unsigned factor counts its own value). b is split into limbs of LimbW bits, the top one
// carrying b's sign: b = sum_k b_k 2^(k LimbW), each a * b_k one LimbW x LimbW product (one 18x18
// multiplier of a Stratix III DSP block, which takes the sign per operand), a top limb of at most
// SmallW bits as shift-and-add in logic. A 60-bit b takes four 18x18 multipliers here, where a
// plain product would take two 36x36 tiles (eight); a 19-bit b one multiplier and an adder.
`default_nettype none

module tva_mul_limbs #(
  parameter int AW     = 2,
  parameter bit AS     = 1'b1,
  parameter int BW     = 2,
  parameter bit BS     = 1'b1,
  parameter int LimbW  = tva_cfg_pkg::LimbW,
  parameter int SmallW = 4
) (
  input  logic [AW-1:0]    a_i,
  input  logic [BW-1:0]    b_i,
  output logic [AW+BW-1:0] y_o
);
  localparam int YW = AW + BW;
  localparam int N = (BW + LimbW - 1) / LimbW;       // limbs of b
  localparam int TopW = BW - (N - 1) * LimbW;        // width of the top limb
  if (AW > LimbW) begin : g_bad_width
    $error("tva_mul_limbs: the first factor must fit one limb");
  end

  // a as a signed value one bit wider when unsigned (its value), so that every partial product
  // is a signed product of patterns whose values are exact.
  logic signed [AW:0] a;
  assign a = AS ? (AW+1)'($signed(a_i)) : $signed({1'b0, a_i});

  // Top limb (the whole of b when it fits one limb), signed when b is; its product with a fits
  // PtW bits.
  localparam int PtW = (N == 1) ? YW : AW + TopW + 1;
  logic signed [TopW:0] top;
  assign top = BS ? (TopW+1)'($signed(b_i[BW-1 -: TopW])) : $signed({1'b0, b_i[BW-1 -: TopW]});
  logic signed [PtW-1:0] ptop;
  if (TopW > SmallW) begin : g_top_mul
    assign ptop = a * top;
  end else begin : g_top_shift_add
    // a * top as shifted adds of a: bit k of the top limb weighs 2^k, its sign bit (b signed)
    // -2^(TopW-1)
    always_comb begin
      ptop = '0;
      for (int k = 0; k < TopW; k++) begin
        if (top[k]) begin
          if (BS && k == TopW - 1) ptop = ptop - (PtW'(a) <<< k);
          else                     ptop = ptop + (PtW'(a) <<< k);
        end
      end
    end
  end

  if (N == 1) begin : g_one_limb
    assign y_o = ptop;
  end else begin : g_limbs
    // lower limbs: unsigned LimbW-bit values, each partial product at its own width
    logic signed [YW-1:0] acc;
    always_comb begin
      acc = '0;
      for (int k = 0; k < N - 1; k++) begin
        logic signed [AW+LimbW:0] pk;
        pk = a * $signed({1'b0, b_i[k*LimbW +: LimbW]});
        acc = acc + (YW'(pk) <<< (k * LimbW));
      end
    end
    assign y_o = acc + (YW'(ptop) <<< ((N - 1) * LimbW));
  end
endmodule

`default_nettype wire
