// tva_setup.sv - per-solve model set-up of the allocator: FxModelT from a request, bit for bit
// as hls/alloc/pso_mpc.hpp setup_model() (eq. (10) stiffness, slip limit, Phi, Gamma, yaw-moment
// gains, clamps, the SCA warm start of sca_allocation(), and the response form of the
// prediction of response_coefficients(): G_k, M_m, X_j, MzX_j).
//
// Use: drive the request fields and start_i = 1 for one clock while idle; that edge (edge 1) is
// the request register. done_o pulses for one clock after edge tva_cfg_pkg::SetupCycles; from
// then on the outputs hold the model until the next accepted start_i (the swarm reads them for a
// whole solve). start_i while a set-up is running is ignored. Flat vectors: element k of a
// wheel vector at [k*W +: W], wheels FL FR RL RR; the response form (step-major, H = Horizon):
//   gm_o  element (k, i) at [(k*Wheels + i)*GmW +: GmW]        G_{k+1}, k = 0..H-2
//   mc_o  element (m, i) at [(m*Wheels + i)*MCoefW +: MCoefW]  M_m,     m = 0..H-1
//   xs_o  element (j, i) at [(j*Wheels + i)*XAccW +: XAccW]    X_{j+1}, j = 0..H-1
//   mzx_o element j      at [j*MzAccW +: MzAccW]               MzX_{j+1}
//
// Schedule (hls/alloc/cycle_model.hpp setup_cycles() states the same): the four wheels stream
// through one pipeline one clock apart; stage s of wheel i is written at edge 1 + s + i. Every
// product stage is one register (tva_cfg_pkg::MulLatency = 1); the reciprocal and exp units
// (rtl/arith, II = 1) take RecipLatency / ExpLatency stages; exp_small and exp_neg run on one
// 2^f core (their uses are ten clocks apart):
//   StDfz            dfz = Fz / Fz0 - 1
//   StArg            arg = pkx3 dfz (into exp_small), lin = pkx1 + pkx2 dfz
//   StE = StArg + E  exp(arg) out of the unit (lin delayed to meet it)
//   StH              h = lin exp(arg);  1/h issues
//   StCk             Ck = Fz h -> ck_o;  coef = c1 + c2 (kappa + 1)
//   StP              coef Ck (exact);  gain = +-(d/2) Ck -> gain_o
//   StY              y = coef Ck / V;  exp(-y) and 1/y issue
//   StPhiO           Phi = PhiT(exp(-y)) -> phi_o
//   StKl             klim = min(kappa_max, mu / h) (kappa_max for Fz = 0) -> klim_o
//   StSer            y^2, y^3 of the series (y < 2^SmallYLog2), beside exp(-y) and 1/y
//   StG              g = series or (1 - exp(-y)) / y
//   StGamma          Gamma = b Ts g -> gamma_o
//   StGamma + k      G_k = Phi G_{k-1} -> gm_o (k = 1..H-1, G_0 = Gamma)
//   StM0 + m         M_m = g G_m -> mc_o (StM0 = StGamma + 1, m = 0..H-1); wheel Wheels-1's
//                    M_{H-1} is the last output, at edge SetupCycles
//   StX0 + j         X_j = Phi X_{j-1} -> xs_o (StX0 = StPhiO, j = 1..H, X_0 = x0)
//   StX0 + 1 + j     g_i X_{j,i} added to the exact running sum of MzX_j (wheel 0 starts it);
//                    wheel Wheels-1 rounds it -> mzx_o
// Phi, g and x0 of the wheel in front of a response-form stage are read from the output
// registers (written earlier in the same set-up); G and X travel down their own pipelines.
// 1/V (the shared reciprocal core's first slot, then held), b Ts = BTsCoef / V, the clamps of
// Tt and t_prev, x0, Mz_ref [kNm] and the SCA warm start are computed once per request beside
// the wheel pipeline.
`default_nettype none

// Port widths are parameters with the package's values as defaults (do not override them):
// tva_cfg_pkg:: names in a port list make Verilator 5.006 -Wall report every unused package
// parameter.
module tva_setup #(
  parameter int Wheels    = tva_cfg_pkg::Wheels,
  parameter int Horizon   = tva_cfg_pkg::Horizon,
  parameter int KappaW    = tva_cfg_pkg::KappaW,
  parameter int FzW       = tva_cfg_pkg::FzW,
  parameter int MuW       = tva_cfg_pkg::MuW,
  parameter int SpeedW    = tva_cfg_pkg::SpeedW,
  parameter int MzRefW    = tva_cfg_pkg::MzRefW,
  parameter int TotalW    = tva_cfg_pkg::TotalW,
  parameter int TorqueW   = tva_cfg_pkg::TorqueW,
  parameter int PhiW      = tva_cfg_pkg::PhiW,
  parameter int GammaW    = tva_cfg_pkg::GammaW,
  parameter int GainW     = tva_cfg_pkg::GainW,
  parameter int KlimW     = tva_cfg_pkg::KlimW,
  parameter int CkW       = tva_cfg_pkg::CkW,
  parameter int MzW       = tva_cfg_pkg::MzW,
  parameter int InvSpeedW = tva_cfg_pkg::InvSpeedW,
  parameter int StatusW   = tva_cfg_pkg::StatusW,
  parameter int GmW       = tva_cfg_pkg::GmW,
  parameter int MCoefW    = tva_cfg_pkg::MCoefW,
  parameter int XAccW     = tva_cfg_pkg::XAccW,
  parameter int MzAccW    = tva_cfg_pkg::MzAccW
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      start_i,   // sample the request (ignored while running)
  input  logic [Wheels*KappaW-1:0]  kappa_i,
  input  logic [Wheels*FzW-1:0]     fz_i,
  input  logic [MuW-1:0]            mu_i,
  input  logic [SpeedW-1:0]         v_i,
  input  logic [MzRefW-1:0]         mzref_i,
  input  logic [TotalW-1:0]         tt_i,
  input  logic [Wheels*TorqueW-1:0] tprev_i,
  output logic                      done_o,    // one-clock pulse: the model below is valid
  output logic [Wheels*PhiW-1:0]    phi_o,
  output logic [Wheels*GammaW-1:0]  gamma_o,
  output logic [Wheels*GainW-1:0]   gain_o,
  output logic [Wheels*KlimW-1:0]   klim_o,
  output logic [Wheels*KappaW-1:0]  x0_o,      // kappa of the request (X_0)
  output logic [Wheels*CkW-1:0]     ck_o,
  output logic [Wheels*TorqueW-1:0] tprev_o,   // t_prev clamped to +-Te_max
  output logic [TotalW-1:0]         ttc_o,     // Tt clamped to +-4 Te_max
  output logic [MzW-1:0]            mzr_o,     // Mz_ref [kNm]
  output logic [InvSpeedW-1:0]      inv_v_o,
  output logic [StatusW-1:0]        status_o,  // 1 = Tt clamped
  output logic [Wheels*TorqueW-1:0] sca_o,     // SCA warm start
  // response form of the prediction (layout in the banner)
  output logic [(Horizon-1)*Wheels*GmW-1:0] gm_o,
  output logic [Horizon*Wheels*MCoefW-1:0]  mc_o,
  output logic [Horizon*Wheels*XAccW-1:0]   xs_o,
  output logic [Horizon*MzAccW-1:0]         mzx_o
);
  // ---------------------------------------------------------------- names from the package
  localparam int KappaF = tva_cfg_pkg::KappaF;
  localparam int FzF = tva_cfg_pkg::FzF;
  localparam int DfzW = tva_cfg_pkg::DfzW;
  localparam int DfzF = tva_cfg_pkg::DfzF;
  localparam int LinW = tva_cfg_pkg::LinW;
  localparam int LinF = tva_cfg_pkg::LinF;
  localparam int ExpArgW = tva_cfg_pkg::ExpArgW;
  localparam int ExpSmallW = tva_cfg_pkg::ExpSmallW;
  localparam int HW = tva_cfg_pkg::HW;
  localparam int HF = tva_cfg_pkg::HF;
  localparam int CkF = tva_cfg_pkg::CkF;
  localparam int CoefW = tva_cfg_pkg::ATsCoefW;
  localparam int CoefF = tva_cfg_pkg::ATsCoefF;
  localparam int YW = tva_cfg_pkg::YW;
  localparam int YF = tva_cfg_pkg::YF;
  localparam int PhiWideW = tva_cfg_pkg::PhiWideW;
  localparam int PhiWideF = tva_cfg_pkg::PhiWideF;
  localparam int InvYW = tva_cfg_pkg::InvYW;
  localparam int InvHW = tva_cfg_pkg::InvHW;
  localparam int GRatioW = tva_cfg_pkg::GRatioW;
  localparam int GRatioF = tva_cfg_pkg::GRatioF;
  localparam int BTsW = tva_cfg_pkg::BTsW;
  localparam int InvSpeedF = tva_cfg_pkg::InvSpeedF;
  localparam int Y2W = tva_cfg_pkg::SerY2W;
  localparam int Y2F = tva_cfg_pkg::SerY2F;
  localparam int Y3W = tva_cfg_pkg::SerY3W;
  localparam int Y3F = tva_cfg_pkg::SerY3F;
  localparam int PhiF = tva_cfg_pkg::PhiF;
  localparam int GainF = tva_cfg_pkg::GainF;
  localparam int GmF = tva_cfg_pkg::GmF;
  localparam int MCoefF = tva_cfg_pkg::MCoefF;
  localparam int XAccF = tva_cfg_pkg::XAccF;
  localparam int MzAccF = tva_cfg_pkg::MzAccF;
  localparam int MzXSumW = tva_cfg_pkg::MzXSumW;
  localparam int MzXSumF = tva_cfg_pkg::MzXSumF;

  // Package constants used in logic, as local copies (a tva_cfg_pkg:: constant in an expression
  // makes Verilator 5.006 -Wall report every unused package parameter).
  localparam logic [tva_cfg_pkg::ATsC1W-1:0] ATsC1 = tva_cfg_pkg::ATsC1Raw;
  localparam logic [tva_cfg_pkg::ATsC2W-1:0] ATsC2 = tva_cfg_pkg::ATsC2Raw;
  localparam logic [tva_cfg_pkg::BTsCoefW-1:0] BTsCoef = tva_cfg_pkg::BTsCoefRaw;
  localparam logic [tva_cfg_pkg::HalfTrackW-1:0] HalfTrack = tva_cfg_pkg::HalfTrackRaw;
  localparam logic [tva_cfg_pkg::InvFz0W-1:0] InvFz0 = tva_cfg_pkg::InvFz0Raw;
  localparam logic [tva_cfg_pkg::InvScaleW-1:0] InvScale = tva_cfg_pkg::InvScaleRaw;
  localparam logic [KlimW-1:0] KappaMax = tva_cfg_pkg::KappaMaxRaw;
  localparam logic [tva_cfg_pkg::Pkx1W-1:0] Pkx1 = tva_cfg_pkg::Pkx1Raw;
  localparam logic [tva_cfg_pkg::Pkx2W-1:0] Pkx2 = tva_cfg_pkg::Pkx2Raw;
  localparam logic [tva_cfg_pkg::Pkx3W-1:0] Pkx3 = tva_cfg_pkg::Pkx3Raw;
  localparam logic [Wheels-1:0] RightWheels = tva_cfg_pkg::RightWheels;
  localparam logic [tva_cfg_pkg::SerSixthW-1:0] SerSixth = tva_cfg_pkg::SerSixthRaw;
  localparam logic [tva_cfg_pkg::SerTwentyFourthW-1:0] SerTwentyFourth = tva_cfg_pkg::SerTwentyFourthRaw;
  localparam logic [TorqueW-1:0] TeMax = tva_cfg_pkg::TeMaxRaw;
  localparam logic [TotalW-1:0] TtMax = tva_cfg_pkg::TtMaxRaw;
  localparam logic [SpeedW-1:0] VMin = tva_cfg_pkg::VMinRaw;

  // ---------------------------------------------------------------- schedule
  localparam int ExpLat = tva_cfg_pkg::ExpLatency;
  localparam int RecLat = tva_cfg_pkg::RecipLatency;
  localparam int GLat = (ExpLat > RecLat) ? ExpLat : RecLat;  // exp(-y) and 1/y side by side
  localparam int StDfz = 1;
  localparam int StArg = StDfz + 1;
  localparam int StE = StArg + ExpLat;
  localparam int StH = StE + 1;
  localparam int StCk = StH + 1;
  localparam int StP = StCk + 1;
  localparam int StY = StP + 1;
  localparam int StPhiO = StY + ExpLat + 1;
  // Wheel i enters stage s S clocks after wheel i - 1 (S = SetupWheelSpacing): a unit used by
  // stages whose numbers differ modulo S serves all of them (the X, MzX, G and M chains below
  // each run on one multiplier), and one reciprocal core takes 1/V (issued once, cyc_q = 1), 1/h
  // (cyc_q = StH + 1 + S i) and 1/y (StY + 1 + S i) as StY - StH is not a multiple of S.
  localparam int S = tva_cfg_pkg::SetupWheelSpacing;
  localparam int StKl = StH + RecLat + 1;
  localparam int StSer = StY + GLat;
  localparam int StG = StSer + 1;
  localparam int StGamma = StG + 1;
  localparam int StM0 = StGamma + 1;          // M_m at StM0 + m; G_k at StGamma + k
  localparam int StX0 = StPhiO;               // X_j at StX0 + j; MzX_j's sum at StX0 + 1 + j
  localparam int StLast = StM0 + Horizon - 1;  // M_{H-1}, the last output
  // Last edge: wheel Wheels-1 leaves StLast. Equals tva_cfg_pkg::SetupCycles (the bench checks
  // done_o against it; hls/alloc/cycle_model.hpp derives it the same way).
  localparam int LastEdge = StLast + 1 + S * (Wheels - 1);
  localparam int CntW = $clog2(LastEdge + 1);
  localparam int WIdxW = $clog2(Wheels);

  if (LastEdge != tva_cfg_pkg::SetupCycles) begin : g_check_schedule
    $error("tva_setup: schedule differs from tva_cfg_pkg::SetupCycles (hls/alloc/cycle_model.hpp)");
  end
  if (tva_cfg_pkg::MulLatency != 1 || 2 + RecLat > StY || (StY - StH) % S == 0) begin : g_check_latency
    $error("tva_setup: written for one-register products, 1/V held before wheel 0's y and 1/h, 1/y in distinct slots");
  end
  if (S < Horizon || (S & (S - 1)) != 0) begin : g_check_spacing
    $error("tva_setup: the wheel spacing must be a power of two of at least Horizon (one multiplier per chain)");
  end
  if ((StY - StArg) % S == 0) begin : g_check_exp_core
    $error("tva_setup: exp_small's and exp_neg's uses of the shared 2^f core overlap");
  end
  if (StX0 + 1 + Horizon > StLast || StKl > StLast) begin : g_check_last
    $error("tva_setup: written for M_{H-1} as the last output (done_o is timed on it)");
  end
  if (GmW != GammaW || GmF != tva_cfg_pkg::GammaF || tva_cfg_pkg::GmS != tva_cfg_pkg::GammaS
      || MzXSumF != GainF + XAccF) begin : g_check_types
    $error("tva_setup: written for GmT = GammaT and MzXSumT = the exact sum of g X (pso_mpc.hpp)");
  end

  // ---------------------------------------------------------------- control
  // cyc_q = number of the last edge of the running set-up (1 = request register), 0 when idle.
  logic [CntW-1:0] cyc_d, cyc_q;
  logic            done_d, done_q;
  logic            load;

  always_comb begin
    cyc_d = cyc_q;
    done_d = 1'b0;
    load = 1'b0;
    if (cyc_q == '0) begin
      if (start_i) begin
        load = 1'b1;
        cyc_d = CntW'(1);
      end
    end else if (cyc_q == CntW'(LastEdge - 1)) begin
      cyc_d = '0;
      done_d = 1'b1;
    end else begin
      cyc_d = cyc_q + CntW'(1);
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cyc_q <= '0;
      done_q <= 1'b0;
    end else begin
      cyc_q <= cyc_d;
      done_q <= done_d;
    end
  end
  assign done_o = done_q;

  // Wheel handled by the logic in front of stage s: the one written at edge cyc_q + 1 = 1 + s + S i
  // (S a power of two).
  function automatic logic [WIdxW-1:0] wheel_at(input logic [CntW-1:0] cyc, input logic [CntW-1:0] stage);
    wheel_at = WIdxW'((cyc - stage) >> $clog2(S));
  endfunction
  // Stage s holds a wheel in front of its register (the coming edge writes wheel wheel_at()).
  function automatic logic active(input logic [CntW-1:0] cyc, input int stage);
    int d;
    d = 0;
    d[CntW-1:0] = cyc;
    d = d - stage;
    active = d >= 0 && d % S == 0 && d / S < Wheels;
  endfunction
  // Stage s writes wheel w at the coming edge.
  function automatic logic writes(input logic [CntW-1:0] cyc, input int stage, input int w);
    writes = cyc == CntW'(stage + S * w);
  endfunction

  // ---------------------------------------------------------------- request register
  logic [Wheels*KappaW-1:0]  req_kappa_q;
  logic [Wheels*FzW-1:0]     req_fz_q;
  logic [MuW-1:0]    req_mu_q;
  logic [SpeedW-1:0] req_v_q;
  logic [MzRefW-1:0] req_mzref_q;
  logic [TotalW-1:0]         req_tt_q;
  logic [Wheels*TorqueW-1:0] req_tprev_q;

  always_ff @(posedge clk_i) begin
    if (load) begin
      req_kappa_q <= kappa_i;
      req_fz_q <= fz_i;
      req_mu_q <= mu_i;
      req_v_q <= v_i;
      req_mzref_q <= mzref_i;
      req_tt_q <= tt_i;
      req_tprev_q <= tprev_i;
    end
  end

  // ---------------------------------------------------------------- once per request
  // ---- the reciprocal core shared by 1/V, 1/y and 1/h (tva_fx_recip_core: each input
  // left-aligned in the widest format gives that format's q and mantissa reciprocal; one
  // denormalisation per format). Issue slots (the input sampled at the edge after cyc_q): 1/V
  // at cyc_q = 1, 1/h at StH + 1 + S i, 1/y at StY + 1 + S i; each result is on its
  // denormaliser's output RecLat edges after its sampling edge, as from a unit of its own.
  localparam int RecCoreW = (SpeedW > HW) ? ((SpeedW > YW) ? SpeedW : YW) : ((HW > YW) ? HW : YW);
  localparam int RecQzW = $clog2(RecCoreW) + 1;
  localparam int RecNrW = tva_cfg_pkg::RecipNrW;
  logic [RecCoreW-1:0] rec_x;
  logic [RecNrW-1:0]   rec_y;
  logic [RecQzW-1:0]   rec_qz;
  logic [SpeedW-1:0]   v_c;
  tva_fx_recip_core #(.InW(RecCoreW)) u_recip_core (.clk_i(clk_i), .x_i(rec_x), .y_o(rec_y), .qz_o(rec_qz));

  // V = max(v, v_min); 1/V held from edge 2 + RecLat on (its result is on the denormaliser
  // during cyc_q = 1 + RecLat).
  logic [InvSpeedW-1:0] inv_v_w, inv_v;
  assign v_c = (req_v_q < VMin) ? VMin : req_v_q;
  tva_fx_recip_denorm #(.InW(SpeedW), .InF(tva_cfg_pkg::SpeedF), .OutW(InvSpeedW), .OutF(InvSpeedF), .CoreQzW(RecQzW))
    u_recip_v (.clk_i(clk_i), .y_i(rec_y), .qz_i(rec_qz), .y_o(inv_v_w));
  always_ff @(posedge clk_i) begin
    if (cyc_q == CntW'(1 + RecLat)) inv_v <= inv_v_w;
  end

  // b Ts = BTsCoef / V (product rule: F = BTsCoefF + InvSpeedF), free-running from the unit.
  localparam int BtsPW = tva_cfg_pkg::BTsCoefW + InvSpeedW;
  localparam int BtsPF = tva_cfg_pkg::BTsCoefF + InvSpeedF;
  logic [BtsPW-1:0] bts_p;
  logic [BTsW-1:0]  bts_d, bts_q;
  tva_fx_mul #(.AW(tva_cfg_pkg::BTsCoefW), .AS(0), .BW(InvSpeedW), .BS(0)) u_bts_mul (
    .a_i(BTsCoef), .b_i(inv_v), .p_o(bts_p));
  tva_fx_quant #(.InW(BtsPW), .InF(BtsPF), .InS(1'b0), .OutW(BTsW), .OutF(tva_cfg_pkg::BTsF), .OutS(1'b0), .Round(1), .Sat(1'b1))
    u_bts_q (.a_i(bts_p), .y_o(bts_d));
  always_ff @(posedge clk_i) bts_q <= bts_d;

  // Tt clamp and status, t_prev clamp, x0 (= kappa), Mz_ref in kNm: written at edge 2.
  logic [TotalW-1:0]                 ttc_d;
  logic [StatusW-1:0]   status_d;
  logic [Wheels*TorqueW-1:0]         tprev_d;
  localparam int MzPW = MzRefW + tva_cfg_pkg::InvScaleW;
  localparam int MzPF = tva_cfg_pkg::MzRefF + tva_cfg_pkg::InvScaleF;
  logic [MzPW-1:0]                   mzr_p;
  logic [MzW-1:0]       mzr_d;

  always_comb begin
    ttc_d = req_tt_q;
    status_d = '0;
    if (signed'(req_tt_q) > signed'(TtMax)) begin
      ttc_d = TtMax;
      status_d = StatusW'(1);
    end else if (signed'(req_tt_q) < -signed'(TtMax)) begin
      ttc_d = TotalW'(-signed'(TtMax));
      status_d = StatusW'(1);
    end
  end

  for (genvar i = 0; i < Wheels; i++) begin : g_req_wheel
    logic signed [TorqueW-1:0] tp;
    assign tp = signed'(req_tprev_q[i*TorqueW +: TorqueW]);
    assign tprev_d[i*TorqueW +: TorqueW] =
        (tp > signed'(TeMax)) ? TeMax
      : ((tp < -signed'(TeMax)) ? TorqueW'(-signed'(TeMax)) : TorqueW'(tp));
  end

  tva_fx_mul #(.AW(MzRefW), .AS(1), .BW(tva_cfg_pkg::InvScaleW), .BS(0)) u_mzr_mul (
    .a_i(req_mzref_q), .b_i(InvScale), .p_o(mzr_p));
  tva_fx_quant #(.InW(MzPW), .InF(MzPF), .InS(1'b1), .OutW(MzW), .OutF(tva_cfg_pkg::MzF), .OutS(1'b1), .Round(1), .Sat(1'b1))
    u_mzr_q (.a_i(mzr_p), .y_o(mzr_d));

  always_ff @(posedge clk_i) begin
    if (writes(cyc_q, 1, 0)) begin
      ttc_o <= ttc_d;
      status_o <= status_d;
      tprev_o <= tprev_d;
      x0_o <= req_kappa_q;
      mzr_o <= mzr_d;
    end
    if (done_d) inv_v_o <= inv_v;
  end

  // SCA warm start from the clamped Tt (combinational ttc_d: valid while the request is held).
  tva_setup_sca u_sca (.clk_i(clk_i), .ttc_i(ttc_d), .mzref_i(req_mzref_q), .sca_o(sca_o));

  // ---------------------------------------------------------------- wheel pipeline
  // Two multipliers shared by stages whose wheels never meet (their numbers differ modulo S, or
  // by at least S Wheels): sh_a x sh_b (unsigned, 18 x 28 bits) for dfz = Fz InvFz0,
  // Ck = Fz h, kl = mu (1/h) and gain = (d/2) Ck; wd_a x wd_b (unsigned 24 x 28) for h = lin
  // exp and coef Ck. Each user takes the low bits of the product (exact: its operands are the
  // shared ones zero-extended). The operand multiplexers follow the stages (end of the file).
  // widths: the widest of the users' operands
  localparam int ShA1 = (FzW > MuW) ? FzW : MuW;
  localparam int ShAW = (ShA1 > tva_cfg_pkg::HalfTrackW) ? ShA1 : tva_cfg_pkg::HalfTrackW;
  localparam int ShB1 = (tva_cfg_pkg::InvFz0W > HW) ? tva_cfg_pkg::InvFz0W : HW;
  localparam int ShB2 = (InvHW > CkW) ? InvHW : CkW;
  localparam int ShBW = (ShB1 > ShB2) ? ShB1 : ShB2;
  localparam int WdAW = (LinW > CoefW) ? LinW : CoefW;
  localparam int WdBW = (ExpSmallW > CkW) ? ExpSmallW : CkW;
  logic [ShAW-1:0] sh_a;
  logic [ShBW-1:0] sh_b;
  logic [ShAW+ShBW-1:0] sh_p;
  logic [WdAW-1:0] wd_a;
  logic [WdBW-1:0] wd_b;
  logic [WdAW+WdBW-1:0] wd_p;
  tva_fx_mul #(.AW(ShAW), .AS(0), .BW(ShBW), .BS(0)) u_sh_mul (.a_i(sh_a), .b_i(sh_b), .p_o(sh_p));
  tva_fx_mul #(.AW(WdAW), .AS(0), .BW(WdBW), .BS(0)) u_wd_mul (.a_i(wd_a), .b_i(wd_b), .p_o(wd_p));
  // Request fields of the wheel in front of a stage.
  logic [WIdxW-1:0]  w_dfz, w_ck;
  logic [FzW-1:0]    fz_dfz, fz_ck;
  logic [KappaW-1:0] kappa_ck;
  assign w_dfz = wheel_at(cyc_q, CntW'(StDfz));
  assign w_ck = wheel_at(cyc_q, CntW'(StCk));
  assign fz_dfz = req_fz_q[w_dfz*FzW +: FzW];
  assign fz_ck = req_fz_q[w_ck*FzW +: FzW];
  assign kappa_ck = req_kappa_q[w_ck*KappaW +: KappaW];

  // ---- StDfz: dfz = Fz InvFz0 - 1 (product F = FzF + InvFz0F; minus one: two more bits, exact)
  localparam int DfzPW = FzW + tva_cfg_pkg::InvFz0W;
  localparam int DfzPF = FzF + tva_cfg_pkg::InvFz0F;
  localparam int DfzSW = DfzPW + 2;
  logic [DfzPW-1:0]        dfz_p;
  logic signed [DfzSW-1:0] dfz_s;
  logic [DfzW-1:0]         dfz_d, dfz_q;
  assign dfz_p = sh_p[DfzPW-1:0];
  assign dfz_s = signed'(DfzSW'(dfz_p)) - (DfzSW'(1) <<< DfzPF);
  tva_fx_quant #(.InW(DfzSW), .InF(DfzPF), .InS(1'b1), .OutW(DfzW), .OutF(DfzF), .OutS(1'b1), .Round(1), .Sat(1'b1)) u_dfz_q (
    .a_i(dfz_s), .y_o(dfz_d));
  always_ff @(posedge clk_i) dfz_q <= dfz_d;

  // ---- StArg: arg = pkx3 dfz; lin = pkx1 + pkx2 dfz (pkx1 aligned to the product's fraction bits)
  localparam int ArgPW = tva_cfg_pkg::Pkx3W + DfzW;
  localparam int ArgPF = tva_cfg_pkg::Pkx3F + DfzF;
  localparam int LinPW = tva_cfg_pkg::Pkx2W + DfzW;
  localparam int LinPF = tva_cfg_pkg::Pkx2F + DfzF;
  localparam int LinAl = LinPF - tva_cfg_pkg::Pkx1F;  // pkx1's left shift (>= 0)
  localparam int LinSW = ((LinPW > tva_cfg_pkg::Pkx1W + LinAl) ? LinPW : tva_cfg_pkg::Pkx1W + LinAl) + 1;
  logic [ArgPW-1:0]        arg_p;
  logic [ExpArgW-1:0]      arg_d, arg_q;
  logic [LinPW-1:0]        lin_p;
  logic signed [LinSW-1:0] lin_s;
  logic [LinW-1:0]         lin_d, lin_q;
  tva_fx_mul #(.AW(tva_cfg_pkg::Pkx3W), .AS(1), .BW(DfzW), .BS(1)) u_arg_mul (
    .a_i(Pkx3), .b_i(dfz_q), .p_o(arg_p));
  tva_fx_quant #(.InW(ArgPW), .InF(ArgPF), .InS(1'b1), .OutW(ExpArgW), .OutF(tva_cfg_pkg::ExpArgF), .OutS(1'b1), .Round(1), .Sat(1'b1))
    u_arg_q (.a_i(arg_p), .y_o(arg_d));
  tva_fx_mul #(.AW(tva_cfg_pkg::Pkx2W), .AS(1), .BW(DfzW), .BS(1)) u_lin_mul (
    .a_i(Pkx2), .b_i(dfz_q), .p_o(lin_p));
  assign lin_s = LinSW'(signed'(lin_p)) + (LinSW'(signed'(Pkx1)) <<< LinAl);
  tva_fx_quant #(.InW(LinSW), .InF(LinPF), .InS(1'b1), .OutW(LinW), .OutF(LinF), .OutS(1'b0), .Round(1), .Sat(1'b1)) u_lin_q (
    .a_i(lin_s), .y_o(lin_d));
  always_ff @(posedge clk_i) begin
    arg_q <= arg_d;
    lin_q <= lin_d;
  end

  // ---- StE: exp(arg) from the unit; lin delayed to meet it
  logic [ExpSmallW-1:0] e_w;
  logic [LinW-1:0]      lin_e;
  // exp_small and exp_neg share one 2^f core (tva_fx_exp2_frac): wheel i's f of exp_small is in
  // the unit's stage-1 register while cyc_q = StArg + 2 + S i, exp_neg's while cyc_q = StY + 2 +
  // S i (StY - StArg is not a multiple of S: checked above).
  localparam int CoreFW = tva_cfg_pkg::ExpZF;
  localparam int CoreSideW = tva_cfg_pkg::ExpCoreSideW;
  localparam int CoreE2W = tva_cfg_pkg::Exp2RomW;
  logic [CoreFW-1:0]    core_f_small, core_f_neg, core_f;
  logic [CoreSideW-1:0] core_side_small, core_side_neg, core_side_in, core_side_out;
  logic [CoreE2W-1:0]   core_e2;
  logic                 core_neg;
  assign core_neg = active(cyc_q, StY + 2);
  assign core_f = core_neg ? core_f_neg : core_f_small;
  assign core_side_in = core_neg ? core_side_neg : core_side_small;
  tva_fx_exp2_frac #(.FW(CoreFW), .E2W(CoreE2W), .SideW(CoreSideW)) u_exp2_core (
    .clk_i(clk_i), .f_i(core_f), .side_i(core_side_in), .e2_o(core_e2), .side_o(core_side_out));
  tva_fx_exp_small #(.InW(ExpArgW), .InF(tva_cfg_pkg::ExpArgF), .OutW(ExpSmallW), .OutF(tva_cfg_pkg::ExpSmallF),
                     .ExtCore(1'b1))
    u_exp_small (.clk_i(clk_i), .x_i(arg_q), .y_o(e_w), .core_f_o(core_f_small),
                 .core_side_o(core_side_small), .core_e2_i(core_e2), .core_side_i(core_side_out));
  tva_delay #(.W(LinW), .N(ExpLat)) u_lin_dly (.clk_i(clk_i), .d_i(lin_q), .q_o(lin_e));

  // ---- StH: h = lin exp(arg)
  localparam int HPW = LinW + ExpSmallW;
  localparam int HPF = LinF + tva_cfg_pkg::ExpSmallF;
  logic [HPW-1:0] h_p;
  logic [HW-1:0]  h_d, h_q;
  assign h_p = wd_p[HPW-1:0];
  tva_fx_quant #(.InW(HPW), .InF(HPF), .InS(1'b0), .OutW(HW), .OutF(HF), .OutS(1'b0), .Round(1), .Sat(1'b1)) u_h_q (
    .a_i(h_p), .y_o(h_d));
  always_ff @(posedge clk_i) h_q <= h_d;

  // ---- StCk: Ck = Fz h; coef = c1 + c2 (kappa + 1) (kappa + 1: one more bit, exact; c1 aligned
  // to the product's fraction bits)
  localparam int CkPW = FzW + HW;
  localparam int CkPF = FzF + HF;
  localparam int K1W = KappaW + 1;
  localparam int C2PW = tva_cfg_pkg::ATsC2W + K1W;
  localparam int C2PF = tva_cfg_pkg::ATsC2F + KappaF;
  localparam int C1Al = C2PF - tva_cfg_pkg::ATsC1F;  // c1's left shift (>= 0)
  localparam int CoefSW = ((C2PW > tva_cfg_pkg::ATsC1W + 1 + C1Al) ? C2PW : tva_cfg_pkg::ATsC1W + 1 + C1Al) + 1;
  logic [CkPW-1:0]          ck_p;
  logic [CkW-1:0]           ck_d, ck_q;
  logic signed [K1W-1:0]    k1;
  logic [C2PW-1:0]          c2_p;
  logic signed [CoefSW-1:0] coef_s;
  logic [CoefW-1:0]         coef_d, coef_q;
  assign ck_p = sh_p[CkPW-1:0];
  tva_fx_quant #(.InW(CkPW), .InF(CkPF), .InS(1'b0), .OutW(CkW), .OutF(CkF), .OutS(1'b0), .Round(1), .Sat(1'b1)) u_ck_q (
    .a_i(ck_p), .y_o(ck_d));
  assign k1 = K1W'(signed'(kappa_ck)) + (K1W'(1) <<< KappaF);
  tva_fx_mul #(.AW(tva_cfg_pkg::ATsC2W), .AS(0), .BW(K1W), .BS(1)) u_c2_mul (
    .a_i(ATsC2), .b_i(k1), .p_o(c2_p));
  assign coef_s = CoefSW'(signed'(c2_p)) + (signed'(CoefSW'(ATsC1)) <<< C1Al);
  tva_fx_quant #(.InW(CoefSW), .InF(C2PF), .InS(1'b1), .OutW(CoefW), .OutF(CoefF), .OutS(1'b0), .Round(1), .Sat(1'b1)) u_coef_q (
    .a_i(coef_s), .y_o(coef_d));
  always_ff @(posedge clk_i) begin
    ck_q <= ck_d;
    coef_q <= coef_d;
  end

  // ---- 1/h (unit from StH) and StKl: kl = mu / h
  localparam int KlPW = MuW + InvHW;
  localparam int KlPF = tva_cfg_pkg::MuF + tva_cfg_pkg::InvHF;
  logic [InvHW-1:0] inv_h;
  logic [KlPW-1:0]  kl_p;
  logic [KlimW-1:0] kl_d;
  tva_fx_recip_denorm #(.InW(HW), .InF(HF), .OutW(InvHW), .OutF(tva_cfg_pkg::InvHF), .CoreQzW(RecQzW))
    u_recip_h (.clk_i(clk_i), .y_i(rec_y), .qz_i(rec_qz), .y_o(inv_h));
  assign kl_p = sh_p[KlPW-1:0];
  tva_fx_quant #(.InW(KlPW), .InF(KlPF), .InS(1'b0), .OutW(KlimW), .OutF(tva_cfg_pkg::KlimF), .OutS(1'b0), .Round(1), .Sat(1'b1))
    u_kl_q (.a_i(kl_p), .y_o(kl_d));

  // ---- StP: coef Ck (exact); gain = (d/2) Ck, sign by wheel side
  localparam int PPW = CoefW + CkW;
  localparam int PPF = CoefF + CkF;
  localparam int GnPW = tva_cfg_pkg::HalfTrackW + CkW;
  localparam int GnPF = tva_cfg_pkg::HalfTrackF + CkF;
  logic [PPW-1:0]   p_d, p_q;
  logic [GnPW-1:0]  gn_p;
  logic [GainW-1:0] gn_d;
  assign p_d = wd_p[PPW-1:0];
  assign gn_p = sh_p[GnPW-1:0];
  tva_fx_quant #(.InW(GnPW), .InF(GnPF), .InS(1'b0), .OutW(GainW), .OutF(tva_cfg_pkg::GainF), .OutS(1'b1), .Round(1), .Sat(1'b1))
    u_gn_q (.a_i(gn_p), .y_o(gn_d));
  always_ff @(posedge clk_i) p_q <= p_d;

  // ---- StY: y = (coef Ck) / V
  localparam int YPW = PPW + InvSpeedW;
  localparam int YPF = PPF + InvSpeedF;
  logic [YPW-1:0] y_p;
  logic [YW-1:0]  y_d, y_q;
  tva_fx_mul #(.AW(PPW), .AS(0), .BW(InvSpeedW), .BS(0)) u_y_mul (.a_i(p_q), .b_i(inv_v), .p_o(y_p));
  tva_fx_quant #(.InW(YPW), .InF(YPF), .InS(1'b0), .OutW(YW), .OutF(YF), .OutS(1'b0), .Round(1), .Sat(1'b1)) u_y_q (
    .a_i(y_p), .y_o(y_d));
  always_ff @(posedge clk_i) y_q <= y_d;

  // the shared reciprocal core's input (issue slots above)
  always_comb begin
    if (cyc_q == CntW'(1)) rec_x = {v_c, {(RecCoreW - SpeedW){1'b0}}};
    else if (active(cyc_q, StH + 1)) rec_x = {h_q, {(RecCoreW - HW){1'b0}}};
    else rec_x = {y_q, {(RecCoreW - YW){1'b0}}};
  end

  // ---- exp(-y) and 1/y (units from StY), aligned to StSer
  logic [PhiWideW-1:0] phi_w, phi_a;
  logic [InvYW-1:0]    inv_y, inv_y_a;
  logic [PhiW-1:0]     phi_d;
  tva_fx_exp_neg #(.InW(YW), .InF(YF), .OutW(PhiWideW), .OutF(PhiWideF), .ExtCore(1'b1))
    u_exp_neg (.clk_i(clk_i), .x_i(y_q), .y_o(phi_w), .core_f_o(core_f_neg),
               .core_side_o(core_side_neg), .core_e2_i(core_e2), .core_side_i(core_side_out));
  tva_fx_recip_denorm #(.InW(YW), .InF(YF), .OutW(InvYW), .OutF(tva_cfg_pkg::InvYF), .CoreQzW(RecQzW))
    u_recip_y (.clk_i(clk_i), .y_i(rec_y), .qz_i(rec_qz), .y_o(inv_y));
  tva_delay #(.W(PhiWideW), .N(GLat - ExpLat)) u_phi_dly (.clk_i(clk_i), .d_i(phi_w), .q_o(phi_a));
  tva_delay #(.W(InvYW), .N(GLat - RecLat)) u_inv_y_dly (.clk_i(clk_i), .d_i(inv_y), .q_o(inv_y_a));
  // StPhiO: Phi = PhiT(exp(-y))
  tva_fx_quant #(.InW(PhiWideW), .InF(PhiWideF), .InS(1'b0), .OutW(PhiW), .OutF(tva_cfg_pkg::PhiF), .OutS(1'b0), .Round(1), .Sat(1'b1))
    u_phi_q (.a_i(phi_w), .y_o(phi_d));

  // ---- series branch: y < 2^SmallYLog2 <=> the bits of y from YLoW up are zero; there y equals
  // its low YLoW bits, so the series uses only those.
  localparam int YLoW = YF + tva_cfg_pkg::SmallYLog2;
  logic [YLoW:0]    ys_y, ys_a;  // {small, y[YLoW-1:0]}
  logic [2*YLoW-1:0] y2_p;
  logic [Y2W-1:0]    y2_d, y2_q;
  logic [Y2W+YLoW-1:0] y3_p;
  logic [Y3W-1:0]    y3_d, y3_q;
  logic              small_q;
  logic [YLoW-1:0]   ylo_q;
  assign ys_y = {y_q[YW-1:YLoW] == '0, y_q[YLoW-1:0]};
  tva_delay #(.W(YLoW + 1), .N(GLat - 1)) u_ys_dly (.clk_i(clk_i), .d_i(ys_y), .q_o(ys_a));
  // StSer: y2 = Y2T(y y) (RND, WRAP), y3 = Y3T(y2 y) (RND, WRAP)
  tva_fx_mul #(.AW(YLoW), .AS(0), .BW(YLoW), .BS(0)) u_y2_mul (
    .a_i(ys_a[YLoW-1:0]), .b_i(ys_a[YLoW-1:0]), .p_o(y2_p));
  tva_fx_quant #(.InW(2 * YLoW), .InF(2 * YF), .InS(1'b0), .OutW(Y2W), .OutF(Y2F), .OutS(1'b0), .Round(1), .Sat(1'b0)) u_y2_q (
    .a_i(y2_p), .y_o(y2_d));
  tva_fx_mul #(.AW(Y2W), .AS(0), .BW(YLoW), .BS(0)) u_y3_mul (
    .a_i(y2_d), .b_i(ys_a[YLoW-1:0]), .p_o(y3_p));
  tva_fx_quant #(.InW(Y2W + YLoW), .InF(Y2F + YF), .InS(1'b0), .OutW(Y3W), .OutF(Y3F), .OutS(1'b0), .Round(1), .Sat(1'b0)) u_y3_q (
    .a_i(y3_p), .y_o(y3_d));
  always_ff @(posedge clk_i) begin
    y2_q <= y2_d;
    y3_q <= y3_d;
    small_q <= ys_a[YLoW];
    ylo_q <= ys_a[YLoW-1:0];
  end

  // ---- StG: g = 1 - y/2 + y2/6 - y3/24 (series, all terms aligned to SerF fraction bits, exact)
  //           or (1 - exp(-y)) / y (1 - exp(-y): two more bits, signed, exact)
  localparam int T1F = YF + 1;                                        // y * 1/2
  localparam int T2F = Y2F + tva_cfg_pkg::SerSixthF;                   // y2 * 1/6
  localparam int T3F = Y3F + tva_cfg_pkg::SerTwentyFourthF;            // y3 * 1/24
  localparam int SerF12 = (T1F > T2F) ? T1F : T2F;
  localparam int SerF = (SerF12 > T3F) ? SerF12 : T3F;
  localparam int SerSW = SerF + 4;  // |terms| < 2, so SerF + 4 bits hold the sum exactly
  localparam int T2PW = Y2W + tva_cfg_pkg::SerSixthW;
  localparam int T3PW = Y3W + tva_cfg_pkg::SerTwentyFourthW;
  localparam int OmpW = PhiWideW + 2;
  localparam int GrPW = OmpW + InvYW;
  localparam int GrPF = PhiWideF + tva_cfg_pkg::InvYF;
  logic [T2PW-1:0]         t2_p;
  logic [T3PW-1:0]         t3_p;
  logic signed [SerSW-1:0] ser_s;
  logic [GRatioW-1:0]      gs_d, gr_d, g_q;
  logic signed [OmpW-1:0]  omp;
  logic [GrPW-1:0]         gr_p;
  tva_fx_mul #(.AW(Y2W), .AS(0), .BW(tva_cfg_pkg::SerSixthW), .BS(0)) u_t2_mul (
    .a_i(y2_q), .b_i(SerSixth), .p_o(t2_p));
  tva_fx_mul #(.AW(Y3W), .AS(0), .BW(tva_cfg_pkg::SerTwentyFourthW), .BS(0)) u_t3_mul (
    .a_i(y3_q), .b_i(SerTwentyFourth), .p_o(t3_p));
  assign ser_s = (SerSW'(1) <<< SerF)
               - (signed'(SerSW'(ylo_q)) <<< (SerF - T1F))
               + (signed'(SerSW'(t2_p)) <<< (SerF - T2F))
               - (signed'(SerSW'(t3_p)) <<< (SerF - T3F));
  tva_fx_quant #(.InW(SerSW), .InF(SerF), .InS(1'b1), .OutW(GRatioW), .OutF(GRatioF), .OutS(1'b0), .Round(1), .Sat(1'b1)) u_gs_q (
    .a_i(ser_s), .y_o(gs_d));
  assign omp = (OmpW'(1) <<< PhiWideF) - signed'(OmpW'(phi_a));
  tva_fx_mul #(.AW(OmpW), .AS(1), .BW(InvYW), .BS(0)) u_gr_mul (.a_i(omp), .b_i(inv_y_a), .p_o(gr_p));
  tva_fx_quant #(.InW(GrPW), .InF(GrPF), .InS(1'b1), .OutW(GRatioW), .OutF(GRatioF), .OutS(1'b0), .Round(1), .Sat(1'b1)) u_gr_q (
    .a_i(gr_p), .y_o(gr_d));
  always_ff @(posedge clk_i) g_q <= small_q ? gs_d : gr_d;

  // ---- StGamma: Gamma = b Ts g
  localparam int GmPW = BTsW + GRatioW;
  localparam int GmPF = tva_cfg_pkg::BTsF + GRatioF;
  logic [GmPW-1:0]   gm_p;
  logic [GammaW-1:0] gamma_d;
  tva_fx_mul #(.AW(BTsW), .AS(0), .BW(GRatioW), .BS(0)) u_gm_mul (.a_i(bts_q), .b_i(g_q), .p_o(gm_p));
  tva_fx_quant #(.InW(GmPW), .InF(GmPF), .InS(1'b0), .OutW(GammaW), .OutF(tva_cfg_pkg::GammaF), .OutS(1'b0), .Round(1), .Sat(1'b1))
    u_gm_q (.a_i(gm_p), .y_o(gamma_d));

  // ---------------------------------------------------------------- response form
  // G chain: entry k of gch holds G_k of the wheel at stage StGamma + k (G_0 = Gamma; GmT =
  // GammaT, checked above). G_k = GmT(Phi G_{k-1}) (product F = PhiF + GmF).
  // One multiplier for the chain: stage StGamma + k holds a wheel at most every S clocks and
  // S >= Horizon, so at most one k is in front of its register at a time.
  localparam int GkPW = PhiW + GmW;
  logic [Horizon*GmW-1:0] gch_d, gch_q;
  logic [PhiW-1:0] gk_a;
  logic [GmW-1:0]  gk_b;
  logic [GkPW-1:0] gk_p;
  always_comb begin
    gk_a = phi_o[wheel_at(cyc_q, CntW'(StGamma + 1))*PhiW +: PhiW];
    gk_b = gch_q[0 +: GmW];
    for (int k = 2; k < Horizon; k++) begin
      if (active(cyc_q, StGamma + k)) begin
        gk_a = phi_o[wheel_at(cyc_q, CntW'(StGamma + k))*PhiW +: PhiW];
        gk_b = gch_q[(k-1)*GmW +: GmW];
      end
    end
  end
  tva_fx_mul #(.AW(PhiW), .AS(0), .BW(GmW), .BS(0)) u_gk_mul (.a_i(gk_a), .b_i(gk_b), .p_o(gk_p));
  assign gch_d[0 +: GmW] = gamma_d;
  for (genvar k = 1; k < Horizon; k++) begin : g_gk
    tva_fx_quant #(.InW(GkPW), .InF(PhiF + GmF), .InS(1'b0), .OutW(GmW), .OutF(GmF), .OutS(1'b0), .Round(1), .Sat(1'b1))
      u_gk_q (.a_i(gk_p), .y_o(gch_d[k*GmW +: GmW]));
  end
  always_ff @(posedge clk_i) gch_q <= gch_d;

  // M_m = MCoefT(g G_m) at stage StM0 + m (product F = GainF + GmF, signed).
  // (one multiplier, as the G chain)
  localparam int MmPW = GainW + GmW;
  logic [Horizon*MCoefW-1:0] mc_d;
  logic [GainW-1:0] mm_a;
  logic [GmW-1:0]   mm_b;
  logic [MmPW-1:0]  mm_p;
  always_comb begin
    mm_a = gain_o[wheel_at(cyc_q, CntW'(StM0))*GainW +: GainW];
    mm_b = gch_q[0 +: GmW];
    for (int m = 1; m < Horizon; m++) begin
      if (active(cyc_q, StM0 + m)) begin
        mm_a = gain_o[wheel_at(cyc_q, CntW'(StM0 + m))*GainW +: GainW];
        mm_b = gch_q[m*GmW +: GmW];
      end
    end
  end
  tva_fx_mul #(.AW(GainW), .AS(1), .BW(GmW), .BS(0)) u_mm_mul (.a_i(mm_a), .b_i(mm_b), .p_o(mm_p));
  for (genvar m = 0; m < Horizon; m++) begin : g_mm
    tva_fx_quant #(.InW(MmPW), .InF(GainF + GmF), .InS(1'b1), .OutW(MCoefW), .OutF(MCoefF), .OutS(1'b1), .Round(1), .Sat(1'b1))
      u_mm_q (.a_i(mm_p), .y_o(mc_d[m*MCoefW +: MCoefW]));
  end

  // X chain: entry j of xch holds X_{j+1} of the wheel at stage StX0 + 1 + j.
  // X_0 = XAccT(x0); X_{j+1} = XAccT(Phi X_j) (product F = PhiF + XAccF).
  localparam int XjPW = PhiW + XAccW;
  logic [WIdxW-1:0]          w_x0;
  logic [XAccW-1:0]          xs0;
  logic [Horizon*XAccW-1:0]  xch_d, xch_q;
  assign w_x0 = wheel_at(cyc_q, CntW'(StX0 + 1));
  tva_fx_quant #(.InW(KappaW), .InF(KappaF), .InS(1'b1), .OutW(XAccW), .OutF(XAccF), .OutS(1'b1), .Round(1), .Sat(1'b1))
    u_xs0_q (.a_i(x0_o[w_x0*KappaW +: KappaW]), .y_o(xs0));
  // (one multiplier, as the G chain)
  logic [PhiW-1:0]  xj_a;
  logic [XAccW-1:0] xj_b;
  logic [XjPW-1:0]  xj_p;
  always_comb begin
    xj_a = phi_o[wheel_at(cyc_q, CntW'(StX0 + 1))*PhiW +: PhiW];
    xj_b = xs0;
    for (int j = 1; j < Horizon; j++) begin
      if (active(cyc_q, StX0 + 1 + j)) begin
        xj_a = phi_o[wheel_at(cyc_q, CntW'(StX0 + 1 + j))*PhiW +: PhiW];
        xj_b = xch_q[(j-1)*XAccW +: XAccW];
      end
    end
  end
  tva_fx_mul #(.AW(PhiW), .AS(0), .BW(XAccW), .BS(1)) u_xj_mul (.a_i(xj_a), .b_i(xj_b), .p_o(xj_p));
  for (genvar j = 0; j < Horizon; j++) begin : g_xj
    tva_fx_quant #(.InW(XjPW), .InF(PhiF + XAccF), .InS(1'b1), .OutW(XAccW), .OutF(XAccF), .OutS(1'b1), .Round(1), .Sat(1'b1))
      u_xj_q (.a_i(xj_p), .y_o(xch_d[j*XAccW +: XAccW]));
  end
  always_ff @(posedge clk_i) xch_q <= xch_d;

  // MzX_{j+1} = MzAccT(sum_i g_i X_{j+1,i}): at stage StX0 + 2 + j each wheel adds its exact
  // product (F = GainF + XAccF = MzXSumF) to a running sum in MzXSumT (wheel 0 starts it, the
  // sum of the four is exact in that type whatever the order); wheel Wheels-1's sum is rounded.
  // (one multiplier, as the G chain; each running sum holds between its wheels)
  localparam int GxPW = GainW + XAccW;
  logic [GainW-1:0] gx_a;
  logic [XAccW-1:0] gx_b;
  logic [GxPW-1:0]  gx_p;
  always_comb begin
    gx_a = gain_o[wheel_at(cyc_q, CntW'(StX0 + 2))*GainW +: GainW];
    gx_b = xch_q[0 +: XAccW];
    for (int j = 1; j < Horizon; j++) begin
      if (active(cyc_q, StX0 + 2 + j)) begin
        gx_a = gain_o[wheel_at(cyc_q, CntW'(StX0 + 2 + j))*GainW +: GainW];
        gx_b = xch_q[j*XAccW +: XAccW];
      end
    end
  end
  tva_fx_mul #(.AW(GainW), .AS(1), .BW(XAccW), .BS(1)) u_gx_mul (.a_i(gx_a), .b_i(gx_b), .p_o(gx_p));
  for (genvar j = 0; j < Horizon; j++) begin : g_mzx
    logic [WIdxW-1:0]   w;
    logic [MzXSumW-1:0] acc_d, acc_q;
    logic [MzAccW-1:0]  mzx_d;
    assign w = wheel_at(cyc_q, CntW'(StX0 + 2 + j));
    assign acc_d = ((w == '0) ? '0 : acc_q) + MzXSumW'(signed'(gx_p));
    tva_fx_quant #(.InW(MzXSumW), .InF(MzXSumF), .InS(1'b1), .OutW(MzAccW), .OutF(MzAccF), .OutS(1'b1), .Round(1), .Sat(1'b1))
      u_mzx_q (.a_i(acc_d), .y_o(mzx_d));
    always_ff @(posedge clk_i) begin
      if (active(cyc_q, StX0 + 2 + j)) acc_q <= acc_d;
      if (writes(cyc_q, StX0 + 2 + j, Wheels - 1)) mzx_o[j*MzAccW +: MzAccW] <= mzx_d;
    end
  end

  // ---------------------------------------------------------------- shared multipliers' operands
  // users of one multiplier must never hold a wheel at the same clock
  function automatic bit meet(input int s1, input int s2);
    int d;
    d = (s1 > s2) ? s1 - s2 : s2 - s1;
    meet = d % S == 0 && d < S * Wheels;
  endfunction
  if (meet(StDfz, StCk) || meet(StDfz, StKl) || meet(StDfz, StP) || meet(StCk, StKl)
      || meet(StCk, StP) || meet(StKl, StP) || meet(StH, StP)) begin : g_check_shared_slots
    $error("tva_setup: two users of a shared multiplier hold wheels at the same clock");
  end
  always_comb begin
    sh_a = ShAW'(fz_dfz);
    sh_b = ShBW'(InvFz0);
    if (active(cyc_q, StCk)) begin
      sh_a = ShAW'(fz_ck);
      sh_b = ShBW'(h_q);
    end else if (active(cyc_q, StKl)) begin
      sh_a = ShAW'(req_mu_q);
      sh_b = ShBW'(inv_h);
    end else if (active(cyc_q, StP)) begin
      sh_a = ShAW'(HalfTrack);
      sh_b = ShBW'(ck_q);
    end
    wd_a = WdAW'(lin_e);
    wd_b = WdBW'(e_w);
    if (active(cyc_q, StP)) begin
      wd_a = WdAW'(coef_q);
      wd_b = WdBW'(ck_q);
    end
  end

  // ---------------------------------------------------------------- per-wheel output registers
  for (genvar w = 0; w < Wheels; w++) begin : g_out
    logic fz_zero;
    assign fz_zero = req_fz_q[w*FzW +: FzW] == '0;
    always_ff @(posedge clk_i) begin
      if (writes(cyc_q, StCk, w)) ck_o[w*CkW +: CkW] <= ck_d;
      if (writes(cyc_q, StP, w)) begin
        // kWheelSide: right wheels +1, left wheels -1 (GainT(-gain) never saturates: gain >= 0)
        gain_o[w*GainW +: GainW] <= RightWheels[w] ? gn_d : GainW'(-signed'(gn_d));
      end
      if (writes(cyc_q, StKl, w)) begin
        klim_o[w*KlimW +: KlimW] <= (fz_zero || kl_d >= KappaMax) ? KappaMax : kl_d;
      end
      if (writes(cyc_q, StPhiO, w)) phi_o[w*PhiW +: PhiW] <= phi_d;
      if (writes(cyc_q, StGamma, w)) gamma_o[w*GammaW +: GammaW] <= gamma_d;
    end
    for (genvar k = 0; k < Horizon - 1; k++) begin : g_gm
      always_ff @(posedge clk_i) begin
        if (writes(cyc_q, StGamma + 1 + k, w)) gm_o[(k*Wheels + w)*GmW +: GmW] <= gch_d[(k+1)*GmW +: GmW];
      end
    end
    for (genvar m = 0; m < Horizon; m++) begin : g_mc
      always_ff @(posedge clk_i) begin
        if (writes(cyc_q, StM0 + m, w)) mc_o[(m*Wheels + w)*MCoefW +: MCoefW] <= mc_d[m*MCoefW +: MCoefW];
      end
    end
    for (genvar j = 0; j < Horizon; j++) begin : g_xs
      always_ff @(posedge clk_i) begin
        if (writes(cyc_q, StX0 + 1 + j, w)) xs_o[(j*Wheels + w)*XAccW +: XAccW] <= xch_d[j*XAccW +: XAccW];
      end
    end
  end
endmodule

`default_nettype wire
