// tb_recip_h.sv - bench top: tva_fx_recip for (HT, InvHT) of hls/alloc/config.hpp, widths from
// tva_cfg_pkg (a parameterised unit cannot be a Verilator top itself). rst_ni only satisfies the
// bench harness (the unit has no reset). Its rtl_lint_/rtl_yosys_ ctests also cover the unit.
`default_nettype none

module tb_recip_h #(
  parameter int InW  = tva_cfg_pkg::HW,
  parameter int InF  = tva_cfg_pkg::HF,
  parameter int OutW = tva_cfg_pkg::InvHW,
  parameter int OutF = tva_cfg_pkg::InvHF
) (
  input  logic            clk_i,
  input  logic            rst_ni,
  input  logic [InW-1:0]  x_i,
  output logic [OutW-1:0] y_o
);

  logic unused_rst_ni;
  assign unused_rst_ni = rst_ni;

  tva_fx_recip #(
    .InW (InW),
    .InF (InF),
    .OutW(OutW),
    .OutF(OutF)
  ) u_dut (
    .clk_i,
    .x_i,
    .y_o
  );

endmodule

`default_nettype wire
