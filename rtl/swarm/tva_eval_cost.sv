// tva_eval_cost.sv - cost() of hls/alloc/pso_mpc.hpp (eqs. (15)-(24)) as a pipeline of
// Horizon + 2 register stages, one plan per clock, bit for bit.
//
// With H = Horizon and the plan u_0 .. u_{H-1} at u_i (u(j, i) at [(j*Wheels + i)*TorqueW +:
// TorqueW]; sampled at edge k, cost_o valid after edge k + H + 1):
//   stage 1      u^2 and du^2 of every step and wheel, their sums;  x_1 = Phi x_0 + Gamma u_0
//   stage s      x_s = SlipT(Phi x_{s-1} + Gamma u_{s-1})                         (s = 2 .. H)
//   stage s + 1  Mz_s = sum_i g_i x_s,i;  err_s = MzT(Mz_ref - Mz_s);  dead zone d_s   (s = 1 .. H)
//   stage s + 2  err_s^2, sum_i d_s,i^2 into the running sums                      (s = 1 .. H)
//   stage H + 1  terminal x_H^2 (front, rear)
//   stage H + 2  err_H^2, d_H^2, the weight products and the adder tree into CostT
// The sums of squares wrap modulo 2^W of their C++ types, as `+=` into those types does (they
// never reach that range), so their order is free. Datapath registers only (no reset).
//
// Multipliers per plan. In one 18x18 block each: u^2 12 (18 b x 18 b), Gamma u 12 (18 b unsigned
// x 18 b signed). Wider (36x36 mode or two blocks): du^2 12 (19x19), Phi x 12 (18 b unsigned x
// 21 b), g x 12 (18x21), d^2 12 (21x21), x_H^2 4 (21x21), err^2 3 (28x28). The six weights are
// products by package constants (18 b x 40..60 b: shift-add or several blocks).
`default_nettype none

module tva_eval_cost (
  input  logic                                                   clk_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::PhiW-1:0]       phi_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::GammaW-1:0]     gamma_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::GainW-1:0]      gain_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::KlimW-1:0]      klim_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::SlipW-1:0]      x0_i,
  input  logic [tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0]    tprev_i,
  input  logic [tva_cfg_pkg::MzW-1:0]                            mzr_i,
  input  logic [tva_cfg_pkg::Horizon*tva_cfg_pkg::Wheels*tva_cfg_pkg::TorqueW-1:0] u_i,
  output logic [tva_cfg_pkg::CostW-1:0]                          cost_o
);
  localparam int H = tva_cfg_pkg::Horizon;
  localparam int Wheels = tva_cfg_pkg::Wheels;
  localparam int TorqueW = tva_cfg_pkg::TorqueW, TorqueF = tva_cfg_pkg::TorqueF;
  localparam int PhiW = tva_cfg_pkg::PhiW, PhiF = tva_cfg_pkg::PhiF;
  localparam int GammaW = tva_cfg_pkg::GammaW, GammaF = tva_cfg_pkg::GammaF;
  localparam int GainW = tva_cfg_pkg::GainW, GainF = tva_cfg_pkg::GainF;
  localparam int KlimW = tva_cfg_pkg::KlimW, KlimF = tva_cfg_pkg::KlimF;
  localparam int SlipW = tva_cfg_pkg::SlipW, SlipF = tva_cfg_pkg::SlipF;
  localparam int MzW = tva_cfg_pkg::MzW, MzF = tva_cfg_pkg::MzF;
  localparam int MzSumW = tva_cfg_pkg::MzSumW, MzSumF = tva_cfg_pkg::MzSumF;
  localparam int CostW = tva_cfg_pkg::CostW, CostF = tva_cfg_pkg::CostF;
  localparam int SumU2W = tva_cfg_pkg::SumU2W, SumDu2W = tva_cfg_pkg::SumDu2W;
  localparam int SumSlip2W = tva_cfg_pkg::SumSlip2W, SumErr2W = tva_cfg_pkg::SumErr2W;
  localparam int UW = Wheels * TorqueW;  // one step of the plan
  localparam int XW = Wheels * SlipW;    // one slip state vector

  // The sums are exact (fraction bits = twice the operand's), which makes them order-free.
  if (tva_cfg_pkg::SumU2F != 2 * TorqueF || tva_cfg_pkg::SumDu2F != 2 * TorqueF
      || tva_cfg_pkg::SumSlip2F != 2 * SlipF || tva_cfg_pkg::SumErr2F != 2 * MzF
      || MzSumF != GainF + SlipF) begin : g_bad_sums
    $error("tva_eval_cost: the sums of squares and sum g x must be exact");
  end
  if (H < 2) begin : g_bad_h
    $error("tva_eval_cost: written for a horizon of at least 2 steps");
  end

  // ---- widths by the ac_fixed result rules (a * b: W1 + W2 bits, F1 + F2 fraction bits;
  //      a +- b: one integer bit more than the wider). An unsigned factor is zero-extended by one
  //      bit to enter a signed product.
  localparam int DuW = TorqueW + 1;                                      // u - prev
  localparam int PxW = PhiW + 1 + SlipW, PxF = PhiF + SlipF;             // Phi x
  localparam int GuW = GammaW + 1 + TorqueW, GuF = GammaF + TorqueF;     // Gamma u
  localparam int XsF = (PxF > GuF) ? PxF : GuF;
  localparam int XsI = ((PxW - PxF > GuW - GuF) ? PxW - PxF : GuW - GuF) + 1;
  localparam int XsW = XsI + XsF;                                        // Phi x + Gamma u
  localparam int GxW = GainW + SlipW;                                    // g x
  localparam int EF = (MzF > MzSumF) ? MzF : MzSumF;                     // Mz_ref - Mz
  localparam int EI = ((MzW - MzF > MzSumW - MzSumF) ? MzW - MzF : MzSumW - MzSumF) + 1;
  localparam int EW = EI + EF;
  localparam int DzF = (SlipF > KlimF) ? SlipF : KlimF;                  // x -+ klim
  localparam int DzI = ((SlipW - SlipF > KlimW - KlimF + 1) ? SlipW - SlipF : KlimW - KlimF + 1) + 1;
  localparam int DzW = DzI + DzF;
  localparam int TermW = 2 * SlipW + 1, TermF = 2 * SlipF;               // x_a^2 + x_b^2

  // ================================================================ stage 1: squares of u, du
  logic [SumU2W-1:0] su2_d;
  logic [SumDu2W-1:0] sdu2_d;
  always_comb begin
    su2_d = '0;
    sdu2_d = '0;
    for (int j = 0; j < H; j++) begin
      for (int i = 0; i < Wheels; i++) begin
        logic signed [TorqueW-1:0] uk, pv;
        logic signed [DuW-1:0] du;
        uk = $signed(u_i[(j*Wheels + i)*TorqueW +: TorqueW]);
        pv = (j == 0) ? $signed(tprev_i[i*TorqueW +: TorqueW])
                      : $signed(u_i[((j-1)*Wheels + i)*TorqueW +: TorqueW]);
        du = DuW'(uk) - DuW'(pv);
        su2_d = su2_d + SumU2W'(uk * uk);
        sdu2_d = sdu2_d + SumDu2W'(du * du);
      end
    end
  end
  // carried to stage H + 2 (registered at stages 1 .. H + 1)
  logic [SumU2W-1:0] su2_q;
  logic [SumDu2W-1:0] sdu2_q;
  tva_eval_delay #(.W(SumU2W), .N(H + 1)) u_dly_su2 (.clk_i, .d_i(su2_d), .q_o(su2_q));
  tva_eval_delay #(.W(SumDu2W), .N(H + 1)) u_dly_sdu2 (.clk_i, .d_i(sdu2_d), .q_o(sdu2_q));

  // ================================================================ slip states x_1 .. x_H
  // x_q[(s-1)*XW +: XW] = x_s, registered at stage s; u_s reaches stage s + 1 through s registers.
  logic [H*XW-1:0] x_q;
  for (genvar s = 1; s <= H; s++) begin : g_step
    logic [XW-1:0] x_prev, x_d;
    logic [UW-1:0] u_s;  // u_{s-1} in stage s
    if (s == 1) begin : g_first
      assign x_prev = x0_i;
      assign u_s = u_i[0 +: UW];
    end else begin : g_later
      assign x_prev = x_q[(s-2)*XW +: XW];
      tva_eval_delay #(.W(UW), .N(s - 1)) u_dly_u (.clk_i, .d_i(u_i[(s-1)*UW +: UW]), .q_o(u_s));
    end
    for (genvar i = 0; i < Wheels; i++) begin : g_wheel
      logic signed [PxW-1:0] px;
      logic signed [GuW-1:0] gu;
      logic signed [XsW-1:0] xs;
      assign px = $signed({1'b0, phi_i[i*PhiW +: PhiW]}) * $signed(x_prev[i*SlipW +: SlipW]);
      assign gu = $signed({1'b0, gamma_i[i*GammaW +: GammaW]}) * $signed(u_s[i*TorqueW +: TorqueW]);
      assign xs = (XsW'(px) <<< (XsF - PxF)) + (XsW'(gu) <<< (XsF - GuF));
      tva_eval_quant #(.InW(XsW), .InF(XsF), .InS(1'b1), .OutW(SlipW), .OutF(SlipF), .OutS(1'b1),
                       .Round(1), .Sat(1'b1)) u_q_x (.a_i(xs), .y_o(x_d[i*SlipW +: SlipW]));
    end
    always_ff @(posedge clk_i) x_q[(s-1)*XW +: XW] <= x_d;
  end

  // ================================================================ Mz, err and dead zone of x_s
  // computed in stage s + 1 from x_s; err_q / dz_q slot s-1 registered at stage s + 1
  logic [H*MzW-1:0] err_q;
  logic [H*XW-1:0] dz_q;
  for (genvar s = 1; s <= H; s++) begin : g_track
    logic [XW-1:0] xs;
    logic signed [MzSumW-1:0] mz;
    logic signed [EW-1:0] e_full;
    logic [MzW-1:0] err_d;
    logic [XW-1:0] dz_d;
    assign xs = x_q[(s-1)*XW +: XW];
    always_comb begin
      mz = '0;
      for (int i = 0; i < Wheels; i++) begin
        logic signed [GxW-1:0] gx;
        gx = $signed(gain_i[i*GainW +: GainW]) * $signed(xs[i*SlipW +: SlipW]);
        mz = mz + MzSumW'(gx);
      end
    end
    assign e_full = (EW'($signed(mzr_i)) <<< (EF - MzF)) - (EW'(mz) <<< (EF - MzSumF));
    tva_eval_quant #(.InW(EW), .InF(EF), .InS(1'b1), .OutW(MzW), .OutF(MzF), .OutS(1'b1),
                     .Round(1), .Sat(1'b1)) u_q_err (.a_i(e_full), .y_o(err_d));
    for (genvar i = 0; i < Wheels; i++) begin : g_dz
      logic signed [DzW-1:0] xa, ka, up, lo, sel;
      logic [SlipW-1:0] dq;
      assign xa = DzW'($signed(xs[i*SlipW +: SlipW])) <<< (DzF - SlipF);
      assign ka = $signed(DzW'(klim_i[i*KlimW +: KlimW])) <<< (DzF - KlimF);
      assign up = xa - ka;
      assign lo = xa + ka;
      assign sel = (lo < 0) ? lo : up;
      tva_eval_quant #(.InW(DzW), .InF(DzF), .InS(1'b1), .OutW(SlipW), .OutF(SlipF), .OutS(1'b1),
                       .Round(1), .Sat(1'b1)) u_q_d (.a_i(sel), .y_o(dq));
      assign dz_d[i*SlipW +: SlipW] = ((lo < 0) || (up > 0)) ? dq : '0;
    end
    always_ff @(posedge clk_i) begin
      err_q[(s-1)*MzW +: MzW] <= err_d;
      dz_q[(s-1)*XW +: XW] <= dz_d;
    end
  end

  // ================================================================ squares of err_s and d_s
  logic [H*SumErr2W-1:0] e2;   // err_s^2 in stage s + 2
  logic [H*SumSlip2W-1:0] d2;  // sum_i d_s,i^2 in stage s + 2
  for (genvar s = 1; s <= H; s++) begin : g_sq
    logic signed [MzW-1:0] e;
    assign e = $signed(err_q[(s-1)*MzW +: MzW]);
    assign e2[(s-1)*SumErr2W +: SumErr2W] = SumErr2W'(e * e);
    always_comb begin
      d2[(s-1)*SumSlip2W +: SumSlip2W] = '0;
      for (int i = 0; i < Wheels; i++) begin
        logic signed [SlipW-1:0] d;
        d = $signed(dz_q[(s-1)*XW + i*SlipW +: SlipW]);
        d2[(s-1)*SumSlip2W +: SumSlip2W] = d2[(s-1)*SumSlip2W +: SumSlip2W] + SumSlip2W'(d * d);
      end
    end
  end
  // running sums: acc slot k-3 = sum over s <= k - 2, registered at stage k (k = 3 .. H + 1)
  logic [(H-1)*SumErr2W-1:0] se2_acc_q;
  logic [(H-1)*SumSlip2W-1:0] sd2_acc_q;
  for (genvar k = 3; k <= H + 1; k++) begin : g_acc
    if (k == 3) begin : g_first
      always_ff @(posedge clk_i) begin
        se2_acc_q[0 +: SumErr2W] <= e2[0 +: SumErr2W];
        sd2_acc_q[0 +: SumSlip2W] <= d2[0 +: SumSlip2W];
      end
    end else begin : g_later
      always_ff @(posedge clk_i) begin
        se2_acc_q[(k-3)*SumErr2W +: SumErr2W] <=
            se2_acc_q[(k-4)*SumErr2W +: SumErr2W] + e2[(k-3)*SumErr2W +: SumErr2W];
        sd2_acc_q[(k-3)*SumSlip2W +: SumSlip2W] <=
            sd2_acc_q[(k-4)*SumSlip2W +: SumSlip2W] + d2[(k-3)*SumSlip2W +: SumSlip2W];
      end
    end
  end

  // ================================================================ terminal cost (stage H + 1)
  logic signed [TermW-1:0] tf_d, tr_d, tf_q, tr_q;
  logic signed [SlipW-1:0] xh_fl, xh_fr, xh_rl, xh_rr;
  assign xh_fl = $signed(x_q[(H-1)*XW + 0*SlipW +: SlipW]);
  assign xh_fr = $signed(x_q[(H-1)*XW + 1*SlipW +: SlipW]);
  assign xh_rl = $signed(x_q[(H-1)*XW + 2*SlipW +: SlipW]);
  assign xh_rr = $signed(x_q[(H-1)*XW + 3*SlipW +: SlipW]);
  assign tf_d = TermW'(xh_fl * xh_fl) + TermW'(xh_fr * xh_fr);
  assign tr_d = TermW'(xh_rl * xh_rl) + TermW'(xh_rr * xh_rr);
  always_ff @(posedge clk_i) begin
    tf_q <= tf_d;
    tr_q <= tr_d;
  end

  // ================================================================ stage H + 2: weights, tree
  logic [SumErr2W-1:0] se2;
  logic [SumSlip2W-1:0] sd2;
  assign se2 = se2_acc_q[(H-2)*SumErr2W +: SumErr2W] + e2[(H-1)*SumErr2W +: SumErr2W];
  assign sd2 = sd2_acc_q[(H-2)*SumSlip2W +: SumSlip2W] + d2[(H-1)*SumSlip2W +: SumSlip2W];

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
  assign jt_full = tva_cfg_pkg::WTrackRaw * se2;
  assign je_full = tva_cfg_pkg::WEnergyRaw * su2_q;
  assign jr_full = tva_cfg_pkg::WRateRaw * sdu2_q;
  assign js_full = tva_cfg_pkg::WSlipRaw * sd2;
  assign jf_full = $signed({1'b0, tva_cfg_pkg::WTermFRaw}) * tf_q;
  assign jb_full = $signed({1'b0, tva_cfg_pkg::WTermRRaw}) * tr_q;

  logic [CostW-1:0] j_track, j_energy, j_rate, j_slip, j_front, j_rear, j_term, j_total;
  tva_eval_quant #(.InW(JtW), .InF(JtF), .InS(1'b0), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_jt (.a_i(jt_full), .y_o(j_track));
  tva_eval_quant #(.InW(JeW), .InF(JeF), .InS(1'b0), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_je (.a_i(je_full), .y_o(j_energy));
  tva_eval_quant #(.InW(JrW), .InF(JrF), .InS(1'b0), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_jr (.a_i(jr_full), .y_o(j_rate));
  tva_eval_quant #(.InW(JsW), .InF(JsF), .InS(1'b0), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_js (.a_i(js_full), .y_o(j_slip));
  tva_eval_quant #(.InW(JfW), .InF(JfF), .InS(1'b1), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_jf (.a_i(jf_full), .y_o(j_front));
  tva_eval_quant #(.InW(JbW), .InF(JbF), .InS(1'b1), .OutW(CostW), .OutF(CostF), .OutS(1'b0),
                   .Round(0), .Sat(1'b1)) u_q_jb (.a_i(jb_full), .y_o(j_rear));
  // j_term = CostT(CostT(front) + CostT(rear))
  logic [CostW:0] term_sum;
  assign term_sum = (CostW + 1)'(j_front) + (CostW + 1)'(j_rear);
  tva_eval_quant #(.InW(CostW + 1), .InF(CostF), .InS(1'b0), .OutW(CostW), .OutF(CostF),
                   .OutS(1'b0), .Round(0), .Sat(1'b1)) u_q_term (.a_i(term_sum), .y_o(j_term));
  // balanced tree (j_track + j_energy) + (j_rate + (j_slip + j_term)), saturating into CostT
  logic [CostW+2:0] total;
  assign total = ((CostW + 3)'(j_track) + (CostW + 3)'(j_energy))
               + ((CostW + 3)'(j_rate) + ((CostW + 3)'(j_slip) + (CostW + 3)'(j_term)));
  tva_eval_quant #(.InW(CostW + 3), .InF(CostF), .InS(1'b0), .OutW(CostW), .OutF(CostF),
                   .OutS(1'b0), .Round(0), .Sat(1'b1)) u_q_total (.a_i(total), .y_o(j_total));
  always_ff @(posedge clk_i) cost_o <= j_total;
endmodule

`default_nettype wire
