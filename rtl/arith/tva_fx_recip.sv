// tva_fx_recip.sv - pipelined reciprocal y_o = fxm::recip<Out>(x_i) of hls/alloc/fx_math.hpp,
// bit for bit, for an unsigned input (InW, InF) and an unsigned output (OutW, OutF) with AC_RND /
// AC_SAT (x = 0 gives Out's maximum). Used with (SpeedT, InvSpeedT), (YT, InvYT), (HT, InvHT).
//
// Initiation interval 1 (a new x_i every clock), latency tva_cfg_pkg::RecipLatency = 7 in the
// convention of rtl/README.md (x_i sampled at edge k shows at y_o after edge k + 6). No reset:
// datapath only (rtl/README.md reset policy); the first 6 outputs after power-up are undefined.
// Built from tva_fx_recip_core (stages 1-6) and tva_fx_recip_denorm (stage 7); a core can serve
// several input formats (one denormaliser each). Stages (registered at the end of each):
//   1      normalise: p = leading one of x, q = InW-1-p, m = x << q (m in [1, 2), InW-1 frac bits)
//   2      seed ROM (tva_fx_recip_seed_rom) at m's 6 bits below the leading one, y0 in RecipNr
//   3, 4   Newton step 1: my = m y (RecipCorr, AC_RND/AC_SAT), corr = 2 - my (clamped at 0);
//          then y = y corr (RecipNr, AC_RND/AC_SAT)
//   5, 6   Newton step 2 (tva_cfg_pkg::RecipNewtonSteps steps, two stages each)
//   7      denormalise: 1/x = y 2^(F-p) = (y << q) 2^-(NrF + I - 1), rounded (AC_RND) into
//          OutF fraction bits, clamped to OutW bits (AC_SAT); x = 0 -> all ones
// Multipliers per Newton step: InW x 32 (m y) and 32 x 34 (y corr); in 18x18 blocks
// 2 * (ceil(InW/18) * 2 + 2 * 2): 12 for InW = 18 (SpeedT), 16 for InW = 24 / 28 (HT, YT).
`default_nettype none

module tva_fx_recip #(
  parameter int InW  = tva_cfg_pkg::SpeedW,
  parameter int InF  = tva_cfg_pkg::SpeedF,
  parameter int OutW = tva_cfg_pkg::InvSpeedW,
  parameter int OutF = tva_cfg_pkg::InvSpeedF
) (
  input  logic            clk_i,
  input  logic [InW-1:0]  x_i,
  output logic [OutW-1:0] y_o
);
  localparam int NrW = tva_cfg_pkg::RecipNrW;
  localparam int QzW = $clog2(InW) + 1;
  logic [NrW-1:0] y;
  logic [QzW-1:0] qz;
  tva_fx_recip_core #(.InW(InW)) u_core (.clk_i, .x_i, .y_o(y), .qz_o(qz));
  tva_fx_recip_denorm #(.InW(InW), .InF(InF), .OutW(OutW), .OutF(OutF), .CoreQzW(QzW))
    u_denorm (.clk_i, .y_i(y), .qz_i(qz), .y_o);
endmodule

`default_nettype wire
