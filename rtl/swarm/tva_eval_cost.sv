// tva_eval_cost.sv - cost() of hls/alloc/pso_mpc.hpp (eqs. (15)-(24), response form of the
// prediction, hls/alloc/config.hpp) as a pipeline of five register stages that takes one horizon
// step of a plan per clock (FxConfig::eval_interval = Horizon clocks per plan), bit for bit.
//
// Use: the steps u_0 .. u_{H-1} of one plan on consecutive clocks, u_j at u_i (wheel i at
// [i*TorqueW +: TorqueW]) with slice_i = j; a step sampled at edge k has its share of the cost
// registered after edge k + 4; cost_o holds the plan's cost after the edge that registers step
// H-1's share (edge k + 4 for step H-1 sampled at edge k) and is don't-care after the others.
// Steps of one plan must come on consecutive clocks (stage 1 reads the previous clock's step);
// plans may follow each other back to back or with idle clocks between them.
//   stage 1  products of step j (two per wheel for x and two for Mz, below); u_j^2 and du_j^2
//            (du_0 = u_0 - t_prev) and their sums over the wheels
//   stage 2  x(k+j+1)_i and Mz(k+j+1), exact, from the carry of the previous step; running sums
//            of u^2 and du^2
//   stage 3  dead zone d = SlipT(x - klim or x + klim); x(k+H) into XTermT; err = ErrT(Mz_ref - Mz)
//   stage 4  err^2, d^2 and their running sums; x(k+H)^2 front and rear (step H-1)
//   stage 5  the weight products and the adder tree into CostT (step H-1)
// Response-form products, balanced over the steps (H = 3): x(k+1) = X_1 + G_0 u_0, x(k+2) = X_2
// + G_1 u_0 + G_0 u_1, x(k+3) = X_3 + G_2 u_0 + G_1 u_1 + G_0 u_2 (G_0 = Gamma). Step j computes
// G_0 u_j and one more product: G_1 u_0 (j = 0), G_2 u_0 (j = 1), G_1 u_1 (j = 2); the second
// product of steps 0 and 1 starts the carry of the next step's sum (X_{j+2} + that product),
// the one of step 2 joins x(k+3) directly. Mz the same with M_m in place of G_m, summed over
// the wheels. So every step takes two products per wheel for x and two for Mz.
// Sums. cost() adds the products one by one into XAccT and MzAccT (AC_SAT at every `+=`); here
// x and Mz are the exact sums, a few bits wider, which gives the same cost for every model and
// plan in the types' ranges: the products have the accumulators' LSB, so an addition can only
// saturate, and once one saturates (|x| at 2^(XAccI-1), |Mz| at 2^(MzAccI-1)) the remaining
// products (|G u|, |M u| <= 2) leave both the C++ value and the exact one beyond the ranges of
// SlipT and XTermT (x -+ klim) and of ErrT (Mz_ref - Mz), whose AC_SAT then gives the same
// value for both. rtl/gen/emit_swarm.cpp checks these bounds at compile time. So the sums are
// exact, in any order, without a clamp between the additions. The sums of squares wrap modulo
// 2^W of their C++ types, as `+=` into those types does (they never reach that range), so their
// order is free too. Datapath registers only (no reset).
//
// Multipliers (Stratix III 18x18 multipliers; the DSP takes the sign per operand), per step:
// G u 8 (18 b unsigned x 18 b signed), M u 8 (18x18 signed), u^2 4: one each. The squares
// through their magnitudes (tva_fx_square): du^2 4 (19 b) and d^2 4 (22 b) one each plus
// shifted adds, err^2 (30 b) three. Per plan (used once every H clocks): x(k+H)^2 4 (29 b) three
// each; the six weights (18 b package constants) by the sums in 18-bit limbs (tva_mul_limbs):
// one per limb, 2 to 4 each.
`default_nettype none

module tva_eval_cost (
  input  logic                                                   clk_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::GammaW-1:0]     gamma_i,
  input  logic [(tva_cfg_pkg::Horizon-1)*tva_cfg_pkg::Wheels*tva_cfg_pkg::GmW-1:0] gm_i,
  input  logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::Wheels*tva_cfg_pkg::MCoefW-1:0]  mc_i,
  input  logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::Wheels*tva_cfg_pkg::XAccW-1:0]   xs_i,
  input  logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::MzAccW-1:0]    mzx_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::KlimW-1:0]      klim_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0]    tprev_i,
  input  logic [tva_cfg_pkg::MzW-1:0]                            mzr_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0]    u_i,      // step slice_i of the plan
  input  logic [tva_cfg_pkg::EvalSliceW-1:0]                     slice_i,
  output logic [tva_cfg_pkg::CostW-1:0]                          cost_o
);
  localparam int H = tva_cfg_pkg::Horizon;
  localparam int Wheels = tva_cfg_pkg::Wheels;
  localparam int TorqueW = tva_cfg_pkg::TorqueW, TorqueF = tva_cfg_pkg::TorqueF;
  localparam int GammaW = tva_cfg_pkg::GammaW, GammaF = tva_cfg_pkg::GammaF;
  localparam int GmW = tva_cfg_pkg::GmW;
  localparam int MCoefW = tva_cfg_pkg::MCoefW, MCoefF = tva_cfg_pkg::MCoefF;
  localparam int XAccW = tva_cfg_pkg::XAccW, XAccF = tva_cfg_pkg::XAccF;
  localparam int XAccI = tva_cfg_pkg::XAccI;
  localparam int MzAccW = tva_cfg_pkg::MzAccW, MzAccF = tva_cfg_pkg::MzAccF;
  localparam int MzAccI = tva_cfg_pkg::MzAccI;
  localparam int KlimW = tva_cfg_pkg::KlimW, KlimF = tva_cfg_pkg::KlimF;
  localparam int KlimI = tva_cfg_pkg::KlimI;
  localparam int SlipW = tva_cfg_pkg::SlipW, SlipF = tva_cfg_pkg::SlipF;
  localparam int MzF = tva_cfg_pkg::MzF, MzI = tva_cfg_pkg::MzI;
  localparam int ErrW = tva_cfg_pkg::ErrW, ErrF = tva_cfg_pkg::ErrF;
  localparam int XTermW = tva_cfg_pkg::XTermW, XTermF = tva_cfg_pkg::XTermF;
  localparam int CostW = tva_cfg_pkg::CostW, CostF = tva_cfg_pkg::CostF;
  localparam int SumU2W = tva_cfg_pkg::SumU2W, SumDu2W = tva_cfg_pkg::SumDu2W;
  localparam int SumSlip2W = tva_cfg_pkg::SumSlip2W, SumErr2W = tva_cfg_pkg::SumErr2W;

  // ---- widths by the ac_fixed result rules (a * b: W1 + W2 bits, F1 + F2 fraction bits, signed
  //      if either is; a +- b: one integer bit more than the wider, max(F1, F2) fraction bits, an
  //      unsigned operand of a signed sum counting one integer bit more). An unsigned factor is
  //      zero-extended by one bit to enter a signed product (the value fits W1 + W2 bits).
  localparam int DuW = TorqueW + 1;                 // u - prev
  localparam int GuW = GammaW + TorqueW;            // G u, fraction bits GammaF + TorqueF
  localparam int MuW = MCoefW + TorqueW;            // M u, fraction bits MCoefF + TorqueF
  // Exact sums of n terms of at most W bits (the sum of n + 1 values needs $clog2(n + 1) more).
  localparam int XSumW = XAccW + $clog2(H + 1), XSumI = XAccI + $clog2(H + 1);      // x, F = XAccF
  localparam int MzSumW = MzAccW + $clog2(H*Wheels + 1);                            // Mz, F = MzAccF
  localparam int MzSumI = MzAccI + $clog2(H*Wheels + 1);
  localparam int DzF = (XAccF > KlimF) ? XAccF : KlimF;                  // x -+ klim
  localparam int DzI = ((XSumI > KlimI + 1) ? XSumI : KlimI + 1) + 1;
  localparam int DzW = DzI + DzF;
  localparam int EF = (MzF > MzAccF) ? MzF : MzAccF;                     // Mz_ref - Mz
  localparam int EI = ((MzI > MzSumI) ? MzI : MzSumI) + 1;
  localparam int EW = EI + EF;
  localparam int TermW = 2 * XTermW + 1, TermF = 2 * XTermF;             // x_a^2 + x_b^2

  // Exact sums: the accumulators have the products' LSB (config.hpp state_frac_bits and
  // mz_frac_bits), so x += G u and Mz += M u never round; G_m shares Gamma's type; the sums of
  // squares have twice their operand's fraction bits.
  if (GuW > XAccW || MuW > MzAccW || GammaF + TorqueF != XAccF || MCoefF + TorqueF != MzAccF
      || GmW != GammaW || tva_cfg_pkg::GmF != GammaF || tva_cfg_pkg::GmS != tva_cfg_pkg::GammaS
      || tva_cfg_pkg::GammaS != 0 || tva_cfg_pkg::MCoefS != 1) begin : g_bad_acc
    $error("tva_eval_cost: x and Mz must be exact sums of G u and M u");
  end
  if (tva_cfg_pkg::SumU2F != 2 * TorqueF || tva_cfg_pkg::SumDu2F != 2 * TorqueF
      || tva_cfg_pkg::SumSlip2F != 2 * SlipF || tva_cfg_pkg::SumErr2F != 2 * ErrF) begin : g_bad_sums
    $error("tva_eval_cost: the sums of squares must be exact");
  end
  if (H != 3 || Wheels != 4) begin : g_bad_shape
    $error("tva_eval_cost: written for a horizon of 3 steps (the product balance of the banner) and the wheels FL FR RL RR");
  end

  // ---- the step tag down the pipeline: tag_q[s] = slice of the step registered at stage s + 1
  localparam int SliceW = tva_cfg_pkg::EvalSliceW;
  logic [SliceW-1:0] tag1_q, tag2_q, tag3_q;
  always_ff @(posedge clk_i) begin
    tag1_q <= slice_i;
    tag2_q <= tag1_q;
    tag3_q <= tag2_q;
  end

  // ================================================================ stage 1
  // The previous clock's step (u_{j-1} of the same plan when slice_i = j > 0).
  logic [Wheels*TorqueW-1:0] uprev_q;
  always_ff @(posedge clk_i) uprev_q <= u_i;

  logic first, second;  // step 0, step 1
  assign first = slice_i == SliceW'(0);
  assign second = slice_i == SliceW'(1);

  // ---- squares of u and du and their sums over the wheels
  logic [SumU2W-1:0] su2_d, su2s_q;
  logic [SumDu2W-1:0] sdu2_d, sdu2s_q;
  logic [Wheels*2*DuW-1:0] dd_all;
  for (genvar i = 0; i < Wheels; i++) begin : g_du
    logic [DuW-1:0] du;
    logic [TorqueW-1:0] u_before;
    assign u_before = first ? tprev_i[i*TorqueW +: TorqueW] : uprev_q[i*TorqueW +: TorqueW];
    assign du = DuW'($signed(u_i[i*TorqueW +: TorqueW])) - DuW'($signed(u_before));
    // du^2 through its magnitude on one 18x18 multiplier (tva_fx_square), exact
    tva_fx_square #(.W(DuW)) u_sq_du (.a_i(du), .y_o(dd_all[i*2*DuW +: 2*DuW]));
  end
  always_comb begin
    su2_d = '0;
    sdu2_d = '0;
    for (int i = 0; i < Wheels; i++) begin
      logic signed [TorqueW-1:0] uk;
      logic signed [2*TorqueW-1:0] uu;
      uk = $signed(u_i[i*TorqueW +: TorqueW]);
      uu = uk * uk;
      su2_d = su2_d + SumU2W'(uu);
      sdu2_d = sdu2_d + SumDu2W'(dd_all[i*2*DuW +: 2*DuW]);
    end
  end

  // ---- products of the response form (banner): pa = G_0 u_j, pb = G_1 u_0 / G_2 u_0 / G_1 u_1;
  //      qa, qb the same with M_m
  logic [Wheels*GuW-1:0] pa_d, pb_d, pa_q, pb_q;
  logic [Wheels*MuW-1:0] qa_d, qb_d, qa_q, qb_q;
  for (genvar i = 0; i < Wheels; i++) begin : g_prod
    logic [GammaW-1:0] g_b;
    logic [MCoefW-1:0] m_b;
    logic signed [TorqueW-1:0] u_a, u_b;
    assign u_a = $signed(u_i[i*TorqueW +: TorqueW]);
    assign u_b = first ? u_a : $signed(uprev_q[i*TorqueW +: TorqueW]);
    assign g_b = second ? gm_i[(1*Wheels + i)*GmW +: GmW] : gm_i[(0*Wheels + i)*GmW +: GmW];
    assign m_b = second ? mc_i[(2*Wheels + i)*MCoefW +: MCoefW] : mc_i[(1*Wheels + i)*MCoefW +: MCoefW];
    assign pa_d[i*GuW +: GuW] = $signed({1'b0, gamma_i[i*GammaW +: GammaW]}) * u_a;
    assign pb_d[i*GuW +: GuW] = $signed({1'b0, g_b}) * u_b;
    assign qa_d[i*MuW +: MuW] = $signed(mc_i[(0*Wheels + i)*MCoefW +: MCoefW]) * u_a;
    assign qb_d[i*MuW +: MuW] = $signed(m_b) * u_b;
  end
  always_ff @(posedge clk_i) begin
    pa_q <= pa_d;
    pb_q <= pb_d;
    qa_q <= qa_d;
    qb_q <= qb_d;
    su2s_q <= su2_d;
    sdu2s_q <= sdu2_d;
  end

  // ================================================================ stage 2: x and Mz, exact
  // x_q: x(k+j+1)_i at [i*XSumW]; mz_q: Mz(k+j+1). The carries hold X_{j+2} + the second
  // products of step j for step j + 1 (steps 0 and 1).
  logic first2, last2;
  assign first2 = tag1_q == SliceW'(0);
  assign last2 = tag1_q == SliceW'(H - 1);
  logic [Wheels*XSumW-1:0] x_d, x_q, xc_d, xc_q;
  logic [MzSumW-1:0] mz_d, mz_q, mzc_d, mzc_q;
  logic [SumU2W-1:0] su2_acc_d, su2_acc_q;
  logic [SumDu2W-1:0] sdu2_acc_d, sdu2_acc_q;
  for (genvar i = 0; i < Wheels; i++) begin : g_x
    always_comb begin
      logic signed [XSumW-1:0] base, nxt;
      base = first2 ? XSumW'($signed(xs_i[(0*Wheels + i)*XAccW +: XAccW]))
                    : $signed(xc_q[i*XSumW +: XSumW]);
      nxt = first2 ? XSumW'($signed(xs_i[(1*Wheels + i)*XAccW +: XAccW]))
                                   : XSumW'($signed(xs_i[(2*Wheels + i)*XAccW +: XAccW]));
      x_d[i*XSumW +: XSumW] = base + XSumW'($signed(pa_q[i*GuW +: GuW]))
                            + (last2 ? XSumW'($signed(pb_q[i*GuW +: GuW])) : '0);
      xc_d[i*XSumW +: XSumW] = nxt + XSumW'($signed(pb_q[i*GuW +: GuW]));
    end
  end
  always_comb begin
    logic signed [MzSumW-1:0] base, nxt, sa, sb;
    base = first2 ? MzSumW'($signed(mzx_i[0*MzAccW +: MzAccW])) : $signed(mzc_q);
    nxt = first2 ? MzSumW'($signed(mzx_i[1*MzAccW +: MzAccW]))
                                 : MzSumW'($signed(mzx_i[2*MzAccW +: MzAccW]));
    sa = '0;
    sb = '0;
    for (int i = 0; i < Wheels; i++) begin
      sa = sa + MzSumW'($signed(qa_q[i*MuW +: MuW]));
      sb = sb + MzSumW'($signed(qb_q[i*MuW +: MuW]));
    end
    mz_d = base + sa + (last2 ? sb : '0);
    mzc_d = nxt + sb;
  end
  assign su2_acc_d = (first2 ? '0 : su2_acc_q) + su2s_q;
  assign sdu2_acc_d = (first2 ? '0 : sdu2_acc_q) + sdu2s_q;
  always_ff @(posedge clk_i) begin
    x_q <= x_d;
    xc_q <= xc_d;
    mz_q <= mz_d;
    mzc_q <= mzc_d;
    su2_acc_q <= su2_acc_d;
    sdu2_acc_q <= sdu2_acc_d;
  end
  // the sums of u^2 and du^2 (complete after step H-1) to stage 5
  logic [SumU2W-1:0] su2_q;
  logic [SumDu2W-1:0] sdu2_q;
  tva_delay #(.W(SumU2W), .N(2)) u_dly_su2 (.clk_i, .d_i(su2_acc_q), .q_o(su2_q));
  tva_delay #(.W(SumDu2W), .N(2)) u_dly_sdu2 (.clk_i, .d_i(sdu2_acc_q), .q_o(sdu2_q));

  // ================================================================ stage 3
  // dz_q: d of wheel i at [i*SlipW]; x3_q: x(k+H) of wheel i as XTermT at [i*XTermW] (step
  // H-1); err_q: ErrT(Mz_ref - Mz(k+j+1))
  logic [Wheels*SlipW-1:0] dz_d, dz_q;
  logic [Wheels*XTermW-1:0] x3_d, x3_q;
  logic [ErrW-1:0] err_d, err_q;
  // dead zone of eq. (18): d = x - klim if that is > 0, x + klim if that is < 0, else 0
  for (genvar i = 0; i < Wheels; i++) begin : g_dz
    logic signed [DzW-1:0] xa, ka, up, lo, sel;
    logic [SlipW-1:0] dq;
    assign xa = DzW'($signed(x_q[i*XSumW +: XSumW])) <<< (DzF - XAccF);
    assign ka = $signed(DzW'(klim_i[i*KlimW +: KlimW])) <<< (DzF - KlimF);
    assign up = xa - ka;
    assign lo = xa + ka;
    assign sel = (lo < 0) ? lo : up;
    tva_fx_quant #(.InW(DzW), .InF(DzF), .InS(1'b1), .OutW(SlipW), .OutF(SlipF), .OutS(1'b1),
                     .Round(1), .Sat(1'b1)) u_q_d (.a_i(sel), .y_o(dq));
    assign dz_d[i*SlipW +: SlipW] = ((lo < 0) || (up > 0)) ? dq : '0;
    tva_fx_quant #(.InW(XSumW), .InF(XAccF), .InS(1'b1), .OutW(XTermW), .OutF(XTermF), .OutS(1'b1),
                     .Round(1), .Sat(1'b1))
      u_q_x3 (.a_i(x_q[i*XSumW +: XSumW]), .y_o(x3_d[i*XTermW +: XTermW]));
  end
  logic signed [EW-1:0] e_full;
  assign e_full = (EW'($signed(mzr_i)) <<< (EF - MzF)) - (EW'($signed(mz_q)) <<< (EF - MzAccF));
  tva_fx_quant #(.InW(EW), .InF(EF), .InS(1'b1), .OutW(ErrW), .OutF(ErrF), .OutS(1'b1),
                   .Round(1), .Sat(1'b1)) u_q_err (.a_i(e_full), .y_o(err_d));
  always_ff @(posedge clk_i) begin
    dz_q <= dz_d;
    x3_q <= x3_d;
    err_q <= err_d;
  end

  // ================================================================ stage 4
  // running sums of err^2 and d^2 (complete after step H-1); x(k+H)^2 front and rear
  logic first4;
  assign first4 = tag3_q == SliceW'(0);
  logic [SumErr2W-1:0] se2_d, se2_q;
  logic [SumSlip2W-1:0] sd2_d, sd2_q;
  // the squares through their magnitudes on 18x18 multipliers (tva_fx_square), exact
  logic [2*ErrW-1:0] ee;
  logic [Wheels*2*SlipW-1:0] d2_all;
  tva_fx_square #(.W(ErrW)) u_sq_e (.a_i(err_q), .y_o(ee));
  for (genvar i = 0; i < Wheels; i++) begin : g_sq
    tva_fx_square #(.W(SlipW)) u_sq_d (.a_i(dz_q[i*SlipW +: SlipW]), .y_o(d2_all[i*2*SlipW +: 2*SlipW]));
  end
  always_comb begin
    se2_d = (first4 ? '0 : se2_q) + SumErr2W'(ee);
    sd2_d = first4 ? '0 : sd2_q;
    for (int i = 0; i < Wheels; i++) sd2_d = sd2_d + SumSlip2W'(d2_all[i*2*SlipW +: 2*SlipW]);
  end
  logic [2*XTermW-1:0] sq_fl, sq_fr, sq_rl, sq_rr;
  logic signed [TermW-1:0] tf_d, tr_d, tf_q, tr_q;
  tva_fx_square #(.W(XTermW)) u_sq_fl (.a_i(x3_q[0*XTermW +: XTermW]), .y_o(sq_fl));
  tva_fx_square #(.W(XTermW)) u_sq_fr (.a_i(x3_q[1*XTermW +: XTermW]), .y_o(sq_fr));
  tva_fx_square #(.W(XTermW)) u_sq_rl (.a_i(x3_q[2*XTermW +: XTermW]), .y_o(sq_rl));
  tva_fx_square #(.W(XTermW)) u_sq_rr (.a_i(x3_q[3*XTermW +: XTermW]), .y_o(sq_rr));
  assign tf_d = TermW'(sq_fl) + TermW'(sq_fr);
  assign tr_d = TermW'(sq_rl) + TermW'(sq_rr);
  always_ff @(posedge clk_i) begin
    se2_q <= se2_d;
    sd2_q <= sd2_d;
    tf_q <= tf_d;
    tr_q <= tr_d;
  end

  // ================================================================ stage 5: weights, tree
  localparam int JtW = tva_cfg_pkg::WTrackW + SumErr2W, JtF = tva_cfg_pkg::WTrackF + tva_cfg_pkg::SumErr2F;
  localparam int JeW = tva_cfg_pkg::WEnergyW + SumU2W, JeF = tva_cfg_pkg::WEnergyF + tva_cfg_pkg::SumU2F;
  localparam int JrW = tva_cfg_pkg::WRateW + SumDu2W, JrF = tva_cfg_pkg::WRateF + tva_cfg_pkg::SumDu2F;
  localparam int JsW = tva_cfg_pkg::WSlipW + SumSlip2W, JsF = tva_cfg_pkg::WSlipF + tva_cfg_pkg::SumSlip2F;
  localparam int JfW = tva_cfg_pkg::WTermFW + 1 + TermW, JfF = tva_cfg_pkg::WTermFF + TermF;
  localparam int JbW = tva_cfg_pkg::WTermRW + 1 + TermW, JbF = tva_cfg_pkg::WTermRF + TermF;
  logic [JtW-1:0] jt_full;
  logic [JeW-1:0] je_full;
  logic [JrW-1:0] jr_full;
  logic [JsW-1:0] js_full;
  logic signed [JfW-1:0] jf_full;
  logic signed [JbW-1:0] jb_full;
  // products by the weights on 18x18 multipliers, the sums split into 18-bit limbs
  // (tva_mul_limbs), exact
  tva_mul_limbs #(.AW(tva_cfg_pkg::WTrackW), .AS(1'b0), .BW(SumErr2W), .BS(1'b0))
    u_w_track (.a_i(tva_cfg_pkg::WTrackRaw), .b_i(se2_q), .y_o(jt_full));
  tva_mul_limbs #(.AW(tva_cfg_pkg::WEnergyW), .AS(1'b0), .BW(SumU2W), .BS(1'b0))
    u_w_energy (.a_i(tva_cfg_pkg::WEnergyRaw), .b_i(su2_q), .y_o(je_full));
  tva_mul_limbs #(.AW(tva_cfg_pkg::WRateW), .AS(1'b0), .BW(SumDu2W), .BS(1'b0))
    u_w_rate (.a_i(tva_cfg_pkg::WRateRaw), .b_i(sdu2_q), .y_o(jr_full));
  tva_mul_limbs #(.AW(tva_cfg_pkg::WSlipW), .AS(1'b0), .BW(SumSlip2W), .BS(1'b0))
    u_w_slip (.a_i(tva_cfg_pkg::WSlipRaw), .b_i(sd2_q), .y_o(js_full));
  logic [JfW-2:0] jf_y;
  logic [JbW-2:0] jb_y;
  tva_mul_limbs #(.AW(tva_cfg_pkg::WTermFW), .AS(1'b0), .BW(TermW), .BS(1'b1))
    u_w_front (.a_i(tva_cfg_pkg::WTermFRaw), .b_i(tf_q), .y_o(jf_y));
  tva_mul_limbs #(.AW(tva_cfg_pkg::WTermRW), .AS(1'b0), .BW(TermW), .BS(1'b1))
    u_w_rear (.a_i(tva_cfg_pkg::WTermRRaw), .b_i(tr_q), .y_o(jb_y));
  assign jf_full = JfW'($signed(jf_y));
  assign jb_full = JbW'($signed(jb_y));

  logic [CostW-1:0] j_track, j_energy, j_rate, j_slip, j_front, j_rear, j_term, j_total;
  tva_fx_quant #(.InW(JtW), .InF(JtF), .InS(1'b0), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_jt (.a_i(jt_full), .y_o(j_track));
  tva_fx_quant #(.InW(JeW), .InF(JeF), .InS(1'b0), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_je (.a_i(je_full), .y_o(j_energy));
  tva_fx_quant #(.InW(JrW), .InF(JrF), .InS(1'b0), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_jr (.a_i(jr_full), .y_o(j_rate));
  tva_fx_quant #(.InW(JsW), .InF(JsF), .InS(1'b0), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_js (.a_i(js_full), .y_o(j_slip));
  tva_fx_quant #(.InW(JfW), .InF(JfF), .InS(1'b1), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_jf (.a_i(jf_full), .y_o(j_front));
  tva_fx_quant #(.InW(JbW), .InF(JbF), .InS(1'b1), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_jb (.a_i(jb_full), .y_o(j_rear));
  // j_term = CostT(CostT(front) + CostT(rear))
  logic [CostW:0] term_sum;
  assign term_sum = (CostW + 1)'(j_front) + (CostW + 1)'(j_rear);
  tva_fx_quant #(.InW(CostW + 1), .InF(CostF), .InS(1'b0), .OutW(CostW), .OutF(CostF),
                   .OutS(1'b0), .Round(0), .Sat(1'b1)) u_q_term (.a_i(term_sum), .y_o(j_term));
  // balanced tree (j_track + j_energy) + (j_rate + (j_slip + j_term)), saturating into CostT
  logic [CostW+2:0] total;
  assign total = ((CostW + 3)'(j_track) + (CostW + 3)'(j_energy))
               + ((CostW + 3)'(j_rate) + ((CostW + 3)'(j_slip) + (CostW + 3)'(j_term)));
  tva_fx_quant #(.InW(CostW + 3), .InF(CostF), .InS(1'b0), .OutW(CostW), .OutF(CostF),
                   .OutS(1'b0), .Round(0), .Sat(1'b1)) u_q_total (.a_i(total), .y_o(j_total));
  always_ff @(posedge clk_i) cost_o <= j_total;
endmodule

`default_nettype wire
