// pso_mpc.hpp - the PSO-MPC torque allocator as synthesizable fixed-point C++ (HLS top).
//
// Interface: FxRequestT (the fields of tva::AllocRequest in fixed point: the serial protocol's
// payload) in, FxResponseT (four torques, status) out; the state carried between solves is the
// nine random lanes and the previous best plan (warm start of particle 0). PsoMpcT<Cfg>::run()
// is the top; its parts are free functions so that tests reach them:
//   setup_model()  - per-solve model (eq. (10) stiffness or its secant past the friction limit,
//                    prediction_stiffness(); slip limit, a, b, Phi, Gamma, Mz gains)
//                    with one reciprocal / exp unit used sequentially (fx_math.hpp),
//   coords_to_torques(), repair(), torques_to_coords() - the Hadamard basis and the box repair
//                    of golden/alloc/torque_space.hpp,
//   cost()         - the cost of golden/alloc/mpc_model.hpp (eqs. (15)-(24)), one plan every
//                    FxConfig::eval_interval clocks in hardware (the evaluator's pipeline),
//   move_particle(), init_position(), offset_position() - one particle's PSO move / random
//                    initial position / pattern-search candidate (the evaluator's first stages),
//   PsoMpcT::run() - the PSO exactly as the SPECIFICATION of golden/alloc/pso.hpp says.
// All word lengths and constants come from config.hpp. Static arrays, constant loop bounds,
// labelled loops, no heap, no recursion, no floating point; TVA_HLS_PRAGMA (types/hls_pragma.hpp)
// marks the intended schedule and is empty in C simulation.
//
// Random numbers: golden/alloc/rng.hpp's Xoshiro128pp (plain uint32 shifts / xors / adds,
// synthesizable as it is); hls/rng holds its cycle-accurate twin for the RTL.
//
// DECISIONS (fixed point vs the golden double model; each is tested in tests/hls_alloc):
//  - Exact sums. Torques have the Tt LSB (2^-8 Nm). coords_to_torques rounds FL, FR, RL and gives
//    RR = Tt_c - (FL + FR + RL), so every plan sums to Tt_c exactly before the repair (the
//    golden sum is exact in real arithmetic; the repair's three-pass proof needs it).
//  - Repair distribution. delta = r (1/n) with 1/n rounded down and delta rounded toward zero;
//    the first free wheel (order FL FR RL RR) takes r - (n - 1) delta, the others delta. So a
//    pass that saturates no wheel absorbs r exactly and no wheel moves against r: the golden
//    three-pass proof holds bit for bit and the result sums exactly to Tt_c.
//  - Positions are rounded to PosT (2^-7 Nm) when written back from the repaired torques; the
//    particle keeps the repaired torques themselves (what the cost saw) for pbest/gbest, so the
//    answer is exactly the plan whose cost won.
//  - c r products are rounded to 18 bits before they multiply the position differences.
#ifndef TVA_HLS_ALLOC_PSO_MPC_HPP
#define TVA_HLS_ALLOC_PSO_MPC_HPP

#include <cstdint>
#include <type_traits>

#include "alloc/config.hpp"
#include "alloc/fx_math.hpp"
#include "types/hls_pragma.hpp"
#include "alloc/rng.hpp"

