// tva_eval_t2c.sv - torques_to_coords() of hls/alloc/pso_mpc.hpp for one step (combinational):
// the position written back from the repaired torques, bit for bit:
//   a = PosT(((FR - FL) + (RR - RL)) / 2),  b = PosT(((FL + FR) - (RL + RR)) / 2),
//   c = PosT(((FR - FL) + (RL - RR)) / 2)   (AC_RND, AC_SAT). No multipliers.
`default_nettype none

module tva_eval_t2c (
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] t_i,
  output logic [tva_cfg_pkg::PosW-1:0]                        a_o,
  output logic [tva_cfg_pkg::PosW-1:0]                        b_o,
  output logic [tva_cfg_pkg::PosW-1:0]                        c_o
);
  localparam int TorqueW = tva_cfg_pkg::TorqueW, TorqueF = tva_cfg_pkg::TorqueF;
  localparam int PosW = tva_cfg_pkg::PosW, PosF = tva_cfg_pkg::PosF;
  // two levels of +-: 2 more integer bits; x 1/2 (HalfT, raw 1): HalfF more fraction bits
  localparam int SW = TorqueW + 2, SF = TorqueF + tva_cfg_pkg::HalfF;

  logic signed [SW-1:0] fl, fr, rl, rr, sa, sb, sc;
  assign fl = SW'($signed(t_i[0*TorqueW +: TorqueW]));
  assign fr = SW'($signed(t_i[1*TorqueW +: TorqueW]));
  assign rl = SW'($signed(t_i[2*TorqueW +: TorqueW]));
  assign rr = SW'($signed(t_i[3*TorqueW +: TorqueW]));
  assign sa = (fr - fl) + (rr - rl);
  assign sb = (fl + fr) - (rl + rr);
  assign sc = (fr - fl) + (rl - rr);
  tva_fx_quant #(.InW(SW), .InF(SF), .InS(1'b1), .OutW(PosW), .OutF(PosF), .OutS(1'b1),
                   .Round(1), .Sat(1'b1)) u_q_a (.a_i(sa), .y_o(a_o));
  tva_fx_quant #(.InW(SW), .InF(SF), .InS(1'b1), .OutW(PosW), .OutF(PosF), .OutS(1'b1),
                   .Round(1), .Sat(1'b1)) u_q_b (.a_i(sb), .y_o(b_o));
  tva_fx_quant #(.InW(SW), .InF(SF), .InS(1'b1), .OutW(PosW), .OutF(PosF), .OutS(1'b1),
                   .Round(1), .Sat(1'b1)) u_q_c (.a_i(sc), .y_o(c_o));
endmodule

`default_nettype wire
