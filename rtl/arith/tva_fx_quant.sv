// tva_fx_quant.sv - conversion of a fixed-point value INTO an ac_fixed type (combinational).
//
// Models the assignment of an exact ac_fixed value (InW bits, InF fraction bits, signed if InS)
// to a narrower or rescaled type (OutW, OutF, OutS) with its quantisation and overflow modes
// (hls/types/tva_ac_common.h, convert()):
//   Round = 0  AC_TRN       floor
//   Round = 1  AC_RND       add half an output LSB, then floor (round half toward +inf)
//   Round = 2  AC_TRN_ZERO  toward zero
//   Sat   = 1  AC_SAT       clamp to [min, max] of the output type;  Sat = 0  AC_WRAP (low bits)
// Fraction bits may grow (OutF > InF: exact left shift) or shrink (bits dropped with Round).
// Saturation tests the exact rounded value against the output range, which is what ac_types
// does (it skips the test only where overflow cannot happen); the test is a reduction over the
// bits above the output (they must all repeat the sign), not two magnitude comparisons: the same
// result in about half the LUTs. Shared by the set-up and the
// evaluator: every narrowing of a stored value in the datapath goes through it.
`default_nettype none

module tva_fx_quant #(
  parameter int InW   = 2,
  parameter int InF   = 0,
  parameter bit InS   = 1'b1,
  parameter int OutW  = 2,
  parameter int OutF  = 0,
  parameter bit OutS  = 1'b1,
  parameter int Round = 0,
  parameter bit Sat   = 1'b1
) (
  input  logic [InW-1:0]  a_i,
  output logic [OutW-1:0] y_o
);
  // Dn bits dropped (or Up bits appended) to reach OutF fraction bits.
  localparam int Dn = (InF > OutF) ? InF - OutF : 0;
  localparam int Up = (OutF > InF) ? OutF - InF : 0;
  // Work width: the shifted source with a sign bit and room for the rounding increment, and the
  // output range as signed constants.
  localparam int SrcW = InW + Up + 2;
  localparam int WW = (SrcW > OutW + 2) ? SrcW : OutW + 2;
  localparam logic signed [WW-1:0] MaxV = OutS ? (WW'(1) <<< (OutW - 1)) - WW'(1)
                                               : (WW'(1) <<< OutW) - WW'(1);
  localparam logic signed [WW-1:0] MinV = OutS ? -(WW'(1) <<< (OutW - 1)) : '0;

  logic signed [WW-1:0] src;   // the exact source value in units of 2^-(InF + Up)
  logic                 qb;    // first dropped bit (half an output LSB)
  logic                 rb;    // any further dropped bit
  logic                 inc;   // rounding increment
  logic signed [WW-1:0] rnd;   // rounded value in output LSBs

  if (InS) begin : g_sext
    assign src = WW'($signed(a_i)) <<< Up;
  end else begin : g_zext
    assign src = $signed(WW'(a_i)) <<< Up;
  end

  if (Dn >= 1) begin : g_qb
    assign qb = src[Dn-1];
  end else begin : g_no_qb
    assign qb = 1'b0;
  end
  if (Dn >= 2) begin : g_rb
    assign rb = |src[Dn-2:0];
  end else begin : g_no_rb
    assign rb = 1'b0;
  end

  always_comb begin
    unique case (Round)
      1:       inc = qb;
      2:       inc = src[WW-1] & (qb | rb);
      default: inc = 1'b0;
    endcase
  end
  // fl = src >>> Dn, and the rounding increment added to src's kept bits only (FlW bits, with
  // src's two headroom bits: the sum cannot overflow), then sign-extended: an adder of FlW bits
  // instead of WW.
  if (Dn <= WW - 2) begin : g_rnd_narrow
    localparam int FlW = WW - Dn;
    logic signed [FlW-1:0] fl_n, rnd_n;
    assign fl_n = src[WW-1:Dn];
    assign rnd_n = fl_n + FlW'(inc);
    assign rnd = WW'(rnd_n);
  end else begin : g_rnd_wide
    assign rnd = (src >>> Dn) + WW'(inc);
  end

  if (Sat) begin : g_sat
    // In range exactly when the bits above the output's sign (signed) or above its width
    // (unsigned) are copies of rnd's sign bit and, unsigned, that sign is 0: a reduction instead
    // of two comparisons with MaxV and MinV (same result).
    localparam int TopLo = OutS ? OutW - 1 : OutW;
    logic neg, any_one, all_one;
    assign neg = rnd[WW-1];
    assign any_one = |rnd[WW-2:TopLo];
    assign all_one = &rnd[WW-2:TopLo];
    always_comb begin
      if (!neg && any_one) begin
        y_o = MaxV[OutW-1:0];
      end else if (neg && (!OutS || !all_one)) begin
        y_o = MinV[OutW-1:0];
      end else begin
        y_o = rnd[OutW-1:0];
      end
    end
  end else begin : g_wrap
    // AC_WRAP keeps the low OutW bits; the rest is dropped on purpose
    logic unused_high;
    assign unused_high = ^rnd;
    assign y_o = rnd[OutW-1:0];
  end
endmodule

`default_nettype wire
