// tb_exp_small_arg.sv - bench top: tva_fx_exp_small for (ExpArgT, ExpSmallT) of hls/alloc/config.hpp, widths from
// tva_cfg_pkg (a parameterised unit cannot be a Verilator top itself). rst_ni only satisfies the
// bench harness (the unit has no reset). Its rtl_lint_/rtl_yosys_ ctests also cover the unit.
`default_nettype none

module tb_exp_small_arg #(
  parameter int InW  = tva_cfg_pkg::ExpArgW,
  parameter int InF  = tva_cfg_pkg::ExpArgF,
  parameter int OutW = tva_cfg_pkg::ExpSmallW,
  parameter int OutF = tva_cfg_pkg::ExpSmallF
) (
  input  logic            clk_i,
  input  logic            rst_ni,
  input  logic [InW-1:0]  x_i,
  output logic [OutW-1:0] y_o
);

  logic unused_rst_ni;
  assign unused_rst_ni = rst_ni;
  // the unit's own 2^f core (ExtCore = 0): the shared-core ports are not used
  logic [tva_cfg_pkg::ExpZF-1:0] unused_core_f;
  logic [tva_cfg_pkg::ExpCoreSideW-1:0] unused_core_side;

  tva_fx_exp_small #(
    .InW (InW),
    .InF (InF),
    .OutW(OutW),
    .OutF(OutF)
  ) u_dut (
    .clk_i,
    .x_i,
    .y_o,
    .core_f_o   (unused_core_f),
    .core_side_o(unused_core_side),
    .core_e2_i  ('0),
    .core_side_i('0)
  );

endmodule

`default_nettype wire