namespace tva::hls {

template <class Cfg>
struct FxRequestT {
  typename Cfg::KappaT kappa[kWheels];
  typename Cfg::FzT fz[kWheels];
  typename Cfg::MuT mu;
  typename Cfg::SpeedT v;
  typename Cfg::MzRefT mz_ref;
  typename Cfg::TotalT tt;
  typename Cfg::TorqueT t_prev[kWheels];
};

template <class Cfg>
struct FxResponseT {
  typename Cfg::TorqueT tc[kWheels];
  typename Cfg::StatusT status;
};

template <class Cfg>
struct FxPlanT {
  typename Cfg::TorqueT t[kHorizon][kWheels];  // u(k+j), wheels FL FR RL RR [Nm]
};

template <class Cfg>
struct FxModelT {
  typename Cfg::PhiT phi[kWheels];
  typename Cfg::GammaT gamma[kWheels];
  typename Cfg::GainT gain[kWheels];
  typename Cfg::KlimT klim[kWheels];
  typename Cfg::KappaT x0[kWheels];      // kappa of the request (X_0)
  typename Cfg::CkT ck[kWheels];
  typename Cfg::TorqueT t_prev[kWheels];  // clamped to +-Te_max
  typename Cfg::TotalT tt_c;              // clamped to +-4 Te_max
  typename Cfg::MzT mzr;                  // Mz_ref [kNm]
  typename Cfg::InvSpeedT inv_v;
  typename Cfg::StatusT status;
  typename Cfg::TorqueT sca[kWheels];     // SCA allocation (warm start of particle 2)
  // Response form of the prediction (config.hpp): G_1, G_2 (G_0 = gamma), M_0..M_2, X_1..X_3,
  // MzX_1..MzX_3.
  typename Cfg::GmT gm[kHorizon - 1][kWheels];
  typename Cfg::MCoefT mc[kHorizon][kWheels];
  typename Cfg::XAccT xs[kHorizon][kWheels];
  typename Cfg::MzAccT mzx[kHorizon];
};

template <class Cfg>
using PosVecT = typename Cfg::PosT[Cfg::dims];

namespace detail {
template <class T>
constexpr T max_of() {
  T t;
  t.template set_val<AC_VAL_MAX>();
  return t;
}
// 1/2 as a one-bit fraction: a function, not a constexpr variable, because ac_types' ac_fixed has
// no constexpr constructor (the design compiles against both type implementations).
inline ac_fixed<1, 0, false> half() { return from_raw<ac_fixed<1, 0, false>>(1); }
}  // namespace detail

// Internal types and constants of sca_allocation() and setup_model(), named here so that the RTL
// package can export them (rtl/gen/emit_setup.cpp); the two functions below use exactly these.
template <class Cfg>
struct SetupInternalsT {
  // sca_allocation(): Tt_c / 4 (Tt_c's pattern with two more fraction bits, exact) and
  // Tt_c / 4 +- min(|D|, room) (exact).
  using ScaCommonT = ac_fixed<Cfg::TotalT::width + 2, Cfg::TotalT::i_width, true>;
  using ScaSumT = ac_fixed<Cfg::ScaDiffT::width + 2, Cfg::ScaDiffT::i_width + 1, true>;
  // setup_model(), series branch of Gamma (y < 2^small_y_log2): y^2, y^3 and the constants
  // 1/6 and 1/24 (rounded up).
  using Y2T = ac_fixed<30, -8, false, AC_RND>;
  using Y3T = ac_fixed<30, -12, false, AC_RND>;
  using SixthT = ac_fixed<18, -2, false>;
  using TwentyFourthT = ac_fixed<18, -4, false>;
  static constexpr long long sixth_raw = (1LL << 20) / 6 + 1;
  static constexpr long long twentyfourth_raw = (1LL << 22) / 24 + 1;
  // response_coefficients(): MzX_j before its rounding, the exact sum of the four g_i X_{j,i}
  // (a product has the sum of the operands' widths and integer bits; each of the two adder
  // levels adds one bit).
  using MzXSumT = ac_fixed<Cfg::GainT::width + Cfg::XAccT::width + 2, Cfg::GainT::i_width + Cfg::XAccT::i_width + 2, true>;
  // prediction_stiffness(): |kappa| h (the friction-limit test, exact) and mu Fz (exact).
  using KappaHT = ac_fixed<Cfg::KappaMagT::width + Cfg::HT::width, Cfg::KappaMagT::i_width + Cfg::HT::i_width, false>;
  using MuFzT = ac_fixed<Cfg::MuT::width + Cfg::FzT::width, Cfg::MuT::i_width + Cfg::FzT::i_width, false>;
};

// SCA warm start (see config.hpp ScaGainT): computed beside the set-up, from the clamped Tt.
template <class Cfg>
void sca_allocation(const typename Cfg::TotalT& tt_c, const typename Cfg::MzRefT& mz_ref,
                    typename Cfg::TorqueT out[kWheels]) {
  using TorqueT = typename Cfg::TorqueT;
  using Si = SetupInternalsT<Cfg>;
  const typename Cfg::ScaDiffT dd = mz_ref * from_raw<typename Cfg::ScaGainT>(Cfg::sca_gain_raw);
  const typename Si::ScaCommonT common = tt_c * ac_fixed<1, -1, false>(0.25);
  const auto te = from_raw<TorqueT>(Cfg::te_max_raw);
  const auto room = te - (common < 0 ? decltype(common)(-common) : common);  // >= 0
  const bool neg = dd < 0;
  const typename Cfg::ScaDiffT mag_d = neg ? typename Cfg::ScaDiffT(-dd) : dd;
  const typename Cfg::ScaDiffT mag = mag_d < room ? mag_d : typename Cfg::ScaDiffT(room);
  [[maybe_unused]] SCA_WHEELS:
  for (int i = 0; i < kWheels; ++i) {
    TVA_HLS_PRAGMA(hls_unroll yes)
    const bool up = (kWheelSide[i] > 0.0) != neg;
    const typename Si::ScaSumT t = up ? common + mag : common - mag;
    const TorqueT nte = -te;
    out[i] = t > te ? te : (t < nte ? nte : TorqueT(t));
  }
}

// Response form of the prediction (config.hpp DECISION): G_m = Phi G_{m-1}, X_j = Phi X_{j-1}
// (X_0 = x0), M_m = g G_m, MzX_j = sum_i g_i X_{j,i}; each rounded once into its type.
template <class Cfg>
void response_coefficients(FxModelT<Cfg>& m) {
  using C = Cfg;
  [[maybe_unused]] RESPONSE_WHEELS:
  for (int i = 0; i < kWheels; ++i) {
    typename C::GmT g_prev = m.gamma[i];
    m.mc[0][i] = m.gain[i] * m.gamma[i];
    [[maybe_unused]] RESPONSE_G:
    for (int k = 0; k < kHorizon - 1; ++k) {
      m.gm[k][i] = m.phi[i] * g_prev;
      g_prev = m.gm[k][i];
      m.mc[k + 1][i] = m.gain[i] * m.gm[k][i];
    }
    typename C::XAccT x = m.x0[i];
    [[maybe_unused]] RESPONSE_X:
    for (int j = 0; j < kHorizon; ++j) {
      x = m.phi[i] * x;
      m.xs[j][i] = x;
    }
  }
  [[maybe_unused]] RESPONSE_MZ:
  for (int j = 0; j < kHorizon; ++j) {
    const auto sum = (m.gain[0] * m.xs[j][0] + m.gain[1] * m.xs[j][1]) +
                     (m.gain[2] * m.xs[j][2] + m.gain[3] * m.xs[j][3]);
    static_assert(std::is_same_v<std::remove_const_t<decltype(sum)>, typename SetupInternalsT<Cfg>::MzXSumT>,
                  "MzXSumT names the exact sum");
    m.mzx[j] = typename C::MzAccT(sum);
  }
}

// ------------------------------------------------------------------ model set-up (per solve)
// h = Kx / Fz of eq. (10): (pkx1 + pkx2 dfz) exp(pkx3 dfz), dfz = Fz / Fz0 - 1.
template <class Cfg>
typename Cfg::HT tyre_h(const typename Cfg::FzT& fz) {
  using C = Cfg;
  const ac_fixed<2, 2, false> one = 1;
  const typename C::DfzT dfz = fz * from_raw<typename C::InvFz0T>(C::inv_fz0_raw) - one;
  const typename C::ExpArgT arg = from_raw<typename C::Pkx3T>(C::pkx3_raw) * dfz;
  const typename C::ExpSmallT e = fxm::exp_small<typename C::ExpSmallT>(arg);
  const typename C::LinT lin = from_raw<typename C::Pkx1T>(C::pkx1_raw) + from_raw<typename C::Pkx2T>(C::pkx2_raw) * dfz;
  return typename C::HT(lin * e);
}

// Ck of wheel i (golden SlipStiffness::kSecant). DECISION: past the linear tyre's friction limit
// (|kappa| Kx > mu Fz, i.e. |kappa| h > mu with Fz > 0) the prediction uses the secant
// mu Fz / |kappa| of the saturating tyre at the measured slip, so that a wheel that already slips
// is not predicted to respond with the zero-slip slope Kx; below the limit Ck = Kx. The test is
// exact (|kappa| h and mu compared unrounded), 1/|kappa| comes from the reciprocal unit, mu Fz is
// exact and the secant is rounded once into CkT. kappa is the request's, any value of KappaT.
template <class Cfg>
typename Cfg::CkT prediction_stiffness(const typename Cfg::KappaT& kappa, const typename Cfg::FzT& fz,
                                       const typename Cfg::MuT& mu, const typename Cfg::HT& h) {
  using C = Cfg;
  using Si = SetupInternalsT<Cfg>;
  const typename C::KappaMagT kmag = kappa < 0 ? typename C::KappaMagT(-kappa) : typename C::KappaMagT(kappa);
  const auto kh = kmag * h;
  static_assert(std::is_same_v<std::remove_const_t<decltype(kh)>, typename Si::KappaHT>, "KappaHT names the exact product");
  if (fz != 0 && kh > mu) {
    const typename C::InvKappaT inv_k = fxm::recip<typename C::InvKappaT>(kmag);
    const auto mufz = mu * fz;
    static_assert(std::is_same_v<std::remove_const_t<decltype(mufz)>, typename Si::MuFzT>, "MuFzT names the exact product");
    return typename C::CkT(mufz * inv_k);
  }
  return typename C::CkT(fz * h);  // Kx, eq. (10)
}

template <class Cfg>
FxModelT<Cfg> setup_model(const FxRequestT<Cfg>& r) {
  using C = Cfg;
  using Si = SetupInternalsT<Cfg>;
  FxModelT<Cfg> m;
  const auto v_min = from_raw<typename C::SpeedT>(C::v_min_raw);
  const typename C::SpeedT v = r.v < v_min ? v_min : r.v;
  m.inv_v = fxm::recip<typename C::InvSpeedT>(v);
  const typename C::BTsT bts = from_raw<typename C::BTsCoefT>(C::bts_coef_raw) * m.inv_v;
  const auto kmax = from_raw<typename C::KlimT>(C::kappa_max_raw);
  const auto c1 = from_raw<typename C::ATsC1T>(C::ats_c1_raw);
  const auto c2 = from_raw<typename C::ATsC2T>(C::ats_c2_raw);
  const auto half_track = from_raw<typename C::HalfTrackT>(C::half_track_raw);
  const ac_fixed<2, 2, false> one = 1;
  const typename C::YT y_small = from_raw<typename C::YT>(1LL << (C::YT::width - C::YT::i_width + C::small_y_log2));
  const auto sixth = from_raw<typename Si::SixthT>(Si::sixth_raw);
  const auto twentyfourth = from_raw<typename Si::TwentyFourthT>(Si::twentyfourth_raw);
  // The loop runs on one sequential unit (multiplier + reciprocal + exp); not unrolled.
  [[maybe_unused]] SETUP_WHEELS:
  for (int i = 0; i < kWheels; ++i) {
    const typename C::HT h = tyre_h<Cfg>(r.fz[i]);  // Kx / Fz, eq. (10)
    m.ck[i] = prediction_stiffness<Cfg>(r.kappa[i], r.fz[i], r.mu, h);
    // slip limit min(kappa_max, mu Fz / Kx) = min(kappa_max, mu / h); kappa_max for Fz = 0
    if (r.fz[i] == 0) {
      m.klim[i] = kmax;
    } else {
      const typename C::InvHT inv_h = fxm::recip<typename C::InvHT>(h);
      const typename C::KlimT kl = r.mu * inv_h;
      m.klim[i] = kl < kmax ? kl : kmax;
    }
    // a Ts = (Ts Re^2/J + Ts (4/M)(kappa + 1)) Ck / V   eq. (15a)
    const typename C::ATsCoefT coef = c1 + c2 * (r.kappa[i] + one);
    const typename C::YT y = coef * m.ck[i] * m.inv_v;
    const typename C::PhiWideT phi = fxm::exp_neg<typename C::PhiWideT>(y);
    m.phi[i] = phi;
    // Gamma = b Ts (1 - Phi) / (a Ts)
    typename C::GRatioT g;
    if (y < y_small) {
      const typename Si::Y2T y2 = y * y;
      const typename Si::Y3T y3 = y2 * y;
      g = one - y * detail::half() + y2 * sixth - y3 * twentyfourth;
    } else {
      const typename C::InvYT inv_y = fxm::recip<typename C::InvYT>(y);
      g = (one - phi) * inv_y;
    }
    m.gamma[i] = bts * g;
    const typename C::GainT gain = half_track * m.ck[i];
    // kWheelSide (vehicle_params.hpp): -1 left, +1 right; a constant per unrolled wheel.
    m.gain[i] = kWheelSide[i] < 0.0 ? typename C::GainT(-gain) : gain;
    m.x0[i] = r.kappa[i];
  }
  const auto tt_max = from_raw<typename C::TotalT>(C::tt_max_raw);
  const typename C::TotalT ntt_max = -tt_max;
  m.status = 0;
  m.tt_c = r.tt;
  if (r.tt > tt_max) {
    m.tt_c = tt_max;
    m.status = 1;
  } else if (r.tt < ntt_max) {
    m.tt_c = ntt_max;
    m.status = 1;
  }
  const auto te = from_raw<typename C::TorqueT>(C::te_max_raw);
  const typename C::TorqueT nte = -te;
  [[maybe_unused]] CLAMP_TPREV:
  for (int i = 0; i < kWheels; ++i) {
    TVA_HLS_PRAGMA(hls_unroll yes)
    m.t_prev[i] = r.t_prev[i] > te ? te : (r.t_prev[i] < nte ? nte : r.t_prev[i]);
  }
  m.mzr = r.mz_ref * from_raw<typename C::InvScaleT>(C::inv_scale_raw);
  sca_allocation<Cfg>(m.tt_c, r.mz_ref, m.sca);
  response_coefficients<Cfg>(m);
  return m;
}

// ------------------------------------------------------------------ torque space
// Torques of one step from (a, b, c): FL, FR, RL rounded, RR = Tt_c - (FL + FR + RL) (exact sum),
// then clamped to +-Te_max (step 1 of the repair).
// Internal types of coords_to_torques() (named for the RTL package, rtl/gen/emit_swarm.cpp).
template <class Cfg>
struct C2tTypesT {
  using FourthT = ac_fixed<1, -1, false>;                                         // the constant 1/4
  using QuarterT = ac_fixed<Cfg::TotalT::width + 2, Cfg::TotalT::i_width, true>;  // Tt_c / 4, exact
  using RawT = ac_fixed<Cfg::TotalT::width + 1, Cfg::TotalT::i_width + 1, true, AC_RND, AC_SAT>;  // before the box clamp
};

template <class Cfg>
void coords_to_torques(const typename Cfg::TotalT& tt_c, const typename Cfg::PosT& a,
                       const typename Cfg::PosT& b, const typename Cfg::PosT& c,
                       typename Cfg::TorqueT t[kWheels]) {
  using Raw = typename C2tTypesT<Cfg>::RawT;
  const typename C2tTypesT<Cfg>::QuarterT q = tt_c * typename C2tTypesT<Cfg>::FourthT(0.25);
  const Raw fl = q + (b - a - c) * detail::half();
  const Raw fr = q + (a + b + c) * detail::half();
  const Raw rl = q + (c - a - b) * detail::half();
  const Raw rr = tt_c - ((fl + fr) + rl);
  const Raw raw[kWheels] = {fl, fr, rl, rr};
  const auto te = from_raw<typename Cfg::TorqueT>(Cfg::te_max_raw);
  const typename Cfg::TorqueT nte = -te;
  [[maybe_unused]] CLAMP:
  for (int i = 0; i < kWheels; ++i) {
    TVA_HLS_PRAGMA(hls_unroll yes)
    t[i] = raw[i] > te ? te : (raw[i] < nte ? nte : typename Cfg::TorqueT(raw[i]));
  }
}

// Redistribution passes (torque_space.hpp) on clamped torques; see the DECISION above.
// Internal types of repair() (named for the RTL package, rtl/gen/emit_swarm.cpp).
template <class Cfg>
struct RepairTypesT {
  using RT = ac_fixed<Cfg::TotalT::width + 2, Cfg::TotalT::i_width + 2, true>;             // residual r, first
  using DeltaT = ac_fixed<RT::width, RT::i_width, true, AC_TRN_ZERO, AC_SAT>;               // r (1/n)
  using StepT = ac_fixed<RT::width + 1, RT::i_width + 1, true>;                             // t + delta before the clamp
  using CountT = ac_int<3, false>;                                                          // n - 1
};

template <class Cfg>
void repair(const typename Cfg::TotalT& tt_c, typename Cfg::TorqueT t[kWheels]) {
  using RT = typename RepairTypesT<Cfg>::RT;
  using DeltaT = typename RepairTypesT<Cfg>::DeltaT;
  const auto te = from_raw<typename Cfg::TorqueT>(Cfg::te_max_raw);
  const typename Cfg::TorqueT nte = -te;
  [[maybe_unused]] REPAIR_PASS:
  for (int pass = 0; pass < Cfg::repair_passes; ++pass) {
    TVA_HLS_PRAGMA(hls_unroll yes)
    const RT r = tt_c - ((t[0] + t[1]) + (t[2] + t[3]));
    bool fr[kWheels];
    int n = 0;
    [[maybe_unused]] FREE_WHEELS:
    for (int i = 0; i < kWheels; ++i) {
      TVA_HLS_PRAGMA(hls_unroll yes)
      fr[i] = (r > 0 && t[i] < te) || (r < 0 && t[i] > nte);
      n += fr[i] ? 1 : 0;
    }
    const DeltaT delta = r * from_raw<typename Cfg::RecipNT>(Cfg::recip_n_raw[n]);
    const RT first = r - delta * typename RepairTypesT<Cfg>::CountT(n > 0 ? n - 1 : 0);
    bool seen = false;
    [[maybe_unused]] MOVE_WHEELS:
    for (int i = 0; i < kWheels; ++i) {
      TVA_HLS_PRAGMA(hls_unroll yes)
      if (fr[i]) {
        const typename RepairTypesT<Cfg>::StepT nt = t[i] + (seen ? RT(delta) : first);
        t[i] = nt > te ? te : (nt < nte ? nte : typename Cfg::TorqueT(nt));
        seen = true;
      }
    }
  }
}

template <class Cfg>
void torques_to_coords(const typename Cfg::TorqueT t[kWheels], typename Cfg::PosT& a,
                       typename Cfg::PosT& b, typename Cfg::PosT& c) {
  a = ((t[FR] - t[FL]) + (t[RR] - t[RL])) * detail::half();
  b = ((t[FL] + t[FR]) - (t[RL] + t[RR])) * detail::half();
  c = ((t[FR] - t[FL]) + (t[RL] - t[RR])) * detail::half();
}

// Position X (9 coordinates, in place) -> repaired plan; X is rewritten from the repaired plan.
template <class Cfg>
void repair_position(const typename Cfg::TotalT& tt_c, typename Cfg::PosT x[Cfg::dims],
                     FxPlanT<Cfg>& u) {
  [[maybe_unused]] REPAIR_STEPS:
  for (int j = 0; j < kHorizon; ++j) {
    TVA_HLS_PRAGMA(hls_unroll yes)
    coords_to_torques<Cfg>(tt_c, x[3 * j], x[3 * j + 1], x[3 * j + 2], u.t[j]);
    repair<Cfg>(tt_c, u.t[j]);
    torques_to_coords<Cfg>(u.t[j], x[3 * j], x[3 * j + 1], x[3 * j + 2]);
  }
}

// ------------------------------------------------------------------ cost, eqs. (15)-(24)
// In the response form (config.hpp DECISION): x(k+j) and Mz(k+j) exact from the plan.
template <class Cfg>
typename Cfg::CostT cost(const FxModelT<Cfg>& m, const FxPlanT<Cfg>& u) {
  using C = Cfg;
  typename C::SumU2T su2 = 0;
  typename C::SumDu2T sdu2 = 0;
  typename C::SumSlip2T sd2 = 0;
  typename C::SumErr2T se2 = 0;
  typename C::XTermT x3[kWheels];
  [[maybe_unused]] SQUARES:
  for (int j = 0; j < kHorizon; ++j) {
    TVA_HLS_PRAGMA(hls_unroll yes)
    [[maybe_unused]] SQUARES_WHEELS:
    for (int i = 0; i < kWheels; ++i) {
      TVA_HLS_PRAGMA(hls_unroll yes)
      const typename C::TorqueT uk = u.t[j][i];
      su2 += uk * uk;
      const auto du = uk - (j == 0 ? m.t_prev[i] : u.t[j - 1][i]);
      sdu2 += du * du;
    }
  }
  [[maybe_unused]] STEPS:
  for (int j = 0; j < kHorizon; ++j) {
    TVA_HLS_PRAGMA(hls_unroll yes)
    // Mz(k+j+1) = MzX_{j+1} + sum_{l<=j} sum_i M_{j-l,i} u_i(k+l), exact.
    typename C::MzAccT mz = m.mzx[j];
    [[maybe_unused]] WHEELS:
    for (int i = 0; i < kWheels; ++i) {
      TVA_HLS_PRAGMA(hls_unroll yes)
      // x(k+j+1) = X_{j+1} + Gamma u(k+j) + G_1 u(k+j-1) + G_2 u(k+j-2), exact.
      typename C::XAccT x = m.xs[j][i];
      [[maybe_unused]] LAGS:
      for (int l = 0; l <= j; ++l) {
        TVA_HLS_PRAGMA(hls_unroll yes)
        const int lag = j - l;
        x += (lag == 0 ? m.gamma[i] : m.gm[lag - 1][i]) * u.t[l][i];
        mz += m.mc[lag][i] * u.t[l][i];
      }
      const auto up = x - m.klim[i];
      const auto lo = x + m.klim[i];
      typename C::SlipT d = 0;  // dead zone of eq. (18), rounded into SlipT
      if (up > 0) d = up;
      if (lo < 0) d = lo;
      sd2 += d * d;
      if (j == kHorizon - 1) x3[i] = x;
    }
    const typename C::ErrT err = m.mzr - mz;
    se2 += err * err;
  }
  const auto t_front = x3[FL] * x3[FL] + x3[FR] * x3[FR];
  const auto t_rear = x3[RL] * x3[RL] + x3[RR] * x3[RR];
  const typename C::CostT j_track = from_raw<typename C::WTrackT>(C::w_track_raw) * se2;
  const typename C::CostT j_energy = from_raw<typename C::WEnergyT>(C::w_energy_raw) * su2;
  const typename C::CostT j_rate = from_raw<typename C::WRateT>(C::w_rate_raw) * sdu2;
  const typename C::CostT j_slip = from_raw<typename C::WSlipT>(C::w_slip_raw) * sd2;
  const typename C::CostT j_term = typename C::CostT(from_raw<typename C::WTermFT>(C::w_term_front_raw) * t_front) +
                                   typename C::CostT(from_raw<typename C::WTermRT>(C::w_term_rear_raw) * t_rear);
  // Balanced adder tree, saturating into CostT.
  return typename C::CostT((j_track + j_energy) + (j_rate + (j_slip + j_term)));
}

// ------------------------------------------------------------------ particle move, initial position
// One particle's move (PSO update of every coordinate d with the lane word w[d]): velocity v and
// position x in place; xb = the particle's personal best, xg = the global best position.
template <class Cfg>
void move_particle(const std::uint32_t w[Cfg::dims], const typename Cfg::PosT xb[Cfg::dims],
                   const typename Cfg::PosT xg[Cfg::dims], typename Cfg::PosT x[Cfg::dims],
                   typename Cfg::VelT v[Cfg::dims]) {
  using PosT = typename Cfg::PosT;
  using VelT = typename Cfg::VelT;
  const PosT lo = from_raw<PosT>(Cfg::pos_lo_raw), hi = from_raw<PosT>(Cfg::pos_hi_raw);
  const VelT vmax = from_raw<VelT>(Cfg::vmax_raw);
  const VelT nvmax = -vmax;
  const auto inertia = from_raw<typename Cfg::InertiaT>(Cfg::inertia_raw);
  const auto c1 = from_raw<typename Cfg::AccelT>(Cfg::c1_raw);
  const auto c2 = from_raw<typename Cfg::AccelT>(Cfg::c2_raw);
  [[maybe_unused]] MOVE_DIMS:
  for (int d = 0; d < Cfg::dims; ++d) {
    TVA_HLS_PRAGMA(hls_unroll yes)
    const typename Cfg::RandT r1 = from_raw<typename Cfg::RandT>(w[d] >> 16);
    const typename Cfg::RandT r2 = from_raw<typename Cfg::RandT>(w[d] & 0xffffu);
    const typename Cfg::AccelT c1r1 = c1 * r1;
    const typename Cfg::AccelT c2r2 = c2 * r2;
    const auto vn = inertia * v[d] + c1r1 * (xb[d] - x[d]) + c2r2 * (xg[d] - x[d]);
    const VelT vc = vn > vmax ? vmax : (vn < nvmax ? nvmax : VelT(vn));
    v[d] = vc;
    const auto xn = x[d] + vc;
    x[d] = xn > hi ? hi : (xn < lo ? lo : PosT(xn));
  }
}

// The pattern search's candidate (golden pso.hpp SPECIFICATION): offsets off[d] of the move
// `cand` (0 .. pattern_moves - 1) at step size level `level`, delta = delta_0 2^-level (exact,
// config.hpp): +-delta on the two coordinates of the move, 0 elsewhere.
template <class Cfg>
void pattern_offsets(int cand, int level, typename Cfg::VelT off[Cfg::dims]) {
  using VelT = typename Cfg::VelT;
  const VelT delta = from_raw<VelT>(Cfg::pattern_step_raw >> level);
  const int j = cand / kPatternMovesPerStep, k = cand % kPatternMovesPerStep;
  [[maybe_unused]] PATTERN_DIMS:
  for (int d = 0; d < Cfg::dims; ++d) {
    TVA_HLS_PRAGMA(hls_unroll yes)
    off[d] = 0;
    for (int e = 0; e < 2; ++e) {
      if (d == 3 * j + kPatternPairs[k / 4][e]) off[d] = kPatternSigns[k % 4][e] > 0 ? delta : VelT(-delta);
    }
  }
}

// A pattern-search position: x = clamp(xg + off) with the offsets as the velocity (v = off).
// The evaluator's PATTERN mode: the move's position update with xg in place of x and off in
// place of the clamped velocity.
template <class Cfg>
void offset_position(const typename Cfg::PosT xg[Cfg::dims], const typename Cfg::VelT off[Cfg::dims],
                     typename Cfg::PosT x[Cfg::dims], typename Cfg::VelT v[Cfg::dims]) {
  using PosT = typename Cfg::PosT;
  const PosT lo = from_raw<PosT>(Cfg::pos_lo_raw), hi = from_raw<PosT>(Cfg::pos_hi_raw);
  [[maybe_unused]] OFFSET_DIMS:
  for (int d = 0; d < Cfg::dims; ++d) {
    TVA_HLS_PRAGMA(hls_unroll yes)
    v[d] = off[d];
    const auto xn = xg[d] + off[d];
    x[d] = xn > hi ? hi : (xn < lo ? lo : PosT(xn));
  }
}

// Internal type of init_position() (named for the RTL package, rtl/gen/emit_swarm.cpp).
struct InitTypes {
  using RangeT = ac_int<16, false>;  // R = 4 Te_max [Nm], an integer
};

// Random initial position x = lo + R u (u = the high half of the lane word w[d]), velocity 0.
template <class Cfg>
void init_position(const std::uint32_t w[Cfg::dims], typename Cfg::PosT x[Cfg::dims],
                   typename Cfg::VelT v[Cfg::dims]) {
  const typename Cfg::PosT lo = from_raw<typename Cfg::PosT>(Cfg::pos_lo_raw);
  const InitTypes::RangeT range = Cfg::pos_range_int;
  [[maybe_unused]] INIT_DIMS:
  for (int d = 0; d < Cfg::dims; ++d) {
    TVA_HLS_PRAGMA(hls_unroll yes)
    const typename Cfg::RandT r = from_raw<typename Cfg::RandT>(w[d] >> 16);
    x[d] = lo + range * r;
    v[d] = 0;
  }
}

// ------------------------------------------------------------------ the PSO top
template <class Cfg>
class PsoMpcT {
 public:
  using Request = FxRequestT<Cfg>;
  using Response = FxResponseT<Cfg>;
  using Plan = FxPlanT<Cfg>;
  using Model = FxModelT<Cfg>;
  using PosT = typename Cfg::PosT;
  using VelT = typename Cfg::VelT;
  using CostT = typename Cfg::CostT;
  using TorqueT = typename Cfg::TorqueT;
  static constexpr int P = Cfg::particles;
  static constexpr int D = Cfg::dims;
  static constexpr int G = Cfg::gbest_delay;

