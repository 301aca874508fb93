// emit_config.cpp - section "config" of tva_cfg_pkg: everything hls/alloc/config.hpp defines
// (sizes, request and response fields, PSO, model set-up and cost types, raw constants, lane seed
// states) and the cycle model's numbers (hls/alloc/cycle_model.hpp).
#include "alloc/config.hpp"
#include "alloc/cycle_model.hpp"
#include "sv_emitter.hpp"

namespace tva::rtlgen {

void emit_config(SvEmitter& e) {
  using C = hls::FxConfig;

  e.section("sizes");
  e.int_param("Wheels", C::wheels, "FL FR RL RR");
  e.int_param("Horizon", C::horizon);
  e.int_param("Dims", C::dims, "PSO coordinates (3 Hadamard coordinates per step)");
  e.int_param("Particles", C::particles);
  e.int_param("Iterations", C::iterations, "iterations after the initial swarm: moves, then pattern search");
  e.int_param("MoveIterations", C::move_iterations, "I: swarm moves");
  e.int_param("PatternIterations", C::pattern_iterations, "N: pattern-search iterations");
  e.int_param("PatternLevelIterations", C::pattern_level_iterations, "K: iterations per step size");
  e.int_param("PatternLevels", C::pattern_levels, "step sizes delta_0 2^-l");
  e.int_param("RepairPasses", C::repair_passes);
  e.int_param("LimbW", C::limb_width, "operand width of one 18x18 multiplier: the limb of the exact products");
  e.int_param("WarmParticles", C::warm_particles);
  e.int_param("SlipFracBits", C::slip_frac_bits);
  e.int_param("CoefWidth", C::coef_width);
  e.int_param("TorqueFracBits", C::torque_frac_bits);

  e.section("request and response (serial payload)");
  e.fixed_type<C::KappaT>("Kappa", "wheel slip [-]");
  e.fixed_type<C::FzT>("Fz", "wheel load [N]");
  e.fixed_type<C::MuT>("Mu", "road friction [-]");
  e.fixed_type<C::SpeedT>("Speed", "vehicle speed [m/s]");
  e.fixed_type<C::MzRefT>("MzRef", "yaw-moment request [Nm]");
  e.fixed_type<C::TotalT>("Total", "total torque Tt [Nm]");
  e.fixed_type<C::TorqueT>("Torque", "wheel torque [Nm]");
  e.int_type<C::StatusT>("Status", "0 ok, 1 total clamped");

  e.section("PSO");
  e.fixed_type<C::PosT>("Pos", "Hadamard coordinate [Nm]");
  e.fixed_type<C::VelT>("Vel", "velocity [Nm]");
  e.fixed_type<C::RandT>("Rand", "r1, r2, u: 16-bit halves of a lane word");
  e.fixed_type<C::InertiaT>("Inertia");
  e.fixed_type<C::AccelT>("Accel", "c1, c2 and c r");
  e.raw("InertiaRaw", C::InertiaT::width, C::inertia_raw, "w");
  e.raw("C1Raw", C::AccelT::width, C::c1_raw);
  e.raw("C2Raw", C::AccelT::width, C::c2_raw);
  e.raw("PosLoRaw", C::PosT::width, C::pos_lo_raw, "-2 Te_max");
  e.raw("PosHiRaw", C::PosT::width, C::pos_hi_raw, "+2 Te_max");
  e.int_param("PosRangeInt", C::pos_range_int, "R = 4 Te_max [Nm], an integer");
  e.raw("VmaxRaw", C::VelT::width, C::vmax_raw);
  e.raw("PatternStepRaw", C::VelT::width, C::pattern_step_raw, "delta_0 of the pattern search");
  e.raw("TeMaxRaw", C::TorqueT::width, C::te_max_raw);
  e.raw("TtMaxRaw", C::TotalT::width, C::tt_max_raw, "4 Te_max");
  e.fixed_type<C::RecipNT>("RecipN", "1/n of the repair, rounded down");
  for (int n = 1; n <= 4; ++n)
    e.raw("RecipN" + std::to_string(n) + "Raw", C::RecipNT::width, C::recip_n_raw[n]);
  e.fixed_type<C::ScaGainT>("ScaGain", "Re / (2 d)");
  e.raw("ScaGainRaw", C::ScaGainT::width, C::sca_gain_raw);
  e.fixed_type<C::ScaDiffT>("ScaDiff", "D = Mz_ref Re / (2 d) [Nm]");
  e.comment("initial states of the nine xoshiro128++ lanes, lane d at bits [128 d +: 128],");
  e.comment("each lane {s3, s2, s1, s0} (s0 in the low 32 bits)");
  {
    std::uint32_t w[4 * C::dims];
    for (int d = 0; d < C::dims; ++d)
      for (int k = 0; k < 4; ++k) w[4 * (C::dims - 1 - d) + (3 - k)] = C::lane_seed_states[d][k];
    e.raw_words("LaneSeeds", w, 4 * C::dims);
  }

  e.section("model set-up");
  e.raw("VMinRaw", C::SpeedT::width, C::v_min_raw, "V = max(v, kModelMinSpeed)");
  e.fixed_type<C::InvSpeedT>("InvSpeed", "1/V");
  e.fixed_type<C::InvFz0T>("InvFz0");
  e.raw("InvFz0Raw", C::InvFz0T::width, C::inv_fz0_raw);
  e.fixed_type<C::DfzT>("Dfz", "Fz / Fz0 - 1");
  e.fixed_type<C::Pkx1T>("Pkx1");
  e.fixed_type<C::Pkx2T>("Pkx2");
  e.fixed_type<C::Pkx3T>("Pkx3");
  e.raw("Pkx1Raw", C::Pkx1T::width, C::pkx1_raw);
  e.raw("Pkx2Raw", C::Pkx2T::width, C::pkx2_raw);
  e.raw("Pkx3Raw", C::Pkx3T::width, C::pkx3_raw);
  e.fixed_type<C::ExpArgT>("ExpArg", "pkx3 dfz");
  e.fixed_type<C::ExpSmallT>("ExpSmall", "exp(pkx3 dfz)");
  e.fixed_type<C::LinT>("Lin", "pkx1 + pkx2 dfz");
  e.fixed_type<C::HT>("H", "Kx / Fz");
  e.fixed_type<C::InvHT>("InvH", "Fz / Kx");
  e.fixed_type<C::CkT>("Ck", "Ck [N]: Kx, or the secant mu Fz / |kappa| past the friction limit");
  e.fixed_type<C::KappaMagT>("KappaMag", "|kappa|");
  e.fixed_type<C::InvKappaT>("InvKappa", "1/|kappa| (secant stiffness)");
  e.fixed_type<C::KlimT>("Klim", "slip limit");
  e.raw("KappaMaxRaw", C::KlimT::width, C::kappa_max_raw);
  e.fixed_type<C::ATsCoefT>("ATsCoef");
  e.fixed_type<C::ATsC1T>("ATsC1");
  e.fixed_type<C::ATsC2T>("ATsC2");
  e.raw("ATsC1Raw", C::ATsC1T::width, C::ats_c1_raw);
  e.raw("ATsC2Raw", C::ATsC2T::width, C::ats_c2_raw);
  e.fixed_type<C::YT>("Y", "y = a Ts");
  e.fixed_type<C::PhiWideT>("PhiWide", "exp(-y) before PhiT");
  e.int_param("SmallYLog2", C::small_y_log2, "series for y < 2^SmallYLog2");
  e.fixed_type<C::InvYT>("InvY");
  e.fixed_type<C::GRatioT>("GRatio", "(1 - Phi) / y");
  e.fixed_type<C::BTsT>("BTs", "b Ts");
  e.fixed_type<C::BTsCoefT>("BTsCoef", "Re Ts / J");
  e.raw("BTsCoefRaw", C::BTsCoefT::width, C::bts_coef_raw);
  e.fixed_type<C::HalfTrackT>("HalfTrack", "d / 2 / kTorqueScale");
  e.raw("HalfTrackRaw", C::HalfTrackT::width, C::half_track_raw);
  e.fixed_type<C::InvScaleT>("InvScale", "1 / kTorqueScale");
  e.raw("InvScaleRaw", C::InvScaleT::width, C::inv_scale_raw);
  e.comment("wheel sides (kWheelSide): bit i = 1 for a right wheel (+1), 0 for a left one (-1)");
  {
    long long mask = 0;
    for (int i = 0; i < kWheels; ++i)
      if (kWheelSide[i] > 0.0) mask |= 1LL << i;
    e.raw("RightWheels", kWheels, mask);
  }

  e.section("per-solve coefficients and cost evaluator");
  e.fixed_type<C::PhiT>("Phi", "exp(-a Ts)");
  e.fixed_type<C::GammaT>("Gamma");
  e.fixed_type<C::GainT>("Gain", "yaw-moment gain [kNm]");
  e.fixed_type<C::SlipT>("Slip", "rounded slip state of the dead zone");
  e.fixed_type<C::MzT>("Mz", "Mz_ref [kNm]");
  e.comment("response form of the prediction (config.hpp DECISION)");
  e.fixed_type<C::GmT>("Gm", "G_m = Phi^m Gamma");
  e.fixed_type<C::MCoefT>("MCoef", "M_m = g G_m [kNm/Nm]");
  e.int_param("StateFracBits", C::state_frac_bits);
  e.fixed_type<C::XAccT>("XAcc", "X_j and x(k+j), exact");
  e.int_param("MzFracBits", C::mz_frac_bits);
  e.fixed_type<C::MzAccT>("MzAcc", "MzX_j and Mz(k+j), exact");
  e.fixed_type<C::ErrT>("Err", "Mz_ref - Mz");
  e.fixed_type<C::XTermT>("XTerm", "x(k+3) of the terminal term");
  e.fixed_type<C::CostT>("Cost");
  e.fixed_type<C::WTrackT>("WTrack");
  e.fixed_type<C::WEnergyT>("WEnergy");
  e.fixed_type<C::WRateT>("WRate");
  e.fixed_type<C::WSlipT>("WSlip");
  e.fixed_type<C::WTermFT>("WTermF");
  e.fixed_type<C::WTermRT>("WTermR");
  e.raw("WTrackRaw", C::WTrackT::width, C::w_track_raw);
  e.raw("WEnergyRaw", C::WEnergyT::width, C::w_energy_raw);
  e.raw("WRateRaw", C::WRateT::width, C::w_rate_raw);
  e.raw("WSlipRaw", C::WSlipT::width, C::w_slip_raw);
  e.raw("WTermFRaw", C::WTermFT::width, C::w_term_front_raw);
  e.raw("WTermRRaw", C::WTermRT::width, C::w_term_rear_raw);
  e.fixed_type<C::SumU2T>("SumU2");
  e.fixed_type<C::SumDu2T>("SumDu2");
  e.fixed_type<C::SumSlip2T>("SumSlip2");
  e.fixed_type<C::SumErr2T>("SumErr2");

  e.section("schedule (hls/alloc/cycle_model.hpp)");
  e.int_param("EvalLatency", C::eval_latency, "L: evaluator pipeline stages");
  e.int_param("EvalInterval", C::eval_interval, "T: clocks per particle (half a horizon step per clock)");
  {
    int bits = 1;
    while ((1 << bits) < C::eval_interval) ++bits;
    e.int_param("EvalSliceW", bits, "width of a slice number 0 .. EvalInterval - 1 (step slice / 2, half slice % 2)");
  }
  e.int_param("MulLatency", hls::kMulLatency);
  e.int_param("SetupPrologueSteps", static_cast<long long>(hls::kSetupPrologueSteps.size()),
              "set-up: engine steps once per request");
  e.int_param("SetupWheelSteps", hls::setup_wheel_steps(), "set-up: engine steps per wheel");
  e.int_param("SetupCycles", hls::setup_cycles());
  e.int_param("IterationCycles", hls::iteration_cycles(), "one iteration's feed: Particles EvalInterval");
  e.int_param("SwarmCycles", hls::swarm_cycles(), "every feed, then one drain of the evaluator");
  e.int_param("GbestDelay", C::gbest_delay, "G: a move sees the results of G and more evaluations before it");
  e.int_param("FinalCycles", hls::kFinalCycles);
  e.int_param("SolveCycles", hls::solve_cycles(), "one solve, request to response");
}

}  // namespace tva::rtlgen
