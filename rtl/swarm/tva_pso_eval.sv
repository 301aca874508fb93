// tva_pso_eval.sv - pipelined particle evaluator (placeholder while the pipeline is written).
`default_nettype none

module tva_pso_eval (
  input  logic clk_i,
  input  logic rst_ni,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::PhiW-1:0]    phi_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::GammaW-1:0]  gamma_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::GainW-1:0]   gain_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::KlimW-1:0]   klim_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::SlipW-1:0]   x0_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] tprev_i,
  input  logic [tva_cfg_pkg::TotalW-1:0]                      ttc_i,
  input  logic [tva_cfg_pkg::MzW-1:0]                         mzr_i,
  input  logic                                                in_valid_i,
  input  logic [1:0]                                          in_mode_i,
  input  logic [$clog2(tva_cfg_pkg::Particles)-1:0]           in_idx_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      x_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      xb_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      xg_i,
  input  logic [tva_cfg_pkg::Dims*tva_cfg_pkg::VelW-1:0]      v_i,
  input  logic [tva_cfg_pkg::Dims*32-1:0]                     words_i,
  output logic                                                out_valid_o,
  output logic [$clog2(tva_cfg_pkg::Particles)-1:0]           out_idx_o,
  output logic [tva_cfg_pkg::Dims*tva_cfg_pkg::PosW-1:0]      x_o,
  output logic [tva_cfg_pkg::Dims*tva_cfg_pkg::VelW-1:0]      v_o,
  output logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] u_o,
  output logic [tva_cfg_pkg::CostW-1:0]                       cost_o
);
  assign out_valid_o = 1'b0;
  assign out_idx_o = '0;
  assign x_o = '0;
  assign v_o = '0;
  assign u_o = '0;
  assign cost_o = '0;
endmodule

`default_nettype wire