  PsoMpcT() { reset(); }

  // Reseeds the nine lanes (PsoConfig::seed) and forgets the previous plan.
  void reset() {
    for (int d = 0; d < D; ++d) lanes_[d] = Xoshiro128pp(Cfg::lane_seed_states[d]);
    has_prev_ = false;
  }

  Response run(const Request& req) {
    model_ = setup_model<Cfg>(req);
    return swarm(model_);
  }

  // The swarm part of a solve on a set-up model (the RTL's swarm core has this interface).
  Response swarm(const Model& m) {
    // The pipeline pragmas below state the initiation interval of the RTL's evaluator (a pragma
    // cannot read a constant; hls/directives/catapult.tcl sets it from FxConfig::eval_interval).
    static_assert(FxConfig::eval_interval == 6, "hls_pipeline_init_interval in swarm() states eval_interval");
    const auto tt = m.tt_c;

    // ---- iteration 0: random positions (every particle draws), warm starts, repair, cost
    [[maybe_unused]] INIT_PARTICLES:
    for (int p = 0; p < P; ++p) {
      TVA_HLS_PRAGMA(hls_pipeline_init_interval 6)
      std::uint32_t w[D];
      [[maybe_unused]] INIT_DRAW:
      for (int d = 0; d < D; ++d) {
        TVA_HLS_PRAGMA(hls_unroll yes)
        w[d] = lanes_[d].next();
      }
      init_position<Cfg>(w, x_[p], v_[p]);
    }
    Plan warm[3];
    bool use_warm[3] = {has_prev_, true, true};
    // p = 0: previous plan shifted (u1, u2, u2)
    [[maybe_unused]] WARM_SHIFT:
    for (int j = 0; j < kHorizon; ++j) {
      for (int i = 0; i < kWheels; ++i) warm[0].t[j][i] = prev_.t[j + 1 < kHorizon ? j + 1 : kHorizon - 1][i];
    }
    // p = 1: t_prev held; p = 2: SCA held
    [[maybe_unused]] WARM_HOLD:
    for (int j = 0; j < kHorizon; ++j) {
      for (int i = 0; i < kWheels; ++i) {
        warm[1].t[j][i] = m.t_prev[i];
        warm[2].t[j][i] = m.sca[i];
      }
    }
    [[maybe_unused]] WARM_LOAD:
    for (int k = 0; k < 3; ++k) {
      if (use_warm[k]) {
        for (int j = 0; j < kHorizon; ++j)
          torques_to_coords<Cfg>(warm[k].t[j], x_[k][3 * j], x_[k][3 * j + 1], x_[k][3 * j + 2]);
      }
    }
    // Evaluations e = it P + p commit in order (golden pso.hpp SPECIFICATION): pbest when
    // it = 0 or cost < fb[p], then the running gbest (the first evaluation, then strict <). A move
    // sees the running gbest after the commit of e - G (G = Cfg::gbest_delay, the pipeline's
    // depth in particles): ring_[e mod G], written by that commit, overwritten by e's own.
    // The running gbest position is always xb_[g]: a gbest particle that improves its pbest
    // improves on fg too, and stays the gbest.
    int g = 0;
    CostT fg = 0;
    int e = 0;
    auto commit = [&](int p, bool first) {
      if (first || f_[p] < fb_[p]) {
        fb_[p] = f_[p];
        for (int d = 0; d < D; ++d) xb_[p][d] = x_[p][d];
        ub_[p] = u_[p];
        if (e == 0 || fb_[p] < fg) {
          fg = fb_[p];
          g = p;
        }
      }
      for (int d = 0; d < D; ++d) ring_[e % G][d] = xb_[g][d];
      ++e;
    };
    [[maybe_unused]] INIT_EVAL:
    for (int p = 0; p < P; ++p) {
      TVA_HLS_PRAGMA(hls_pipeline_init_interval 6)
      repair_position<Cfg>(tt, x_[p], u_[p]);
      f_[p] = cost<Cfg>(m, u_[p]);
      commit(p, true);
    }
    trace_g_[0] = g;
    trace_fg_[0] = fg;

    // ---- iterations 1..I (swarm moves) and I+1..I+N (pattern search), delayed gbest
    int cand = 0;
    [[maybe_unused]] ITERATIONS:
    for (int it = 1; it <= Cfg::iterations; ++it) {
      const bool pattern = it > Cfg::move_iterations;
      const int level = pattern ? (it - Cfg::move_iterations - 1) / Cfg::pattern_level_iterations : 0;
      [[maybe_unused]] PARTICLES:
      for (int p = 0; p < P; ++p) {
        TVA_HLS_PRAGMA(hls_pipeline_init_interval 6)
        std::uint32_t w[D];
        [[maybe_unused]] MOVE_DRAW:
        for (int d = 0; d < D; ++d) {
          TVA_HLS_PRAGMA(hls_unroll yes)
          w[d] = lanes_[d].next();
        }
        const PosT* seen = ring_[e % G];
        if (pattern) {
          VelT off[D];
          pattern_offsets<Cfg>(cand, level, off);
          cand = cand == Cfg::pattern_moves - 1 ? 0 : cand + 1;
          offset_position<Cfg>(seen, off, x_[p], v_[p]);
        } else {
          move_particle<Cfg>(w, xb_[p], seen, x_[p], v_[p]);
        }
        repair_position<Cfg>(tt, x_[p], u_[p]);
        f_[p] = cost<Cfg>(m, u_[p]);
        commit(p, false);
      }
      trace_g_[it] = g;
      trace_fg_[it] = fg;
    }

    prev_ = ub_[g];
    has_prev_ = true;
    last_cost_ = fg;
    Response out;
    for (int i = 0; i < kWheels; ++i) out.tc[i] = ub_[g].t[0][i];
    out.status = m.status;
    return out;
  }

