// tva_fx_exp_small.sv - pipelined y_o = fxm::exp_small<Out>(x_i) = exp(x), |x| < 1, of
// hls/alloc/fx_math.hpp, bit for bit, for a signed input (InW, InF, at most 1 integer bit) and an
// unsigned output (OutW, OutF, AC_RND / AC_SAT, at least 2 integer bits). Used with
// (ExpArgT, ExpSmallT).
//
// Initiation interval 1 (a new x_i every clock), latency tva_cfg_pkg::ExpLatency = 6 in the
// convention of rtl/README.md (x_i sampled at edge k shows at y_o after edge k + 5). No reset:
// datapath only; the first 5 outputs after power-up are undefined.
// Stages (registered at the end of each):
//   1     z = x log2 e into ac_fixed<ExpSmallZI + ExpZF, ExpSmallZI, signed, AC_RND, AC_SAT>:
//         f = its ExpZF fraction bits, m = floor(z) (signed, {-2, -1, 0, 1} for |x| < 1)
//   2..5  2^f (tva_fx_exp2_frac), m delayed alongside
//   6     2^f << m in the shift word (ExpSmallWideI integer bits, Exp2RomF + ExpWideGuard
//         fraction bits; ac_fixed shift: a negative m shifts right), rounded into Out, clamped
// Multipliers (18x18 blocks): x log2 e 20 x 26 (4) + the core's 20: 24 blocks.
`default_nettype none

module tva_fx_exp_small #(
  parameter int InW  = tva_cfg_pkg::ExpArgW,
  parameter int InF  = tva_cfg_pkg::ExpArgF,
  parameter int OutW = tva_cfg_pkg::ExpSmallW,
  parameter int OutF = tva_cfg_pkg::ExpSmallF,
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

  localparam int ZI   = tva_cfg_pkg::ExpSmallZI;
  localparam int ZF   = tva_cfg_pkg::ExpZF;
  localparam int ZW   = ZI + ZF;
  localparam int LeW  = tva_cfg_pkg::Log2eW;
  localparam int LeF  = tva_cfg_pkg::Log2eF;
  localparam logic [LeW-1:0] Log2e = tva_cfg_pkg::Log2eRaw;
  localparam int E2W  = tva_cfg_pkg::Exp2RomW;
  localparam int E2F  = tva_cfg_pkg::Exp2RomF;
  // x log2 e: signed x unsigned, exact in InW + LeW + 1 bits (two's complement) with
  // InF + LeF fraction bits; AC_RND drops DZ.
  localparam int PW   = InW + LeW + 1;
  localparam int DZ   = InF + LeF - ZF;
  // shift word of the C++ (WideT)
  localparam int WF   = E2F + tva_cfg_pkg::ExpWideGuard;
  localparam int WW   = tva_cfg_pkg::ExpSmallWideI + WF;
  localparam int DOut = WF - OutF;
  localparam int RW   = WW - DOut + 1;

  if (tva_cfg_pkg::ExpLatency != 6) begin : g_check_latency
    $error("tva_fx_exp_small: this pipeline has 6 stages; tva_cfg_pkg::ExpLatency differs");
  end
  if (InW - InF > 1 || DZ < 1 || PW < ZW || DOut < 1 || OutW - OutF < 2 || CoreFW != ZF
      || CoreE2W != E2W || CoreSideW < ZI) begin : g_check_widths
    $error("tva_fx_exp_small: word lengths outside the range this pipeline is written for");
  end

  // ---------------------------------------------------------------- stage 1: z = x log2 e
  logic signed [PW-1:0] p;
  logic signed [PW-1:0] zr;   // rounded: floor(p 2^-DZ + 1/2)
  logic [PW-ZW:0]       zr_hi;
  logic [ZW-1:0]        z;    // AC_SAT into ZW bits, signed
  // exact (signed x, unsigned log2 e), on 18x18 multipliers in limbs where a factor fits
  // (tva_fx_mul)
  logic [PW-2:0] p_y;
  tva_fx_mul #(.AW(InW), .AS(1), .BW(LeW), .BS(0)) u_mul (.a_i(x_i), .b_i(Log2e), .p_o(p_y));
  assign p = PW'($signed(p_y));
  assign zr    = (p + $signed(PW'(1) << (DZ - 1))) >>> DZ;
  assign zr_hi = zr[PW-1:ZW-1];
  assign z     = (&zr_hi || ~|zr_hi) ? zr[ZW-1:0]
               : (zr[PW-1] ? {1'b1, {(ZW-1){1'b0}}} : {1'b0, {(ZW-1){1'b1}}});

  logic [ZF-1:0] f1_q;
  logic [ZI-1:0] m1_q;
  always_ff @(posedge clk_i) begin
    f1_q <= z[ZF-1:0];
    m1_q <= z[ZW-1:ZF];
  end

  // ---------------------------------------------------------------- stages 2..5: 2^f
  logic [E2W-1:0] e2;
  logic [ZI-1:0]  m5;
  assign core_f_o = f1_q;
  assign core_side_o = CoreSideW'(m1_q);
  if (ExtCore) begin : g_ext_core
    logic unused_side;
    assign unused_side = ^core_side_i;  // the bits above the unit's side word
    assign e2 = core_e2_i;
    assign m5 = core_side_i[ZI-1:0];
  end else begin : g_own_core
    logic unused_core;
    assign unused_core = ^{core_e2_i, core_side_i};  // inputs of the ExtCore = 1 form only
    tva_fx_exp2_frac #(
      .FW   (ZF),
      .E2W  (E2W),
      .SideW(ZI)
    ) u_exp2 (
      .clk_i,
      .f_i   (f1_q),
      .side_i(m1_q),
      .e2_o  (e2),
      .side_o(m5)
    );
  end

  // ---------------------------------------------------------------- stage 6: shift, round, clamp
  logic [WW-1:0]   wide0;
  logic [WW-1:0]   wide;
  logic [ZI-1:0]   m_neg;
  logic [RW-1:0]   r;
  logic [OutW-1:0] out_d;
  assign wide0 = WW'(e2) << (WF - E2F);
  assign m_neg = ZI'(0) - m5;
  assign wide  = m5[ZI-1] ? (wide0 >> m_neg) : (wide0 << m5);
  assign r     = RW'(({1'b0, wide} + ((WW + 1)'(1) << (DOut - 1))) >> DOut);
  assign out_d = (r > RW'({OutW{1'b1}})) ? '1 : OutW'(r);

  logic [OutW-1:0] out_q;
  always_ff @(posedge clk_i) begin
    out_q <= out_d;
  end
  assign y_o = out_q;

endmodule

`default_nettype wire
