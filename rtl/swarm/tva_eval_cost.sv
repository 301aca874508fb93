// tva_eval_cost.sv - cost() of hls/alloc/pso_mpc.hpp (eqs. (15)-(24), response form of the
// prediction, hls/alloc/config.hpp) as a pipeline of six register stages that takes half a
// horizon step of a plan per clock, one wheel pair (FL FR, then RL RR) of a step per clock
// (FxConfig::eval_interval = 2 Horizon clocks per plan), bit for bit.
//
// Use: the slices s = 0 .. 2H-1 of one plan on consecutive clocks: slice s = 2 j + h is wheel
// pair h of step j, u_j of wheels 2h and 2h+1 at u_i (wheel 2h + w at [w*TorqueW +: TorqueW]),
// with slice_i = s; a clock without a plan carries slice_i = 0. cost_o holds the plan's cost
// after edge k + 5 for slice 2H-1 sampled at edge k and is don't-care otherwise. Slices of one
// plan must come on consecutive clocks (stage 1 reads the pair two clocks back, stage 2 the
// carries); plans may follow each other back to back or with idle clocks between them.
// Slot table (slice s of a plan sampled at edge k; stage n registered at edge k + n - 1):
//   stage 1  the pair's products (two per wheel for x and two for Mz, below); u_j^2, du_j^2
//            (du_0 = u_0 - t_prev) and their sums over the pair
//   stage 2  x(k+j+1) of the pair, exact, from the carry of the pair's previous step; Mz: the
//            pair's share added to the step's partial sum (h = 0 starts it from the carry, h = 1
//            completes Mz(k+j+1)); running sums of u^2 and du^2 (complete at s = 2H-1)
//   stage 3  dead zone d = SlipT(x - klim or x + klim) of the pair; x(k+H) into XTermT; err =
//            ErrT(Mz_ref - Mz) (h = 1)
//   stage 4  d^2 of the pair and its running sum; two shared squarers SqA SqB (30 b):
//              s odd      SqA err^2 (running sum se2)    SqB: s = 2H-1: x(k+H)_RL^2
//              s = 2H-2   SqA x(k+H)_FL^2, SqB x(k+H)_FR^2 (front term tf)
//              s = 2H-1 + 1 (the next clock, any slice but 2H-2): SqB x(k+H)_RR^2 (rear term tr)
//   stage 5  weight lanes: lane A (18 b x 63 b), lane B (18 b x 48 b), each result into CostT
//            and registered; by the slice at stage 5:
//              s = 2H-3   A: w_energy su2   B: w_rate sdu2
//              s = 2H-2   A: w_front tf
//              s = 2H-1   A: w_track se2    B: w_slip sd2;   tr = RL^2 + RR^2 registered
//   stage 6  (slice 2H-1 at stage 6) A: w_rear tr; term = CostT(front + rear) and the adder tree
//            into CostT
// Response-form products, balanced over the steps (H = 3): x(k+1) = X_1 + G_0 u_0, x(k+2) = X_2
// + G_1 u_0 + G_0 u_1, x(k+3) = X_3 + G_2 u_0 + G_1 u_1 + G_0 u_2 (G_0 = Gamma). Step j computes
// G_0 u_j and one more product: G_1 u_0 (j = 0), G_2 u_0 (j = 1), G_1 u_1 (j = 2); the second
// product of steps 0 and 1 starts the carry of the next step's sum (X_{j+2} + that product),
// the one of step 2 joins x(k+3) directly. Mz the same with M_m in place of G_m, summed over
// the wheels. So every slice takes two products per wheel of its pair for x and two for Mz.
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
// Multipliers (Stratix III 18x18 multipliers; the DSP takes the sign per operand), per slice:
// G u 2 x 2 (18 b unsigned x 18 b signed: pa and pb of the pair's two wheels), M u 2 x 2 (18x18
// signed): 8; u^2 2: one each.
// The squares through their magnitudes (tva_fx_square): du^2 2 (19 b) one each plus shifted
// adds; d^2 2 (SlipW = 23 b) 2.5 each (l^2, h l and, in 9x9 mode, h^2 of the 5-bit high limb);
// SqA and SqB (30 b) three each. The weights (18 b package constants) by the sums in 18-bit limbs
// (tva_mul_limbs): lane A four, lane B three. 30 in all.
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
  input  logic [2*tva_cfg_pkg::TorqueW-1:0]                      u_i,      // wheel pair of slice slice_i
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
    $error("tva_eval_cost: written for a horizon of 3 steps (the product balance and slot table of the banner) and the wheel pairs FL FR, RL RR");
  end


  localparam int SliceW = tva_cfg_pkg::EvalSliceW;
  localparam int T = 2 * H;  // slices per plan
  localparam int PW = 2;     // wheels per slice
  if (tva_cfg_pkg::EvalInterval != T) begin : g_bad_interval
    $error("tva_eval_cost: written for two wheel pairs per step (EvalInterval = 2 Horizon)");
  end
  localparam logic [SliceW-1:0] SLast = SliceW'(T - 1);     // slice 2H-1: RL RR of step H-1
  localparam logic [SliceW-1:0] SFront = SliceW'(T - 2);    // slice 2H-2: FL FR of step H-1
  localparam logic [SliceW-1:0] SEarly = SliceW'(T - 3);    // slice 2H-3: RL RR of step H-2

  // ---- the slice tag down the pipeline: tagN_q = slice of the pair registered at stage N
  logic [SliceW-1:0] tag1_q, tag2_q, tag3_q, tag4_q;
  always_ff @(posedge clk_i) begin
    tag1_q <= slice_i;
    tag2_q <= tag1_q;
    tag3_q <= tag2_q;
    tag4_q <= tag3_q;
  end

  // ================================================================ stage 1
  // The same pair two clocks back (u_{j-1} of that pair when slice_i = 2 j + h, j > 0).
  logic [PW*TorqueW-1:0] upr1_q, upr2_q;
  always_ff @(posedge clk_i) begin
    upr1_q <= u_i;
    upr2_q <= upr1_q;
  end

  logic h1;
  logic first, second;  // step 0, step 1
  assign h1 = slice_i[0];
  assign first = slice_i < SliceW'(2);
  assign second = slice_i == SliceW'(2) || slice_i == SliceW'(3);

  // ---- squares of u and du and their sums over the pair
  logic [SumU2W-1:0] su2_d, su2s_q;
  logic [SumDu2W-1:0] sdu2_d, sdu2s_q;
  logic [PW*2*DuW-1:0] dd_all;
  for (genvar w = 0; w < PW; w++) begin : g_du
    logic [DuW-1:0] du;
    logic [TorqueW-1:0] u_before, tp;
    assign tp = h1 ? tprev_i[(2 + w)*TorqueW +: TorqueW] : tprev_i[w*TorqueW +: TorqueW];
    assign u_before = first ? tp : upr2_q[w*TorqueW +: TorqueW];
    assign du = DuW'($signed(u_i[w*TorqueW +: TorqueW])) - DuW'($signed(u_before));
    // du^2 through its magnitude on one 18x18 multiplier (tva_fx_square), exact
    tva_fx_square #(.W(DuW)) u_sq_du (.a_i(du), .y_o(dd_all[w*2*DuW +: 2*DuW]));
  end
  always_comb begin
    su2_d = '0;
    sdu2_d = '0;
    for (int w = 0; w < PW; w++) begin
      logic signed [TorqueW-1:0] uk;
      logic signed [2*TorqueW-1:0] uu;
      uk = $signed(u_i[w*TorqueW +: TorqueW]);
      uu = uk * uk;
      su2_d = su2_d + SumU2W'(uu);
      sdu2_d = sdu2_d + SumDu2W'(dd_all[w*2*DuW +: 2*DuW]);
    end
  end

  // ---- products of the response form (banner): pa = G_0 u_j, pb = G_1 u_0 / G_2 u_0 / G_1 u_1;
  //      qa, qb the same with M_m
  logic [PW*GuW-1:0] pa_d, pb_d, pa_q, pb_q;
  logic [PW*MuW-1:0] qa_d, qb_d, qa_q, qb_q;
  for (genvar w = 0; w < PW; w++) begin : g_prod
    logic [GammaW-1:0] g_a, g_b, g1, g2;
    logic [MCoefW-1:0] m_a, m_b, m1, m2;
    logic signed [TorqueW-1:0] u_a, u_b;
    assign g_a = h1 ? gamma_i[(2 + w)*GammaW +: GammaW] : gamma_i[w*GammaW +: GammaW];
    assign g1 = h1 ? gm_i[(0*Wheels + 2 + w)*GmW +: GmW] : gm_i[(0*Wheels + w)*GmW +: GmW];
    assign g2 = h1 ? gm_i[(1*Wheels + 2 + w)*GmW +: GmW] : gm_i[(1*Wheels + w)*GmW +: GmW];
    assign m_a = h1 ? mc_i[(0*Wheels + 2 + w)*MCoefW +: MCoefW] : mc_i[(0*Wheels + w)*MCoefW +: MCoefW];
    assign m1 = h1 ? mc_i[(1*Wheels + 2 + w)*MCoefW +: MCoefW] : mc_i[(1*Wheels + w)*MCoefW +: MCoefW];
    assign m2 = h1 ? mc_i[(2*Wheels + 2 + w)*MCoefW +: MCoefW] : mc_i[(2*Wheels + w)*MCoefW +: MCoefW];
    assign u_a = $signed(u_i[w*TorqueW +: TorqueW]);
    assign u_b = first ? u_a : $signed(upr2_q[w*TorqueW +: TorqueW]);
    assign g_b = second ? g2 : g1;
    assign m_b = second ? m2 : m1;
    assign pa_d[w*GuW +: GuW] = $signed({1'b0, g_a}) * u_a;
    assign pb_d[w*GuW +: GuW] = $signed({1'b0, g_b}) * u_b;
    assign qa_d[w*MuW +: MuW] = $signed(m_a) * u_a;
    assign qb_d[w*MuW +: MuW] = $signed(m_b) * u_b;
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
  // x_q: x(k+j+1) of the pair's wheel w at [w*XSumW]; xc: X_{j+2} + the pair's second products
  // of step j for step j + 1 (read two clocks later, xcd_q). mz_q: the partial sum of Mz(k+j+1)
  // after FL FR (h = 0), Mz(k+j+1) after RL RR (h = 1); mzc_q the carry the same way.
  logic h2, first2, last2;
  assign h2 = tag1_q[0];
  assign first2 = tag1_q < SliceW'(2);
  assign last2 = tag1_q >= SliceW'(T - 2);
  logic [PW*XSumW-1:0] x_d, x_q, xc_d, xc_q, xcd_q;
  logic [MzSumW-1:0] mz_d, mz_q, mzc_d, mzc_q;
  logic [SumU2W-1:0] su2_acc_d, su2_acc_q;
  logic [SumDu2W-1:0] sdu2_acc_d, sdu2_acc_q;
  for (genvar w = 0; w < PW; w++) begin : g_x
    logic [XAccW-1:0] x1, x2, x3;
    assign x1 = h2 ? xs_i[(0*Wheels + 2 + w)*XAccW +: XAccW] : xs_i[(0*Wheels + w)*XAccW +: XAccW];
    assign x2 = h2 ? xs_i[(1*Wheels + 2 + w)*XAccW +: XAccW] : xs_i[(1*Wheels + w)*XAccW +: XAccW];
    assign x3 = h2 ? xs_i[(2*Wheels + 2 + w)*XAccW +: XAccW] : xs_i[(2*Wheels + w)*XAccW +: XAccW];
    always_comb begin
      logic signed [XSumW-1:0] base, nxt;
      base = first2 ? XSumW'($signed(x1)) : $signed(xcd_q[w*XSumW +: XSumW]);
      nxt = first2 ? XSumW'($signed(x2)) : XSumW'($signed(x3));
      x_d[w*XSumW +: XSumW] = base + XSumW'($signed(pa_q[w*GuW +: GuW]))
                            + (last2 ? XSumW'($signed(pb_q[w*GuW +: GuW])) : '0);
      xc_d[w*XSumW +: XSumW] = nxt + XSumW'($signed(pb_q[w*GuW +: GuW]));
    end
  end
  always_comb begin
    logic signed [MzSumW-1:0] base, nxt, sa, sb;
    if (h2) begin
      base = $signed(mz_q);
      nxt = $signed(mzc_q);
    end else begin
      base = first2 ? MzSumW'($signed(mzx_i[0*MzAccW +: MzAccW])) : $signed(mzc_q);
      nxt = first2 ? MzSumW'($signed(mzx_i[1*MzAccW +: MzAccW])) : MzSumW'($signed(mzx_i[2*MzAccW +: MzAccW]));
    end
    sa = '0;
    sb = '0;
    for (int w = 0; w < PW; w++) begin
      sa = sa + MzSumW'($signed(qa_q[w*MuW +: MuW]));
      sb = sb + MzSumW'($signed(qb_q[w*MuW +: MuW]));
    end
    mz_d = base + sa + (last2 ? sb : '0);
    mzc_d = nxt + sb;
  end
  assign su2_acc_d = (tag1_q == '0 ? '0 : su2_acc_q) + su2s_q;
  assign sdu2_acc_d = (tag1_q == '0 ? '0 : sdu2_acc_q) + sdu2s_q;
  always_ff @(posedge clk_i) begin
    x_q <= x_d;
    xc_q <= xc_d;
    xcd_q <= xc_q;
    mz_q <= mz_d;
    mzc_q <= mzc_d;
    su2_acc_q <= su2_acc_d;
    sdu2_acc_q <= sdu2_acc_d;
  end

  // ================================================================ stage 3
  // dz_q: d of the pair's wheel w at [w*SlipW]; x3_q: x(k+H) of wheel w as XTermT (step H-1);
  // err_q: ErrT(Mz_ref - Mz(k+j+1)) (h = 1)
  logic h3;
  assign h3 = tag2_q[0];
  logic [PW*SlipW-1:0] dz_d, dz_q;
  logic [PW*XTermW-1:0] x3_d, x3_q;
  logic [ErrW-1:0] err_d, err_q;
  // dead zone of eq. (18): d = x - klim if that is > 0, x + klim if that is < 0, else 0
  for (genvar w = 0; w < PW; w++) begin : g_dz
    logic signed [DzW-1:0] xa, ka, up, lo, sel;
    logic [SlipW-1:0] dq;
    logic [KlimW-1:0] kl;
    assign kl = h3 ? klim_i[(2 + w)*KlimW +: KlimW] : klim_i[w*KlimW +: KlimW];
    assign xa = DzW'($signed(x_q[w*XSumW +: XSumW])) <<< (DzF - XAccF);
    assign ka = $signed(DzW'(kl)) <<< (DzF - KlimF);
    assign up = xa - ka;
    assign lo = xa + ka;
    assign sel = (lo < 0) ? lo : up;
    tva_fx_quant #(.InW(DzW), .InF(DzF), .InS(1'b1), .OutW(SlipW), .OutF(SlipF), .OutS(1'b1),
                     .Round(1), .Sat(1'b1)) u_q_d (.a_i(sel), .y_o(dq));
    assign dz_d[w*SlipW +: SlipW] = ((lo < 0) || (up > 0)) ? dq : '0;
    tva_fx_quant #(.InW(XSumW), .InF(XAccF), .InS(1'b1), .OutW(XTermW), .OutF(XTermF), .OutS(1'b1),
                     .Round(1), .Sat(1'b1))
      u_q_x3 (.a_i(x_q[w*XSumW +: XSumW]), .y_o(x3_d[w*XTermW +: XTermW]));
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
  // running sums of d^2 (every slice) and err^2 (odd slices), complete after slice 2H-1; the
  // terminal squares on the shared squarers (slot table in the banner)
  logic [SumErr2W-1:0] se2_d, se2_q;
  logic [SumSlip2W-1:0] sd2_d, sd2_q;
  logic [PW*2*SlipW-1:0] d2_all;
  for (genvar w = 0; w < PW; w++) begin : g_sq
    tva_fx_square #(.W(SlipW)) u_sq_d (.a_i(dz_q[w*SlipW +: SlipW]), .y_o(d2_all[w*2*SlipW +: 2*SlipW]));
  end
  localparam int SqW = (ErrW > XTermW) ? ErrW : XTermW;  // SqA: err and x(k+H); SqB: x(k+H)
  logic [SqW-1:0] sqa_in;
  logic [XTermW-1:0] sqb_in;
  logic [2*SqW-1:0] sqa;
  logic [2*XTermW-1:0] sqb;
  logic [XTermW-1:0] x3rr_q;  // x(k+H)_RR, for SqB one clock after slice 2H-1
  always_ff @(posedge clk_i) x3rr_q <= x3_q[1*XTermW +: XTermW];
  always_comb begin
    if (tag3_q[0]) begin
      sqa_in = SqW'($signed(err_q));
      sqb_in = x3_q[0*XTermW +: XTermW];                      // RL (slice 2H-1)
    end else if (tag3_q == SFront) begin
      sqa_in = SqW'($signed(x3_q[0*XTermW +: XTermW]));      // FL
      sqb_in = x3_q[1*XTermW +: XTermW];                      // FR
    end else begin
      sqa_in = SqW'($signed(err_q));                          // unused
      sqb_in = x3rr_q;                                        // RR
    end
  end
  tva_fx_square #(.W(SqW)) u_sq_a (.a_i(sqa_in), .y_o(sqa));
  tva_fx_square #(.W(XTermW)) u_sq_b (.a_i(sqb_in), .y_o(sqb));
  always_comb begin
    se2_d = tag3_q[0] ? ((tag3_q == SliceW'(1) ? '0 : se2_q) + SumErr2W'(sqa)) : se2_q;
    sd2_d = (tag3_q == '0) ? '0 : sd2_q;
    for (int w = 0; w < PW; w++) sd2_d = sd2_d + SumSlip2W'(d2_all[w*2*SlipW +: 2*SlipW]);
  end
  // tf: FL^2 + FR^2 (slice 2H-2); rl2: RL^2 (slice 2H-1); tr = rl2 + RR^2 at stage 5
  logic signed [TermW-1:0] tf_q, rl2_q, tr_d, tr_q;
  always_ff @(posedge clk_i) begin
    se2_q <= se2_d;
    sd2_q <= sd2_d;
    if (tag3_q == SFront) tf_q <= TermW'(sqa) + TermW'(sqb);
    if (tag3_q == SLast) rl2_q <= TermW'(sqb);
  end

  // ================================================================ stage 5: weight lanes
  localparam int JtW = tva_cfg_pkg::WTrackW + SumErr2W, JtF = tva_cfg_pkg::WTrackF + tva_cfg_pkg::SumErr2F;
  localparam int JeW = tva_cfg_pkg::WEnergyW + SumU2W, JeF = tva_cfg_pkg::WEnergyF + tva_cfg_pkg::SumU2F;
  localparam int JrW = tva_cfg_pkg::WRateW + SumDu2W, JrF = tva_cfg_pkg::WRateF + tva_cfg_pkg::SumDu2F;
  localparam int JsW = tva_cfg_pkg::WSlipW + SumSlip2W, JsF = tva_cfg_pkg::WSlipF + tva_cfg_pkg::SumSlip2F;
  localparam int JfW = tva_cfg_pkg::WTermFW + 1 + TermW, JfF = tva_cfg_pkg::WTermFF + TermF;
  localparam int JbW = tva_cfg_pkg::WTermRW + 1 + TermW, JbF = tva_cfg_pkg::WTermRF + TermF;
  // lane A: 18 b constants by se2, su2 or a term (all unsigned values: the terms are sums of
  // squares); lane B: by sdu2 or sd2
  localparam int WW = tva_cfg_pkg::LimbW;
  localparam int AbW0 = (SumErr2W > SumU2W) ? SumErr2W : SumU2W;
  localparam int AbW = (AbW0 > TermW) ? AbW0 : TermW;
  localparam int BbW = (SumSlip2W > SumDu2W) ? SumSlip2W : SumDu2W;
  if (tva_cfg_pkg::WTrackW > WW || tva_cfg_pkg::WEnergyW > WW || tva_cfg_pkg::WRateW > WW
      || tva_cfg_pkg::WSlipW > WW || tva_cfg_pkg::WTermFW > WW || tva_cfg_pkg::WTermRW > WW
      || JfW > WW + AbW || JbW > WW + AbW) begin : g_bad_weights
    $error("tva_eval_cost: the weights must fit one limb (LimbW bits), their products lane A");
  end
  logic [WW-1:0] la_k, lb_k;
  logic [AbW-1:0] la_b;
  logic [BbW-1:0] lb_b;
  logic [WW+AbW-1:0] la_y;
  logic [WW+BbW-1:0] lb_y;
  logic early5, front5, last5;
  assign early5 = tag4_q == SEarly;
  assign front5 = tag4_q == SFront;
  assign last5 = tag4_q == SLast;
  logic [SumU2W-1:0] su2_q;     // su2, sdu2 complete (slice 2H-1 at stage 2) at slice 2H-3 at stage 5
  logic [SumDu2W-1:0] sdu2_q;
  assign su2_q = su2_acc_q;
  assign sdu2_q = sdu2_acc_q;
  always_comb begin
    if (early5) begin
      la_k = WW'(tva_cfg_pkg::WEnergyRaw);
      la_b = AbW'(su2_q);
      lb_k = WW'(tva_cfg_pkg::WRateRaw);
      lb_b = BbW'(sdu2_q);
    end else if (front5) begin
      la_k = WW'(tva_cfg_pkg::WTermFRaw);
      la_b = AbW'(tf_q);
      lb_k = WW'(tva_cfg_pkg::WSlipRaw);
      lb_b = BbW'(sd2_q);
    end else if (last5) begin
      la_k = WW'(tva_cfg_pkg::WTrackRaw);
      la_b = AbW'(se2_q);
      lb_k = WW'(tva_cfg_pkg::WSlipRaw);
      lb_b = BbW'(sd2_q);
    end else begin  // slice 2H-1 at stage 6: the rear term
      la_k = WW'(tva_cfg_pkg::WTermRRaw);
      la_b = AbW'(tr_q);
      lb_k = WW'(tva_cfg_pkg::WSlipRaw);
      lb_b = BbW'(sd2_q);
    end
  end
  tva_mul_limbs #(.AW(WW), .AS(1'b0), .BW(AbW), .BS(1'b0)) u_lane_a (.a_i(la_k), .b_i(la_b), .y_o(la_y));
  tva_mul_limbs #(.AW(WW), .AS(1'b0), .BW(BbW), .BS(1'b0)) u_lane_b (.a_i(lb_k), .b_i(lb_b), .y_o(lb_y));
  assign tr_d = rl2_q + TermW'(sqb);  // at slice 2H-1 at stage 5, SqB holds RR^2

  logic [JtW-1:0] jt_full;
  logic [JeW-1:0] je_full;
  logic [JrW-1:0] jr_full;
  logic [JsW-1:0] js_full;
  logic signed [JfW-1:0] jf_full;
  logic signed [JbW-1:0] jb_full;
  assign jt_full = la_y[JtW-1:0];
  assign je_full = la_y[JeW-1:0];
  assign jf_full = la_y[JfW-1:0];  // the product of a term is >= 0 and below 2^(JfW-1)
  assign jb_full = la_y[JbW-1:0];
  assign jr_full = lb_y[JrW-1:0];
  assign js_full = lb_y[JsW-1:0];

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
  logic [CostW-1:0] je_q, jr_q, jf_q, jt_q, js_q;
  always_ff @(posedge clk_i) begin
    if (early5) begin
      je_q <= j_energy;
      jr_q <= j_rate;
    end
    if (front5) jf_q <= j_front;
    if (last5) begin
      jt_q <= j_track;
      js_q <= j_slip;
      tr_q <= tr_d;
    end
  end

  // ================================================================ stage 6: rear, tree
  // j_term = CostT(CostT(front) + CostT(rear))
  logic [CostW:0] term_sum;
  assign term_sum = (CostW + 1)'(jf_q) + (CostW + 1)'(j_rear);
  tva_fx_quant #(.InW(CostW + 1), .InF(CostF), .InS(1'b0), .OutW(CostW), .OutF(CostF),
                   .OutS(1'b0), .Round(0), .Sat(1'b1)) u_q_term (.a_i(term_sum), .y_o(j_term));
  // balanced tree (j_track + j_energy) + (j_rate + (j_slip + j_term)), saturating into CostT
  logic [CostW+2:0] total;
  assign total = ((CostW + 3)'(jt_q) + (CostW + 3)'(je_q))
               + ((CostW + 3)'(jr_q) + ((CostW + 3)'(js_q) + (CostW + 3)'(j_term)));
  tva_fx_quant #(.InW(CostW + 3), .InF(CostF), .InS(1'b0), .OutW(CostW), .OutF(CostF),
                   .OutS(1'b0), .Round(0), .Sat(1'b1)) u_q_total (.a_i(total), .y_o(j_total));
  always_ff @(posedge clk_i) cost_o <= j_total;
endmodule

`default_nettype wire
