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
// Architecture: one product engine and a step sequencer. The engine forms one exact signed
// product ea x eb per clock (36 x 54 bits: two 18 x 54 limb products, six 18x18 multipliers,
// the only multipliers of the block); every product of the set-up, including the Newton steps
// of the reciprocal (1/V, 1/|kappa|, 1/h, 1/y) and the polynomial of 2^f (exp_small, exp_neg), is one
// engine step. A step drives the engine's operands (an AND-OR over the one-hot step register)
// and loads its own register with the narrowing of the product into the C++ type of its
// value: most steps through one shared narrowing (AC_RND from bit NqR of the product, plus the
// step's constant addend, then AC_SAT or AC_WRAP to the step's width; each such step shifts one
// operand left so that its output LSB lands on bit NqR), the others through the rounding of
// the unit they belong to (the reciprocal's Newton words, 2^f's terms, as in fx_math.hpp) or a
// tva_fx_quant of their own (y, y^2, Phi, X_0, the series' g, MzX, the secant). The prologue (NP steps)
// runs once per request, then the wheel steps (NW each) run for wheel 0, 1, .., Wheels-1 in
// turn: prologue step p is written at edge 2 + p, wheel i's step s at edge 2 + NP + NW i + s,
// done_o after edge 1 + NP + Wheels NW (hls/alloc/cycle_model.hpp setup_cycles()). The steps,
// what each computes and their order are the tables of hls/alloc/cycle_model.hpp
// (kSetupPrologueSteps, kSetupWheelBodySteps, then the response form); the indices below are
// the package's SetupP* / SetupW* (rtl/gen/emit_setup.cpp), named as in the RTL.
// Secant stiffness (pso_mpc.hpp prediction_stiffness()): the reciprocal takes |kappa| (KappaMagT,
// left-aligned like V, h, y), the friction-limit test compares the exact |kappa| h with mu, and
// the secant has a tva_fx_quant of its own (it drops more bits than the shared narrowing's R).
// The polynomial of 2^f is summed in the step after t^3/6 (from registers), and each exp's
// shift in a step of its own or beside another step's product, so that no clock holds a product
// and a second carry chain after its rounding.
// A unit's intermediate values stay in their registers until the unit's next use (y and q of
// the reciprocal until the next normalisation, f, m / s and the 2^f terms of the exp until the
// next z). Logic per clock: the operand AND-OR, the engine (multipliers and limb adders), one
// narrowing and a register's enable.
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
  localparam int KMagW = tva_cfg_pkg::KappaMagW;
  localparam int KMagF = tva_cfg_pkg::KappaMagF;
  localparam int InvKW = tva_cfg_pkg::InvKappaW;
  localparam int InvKF = tva_cfg_pkg::InvKappaF;
  localparam int KhW = tva_cfg_pkg::KappaHW;
  localparam int KhF = tva_cfg_pkg::KappaHF;
  localparam int MuFzW = tva_cfg_pkg::MuFzW;
  localparam int MuFzF = tva_cfg_pkg::MuFzF;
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

  localparam int ZF = tva_cfg_pkg::ExpZF;
  localparam int NrW = tva_cfg_pkg::RecipNrW;
  localparam int NrF = tva_cfg_pkg::RecipNrF;
  localparam int CoW = tva_cfg_pkg::RecipCorrW;
  localparam int CoF = tva_cfg_pkg::RecipCorrF;
  localparam int SdW = tva_cfg_pkg::RecipSeedW;
  localparam int SdF = tva_cfg_pkg::RecipSeedF;
  localparam int RomBits = tva_cfg_pkg::FxRomBits;
  localparam int E2W = tva_cfg_pkg::Exp2RomW;
  localparam int E2F = tva_cfg_pkg::Exp2RomF;
  localparam int TW = tva_cfg_pkg::Exp2TW;
  localparam int TF = tva_cfg_pkg::Exp2TF;
  localparam int T2W = tva_cfg_pkg::Exp2T2W;
  localparam int T2F = tva_cfg_pkg::Exp2T2F;
  localparam int T3W = tva_cfg_pkg::Exp2T3W;
  localparam int T3F = tva_cfg_pkg::Exp2T3F;
  localparam int PolyW = tva_cfg_pkg::Exp2PolyW;
  localparam int PolyF = tva_cfg_pkg::Exp2PolyF;
  localparam int LeW = tva_cfg_pkg::Log2eW;
  localparam int LeF = tva_cfg_pkg::Log2eF;
  localparam logic [tva_cfg_pkg::Log2eW-1:0] Log2e = tva_cfg_pkg::Log2eRaw;
  localparam logic [tva_cfg_pkg::Ln2W-1:0] Ln2 = tva_cfg_pkg::Ln2Raw;
  localparam logic [tva_cfg_pkg::SixthW-1:0] Sixth = tva_cfg_pkg::SixthRaw;
  localparam logic [tva_cfg_pkg::ScaGainW-1:0] ScaGain = tva_cfg_pkg::ScaGainRaw;

  // ---------------------------------------------------------------- schedule (step tables)
  // Prologue steps (once per request; step p runs while pon_q[p]) and wheel steps (wheel i runs
  // step s while on_q[s] and wh_q = i, i = 0..Wheels-1 in turn): the indices of
  // hls/alloc/cycle_model.hpp kSetupPrologueSteps / kSetupWheelBodySteps, from the package.
  localparam int PNv  = tva_cfg_pkg::SetupPVNormalise;
  localparam int PMy1 = tva_cfg_pkg::SetupPVNewton1My;
  localparam int PNy1 = tva_cfg_pkg::SetupPVNewton1Y;
  localparam int PMy2 = tva_cfg_pkg::SetupPVNewton2My;
  localparam int PNy2 = tva_cfg_pkg::SetupPVNewton2Y;
  localparam int PDnv = tva_cfg_pkg::SetupPVDenormalise;
  localparam int PDd  = tva_cfg_pkg::SetupPScaD;
  localparam int PBts = tva_cfg_pkg::SetupPBts;
  localparam int NP   = tva_cfg_pkg::SetupPrologueSteps;
  localparam int SDfz  = tva_cfg_pkg::SetupWDfzKNormalise;
  localparam int SMyk1 = tva_cfg_pkg::SetupWKNewton1My;
  localparam int SNyk1 = tva_cfg_pkg::SetupWKNewton1Y;
  localparam int SMyk2 = tva_cfg_pkg::SetupWKNewton2My;
  localparam int SNyk2 = tva_cfg_pkg::SetupWKNewton2Y;
  localparam int SDnk  = tva_cfg_pkg::SetupWKDenormalise;
  localparam int SArg  = tva_cfg_pkg::SetupWArg;
  localparam int SLin  = tva_cfg_pkg::SetupWLin;
  localparam int SZs   = tva_cfg_pkg::SetupWEsZ;
  localparam int STs   = tva_cfg_pkg::SetupWEsT;
  localparam int ST2s  = tva_cfg_pkg::SetupWEsT2;
  localparam int STss  = tva_cfg_pkg::SetupWEsT6;
  localparam int ST3s  = tva_cfg_pkg::SetupWEsT3;
  localparam int SCoef = tva_cfg_pkg::SetupWCoefEsPoly;
  localparam int SE2s  = tva_cfg_pkg::SetupWEsRomPoly;
  localparam int SEs   = tva_cfg_pkg::SetupWEsShiftMufz;
  localparam int SH    = tva_cfg_pkg::SetupWH;
  localparam int SCk   = tva_cfg_pkg::SetupWKxHNormalise;
  localparam int SMyh1 = tva_cfg_pkg::SetupWHNewton1My;
  localparam int SNyh1 = tva_cfg_pkg::SetupWHNewton1Y;
  localparam int SMyh2 = tva_cfg_pkg::SetupWHNewton2My;
  localparam int SNyh2 = tva_cfg_pkg::SetupWHNewton2Y;
  localparam int SDnh  = tva_cfg_pkg::SetupWHDenormalise;
  localparam int SKh   = tva_cfg_pkg::SetupWKappaH;
  localparam int SSec  = tva_cfg_pkg::SetupWCkSecant;
  localparam int SP    = tva_cfg_pkg::SetupWCoefCk;
  localparam int SKl   = tva_cfg_pkg::SetupWKlim;
  localparam int SGn   = tva_cfg_pkg::SetupWGain;
  localparam int SY    = tva_cfg_pkg::SetupWY;
  localparam int SZn   = tva_cfg_pkg::SetupWEnZYNormalise;
  localparam int SMyy1 = tva_cfg_pkg::SetupWYNewton1My;
  localparam int STn   = tva_cfg_pkg::SetupWEnT;
  localparam int SNyy1 = tva_cfg_pkg::SetupWYNewton1Y;
  localparam int ST2n  = tva_cfg_pkg::SetupWEnT2;
  localparam int SMyy2 = tva_cfg_pkg::SetupWYNewton2My;
  localparam int STsn  = tva_cfg_pkg::SetupWEnT6;
  localparam int SNyy2 = tva_cfg_pkg::SetupWYNewton2Y;
  localparam int ST3n  = tva_cfg_pkg::SetupWEnT3;
  localparam int SDny  = tva_cfg_pkg::SetupWYDenormaliseEnPoly;
  localparam int SE2n  = tva_cfg_pkg::SetupWEnRomPoly;
  localparam int SY2   = tva_cfg_pkg::SetupWSerY2EnShift;
  localparam int SY3   = tva_cfg_pkg::SetupWSerY3Phi;
  localparam int ST2   = tva_cfg_pkg::SetupWSerY26;
  localparam int ST3   = tva_cfg_pkg::SetupWSerY324;
  localparam int SG    = tva_cfg_pkg::SetupWG;
  // The response form after the wheel body (cycle_model.hpp SET-UP):
  //   SGam               Gamma = b Ts g -> gamma_o (G_0)
  //   SGam + 1 + 2m      M_m = g G_m -> mc_o (m = 0..H-1)
  //   SGam + 2k          G_k = Phi G_{k-1} -> gm_o (k = 1..H-1)
  //   SX0 + 2j           X_{j+1} = Phi X_j -> xs_o (j = 0..H-1, X_0 = x0)
  //   SX0 + 2j + 1       g X_{j+1} into MzX_{j+1}'s exact sum (wheel 0 starts it, wheel
  //                      Wheels-1 rounds it -> mzx_o)
  localparam int SGam  = tva_cfg_pkg::SetupWheelBodySteps;
  localparam int SX0   = SGam + 2 * Horizon;
  localparam int NW    = SX0 + 2 * Horizon;
  // done_o after the edge that ends wheel Wheels-1's last step (hls/alloc/cycle_model.hpp
  // setup_cycles() counts the same steps).
  localparam int LastEdge = 1 + NP + Wheels * NW;
  localparam int WIdxW = $clog2(Wheels);

  if (NW != tva_cfg_pkg::SetupWheelSteps || LastEdge != tva_cfg_pkg::SetupCycles) begin : g_check_schedule
    $error("tva_setup: the response form differs from hls/alloc/cycle_model.hpp (tva_cfg_pkg::SetupCycles)");
  end
  if (GmW != GammaW || GmF != tva_cfg_pkg::GammaF || tva_cfg_pkg::GmS != tva_cfg_pkg::GammaS
      || MzXSumF != GainF + XAccF) begin : g_check_types
    $error("tva_setup: written for GmT = GammaT and MzXSumT = the exact sum of g X (pso_mpc.hpp)");
  end

  // ---------------------------------------------------------------- control
  // pon_q / on_q: one-hot step registers of the prologue and of the wheel steps; wh_q the wheel.
  logic [NP-1:0]    pon_q;
  logic [NW-1:0]    on_q;
  logic [WIdxW-1:0] wh_q;
  logic             busy, load, last, done_q;
  assign busy = (|pon_q) || (|on_q);
  assign load = start_i && !busy;
  assign last = on_q[NW-1] && wh_q == WIdxW'(Wheels - 1);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      pon_q <= '0;
      on_q <= '0;
      wh_q <= '0;
      done_q <= 1'b0;
    end else begin
      done_q <= last;
      pon_q <= {pon_q[NP-2:0], load};
      on_q <= {on_q[NW-2:0], pon_q[NP-1] || (on_q[NW-1] && !last)};
      if (load) wh_q <= '0;
      else if (on_q[NW-1]) wh_q <= wh_q + WIdxW'(1);
    end
  end
  assign done_o = done_q;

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

  // request fields of the running wheel
  logic [FzW-1:0]    fz_w;
  logic [KappaW-1:0] kappa_w;
  logic [TorqueW-1:0] tprev_w;
  logic              fz_zero;
  always_comb begin
    fz_w = req_fz_q[0 +: FzW];
    kappa_w = req_kappa_q[0 +: KappaW];
    tprev_w = req_tprev_q[0 +: TorqueW];
    for (int i = 1; i < Wheels; i++) begin
      if (wh_q == WIdxW'(i)) begin
        fz_w = req_fz_q[i*FzW +: FzW];
        kappa_w = req_kappa_q[i*KappaW +: KappaW];
        tprev_w = req_tprev_q[i*TorqueW +: TorqueW];
      end
    end
  end
  assign fz_zero = fz_w == '0;
  // |kappa| (KappaMagT: KappaT's pattern unsigned, so |min| is exact)
  logic [KMagW-1:0] kmag;
  assign kmag = kappa_w[KappaW-1] ? KMagW'(KappaW'(0) - kappa_w) : KMagW'(kappa_w);
  if (KMagW != KappaW || KMagF != KappaF) begin : g_check_kmag
    $error("tva_setup: KappaMagT is KappaT's pattern unsigned (config.hpp)");
  end

  // ---------------------------------------------------------------- the product engine
  // One exact signed product ea x eb per clock (ea unsigned, EaW bits; eb signed, EbW bits):
  // ea's low and high limbs (unsigned) each times eb on LimbW x LimbW multipliers in limbs
  // (tva_mul_limbs: ceil(EbW / LimbW) each). A step drives ea with an unsigned operand
  // (zero-extended; a signed constant as its magnitude, its sign moved onto eb) and eb with the
  // other (zero- or sign-extended) and takes the low AW + BW bits of ep as its
  // exact product (the ac_fixed product: AW + BW bits, the fraction bits added), which its own
  // narrowing (tva_fx_quant or the unit's rounding) turns into its register's type.
  localparam int LimbW = tva_cfg_pkg::LimbW;  // one Stratix III 18x18 multiplier operand
  localparam int EaW = 2 * LimbW;             // widest A operand: 36 (mu Fz of the secant, unsigned)
  localparam int EbW = 3 * LimbW;             // widest B operand: 53 (coef Ck, unsigned)
  localparam int EpW = EaW + EbW;
  logic [EaW-1:0] ea;
  logic [EbW-1:0] eb;
  logic [LimbW+EbW-1:0] ep_lo, ep_hi;
  logic [EpW-1:0] ep;
  tva_mul_limbs #(.AW(LimbW), .AS(1'b0), .BW(EbW), .BS(1'b1), .LimbW(LimbW)) u_mul_lo (
    .a_i(ea[LimbW-1:0]), .b_i(eb), .y_o(ep_lo));
  tva_mul_limbs #(.AW(EaW - LimbW), .AS(1'b0), .BW(EbW), .BS(1'b1), .LimbW(LimbW)) u_mul_hi (
    .a_i(ea[EaW-1:LimbW]), .b_i(eb), .y_o(ep_hi));
  assign ep = EpW'(signed'(ep_lo)) + (EpW'(signed'(ep_hi)) <<< LimbW);
  logic unused_ep;
  assign unused_ep = ^ep;  // each step reads its own low bits

  // Shared narrowing (end of the file): the steps marked N in the operand list below drive the
  // engine with one operand shifted left so that their product's output LSB lands on bit NqR
  // of ep; one rounding (AC_RND) of ep from bit NqR and one clamp (AC_SAT) to the step's output
  // width and signedness give nq_out, which the step's register takes (its low bits).
  localparam int NqOW1 = (MzW > InvSpeedW) ? MzW : InvSpeedW;
  localparam int NqOW2 = (InvHW > InvYW) ? ((InvHW > InvKW) ? InvHW : InvKW) : ((InvYW > InvKW) ? InvYW : InvKW);
  localparam int NqOW3 = (CkW > XAccW) ? CkW : XAccW;
  localparam int NqOW4 = (HW > GRatioW) ? HW : GRatioW;
  localparam int NqOW5 = (NqOW1 > NqOW2) ? NqOW1 : NqOW2;
  localparam int NqOW6 = (NqOW3 > NqOW4) ? NqOW3 : NqOW4;
  localparam int NqOW = (NqOW5 > NqOW6) ? NqOW5 : NqOW6;  // ExpArg, BTs, Klim, Gain, Gamma, Gm, MCoef: 18, 20 (checked)
  logic [NqOW-1:0] nq_out;

  // ---------------------------------------------------------------- once per request
  // Tt clamp and status, x0 (= kappa), Mz_ref in kNm: written at edge 2 (PNv); the t_prev clamp
  // of each wheel at its step SDfz.
  logic [TotalW-1:0]         ttc_d;
  logic [StatusW-1:0]        status_d;
  logic [TorqueW-1:0]        tprev_d;  // the running wheel's (written at its step SDfz)
  localparam int MzPW = MzRefW + tva_cfg_pkg::InvScaleW;
  localparam int MzPF = tva_cfg_pkg::MzRefF + tva_cfg_pkg::InvScaleF;
  logic [MzW-1:0] mzr_d;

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

  assign tprev_d = (signed'(tprev_w) > signed'(TeMax)) ? TeMax
                 : ((signed'(tprev_w) < -signed'(TeMax)) ? TorqueW'(-signed'(TeMax)) : tprev_w);

  assign mzr_d = nq_out[MzW-1:0];  // shared narrowing (below)

  always_ff @(posedge clk_i) begin
    if (pon_q[PNv]) begin
      ttc_o <= ttc_d;
      status_o <= status_d;
      x0_o <= req_kappa_q;
      mzr_o <= mzr_d;
    end
  end

  // SCA warm start: D = Mz_ref ScaGain from the engine at PDd, Tt_c (ttc_d, held with the request)
  tva_setup_sca u_sca (.clk_i(clk_i), .load_i(pon_q[PDd]), .ttc_i(ttc_d),
                       .dd_p_i(ep[MzRefW+tva_cfg_pkg::ScaGainW-1:0]), .sca_o(sca_o));

  // ---------------------------------------------------------------- reciprocal (1/V, 1/h, 1/y)
  // fxm::recip on the engine: an input left-aligned in RecCoreW bits (the widest of V, h, y)
  // gives that format's q and mantissa reciprocal (one core for every format); the normalising step
  // writes m, {x == 0, q} and the seed y0; each Newton step is two engine steps (m y into
  // RecipCorr, AC_RND / AC_SAT, corr = 2 - m y clamped at 0; y corr into RecipNr, AC_RND /
  // AC_SAT); a denormalising step per format (below) reads y and q.
  localparam int RecCoreW = (SpeedW > HW) ? ((SpeedW > YW) ? SpeedW : YW) : ((HW > YW) ? HW : YW);  // >= KMagW (checked)
  localparam int RecQW = $clog2(RecCoreW);
  localparam int RecQzW = RecQW + 1;
  localparam int PmW = RecCoreW + NrW;              // m y, exact, (RecCoreW-1) + NrF frac bits
  localparam int DMy = (RecCoreW - 1) + NrF - CoF;  // bits AC_RND drops into RecipCorr
  localparam int PmRW = PmW - DMy + 1;
  localparam int PyW = NrW + CoW;                   // y corr, exact, NrF + CoF frac bits
  localparam int PyRW = PyW - CoF + 1;
  localparam logic [CoW-1:0] Two = CoW'(1) << (CoF + 1);
  if (DMy < 1 || NrF < SdF || NrW - NrF < SdW - SdF || tva_cfg_pkg::RecipNewtonSteps != 2 || KMagW > RecCoreW) begin : g_check_recip
    $error("tva_setup: reciprocal word lengths or Newton steps outside what the step table is written for");
  end
  logic                 rec_norm, rec_my, rec_ny;
  logic [RecCoreW-1:0]  rec_x, rm_d, rm_q;
  logic [RecQW-1:0]     rq_d;
  logic [RecQzW-1:0]    rqz_q;
  logic [SdW-1:0]       seed;
  logic [NrW-1:0]       ry_q;
  logic [CoW-1:0]       corr_q;
  logic [SpeedW-1:0]    v_c;
  logic [HW-1:0]        h_q;
  logic [YW-1:0]        y_q;
  assign v_c = (req_v_q < VMin) ? VMin : req_v_q;
  assign rec_norm = pon_q[PNv] || on_q[SDfz] || on_q[SCk] || on_q[SZn];
  assign rec_my = pon_q[PMy1] || pon_q[PMy2] || on_q[SMyk1] || on_q[SMyk2] || on_q[SMyh1] || on_q[SMyh2]
               || on_q[SMyy1] || on_q[SMyy2];
  assign rec_ny = pon_q[PNy1] || pon_q[PNy2] || on_q[SNyk1] || on_q[SNyk2] || on_q[SNyh1] || on_q[SNyh2]
               || on_q[SNyy1] || on_q[SNyy2];
  always_comb begin
    rec_x = {y_q, {(RecCoreW - YW){1'b0}}};
    if (pon_q[PNv]) rec_x = {v_c, {(RecCoreW - SpeedW){1'b0}}};
    else if (on_q[SDfz]) rec_x = RecCoreW'({kmag, {(RecCoreW - KMagW){1'b0}}});
    else if (on_q[SCk]) rec_x = {h_q, {(RecCoreW - HW){1'b0}}};
    rq_d = '0;
    for (int k = 0; k < RecCoreW; k++) begin
      if (rec_x[k]) rq_d = RecQW'(RecCoreW - 1 - k);  // the highest set bit wins
    end
    rm_d = rec_x << rq_d;
  end
  tva_fx_recip_seed_rom u_seed_rom (.addr_i(rm_d[RecCoreW-2 -: RomBits]), .data_o(seed));
  // Newton narrowings of the engine's product
  logic [PmW-1:0]  pm;
  logic [PmRW-1:0] pm_r;
  logic [CoW-1:0]  my;
  logic [PyW-1:0]  py;
  logic [PyRW-1:0] py_r;
  assign pm = ep[PmW-1:0];
  // (rounding: floor(v 2^-D) + bit D-1 of v, an adder of the kept bits only; saturation: any bit
  // above the type's width)
  assign pm_r = PmRW'(pm[PmW-1:DMy]) + PmRW'(pm[DMy-1]);
  assign my = (|pm_r[PmRW-1:CoW]) ? '1 : pm_r[CoW-1:0];
  assign py = ep[PyW-1:0];
  assign py_r = PyRW'(py[PyW-1:CoF]) + PyRW'(py[CoF-1]);
  always_ff @(posedge clk_i) begin
    if (rec_norm) begin
      rm_q <= rm_d;
      rqz_q <= {rec_x == '0, rq_d};
      ry_q <= NrW'(seed) << (NrF - SdF);  // RecipSeed -> RecipNr: exact
    end
    if (rec_my) corr_q <= (my > Two) ? '0 : Two - my;
    if (rec_ny) ry_q <= (|py_r[PyRW-1:NrW]) ? '1 : py_r[NrW-1:0];
  end
  // Denormalisation (PDnv, SDnh, SDny): 1/x = y 2^(F-p) = (y << q) 2^-(NrF + I - 1); the engine
  // forms y << q exactly as y x 2^q (q < the format's width, so it fits NrW + InW - 1 bits), and
  // the format's narrowing rounds it (AC_RND) into Out and clamps it (AC_SAT); x = 0 -> all ones
  // (as fxm::recip).
  logic                rec_zero;
  logic [RecCoreW-1:0] rec_pow;  // 2^q
  assign rec_zero = rqz_q[RecQzW-1];
  assign rec_pow = RecCoreW'(1) << rqz_q[RecQW-1:0];
  localparam int BigVW = NrW + SpeedW - 1;
  localparam int BigVF = NrF + (SpeedW - tva_cfg_pkg::SpeedF) - 1;
  localparam int BigHW = NrW + HW - 1;
  localparam int BigHF = NrF + (HW - HF) - 1;
  localparam int BigKW = NrW + KMagW - 1;
  localparam int BigKF = NrF + (KMagW - KMagF) - 1;
  localparam int BigYW = NrW + YW - 1;
  localparam int BigYF = NrF + (YW - YF) - 1;
  logic [InvSpeedW-1:0] inv_v_d, inv_v;
  logic [InvHW-1:0]     inv_h_d, inv_h;
  logic [InvYW-1:0]     inv_y_d, inv_y;
  logic [InvKW-1:0]     inv_k_d, inv_k;
  assign inv_v_d = nq_out[InvSpeedW-1:0];  // shared narrowing (below)
  assign inv_h_d = nq_out[InvHW-1:0];  // shared narrowing (below)
  assign inv_y_d = nq_out[InvYW-1:0];  // shared narrowing (below)
  assign inv_k_d = nq_out[InvKW-1:0];  // shared narrowing (below)
  logic rec_dn;
  assign rec_dn = pon_q[PDnv] || on_q[SDnk] || on_q[SDnh] || on_q[SDny];
  always_ff @(posedge clk_i) begin
    if (pon_q[PDnv]) inv_v <= rec_zero ? '1 : inv_v_d;
    if (on_q[SDnh]) inv_h <= rec_zero ? '1 : inv_h_d;
    if (on_q[SDny]) inv_y <= rec_zero ? '1 : inv_y_d;
    if (on_q[SDnk]) inv_k <= rec_zero ? '1 : inv_k_d;  // |kappa| = 0: unused (never past the limit)
  end

  // b Ts = BTsCoef / V
  localparam int BtsPW = tva_cfg_pkg::BTsCoefW + InvSpeedW;
  localparam int BtsPF = tva_cfg_pkg::BTsCoefF + InvSpeedF;
  logic [BTsW-1:0] bts_d, bts_q;
  assign bts_d = nq_out[BTsW-1:0];  // shared narrowing (below)
  always_ff @(posedge clk_i) begin
    if (pon_q[PBts]) bts_q <= bts_d;
    if (last) inv_v_o <= inv_v;
  end

  // ---------------------------------------------------------------- exp_small and exp_neg
  // fxm::exp_small / exp_neg on the engine: the first step narrows z = x log2 e (exp_small, AC_RND
  // AC_SAT into ExpSmallZI + ExpZF signed bits: f and m) or -z = -(y log2 e) (exp_neg: f and
  // the right shift s = -m, zero when s > PhiWideF + 1); exp2_frac's four products follow (t,
  // t^2, t/6, t^3/6 with the polynomial, ROM x polynomial; each the C++ type's AC_RND + wrap),
  // then a step without product shifts, rounds and clamps 2^f into the unit's Out.
  // exp_small's first step (fxm::exp_small: z = x log2 e)
  localparam int ZIs  = tva_cfg_pkg::ExpSmallZI;
  localparam int ZWs  = ZIs + ZF;
  localparam int PWs  = ExpArgW + LeW + 1;
  localparam int DZs  = tva_cfg_pkg::ExpArgF + LeF - ZF;
  // exp_neg's first step (fxm::exp_neg: -z = -y log2 e, input YT)
  localparam int ZIn  = ((YW - YF) > 0 ? (YW - YF) : 0) + tva_cfg_pkg::ExpNegZGuard;
  localparam int ZWn  = ZIn + ZF;
  localparam int PWn  = YW + LeW;
  localparam int DZn  = YF + LeF - ZF;
  // exp2_frac
  localparam int LoW  = ZF - RomBits;
  localparam int PtW  = LoW + tva_cfg_pkg::Ln2W;
  localparam int DT   = ZF + tva_cfg_pkg::Ln2F - TF;
  localparam int Pt2W = 2 * TW;
  localparam int DT2  = 2 * TF - T2F;
  localparam int TsW  = TW + tva_cfg_pkg::SixthW;
  localparam int Pt3W = T2W + TsW;
  localparam int DT3  = T2F + TF + tva_cfg_pkg::SixthF - T3F;
  localparam int PSumF = (TF > T2F) ? ((TF > T3F) ? TF : T3F) : ((T2F > T3F) ? T2F : T3F);
  localparam int PSumW = PSumF + 2;
  localparam int DPoly = PSumF - PolyF;
  localparam int PrW  = E2W + PolyW;
  localparam int DPr  = E2F + PolyF - tva_cfg_pkg::Exp2ProdF;
  // shift words of the C++ (WideT)
  localparam int WFs  = E2F + tva_cfg_pkg::ExpWideGuard;
  localparam int WWs  = tva_cfg_pkg::ExpSmallWideI + WFs;
  localparam int DOs  = WFs - tva_cfg_pkg::ExpSmallF;
  localparam int RWs  = WWs - DOs + 1;
  localparam int WFn  = E2F + PhiWideF + tva_cfg_pkg::ExpWideGuard;
  localparam int WWn  = tva_cfg_pkg::ExpNegWideI + WFn;
  localparam int DOn  = WFn - PhiWideF;
  localparam int RWn  = WWn - DOn + 1;
  if (tva_cfg_pkg::Exp2ProdW != E2W || tva_cfg_pkg::Exp2ProdF != E2F || DZs < 1 || DZn < 1 || PWs < ZWs
      || PWn < ZWn || DT < 1 || DT2 < 1 || DT3 < 1 || DPoly < 1 || DPr < 1 || DOs < 1 || DOn < 1
      || ExpArgW - tva_cfg_pkg::ExpArgF > 1) begin : g_check_exp
    $error("tva_setup: exp word lengths outside the range the step table is written for");
  end

  logic [ZF-1:0]  ef_q;        // f of the running exp
  logic [ZIs-1:0] esm_q;       // exp_small: m
  // exp_neg's shift s matters only up to PhiWideF + 1 (beyond, the result is 0: enz_q), so its
  // register and shifter take SnW bits
  localparam int SnW = $clog2(PhiWideF + 2);
  logic [SnW-1:0] ens_q;       // exp_neg: s (when s <= PhiWideF + 1)
  logic           enz_q;       // exp_neg: s > PhiWideF + 1 (result 0)
  logic [TW-1:0]  et_q;
  logic [T2W-1:0] et2_q;
  logic [TsW-1:0] ets_q;
  logic [T3W-1:0] et3_q;
  logic [PolyW-1:0] epoly_q;
  logic [E2W-1:0] ee2_q;
  logic [E2W-1:0] rom;
  tva_fx_exp2_rom u_exp2_rom (.addr_i(ef_q[ZF-1 -: RomBits]), .data_o(rom));

  // exp_small z
  logic signed [PWs-1:0] zps, zrs;
  logic [PWs-ZWs:0]      zrs_hi;
  logic [ZWs-1:0]        zs;
  assign zps = PWs'(signed'(ep[PWs-2:0]));
  logic signed [PWs-DZs-1:0] zrs_n;  // the kept bits, rounded (zps has a headroom bit)
  assign zrs_n = signed'(zps[PWs-1:DZs]) + signed'((PWs - DZs)'(zps[DZs-1]));
  assign zrs = PWs'(zrs_n);
  assign zrs_hi = zrs[PWs-1:ZWs-1];
  assign zs = (&zrs_hi || ~|zrs_hi) ? zrs[ZWs-1:0]
            : (zrs[PWs-1] ? {1'b1, {(ZWs-1){1'b0}}} : {1'b0, {(ZWs-1){1'b1}}});
  // exp_neg -z
  logic signed [PWn:0] npn, nrn;
  logic [PWn-ZWn+1:0]  nrn_hi;
  logic [ZWn-1:0]      nzn;
  logic [ZIn-1:0]      sn_d;
  assign npn = -signed'({1'b0, ep[PWn-1:0]});
  logic signed [PWn-DZn:0] nrn_n;  // the kept bits, rounded (npn <= 0 has a headroom bit)
  assign nrn_n = signed'(npn[PWn:DZn]) + signed'((PWn - DZn + 1)'(npn[DZn-1]));
  assign nrn = (PWn + 1)'(nrn_n);
  assign nrn_hi = nrn[PWn:ZWn-1];
  assign nzn = (&nrn_hi || ~|nrn_hi) ? nrn[ZWn-1:0]
             : (nrn[PWn] ? {1'b1, {(ZWn-1){1'b0}}} : {1'b0, {(ZWn-1){1'b1}}});
  assign sn_d = ZIn'(0) - nzn[ZWn-1:ZF];
  // exp2_frac narrowings
  logic [TW-1:0]    t_d;
  logic [T2W-1:0]   t2_d;
  logic [T3W-1:0]   t3_d;
  logic [PSumW-1:0] psum;
  logic [PolyW-1:0] poly_d;
  logic [E2W-1:0]   e2_d;
  // (AC_RND then wrap: floor(v 2^-D) + bit D-1 of v, in the type's width)
  assign t_d = TW'(ep[PtW-1:DT]) + TW'(ep[DT-1]);
  assign t2_d = T2W'(ep[Pt2W-1:DT2]) + T2W'(ep[DT2-1]);
  assign t3_d = T3W'(ep[Pt3W-1:DT3]) + T3W'(ep[DT3-1]);
  // 1 + t + (t2 >> 1) + t3s: ac_fixed '>>' keeps t2's type, so t2's LSB is dropped (from the
  // registers, in the step after t3s)
  assign psum = (PSumW'(1) << PSumF) + (PSumW'(et_q) << (PSumF - TF))
              + ((PSumW'(et2_q) >> 1) << (PSumF - T2F)) + (PSumW'(et3_q) << (PSumF - T3F));
  assign poly_d = PolyW'(psum[PSumW-1:DPoly]) + PolyW'(psum[DPoly-1]);
  assign e2_d = E2W'(ep[PrW-1:DPr]) + E2W'(ep[DPr-1]);
  // shift, round, clamp (steps without product)
  logic [WWs-1:0]       ws0, wss;
  logic [ZIs-1:0]       msn;
  logic [RWs-1:0]       rs;
  logic [ExpSmallW-1:0] es_d, e_q;
  assign ws0 = WWs'(ee2_q) << (WFs - E2F);
  assign msn = ZIs'(0) - esm_q;
  assign wss = esm_q[ZIs-1] ? (ws0 >> msn) : (ws0 << esm_q);
  assign rs = RWs'(wss[WWs-1:DOs]) + RWs'(wss[DOs-1]);
  assign es_d = (|rs[RWs-1:ExpSmallW]) ? '1 : rs[ExpSmallW-1:0];
  logic [WWn-1:0]      wsn;
  logic [RWn-1:0]      rn;
  logic [PhiWideW-1:0] en_d, phiw_q;
  assign wsn = (WWn'(ee2_q) << (WFn - E2F)) >> ens_q;
  assign rn = RWn'(wsn[WWn-1:DOn]) + RWn'(wsn[DOn-1]);
  assign en_d = enz_q ? '0 : ((|rn[RWn-1:PhiWideW]) ? '1 : rn[PhiWideW-1:0]);

  logic exp_t, exp_t2, exp_ts, exp_t3, exp_e2;
  assign exp_t = on_q[STs] || on_q[STn];
  assign exp_t2 = on_q[ST2s] || on_q[ST2n];
  assign exp_ts = on_q[STss] || on_q[STsn];
  assign exp_t3 = on_q[ST3s] || on_q[ST3n];
  assign exp_e2 = on_q[SE2s] || on_q[SE2n];
  always_ff @(posedge clk_i) begin
    if (on_q[SZs]) begin
      ef_q <= zs[ZF-1:0];
      esm_q <= zs[ZWs-1:ZF];
    end
    if (on_q[SZn]) begin
      ef_q <= nzn[ZF-1:0];
      ens_q <= sn_d[SnW-1:0];
      enz_q <= 32'(sn_d) > PhiWideF + 1;
    end
    if (exp_t) et_q <= t_d;
    if (exp_t2) et2_q <= t2_d;
    if (exp_ts) ets_q <= ep[TsW-1:0];
    if (exp_t3) et3_q <= t3_d;
    if (on_q[SCoef] || on_q[SDny]) epoly_q <= poly_d;
    if (exp_e2) ee2_q <= e2_d;
    if (on_q[SEs]) e_q <= es_d;
    if (on_q[SY2]) phiw_q <= en_d;
  end

  // ---------------------------------------------------------------- wheel steps' narrowings
  // dfz = Fz InvFz0 - 1 (product F = FzF + InvFz0F; minus one: two more bits, exact)
  localparam int DfzPW = FzW + tva_cfg_pkg::InvFz0W;
  localparam int DfzPF = FzF + tva_cfg_pkg::InvFz0F;
  localparam int DfzSW = DfzPW + 2;
  logic [DfzW-1:0]         dfz_d, dfz_q;
  assign dfz_d = nq_out[DfzW-1:0];  // shared narrowing (below; the -1 as its addend)

  // arg = pkx3 dfz; lin = pkx1 + pkx2 dfz (pkx1 aligned to the product's fraction bits)
  localparam int ArgPW = tva_cfg_pkg::Pkx3W + DfzW;
  localparam int ArgPF = tva_cfg_pkg::Pkx3F + DfzF;
  localparam int LinPW = tva_cfg_pkg::Pkx2W + DfzW;
  localparam int LinPF = tva_cfg_pkg::Pkx2F + DfzF;
  localparam int LinAl = LinPF - tva_cfg_pkg::Pkx1F;  // pkx1's left shift (>= 0)
  localparam int LinSW = ((LinPW > tva_cfg_pkg::Pkx1W + LinAl) ? LinPW : tva_cfg_pkg::Pkx1W + LinAl) + 1;
  logic [ExpArgW-1:0]      arg_d, arg_q;
  logic [LinW-1:0]         lin_d, lin_q;
  assign arg_d = nq_out[ExpArgW-1:0];  // shared narrowing (below)
  assign lin_d = nq_out[LinW-1:0];  // shared narrowing (below; pkx1 as its addend)

  // coef = c1 + c2 (kappa + 1) (kappa + 1: one more bit, exact; c1 aligned to the product's
  // fraction bits)
  localparam int K1W = KappaW + 1;
  localparam int C2PW = tva_cfg_pkg::ATsC2W + K1W;
  localparam int C2PF = tva_cfg_pkg::ATsC2F + KappaF;
  localparam int C1Al = C2PF - tva_cfg_pkg::ATsC1F;  // c1's left shift (>= 0)
  localparam int CoefSW = ((C2PW > tva_cfg_pkg::ATsC1W + 1 + C1Al) ? C2PW : tva_cfg_pkg::ATsC1W + 1 + C1Al) + 1;
  logic signed [K1W-1:0]    k1;
  logic [CoefW-1:0]         coef_d, coef_q;
  assign k1 = K1W'(signed'(kappa_w)) + (K1W'(1) <<< KappaF);
  assign coef_d = nq_out[CoefW-1:0];  // shared narrowing (below; c1 as its addend)

  // h = lin exp(arg)
  localparam int HPW = LinW + ExpSmallW;
  localparam int HPF = LinF + tva_cfg_pkg::ExpSmallF;
  logic [HW-1:0] h_d;
  assign h_d = nq_out[HW-1:0];  // shared narrowing (below)

  // Kx = Fz h (Ck below the friction limit)
  localparam int CkPW = FzW + HW;
  localparam int CkPF = FzF + HF;
  logic [CkW-1:0] ck_d, ck_q;
  assign ck_d = nq_out[CkW-1:0];  // shared narrowing (below)

  // secant stiffness (pso_mpc.hpp prediction_stiffness()): mu Fz exact at SEs (the engine forms
  // (mu << ShKl) Fz, SKl's and SDfz's operands); past = Fz > 0 and |kappa| h > mu, exact, at SKh;
  // at SSec Ck = CkT(mu Fz (1/|kappa|)) (AC_RND, AC_SAT) if past, else Kx (ck_q from SCk)
  localparam int SecPW = MuFzW + InvKW;
  localparam int SecPF = MuFzF + InvKF;
  logic [MuFzW-1:0] mufz_q;
  logic             past, past_q;
  logic [CkW-1:0]   sec_d, ck_sel;
  assign past = !fz_zero && (ep[KhW-1:0] > (KhW'(req_mu_q) << (KhF - tva_cfg_pkg::MuF)));
  tva_fx_quant #(.InW(SecPW), .InF(SecPF), .InS(1'b0), .OutW(CkW), .OutF(CkF), .OutS(1'b0), .Round(1), .Sat(1'b1)) u_sec_q (
    .a_i(ep[SecPW-1:0]), .y_o(sec_d));
  assign ck_sel = past_q ? sec_d : ck_q;
  if (MuFzW != MuW + FzW || MuFzF != tva_cfg_pkg::MuF + FzF || KhW != KMagW + HW || KhF != KMagF + HF
      || KhF < tva_cfg_pkg::MuF || MuFzW > EaW || InvKW >= EbW || SecPW > EpW
      || tva_cfg_pkg::KappaHS != 0 || tva_cfg_pkg::MuFzS != 0 || tva_cfg_pkg::InvKappaS != 0) begin : g_check_secant
    $error("tva_setup: secant stiffness types differ from what the steps are written for (pso_mpc.hpp)");
  end

  // coef Ck (exact)
  localparam int PPW = CoefW + CkW;
  localparam int PPF = CoefF + CkF;
  logic [PPW-1:0] p_q;

  // kl = mu / h
  localparam int KlPW = MuW + InvHW;
  localparam int KlPF = tva_cfg_pkg::MuF + tva_cfg_pkg::InvHF;
  logic [KlimW-1:0] kl_d;
  assign kl_d = nq_out[KlimW-1:0];  // shared narrowing (below)

  // gain = (d/2) Ck, sign by wheel side
  localparam int GnPW = tva_cfg_pkg::HalfTrackW + CkW;
  localparam int GnPF = tva_cfg_pkg::HalfTrackF + CkF;
  logic [GainW-1:0] gn_d, gain_d, gain_q, gmag_q;  // gmag_q = gn_d >= 0
  assign gn_d = nq_out[GainW-1:0];  // shared narrowing (below)
  // kWheelSide: right wheels +1, left wheels -1 (GainT(-gain) never saturates: gain >= 0)
  assign gain_d = RightWheels[wh_q] ? gn_d : GainW'(-signed'(gn_d));

  // y = (coef Ck) / V
  localparam int YPW = PPW + InvSpeedW;
  localparam int YPF = PPF + InvSpeedF;
  logic [YW-1:0] y_d;
  tva_fx_quant #(.InW(YPW), .InF(YPF), .InS(1'b0), .OutW(YW), .OutF(YF), .OutS(1'b0), .Round(1), .Sat(1'b1)) u_y_q (
    .a_i(ep[YPW-1:0]), .y_o(y_d));

  // Phi = PhiT(exp(-y))
  logic [PhiW-1:0] phi_d, phi_q;
  tva_fx_quant #(.InW(PhiWideW), .InF(PhiWideF), .InS(1'b0), .OutW(PhiW), .OutF(tva_cfg_pkg::PhiF), .OutS(1'b0), .Round(1), .Sat(1'b1))
    u_phi_q (.a_i(phiw_q), .y_o(phi_d));

  // series branch: y < 2^SmallYLog2 <=> the bits of y from YLoW up are zero; there y equals its
  // low YLoW bits, so the series uses only those. y2 = Y2T(y y), y3 = Y3T(y2 y) (RND, WRAP).
  localparam int YLoW = YF + tva_cfg_pkg::SmallYLog2;
  logic            y_small;
  logic [YLoW-1:0] ylo;
  logic [Y2W-1:0]  y2_d, y2_q;
  logic [Y3W-1:0]  y3_d, y3_q;
  assign y_small = y_q[YW-1:YLoW] == '0;
  assign ylo = y_q[YLoW-1:0];
  tva_fx_quant #(.InW(2 * YLoW), .InF(2 * YF), .InS(1'b0), .OutW(Y2W), .OutF(Y2F), .OutS(1'b0), .Round(1), .Sat(1'b0)) u_y2_q (
    .a_i(ep[2*YLoW-1:0]), .y_o(y2_d));
  assign y3_d = nq_out[Y3W-1:0];  // shared narrowing (below; AC_WRAP)

  // g = 1 - y/2 + y2/6 - y3/24 (series, all terms aligned to SerF fraction bits, exact)
  //  or (1 - exp(-y)) / y (1 - exp(-y): two more bits, signed, exact)
  localparam int T1F = YF + 1;                                        // y * 1/2
  localparam int ST2F = Y2F + tva_cfg_pkg::SerSixthF;                 // y2 * 1/6
  localparam int ST3F = Y3F + tva_cfg_pkg::SerTwentyFourthF;          // y3 * 1/24
  localparam int SerF12 = (T1F > ST2F) ? T1F : ST2F;
  localparam int SerF = (SerF12 > ST3F) ? SerF12 : ST3F;
  localparam int SerSW = SerF + 4;  // |terms| < 2, so SerF + 4 bits hold the sum exactly
  localparam int T2PW = Y2W + tva_cfg_pkg::SerSixthW;
  localparam int T3PW = Y3W + tva_cfg_pkg::SerTwentyFourthW;
  localparam int OmpW = PhiWideW + 2;
  localparam int GrPW = OmpW + InvYW;
  localparam int GrPF = PhiWideF + tva_cfg_pkg::InvYF;
  logic [T2PW-1:0]         st2_q;
  logic [T3PW-1:0]         st3_q;
  logic signed [SerSW-1:0] ser_s;
  logic [GRatioW-1:0]      gs_d, gr_d, g_q;
  logic signed [OmpW-1:0]  omp;
  assign ser_s = (SerSW'(1) <<< SerF)
               - (signed'(SerSW'(ylo)) <<< (SerF - T1F))
               + (signed'(SerSW'(st2_q)) <<< (SerF - ST2F))
               - (signed'(SerSW'(st3_q)) <<< (SerF - ST3F));
  tva_fx_quant #(.InW(SerSW), .InF(SerF), .InS(1'b1), .OutW(GRatioW), .OutF(GRatioF), .OutS(1'b0), .Round(1), .Sat(1'b1)) u_gs_q (
    .a_i(ser_s), .y_o(gs_d));
  assign omp = (OmpW'(1) <<< PhiWideF) - signed'(OmpW'(phiw_q));
  assign gr_d = nq_out[GRatioW-1:0];  // shared narrowing (below)

  // Gamma = b Ts g
  localparam int GmPW = BTsW + GRatioW;
  localparam int GmPF = tva_cfg_pkg::BTsF + GRatioF;
  logic [GammaW-1:0] gamma_d;
  assign gamma_d = nq_out[GammaW-1:0];  // shared narrowing (below)

  // ---------------------------------------------------------------- response form
  // G_k = GmT(Phi G_{k-1}) (F = PhiF + GmF, GmT = GammaT); M_m = MCoefT(g G_m) (F = GainF + GmF,
  // signed); X_0 = XAccT(x0), X_{j+1} = XAccT(Phi X_j) (F = PhiF + XAccF); MzX_{j+1} =
  // MzAccT(sum_i g_i X_{j+1,i}) (F = GainF + XAccF = MzXSumF, the sum exact in MzXSumT whatever
  // the order). gk_q holds the running wheel's last G, xk_q its last X.
  localparam int GkPW = PhiW + GmW;
  localparam int MmPW = GainW + GmW;
  localparam int XjPW = PhiW + XAccW;
  localparam int GxPW = GainW + XAccW;
  logic st_gk, st_mm, st_xj, st_gx, st_x0;
  logic [GmW-1:0]    gk_d, gk_q;
  logic [MCoefW-1:0] mm_d;
  logic [XAccW-1:0]  xs0, xj_d, xk_q;
  always_comb begin
    st_gk = 1'b0;
    st_mm = 1'b0;
    st_xj = 1'b0;
    st_gx = 1'b0;
    for (int k = 1; k < Horizon; k++) st_gk = st_gk | on_q[SGam + 2 * k];
    for (int m = 0; m < Horizon; m++) st_mm = st_mm | on_q[SGam + 1 + 2 * m];
    for (int j = 0; j < Horizon; j++) begin
      st_xj = st_xj | on_q[SX0 + 2 * j];
      st_gx = st_gx | on_q[SX0 + 2 * j + 1];
    end
  end
  assign st_x0 = on_q[SX0];
  assign gk_d = nq_out[GmW-1:0];  // shared narrowing (below)
  assign mm_d = nq_out[MCoefW-1:0];  // shared narrowing (below)
  tva_fx_quant #(.InW(KappaW), .InF(KappaF), .InS(1'b1), .OutW(XAccW), .OutF(XAccF), .OutS(1'b1), .Round(1), .Sat(1'b1))
    u_xs0_q (.a_i(kappa_w), .y_o(xs0));
  assign xj_d = nq_out[XAccW-1:0];  // shared narrowing (below)
  // MzX sums: entry j accumulates at SX0 + 2j + 1 (wheel 0 starts it)
  logic [MzXSumW-1:0] gx_sum;
  logic [MzAccW-1:0]  mzx_d;
  logic [Horizon*MzXSumW-1:0] acc_q;
  logic [MzXSumW-1:0] acc_j;
  always_comb begin
    acc_j = '0;
    for (int j = 0; j < Horizon; j++) begin
      if (on_q[SX0 + 2 * j + 1] && wh_q != '0) acc_j = acc_q[j*MzXSumW +: MzXSumW];
    end
  end
  assign gx_sum = acc_j + MzXSumW'(signed'(ep[GxPW-1:0]));
  tva_fx_quant #(.InW(MzXSumW), .InF(MzXSumF), .InS(1'b1), .OutW(MzAccW), .OutF(MzAccF), .OutS(1'b1), .Round(1), .Sat(1'b1))
    u_mzx_q (.a_i(gx_sum), .y_o(mzx_d));

  // ---------------------------------------------------------------- shared narrowing
  // Steps N: (select, output LSB of the exact product D = InF - OutF, output width, signed).
  // R = the largest D; each step's operand is shifted left by R - D (Sh*), so that
  // floor(product 2^-D) and the rounding bit are ep's bits from R and bit R - 1.
  localparam int DMzr = MzPF - tva_cfg_pkg::MzF;
  localparam int DInvV = BigVF - InvSpeedF;
  localparam int DInvH = BigHF - tva_cfg_pkg::InvHF;
  localparam int DInvY = BigYF - tva_cfg_pkg::InvYF;
  localparam int DInvK = BigKF - InvKF;
  localparam int DBts = BtsPF - tva_cfg_pkg::BTsF;
  localparam int DArg = ArgPF - tva_cfg_pkg::ExpArgF;
  localparam int DH = HPF - HF;
  localparam int DCk = CkPF - CkF;
  localparam int DKl = KlPF - tva_cfg_pkg::KlimF;
  localparam int DGn = GnPF - GainF;
  localparam int DGr = GrPF - GRatioF;
  localparam int DGam = GmPF - tva_cfg_pkg::GammaF;
  localparam int DGk = PhiF;                    // (PhiF + GmF) - GmF
  localparam int DMm = GainF + GmF - MCoefF;
  localparam int DXj = PhiF;                    // (PhiF + XAccF) - XAccF
  localparam int DDfz = DfzPF - DfzF;
  localparam int DLin = LinPF - LinF;
  localparam int DCoef = C2PF - CoefF;
  localparam int DY3 = Y2F + YF - Y3F;
  localparam int NqR1 = (DMzr > DInvV) ? DMzr : DInvV;
  localparam int NqR2 = (DInvH > DInvY) ? DInvH : DInvY;
  localparam int NqR3 = (DBts > DArg) ? DBts : DArg;
  localparam int NqR4 = (DH > DCk) ? DH : DCk;
  localparam int NqR5 = (DKl > DGn) ? DKl : DGn;
  localparam int NqR6 = (DGr > DGam) ? DGr : DGam;
  localparam int NqR7 = (DGk > DMm) ? DGk : DMm;
  localparam int NqR8 = (NqR1 > NqR2) ? NqR1 : NqR2;
  localparam int NqR9 = (NqR3 > NqR4) ? NqR3 : NqR4;
  localparam int NqR10 = (NqR5 > NqR6) ? NqR5 : NqR6;
  localparam int NqR14 = (DDfz > DLin) ? DDfz : DLin;
  localparam int NqR15 = (DCoef > DY3) ? DCoef : DY3;
  localparam int NqR16 = (NqR14 > NqR15) ? NqR14 : NqR15;
  localparam int NqR11 = (NqR7 > DXj) ? ((NqR7 > NqR16) ? NqR7 : NqR16) : ((DXj > NqR16) ? DXj : NqR16);
  localparam int NqR12 = (NqR8 > NqR9) ? NqR8 : NqR9;
  localparam int NqR13 = (NqR10 > NqR11) ? NqR10 : NqR11;
  localparam int NqR = (NqR12 > NqR13) ? ((NqR12 > DInvK) ? NqR12 : DInvK) : ((NqR13 > DInvK) ? NqR13 : DInvK);
  localparam int ShMzr = NqR - DMzr, ShInvV = NqR - DInvV, ShInvH = NqR - DInvH, ShInvY = NqR - DInvY;
  localparam int ShBts = NqR - DBts, ShArg = NqR - DArg, ShH = NqR - DH, ShCk = NqR - DCk;
  localparam int ShKl = NqR - DKl, ShGn = NqR - DGn, ShGr = NqR - DGr, ShGam = NqR - DGam;
  localparam int ShGk = NqR - DGk, ShMm = NqR - DMm, ShXj = NqR - DXj, ShInvK = NqR - DInvK;
  // 1/|kappa|'s denormalisation shares 1/h's operand shift when their D agree (config.hpp InvKappaT)
  localparam bit InvKShH = ShInvK == ShInvH;
  localparam int ShDfz = NqR - DDfz, ShLin = NqR - DLin, ShCoef = NqR - DCoef, ShY3 = NqR - DY3;
  // every shifted operand must fit its engine operand (unsigned ones below the sign bit)
  if (DMzr < 1 || DInvV < 1 || DInvH < 1 || DInvY < 1 || DInvK < 1 || NrW + ShInvK >= EbW || NqOW < InvKW || DBts < 1 || DArg < 1 || DH < 1 || DCk < 1
      || DKl < 1 || DGn < 1 || DGr < 1 || DGam < 1 || DGk < 1 || DMm < 1 || DXj < 1
      || MzRefW + ShMzr > EbW || NrW + ShInvV >= EbW || NrW + ShInvH >= EbW || NrW + ShInvY >= EbW
      || tva_cfg_pkg::BTsCoefW + ShBts >= EaW || tva_cfg_pkg::Pkx3W + ShArg > EaW || LinW + ShH >= EaW
      || FzW + ShCk >= EaW || MuW + ShKl >= EaW || tva_cfg_pkg::HalfTrackW + ShGn >= EaW
      || InvYW + ShGr > EaW || BTsW + ShGam >= EaW || PhiW + ShGk >= EaW || GainW + ShMm > EbW
      || PhiW + ShXj >= EaW || DDfz < 1 || DLin < 1 || DCoef < 1 || DY3 < 1
      || tva_cfg_pkg::InvFz0W + ShDfz >= EaW || tva_cfg_pkg::Pkx2W + ShLin > EaW
      || tva_cfg_pkg::ATsC2W + ShCoef >= EaW || YLoW + ShY3 >= EaW
      || LinF < tva_cfg_pkg::Pkx1F || CoefF < tva_cfg_pkg::ATsC1F || NqOW < DfzW || NqOW < LinW
      || NqOW < CoefW || NqOW < Y3W || NqOW < ExpArgW || NqOW < GainW || NqOW < BTsW || NqOW < KlimW
      || NqOW < GammaW || NqOW < GmW || NqOW < MCoefW) begin : g_check_shared_narrowing
    $error("tva_setup: a shared-narrowing step does not fit the engine's operands");
  end
  // the shifted products' widths (one more bit: a sign for the unsigned ones): ep's bits up to
  // NqTop hold them all; one more bit for the rounding increment
  localparam int NqT1 = (MzPW + ShMzr > BigVW + ShInvV) ? MzPW + ShMzr : BigVW + ShInvV;
  localparam int NqT2a = (BigHW + ShInvH > BigYW + ShInvY) ? BigHW + ShInvH : BigYW + ShInvY;
  localparam int NqT2 = (NqT2a > BigKW + ShInvK) ? NqT2a : BigKW + ShInvK;
  localparam int NqT3 = (BtsPW + ShBts > ArgPW + ShArg) ? BtsPW + ShBts : ArgPW + ShArg;
  localparam int NqT4 = (HPW + ShH > CkPW + ShCk) ? HPW + ShH : CkPW + ShCk;
  localparam int NqT5 = (KlPW + ShKl > GnPW + ShGn) ? KlPW + ShKl : GnPW + ShGn;
  localparam int NqT6 = (GrPW + ShGr > GmPW + ShGam) ? GrPW + ShGr : GmPW + ShGam;
  localparam int NqT7 = (GkPW + ShGk > MmPW + ShMm) ? GkPW + ShGk : MmPW + ShMm;
  localparam int NqT8 = (NqT1 > NqT2) ? NqT1 : NqT2;
  localparam int NqT9 = (NqT3 > NqT4) ? NqT3 : NqT4;
  localparam int NqT10 = (NqT5 > NqT6) ? NqT5 : NqT6;
  localparam int NqT14 = (DfzSW + ShDfz > LinSW + ShLin) ? DfzSW + ShDfz : LinSW + ShLin;
  localparam int NqT15 = (CoefSW + ShCoef > Y2W + YLoW + ShY3) ? CoefSW + ShCoef : Y2W + YLoW + ShY3;
  localparam int NqT16 = (NqT14 > NqT15) ? NqT14 : NqT15;
  localparam int NqT17 = (NqT7 > NqT16) ? NqT7 : NqT16;
  localparam int NqT11 = (NqT17 > XjPW + ShXj) ? NqT17 : XjPW + ShXj;
  localparam int NqT12 = (NqT8 > NqT9) ? NqT8 : NqT9;
  localparam int NqT13 = (NqT10 > NqT11) ? NqT10 : NqT11;
  localparam int NqTop = ((NqT12 > NqT13) ? NqT12 : NqT13) + 1;
  localparam int NqW = NqTop - NqR + 1;
  if (NqTop > EpW || NqW - 2 < NqOW) begin : g_check_nq_width
    $error("tva_setup: shared narrowing wider than the engine's product");
  end
  // addends (in output LSBs: their bits are all at or above the output's LSB, so they do not
  // change the rounding bit): dfz - 1, lin + pkx1, coef + c1
  logic n_dfz, n_lin, n_coef;
  assign n_dfz = on_q[SDfz];
  assign n_lin = on_q[SLin];
  assign n_coef = on_q[SCoef];
  localparam logic [NqW-1:0] KDfz = -(NqW'(1) << DfzF);
  localparam logic [NqW-1:0] KLin = NqW'(signed'(Pkx1)) << (LinF - tva_cfg_pkg::Pkx1F);
  localparam logic [NqW-1:0] KCoef = NqW'(ATsC1) << (CoefF - tva_cfg_pkg::ATsC1F);
  logic [NqW-1:0] nq_k;
  assign nq_k = ({NqW{n_dfz}} & KDfz) | ({NqW{n_lin}} & KLin) | ({NqW{n_coef}} & KCoef);
  logic signed [NqW-1:0] nq_r;
  assign nq_r = NqW'(signed'(ep[NqTop-1:NqR])) + nq_k + NqW'(ep[NqR-1]);  // AC_RND
  // AC_SAT: in range when the bits from TopLo (OutW - 1 signed, OutW unsigned) up repeat the sign
  // and, unsigned, the sign is 0 (as tva_fx_quant); mask marks the bits from TopLo up.
  logic n_mzr, n_inv_v, n_inv_h, n_inv_y, n_inv_k, n_bts, n_arg, n_h, n_ck, n_kl, n_gn, n_gr, n_gam;
  assign n_mzr = pon_q[PNv];
  assign n_inv_v = pon_q[PDnv];
  assign n_inv_h = on_q[SDnh];
  assign n_inv_y = on_q[SDny];
  assign n_inv_k = on_q[SDnk];
  assign n_bts = pon_q[PBts];
  assign n_arg = on_q[SArg];
  assign n_h = on_q[SH];
  assign n_ck = on_q[SCk];
  assign n_kl = on_q[SKl];
  assign n_gn = on_q[SGn];
  assign n_gr = on_q[SG];
  assign n_gam = on_q[SGam];
  logic [NqW-1:0]  nq_mask;
  logic [NqOW-1:0] nq_max, nq_min;
  logic            nq_s;
  always_comb begin
    nq_mask = '0;
    nq_max = '0;
    nq_min = '0;
    nq_s = 1'b0;
    // signed outputs: MzT, ExpArgT, GainT, MCoefT, XAccT
    if (n_mzr) begin nq_mask = nq_mask | ('1 << (MzW - 1)); nq_max = nq_max | NqOW'({(MzW-1){1'b1}}); nq_min = nq_min | (NqOW'(1) << (MzW - 1)); nq_s = 1'b1; end
    if (n_arg) begin nq_mask = nq_mask | ('1 << (ExpArgW - 1)); nq_max = nq_max | NqOW'({(ExpArgW-1){1'b1}}); nq_min = nq_min | (NqOW'(1) << (ExpArgW - 1)); nq_s = 1'b1; end
    if (n_dfz) begin nq_mask = nq_mask | ('1 << (DfzW - 1)); nq_max = nq_max | NqOW'({(DfzW-1){1'b1}}); nq_min = nq_min | (NqOW'(1) << (DfzW - 1)); nq_s = 1'b1; end
    if (n_gn) begin nq_mask = nq_mask | ('1 << (GainW - 1)); nq_max = nq_max | NqOW'({(GainW-1){1'b1}}); nq_min = nq_min | (NqOW'(1) << (GainW - 1)); nq_s = 1'b1; end
    if (st_mm) begin nq_mask = nq_mask | ('1 << (MCoefW - 1)); nq_max = nq_max | NqOW'({(MCoefW-1){1'b1}}); nq_min = nq_min | (NqOW'(1) << (MCoefW - 1)); nq_s = 1'b1; end
    if (st_xj) begin nq_mask = nq_mask | ('1 << (XAccW - 1)); nq_max = nq_max | NqOW'({(XAccW-1){1'b1}}); nq_min = nq_min | (NqOW'(1) << (XAccW - 1)); nq_s = 1'b1; end
    // unsigned outputs: the minimum is 0
    if (n_inv_v) begin nq_mask = nq_mask | ('1 << InvSpeedW); nq_max = nq_max | NqOW'({InvSpeedW{1'b1}}); end
    if (n_inv_h) begin nq_mask = nq_mask | ('1 << InvHW); nq_max = nq_max | NqOW'({InvHW{1'b1}}); end
    if (n_inv_y) begin nq_mask = nq_mask | ('1 << InvYW); nq_max = nq_max | NqOW'({InvYW{1'b1}}); end
    if (n_inv_k) begin nq_mask = nq_mask | ('1 << InvKW); nq_max = nq_max | NqOW'({InvKW{1'b1}}); end
    if (n_bts) begin nq_mask = nq_mask | ('1 << BTsW); nq_max = nq_max | NqOW'({BTsW{1'b1}}); end
    if (n_lin) begin nq_mask = nq_mask | ('1 << LinW); nq_max = nq_max | NqOW'({LinW{1'b1}}); end
    if (n_coef) begin nq_mask = nq_mask | ('1 << CoefW); nq_max = nq_max | NqOW'({CoefW{1'b1}}); end
    // y^3: AC_WRAP (no clamp: the mask stays 0)
    if (n_h) begin nq_mask = nq_mask | ('1 << HW); nq_max = nq_max | NqOW'({HW{1'b1}}); end
    if (n_ck) begin nq_mask = nq_mask | ('1 << CkW); nq_max = nq_max | NqOW'({CkW{1'b1}}); end
    if (n_kl) begin nq_mask = nq_mask | ('1 << KlimW); nq_max = nq_max | NqOW'({KlimW{1'b1}}); end
    if (n_gr) begin nq_mask = nq_mask | ('1 << GRatioW); nq_max = nq_max | NqOW'({GRatioW{1'b1}}); end
    if (n_gam) begin nq_mask = nq_mask | ('1 << GammaW); nq_max = nq_max | NqOW'({GammaW{1'b1}}); end
    if (st_gk) begin nq_mask = nq_mask | ('1 << GmW); nq_max = nq_max | NqOW'({GmW{1'b1}}); end
  end
  logic nq_neg, nq_any, nq_all;
  assign nq_neg = nq_r[NqW-1];
  assign nq_any = |(nq_r[NqW-2:0] & nq_mask[NqW-2:0]);
  assign nq_all = &(nq_r[NqW-2:0] | ~nq_mask[NqW-2:0]);
  assign nq_out = (!nq_neg && nq_any) ? nq_max
                : ((nq_neg && (!nq_s || !nq_all)) ? nq_min : nq_r[NqOW-1:0]);
  logic unused_nq_mask;
  assign unused_nq_mask = nq_mask[NqW-1];

  // signs moved onto eb (ea is unsigned): pkx2 and pkx3 by their magnitudes, -dfz when one is
  // negative; g X as |g| (-X on left wheels)
  localparam bit Pkx3Neg = Pkx3[tva_cfg_pkg::Pkx3W-1];
  localparam bit Pkx2Neg = Pkx2[tva_cfg_pkg::Pkx2W-1];
  localparam logic [tva_cfg_pkg::Pkx3W-1:0] Pkx3Mag = Pkx3Neg ? ~Pkx3 + 1'b1 : Pkx3;
  localparam logic [tva_cfg_pkg::Pkx2W-1:0] Pkx2Mag = Pkx2Neg ? ~Pkx2 + 1'b1 : Pkx2;
  localparam int DfzNW = DfzW + 1;
  localparam int XkNW = XAccW + 1;
  logic signed [DfzNW-1:0] dfz_n;
  logic signed [XkNW-1:0]  xk_n;
  assign dfz_n = DfzNW'(0) - DfzNW'(signed'(dfz_q));
  assign xk_n = XkNW'(0) - XkNW'(signed'(xk_q));

  // ---------------------------------------------------------------- the engine's operands
  // One step at a time (one-hot on_q / pon_q): an AND-OR of each step's operands.
  always_comb begin
    ea = '0;
    eb = '0;
    // prologue
    ea = ea | ({EaW{pon_q[PNv]}} & EaW'(InvScale)); eb = eb | ({EbW{pon_q[PNv]}} & (EbW'(signed'(req_mzref_q)) << ShMzr));  // N
    ea = ea | ({EaW{pon_q[PDd]}} & EaW'(ScaGain)); eb = eb | ({EbW{pon_q[PDd]}} & EbW'(signed'(req_mzref_q)));
    ea = ea | ({EaW{pon_q[PBts]}} & (EaW'(BTsCoef) << ShBts));  // N
    eb = eb | ({EbW{pon_q[PBts]}} & EbW'(inv_v));
    // reciprocal Newton steps (all three formats)
    ea = ea | ({EaW{rec_my}} & EaW'(ry_q)); eb = eb | ({EbW{rec_my}} & EbW'(rm_q));
    ea = ea | ({EaW{rec_ny}} & EaW'(ry_q)); eb = eb | ({EbW{rec_ny}} & EbW'(corr_q));
    ea = ea | ({EaW{rec_dn}} & EaW'(rec_pow));  // N (the shift by format on y)
    eb = eb | ({EbW{n_inv_v}} & (EbW'(ry_q) << ShInvV))
            | ({EbW{n_inv_h || (InvKShH && n_inv_k)}} & (EbW'(ry_q) << ShInvH))
            | ({EbW{n_inv_y}} & (EbW'(ry_q) << ShInvY)) | ({EbW{!InvKShH && n_inv_k}} & (EbW'(ry_q) << ShInvK));
    // exp2_frac (both exps)
    ea = ea | ({EaW{exp_t}} & EaW'(ef_q[LoW-1:0])); eb = eb | ({EbW{exp_t}} & EbW'(Ln2));
    ea = ea | ({EaW{exp_t2}} & EaW'(et_q)); eb = eb | ({EbW{exp_t2}} & EbW'(et_q));
    ea = ea | ({EaW{exp_ts}} & EaW'(et_q)); eb = eb | ({EbW{exp_ts}} & EbW'(Sixth));
    ea = ea | ({EaW{exp_t3}} & EaW'(et2_q)); eb = eb | ({EbW{exp_t3}} & EbW'(ets_q));
    ea = ea | ({EaW{exp_e2}} & EaW'(rom)); eb = eb | ({EbW{exp_e2}} & EbW'(epoly_q));
    // wheel steps
    ea = ea | ({EaW{on_q[SDfz]}} & (EaW'(InvFz0) << ShDfz));  // N
    eb = eb | ({EbW{on_q[SDfz] || on_q[SEs]}} & EbW'(fz_w));  // SEs: mu Fz (ea below, SKl's)
    ea = ea | ({EaW{on_q[SArg]}} & (EaW'(Pkx3Mag) << ShArg));  // N
    eb = eb | ({EbW{on_q[SArg]}} & (Pkx3Neg ? EbW'(dfz_n) : EbW'(signed'(dfz_q))));
    ea = ea | ({EaW{on_q[SLin]}} & (EaW'(Pkx2Mag) << ShLin));  // N
    eb = eb | ({EbW{on_q[SLin]}} & (Pkx2Neg ? EbW'(dfz_n) : EbW'(signed'(dfz_q))));
    ea = ea | ({EaW{on_q[SZs]}} & EaW'(Log2e)); eb = eb | ({EbW{on_q[SZs]}} & EbW'(signed'(arg_q)));
    ea = ea | ({EaW{on_q[SCoef]}} & (EaW'(ATsC2) << ShCoef));  // N
    eb = eb | ({EbW{on_q[SCoef]}} & EbW'(signed'(k1)));
    ea = ea | ({EaW{on_q[SH]}} & (EaW'(lin_q) << ShH));  // N
    eb = eb | ({EbW{on_q[SH]}} & EbW'(e_q));
    ea = ea | ({EaW{on_q[SCk]}} & (EaW'(fz_w) << ShCk));  // N
    eb = eb | ({EbW{on_q[SCk] || on_q[SKh]}} & EbW'(h_q));
    ea = ea | ({EaW{on_q[SKh]}} & EaW'(kmag));  // |kappa| h
    ea = ea | ({EaW{on_q[SSec]}} & EaW'(mufz_q)); eb = eb | ({EbW{on_q[SSec]}} & EbW'(inv_k));  // the secant
    ea = ea | ({EaW{on_q[SP]}} & EaW'(coef_q)); eb = eb | ({EbW{on_q[SP]}} & EbW'(ck_q));
    ea = ea | ({EaW{on_q[SKl] || on_q[SEs]}} & (EaW'(req_mu_q) << ShKl));  // N (SEs: mu Fz, exact)
    eb = eb | ({EbW{on_q[SKl]}} & EbW'(inv_h));
    ea = ea | ({EaW{on_q[SGn]}} & (EaW'(HalfTrack) << ShGn));  // N
    eb = eb | ({EbW{on_q[SGn]}} & EbW'(ck_q));
    ea = ea | ({EaW{on_q[SY]}} & EaW'(inv_v)); eb = eb | ({EbW{on_q[SY]}} & EbW'(p_q));
    ea = ea | ({EaW{on_q[SZn]}} & EaW'(y_q)); eb = eb | ({EbW{on_q[SZn]}} & EbW'(Log2e));
    ea = ea | ({EaW{on_q[SY2]}} & EaW'(ylo)); eb = eb | ({EbW{on_q[SY2]}} & EbW'(ylo));
    ea = ea | ({EaW{on_q[SY3]}} & (EaW'(ylo) << ShY3));  // N
    eb = eb | ({EbW{on_q[SY3]}} & EbW'(y2_q));
    ea = ea | ({EaW{on_q[ST2]}} & EaW'(SerSixth)); eb = eb | ({EbW{on_q[ST2]}} & EbW'(y2_q));
    ea = ea | ({EaW{on_q[ST3]}} & EaW'(SerTwentyFourth)); eb = eb | ({EbW{on_q[ST3]}} & EbW'(y3_q));
    ea = ea | ({EaW{on_q[SG]}} & (EaW'(inv_y) << ShGr));  // N
    eb = eb | ({EbW{on_q[SG]}} & EbW'(signed'(omp)));
    ea = ea | ({EaW{on_q[SGam]}} & (EaW'(bts_q) << ShGam));  // N
    eb = eb | ({EbW{on_q[SGam]}} & EbW'(g_q));
    ea = ea | ({EaW{st_gk}} & (EaW'(phi_q) << ShGk));  // N
    eb = eb | ({EbW{st_gk}} & EbW'(gk_q));
    ea = ea | ({EaW{st_mm}} & EaW'(gk_q)); eb = eb | ({EbW{st_mm}} & (EbW'(signed'(gain_q)) << ShMm));  // N
    ea = ea | ({EaW{st_xj}} & (EaW'(phi_q) << ShXj));  // N
    eb = eb | ({EbW{st_xj}} & EbW'(signed'(st_x0 ? xs0 : xk_q)));
    // g X = |g| (side X): |g| = the unsigned gain before its sign
    ea = ea | ({EaW{st_gx}} & EaW'(gmag_q));
    eb = eb | ({EbW{st_gx}} & (RightWheels[wh_q] ? EbW'(signed'(xk_q)) : EbW'(xk_n)));
  end

  // ---------------------------------------------------------------- step registers and outputs
  always_ff @(posedge clk_i) begin
    if (on_q[SDfz]) dfz_q <= dfz_d;
    if (on_q[SArg]) arg_q <= arg_d;
    if (on_q[SLin]) lin_q <= lin_d;
    if (on_q[SCoef]) coef_q <= coef_d;
    if (on_q[SH]) h_q <= h_d;
    if (on_q[SCk]) ck_q <= ck_d;
    if (on_q[SEs]) mufz_q <= ep[ShKl +: MuFzW];
    if (on_q[SKh]) past_q <= past;
    if (on_q[SSec]) ck_q <= ck_sel;
    if (on_q[SP]) p_q <= ep[PPW-1:0];
    if (on_q[SGn]) gain_q <= gain_d;
    if (on_q[SGn]) gmag_q <= gn_d;
    if (on_q[SY]) y_q <= y_d;
    if (on_q[SY3]) phi_q <= phi_d;
    if (on_q[SY2]) y2_q <= y2_d;
    if (on_q[SY3]) y3_q <= y3_d;
    if (on_q[ST2]) st2_q <= ep[T2PW-1:0];
    if (on_q[ST3]) st3_q <= ep[T3PW-1:0];
    if (on_q[SG]) g_q <= y_small ? gs_d : gr_d;
    if (on_q[SGam]) gk_q <= gamma_d;
    if (st_gk) gk_q <= gk_d;
    if (st_xj) xk_q <= xj_d;
    for (int j = 0; j < Horizon; j++) begin
      if (on_q[SX0 + 2 * j + 1]) acc_q[j*MzXSumW +: MzXSumW] <= gx_sum;
    end
  end

  for (genvar w = 0; w < Wheels; w++) begin : g_out
    logic sel;
    assign sel = wh_q == WIdxW'(w);
    always_ff @(posedge clk_i) begin
      if (sel && on_q[SDfz]) tprev_o[w*TorqueW +: TorqueW] <= tprev_d;
      if (sel && on_q[SSec]) ck_o[w*CkW +: CkW] <= ck_sel;
      if (sel && on_q[SGn]) begin
              gain_o[w*GainW +: GainW] <= gain_d;
      end
      if (sel && on_q[SKl]) begin
        klim_o[w*KlimW +: KlimW] <= (fz_zero || kl_d >= KappaMax) ? KappaMax : kl_d;
      end
      if (sel && on_q[SY3]) phi_o[w*PhiW +: PhiW] <= phi_d;
      if (sel && on_q[SGam]) gamma_o[w*GammaW +: GammaW] <= gamma_d;
    end
    for (genvar k = 1; k < Horizon; k++) begin : g_gm
      always_ff @(posedge clk_i) begin
        if (sel && on_q[SGam + 2 * k]) gm_o[((k-1)*Wheels + w)*GmW +: GmW] <= gk_d;
      end
    end
    for (genvar m = 0; m < Horizon; m++) begin : g_mc
      always_ff @(posedge clk_i) begin
        if (sel && on_q[SGam + 1 + 2 * m]) mc_o[(m*Wheels + w)*MCoefW +: MCoefW] <= mm_d;
      end
    end
    for (genvar j = 0; j < Horizon; j++) begin : g_xs
      always_ff @(posedge clk_i) begin
        if (sel && on_q[SX0 + 2 * j]) xs_o[(j*Wheels + w)*XAccW +: XAccW] <= xj_d;
      end
    end
  end
  for (genvar j = 0; j < Horizon; j++) begin : g_mzx
    always_ff @(posedge clk_i) begin
      if (wh_q == WIdxW'(Wheels - 1) && on_q[SX0 + 2 * j + 1]) mzx_o[j*MzAccW +: MzAccW] <= mzx_d;
    end
  end
endmodule

`default_nettype wire
