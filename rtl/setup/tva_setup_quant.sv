// tva_setup_quant.sv - conversion of an exact fixed-point value into a stored type, as ac_fixed
// does it when a value is assigned to a type with AC_RND and AC_SAT (or AC_WRAP).
//
// The source is the raw pattern `in_i` (InW bits, signed when InS = 1) with F_in fraction bits;
// the target has OutW bits (signed when OutS = 1) and F_out = F_in - Drop fraction bits.
//   Drop > 0:  AC_RND, i.e. add half a target LSB, then drop Drop bits (floor);
//   Drop <= 0: exact (the pattern is shifted left by -Drop bits).
//   Sat = 1:   AC_SAT, clamp to [min, max] of the target (an unsigned target clamps negatives to 0);
//   Sat = 0:   AC_WRAP, keep the low OutW bits.
// Combinational; the caller registers the result.
`default_nettype none

module tva_setup_quant #(
  parameter int InW  = 8,
  parameter int InS  = 0,
  parameter int Drop = 0,
  parameter int OutW = 8,
  parameter int OutS = 0,
  parameter int Sat  = 1
) (
  input  logic [InW-1:0]  in_i,
  output logic [OutW-1:0] out_o
);
  localparam int LShift = Drop < 0 ? -Drop : 0;
  // Wide enough for the source, its left shift, the rounding carry and the target's bounds.
  localparam int CW = ((InW + LShift > OutW) ? InW + LShift : OutW) + 3;

  logic signed [CW-1:0] ext;  // source value in source LSBs
  logic signed [CW-1:0] q;    // value in target LSBs after the quantisation

  if (InS != 0) begin : g_sext
    assign ext = CW'(signed'(in_i));
  end else begin : g_zext
    assign ext = signed'(CW'(in_i));
  end

  if (Drop > 0) begin : g_rnd
    // AC_RND: + half an LSB of the target, then floor (arithmetic shift of a signed value).
    assign q = (ext + (CW'(1) <<< (Drop - 1))) >>> Drop;
  end else begin : g_exact
    assign q = ext <<< LShift;
  end

  if (Sat != 0) begin : g_sat
    localparam logic signed [CW-1:0] Hi = (OutS != 0) ? (CW'(1) <<< (OutW - 1)) - CW'(1)
                                                      : (CW'(1) <<< OutW) - CW'(1);
    localparam logic signed [CW-1:0] Lo = (OutS != 0) ? -(CW'(1) <<< (OutW - 1)) : CW'(0);
    assign out_o = (q > Hi) ? OutW'(Hi) : ((q < Lo) ? OutW'(Lo) : OutW'(q));
  end else begin : g_wrap
    logic unused_q_hi;  // AC_WRAP drops the bits above the target on purpose
    assign unused_q_hi = ^q[CW-1:OutW];
    assign out_o = q[OutW-1:0];
  end
endmodule

`default_nettype wire
