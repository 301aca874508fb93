// tva_fx_exp_neg.sv - pipelined y_o = fxm::exp_neg<Out>(x_i) = exp(-x) of hls/alloc/fx_math.hpp,
// bit for bit, for an unsigned input (InW, InF) and an unsigned output (OutW, OutF, AC_RND /
// AC_SAT, at least 1 integer bit). Used with (YT, PhiWideT).
//
// Initiation interval 1 (a new x_i every clock), latency tva_cfg_pkg::ExpLatency = 6 in the
// convention of rtl/README.md (x_i sampled at edge k shows at y_o after edge k + 5). No reset:
// datapath only; the first 5 outputs after power-up are undefined.
// Stages (registered at the end of each):
//   1     -z = -(x log2 e) into ac_fixed<ZI + ZF, ZI, signed, AC_RND, AC_SAT>
//         (ZI = max(I, 0) + ExpNegZGuard, ZF = ExpZF): f = its ZF fraction bits, s = -floor(-z)
//   2..5  2^f (tva_fx_exp2_frac), s delayed alongside
//   6     s > OutF + 1: 0; else (2^f >> s) in the shift word (ExpNegWideI integer bits,
//         Exp2RomF + OutF + ExpWideGuard fraction bits: exact), rounded into Out and clamped
// Multipliers (18x18 blocks): x log2 e 28 x 26 (4) + the core's 20: 24 blocks.
`default_nettype none

module tva_fx_exp_neg #(
  parameter int InW  = tva_cfg_pkg::YW,
  parameter int InF  = tva_cfg_pkg::YF,
  parameter int OutW = tva_cfg_pkg::PhiWideW,
  parameter int OutF = tva_cfg_pkg::PhiWideF,
  // ExtCore = 1: 2^f on a core outside the unit (one tva_fx_exp2_frac shared by two units):
  // stage 1 sends f and the side word on core_f_o / core_side_o, and 2^f and the side
  // word come back four clocks later on core_e2_i / core_side_i (the core's latency). ExtCore = 0:
  // the unit's own core; core_* inputs unused (tie them to 0).
  parameter bit ExtCore = 1'b0,
  // the core's word lengths (package values; do not override)
  parameter int CoreFW = tva_cfg_pkg::ExpZF,
  parameter int CoreE2W = tva_cfg_pkg::Exp2RomW,
  parameter int CoreSideW = tva_cfg_pkg::ExpCoreSideW
) (
  input  logic                 clk_i,
  input  logic [InW-1:0]       x_i,
  output logic [OutW-1:0]      y_o,
  output logic [CoreFW-1:0]    core_f_o,
  output logic [CoreSideW-1:0] core_side_o,
  input  logic [CoreE2W-1:0]   core_e2_i,
  input  logic [CoreSideW-1:0] core_side_i
);

  localparam int I    = InW - InF;
  localparam int ZI   = (I > 0 ? I : 0) + tva_cfg_pkg::ExpNegZGuard;  // -z: signed
  localparam int ZF   = tva_cfg_pkg::ExpZF;
  localparam int ZW   = ZI + ZF;
  localparam int LeW  = tva_cfg_pkg::Log2eW;
  localparam int LeF  = tva_cfg_pkg::Log2eF;
  localparam logic [LeW-1:0] Log2e = tva_cfg_pkg::Log2eRaw;
  localparam int E2W  = tva_cfg_pkg::Exp2RomW;
  localparam int E2F  = tva_cfg_pkg::Exp2RomF;
  // x log2 e: exact in InW + LeW bits (unsigned) with InF + LeF fraction bits; AC_RND drops DZ.
  localparam int PW   = InW + LeW;
  localparam int DZ   = InF + LeF - ZF;
  // shift word of the C++ (WideT): WI integer bits, WF fraction bits
  localparam int WF   = E2F + OutF + tva_cfg_pkg::ExpWideGuard;
  localparam int WW   = tva_cfg_pkg::ExpNegWideI + WF;
  localparam int DOut = WF - OutF;                     // AC_RND into Out drops DOut bits
  localparam int RW   = WW - DOut + 1;

  if (tva_cfg_pkg::ExpLatency != 6) begin : g_check_latency
    $error("tva_fx_exp_neg: this pipeline has 6 stages; tva_cfg_pkg::ExpLatency differs");
  end
  if (DZ < 1 || PW < ZW || DOut < 1 || OutW - OutF < 1 || CoreFW != ZF || CoreE2W != E2W
      || CoreSideW < ZI + 1) begin : g_check_widths
    $error("tva_fx_exp_neg: word lengths outside the range this pipeline is written for");
  end

  // ---------------------------------------------------------------- stage 1: -z = -(x log2 e)
  logic [PW-1:0]        p;
  logic signed [PW:0]   np;   // -(x log2 e), exact
  logic signed [PW:0]   nr;   // rounded: floor(np 2^-DZ + 1/2) <= 0
  logic [PW-ZW+1:0]     nr_hi;
  logic [ZW-1:0]        nz;   // AC_SAT into ZW bits, signed
  // exact, unsigned, on 18x18 multipliers in limbs where a factor fits (tva_fx_mul)
  tva_fx_mul #(.AW(InW), .AS(0), .BW(LeW), .BS(0)) u_mul (.a_i(x_i), .b_i(Log2e), .p_o(p));
  assign np    = -$signed({1'b0, p});
  assign nr    = (np + $signed((PW + 1)'(1) << (DZ - 1))) >>> DZ;
  assign nr_hi = nr[PW:ZW-1];
  assign nz    = (&nr_hi || ~|nr_hi) ? nr[ZW-1:0]
               : (nr[PW] ? {1'b1, {(ZW-1){1'b0}}} : {1'b0, {(ZW-1){1'b1}}});

  // m = floor(-z) = nz's integer bits (<= 0); s = -m, as a ZI-bit unsigned pattern.
  logic [ZI-1:0] s_d;
  logic          zero_d;
  assign s_d    = ZI'(0) - nz[ZW-1:ZF];
  assign zero_d = 32'(s_d) > OutF + 1;

  logic [ZF-1:0] f1_q;
  logic [ZI-1:0] s1_q;
  logic          zero1_q;
  always_ff @(posedge clk_i) begin
    f1_q    <= nz[ZF-1:0];
    s1_q    <= s_d;
    zero1_q <= zero_d;
  end

  // ---------------------------------------------------------------- stages 2..5: 2^f
  logic [E2W-1:0] e2;
  logic [ZI-1:0]  s5;
  logic           zero5;
  assign core_f_o = f1_q;
  assign core_side_o = CoreSideW'({zero1_q, s1_q});
  if (ExtCore) begin : g_ext_core
    logic unused_side;
    assign unused_side = ^core_side_i;  // the bits above the unit's side word
    assign e2 = core_e2_i;
    assign {zero5, s5} = core_side_i[ZI:0];
  end else begin : g_own_core
    logic unused_core;
    assign unused_core = ^{core_e2_i, core_side_i};  // inputs of the ExtCore = 1 form only
    tva_fx_exp2_frac #(
      .FW   (ZF),
      .E2W  (E2W),
      .SideW(ZI + 1)
    ) u_exp2 (
      .clk_i,
      .f_i   (f1_q),
      .side_i({zero1_q, s1_q}),
      .e2_o  (e2),
      .side_o({zero5, s5})
    );
  end

  // ---------------------------------------------------------------- stage 6: shift, round, clamp
  logic [WW-1:0]   wide;
  logic [RW-1:0]   r;
  logic [OutW-1:0] out_d;
  assign wide  = (WW'(e2) << (WF - E2F)) >> s5;
  assign r     = RW'(({1'b0, wide} + ((WW + 1)'(1) << (DOut - 1))) >> DOut);
  assign out_d = zero5 ? '0 : ((r > RW'({OutW{1'b1}})) ? '1 : OutW'(r));

  logic [OutW-1:0] out_q;
  always_ff @(posedge clk_i) begin
    out_q <= out_d;
  end
  assign y_o = out_q;

endmodule

`default_nettype wire