  // Introspection for tests (not ports of the hardware).
  const Plan& last_plan() const { return prev_; }
  CostT last_cost() const { return last_cost_; }
  bool has_previous() const { return has_prev_; }
  const Model& last_model() const { return model_; }  // set-up of the last run()
  // Global best after iteration it (0 = the initial swarm .. I): particle index and cost; the
  // RTL's trace port gives the same pair at the end of each iteration.
  int trace_gbest(int it) const { return trace_g_[it]; }
  CostT trace_gbest_cost(int it) const { return trace_fg_[it]; }
  const Xoshiro128pp& lane(int d) const { return lanes_[d]; }

 private:
  Xoshiro128pp lanes_[D];
  Plan prev_{};
  bool has_prev_ = false;
  CostT last_cost_ = 0;
  Model model_{};
  int trace_g_[Cfg::iterations + 1] = {};
  CostT trace_fg_[Cfg::iterations + 1] = {};
  // Swarm memories (block RAMs in hardware).
  PosT x_[P][D];
  VelT v_[P][D];
  PosT xb_[P][D];
  Plan u_[P];
  Plan ub_[P];
  CostT f_[P];
  CostT fb_[P];
  PosT ring_[G][D];  // the running gbest position after each of the last G commits
};

using FxRequest = FxRequestT<FxConfig>;
using FxResponse = FxResponseT<FxConfig>;
using FxPlan = FxPlanT<FxConfig>;
using FxModel = FxModelT<FxConfig>;
using PsoMpc = PsoMpcT<FxConfig>;

// The synthesis top: one solve of the chosen configuration; `state` holds the lanes and the
// previous plan (registers / RAM of the hardware), `reset` reseeds and forgets.
void pso_mpc_top(const FxRequest& req, FxResponse& resp, PsoMpc& state);

}  // namespace tva::hls

#endif  // TVA_HLS_ALLOC_PSO_MPC_HPP
