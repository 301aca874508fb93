// tva_fx_recip_denorm.sv - the last stage of the reciprocal tva_fx_recip (fxm::recip of
// hls/alloc/fx_math.hpp) for an input format (InW, InF) and an output format (OutW, OutF):
// 1/x = y 2^(F-p) = (y << q) 2^-(NrF + I - 1), rounded (AC_RND) into OutF fraction bits, clamped
// to OutW bits (AC_SAT); x = 0 -> all ones. y_i and qz_i come from tva_fx_recip_core (of InW or
// more bits, the input left-aligned in it); registered output (latency 1).
`default_nettype none

module tva_fx_recip_denorm #(
  parameter int InW     = tva_cfg_pkg::SpeedW,
  parameter int InF     = tva_cfg_pkg::SpeedF,
  parameter int OutW    = tva_cfg_pkg::InvSpeedW,
  parameter int OutF    = tva_cfg_pkg::InvSpeedF,
  parameter int CoreQzW = $clog2(InW) + 1,       // qz of the core (its InW may be larger)
  parameter int NrW     = tva_cfg_pkg::RecipNrW  // package value; do not override
) (
  input  logic               clk_i,
  input  logic [NrW-1:0]     y_i,
  input  logic [CoreQzW-1:0] qz_i,
  output logic [OutW-1:0]    y_o
);
  localparam int I    = InW - InF;                    // integer bits of x
  localparam int NrF  = tva_cfg_pkg::RecipNrF;
  localparam int QW   = $clog2(InW);
  localparam int QzW  = QW + 1;
  localparam int BigW = NrW + InW - 1;
  localparam int BigF = NrF + I - 1;                  // fraction bits of y << q

  if (CoreQzW < QzW || NrW != tva_cfg_pkg::RecipNrW) begin : g_check_widths
    $error("tva_fx_recip_denorm: the core's q must hold this format's");
  end

  // ---------------------------------------------------------------- stage 3 + 2 Steps: denormalise
  // q < InW fits QW bits; a wider core's q has zeros above them
  logic [QW-1:0]  q_n;
  logic           zero_n;
  logic           unused_qz;
  assign zero_n = qz_i[CoreQzW-1];
  assign q_n = qz_i[QW-1:0];
  assign unused_qz = ^qz_i;

  logic [BigW-1:0] big;
  assign big = BigW'(y_i) << q_n;

  // AC_RND, AC_SAT into Out (the project's narrowing); x = 0 gives Out's maximum
  logic [OutW-1:0] r, out_d;
  tva_fx_quant #(.InW(BigW), .InF(BigF), .InS(1'b0), .OutW(OutW), .OutF(OutF), .OutS(1'b0),
                 .Round(1), .Sat(1'b1)) u_q_out (.a_i(big), .y_o(r));
  assign out_d = zero_n ? '1 : r;

  logic [OutW-1:0] out_q;
  always_ff @(posedge clk_i) begin
    out_q <= out_d;
  end
  assign y_o = out_q;

endmodule

`default_nettype wire
