// config.hpp - THE configuration of the fixed-point PSO-MPC allocator (hls/alloc).
//
// hls4ml style: one struct (FxConfigT) holds every word length as a typedef and every count and
// constant as a constexpr value; the design (pso_mpc.hpp) is a template on it, so a word-length
// sweep instantiates the same source with other widths. FxConfig is the chosen configuration.
//
// Every number is DERIVED at compile time from golden/model/vehicle_params.hpp and
// golden/alloc/mpc_config.hpp (nothing retyped). Constants are stored as plain integers (the raw
// pattern of their fixed-point type, *_raw) next to their type, so that a generator can emit the
// RTL's SystemVerilog package from this header alone; the design turns them into ac_fixed values
// with from_raw<T>().
//
// Quantisation policy: where a value is STORED (request fields, per-solve coefficients, state,
// positions, velocities, torques, cost) the type rounds (AC_RND) and saturates (AC_SAT) on
// purpose; intermediate results keep the exact ac_fixed result types (default TRN/WRAP, which
// never act because nothing is narrowed there).
//
// Multipliers. The pipelined cost evaluator is built from products whose operands are at most 18
// bits signed (Stratix III 18x18 blocks) where the dynamic range allows: torques (18 b) squared,
// Gamma, G and M (18 b) x torque (18 b), the PSO products (18 b x 16 b, 18 b x 19 b). The rounded
// slip state of the dead zone is 23 bits (range +-16, LSB 2^-18): its square is a 36x36-mode
// product, as is the terminal term's x(k+3)^2 (29 b). The set-up runs once per solve on one
// product engine and uses up to 41-bit words.
//
// DECISION (word lengths, tb/bench/README.md): slip_frac 18, coef_width 18. The word-length sweep
// measures the cost gap to the golden PSO over 5,500 requests (1,000 at the friction limit and
// the closed loops of dlc_mu0.8_80kmh, dlc_mu0.3_60kmh and the critical dlc_mu0.3_60kmh_traction);
// every slip_frac from 14 up keeps median and p99 at least kWordLengthMargin = 10 times below the
// targets (csim_quality.hpp; 14 bits: p99 0.25 %, 18 bits: 0.018 %, against 3 %). The pooled gap
// hides what the dead zone's resolution does in the loop where the slip penalty acts: the
// quantised penalty is a staircase along the penalised wheel's torque, and the swarm's plans
// step along it from period to period. mpc_csim's J3e on dlc_mu0.3_60kmh_grip (golden 1.44e6,
// exact 1.41e6) at slip_frac 14 / 16 / 17 / 18 / 20: 1.44e7 / 7.2e6 / 4.5e6 / 3.4e6 / 2.0e6; on
// the paper's dlc_mu0.3_60kmh 7.51e5 at every one of them. 18 stays: the core fits its LUT budget
// with the dead zone's 23-bit squarers at 97.8 % of 20,000 LUT6 (442 to spare), and a wider state
// widens those squarers and the dead zone's sums (19 and 20 bits are not synthesised here);
// "smallest" in the sweep counts the slip state's bits first, then 18-bit multiplier operands:
// a coefficient of 14 bits costs the same 18x18 block as one of 18, so 18 is kept (lower p99).
// x(k+j) and Mz(k+j) themselves are exact (response form below).
#ifndef TVA_HLS_ALLOC_CONFIG_HPP
#define TVA_HLS_ALLOC_CONFIG_HPP

#include <array>
#include <cstdint>

#include "alloc/allocator.hpp"
#include "alloc/mpc_config.hpp"
#include "alloc/rng.hpp"
#include "alloc/torque_space.hpp"
#include "model/vehicle_params.hpp"
#include "rng/xoshiro128pp.hpp"
#include "types/fixed.hpp"

namespace tva::hls {

// ---- compile-time helpers (double arithmetic at compile time only; none of it is in the design)
namespace cfg {

constexpr double pow2(int e) {
  double r = 1.0;
  for (int k = 0; k < e; ++k) r *= 2.0;
  for (int k = 0; k > e; --k) r *= 0.5;
  return r;
}
// exp(x) for |x| <= 2 by its Taylor series (compile-time tables and range checks only).
constexpr double exp_c(double x) {
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 40; ++k) {
    term *= x / k;
    sum += term;
  }
  return sum;
}
// Round half away from zero.
constexpr long long round_ll(double x) {
  return x >= 0.0 ? static_cast<long long>(x + 0.5) : -static_cast<long long>(-x + 0.5);
}
// Smallest I such that |x| < 2^I (integer bits of an unsigned type holding x).
constexpr int int_bits(double x) {
  if (x < 0.0) x = -x;
  int i = -64;
  while (pow2(i) <= x) ++i;
  return i;
}
// Raw pattern of x in type T, rounded to nearest (the AC_RND quantisation of a positive value).
template <class T>
constexpr long long raw_of(double x) {
  return round_ll(x * pow2(T::width - T::i_width));
}
// Value of a raw pattern of type T, as a double (for compile-time checks only).
template <class T>
constexpr double value_of(long long raw) {
  return static_cast<double>(raw) / pow2(T::width - T::i_width);
}


}  // namespace cfg

// A fixed-point value from its raw pattern (the form the constants are kept in).
template <class T>
constexpr T from_raw(long long raw) {
  T t;
  t.set_slc(0, ac_int<T::width, T::sign>(raw));
  return t;
}

// The raw pattern of a fixed-point value: its width's low bits, zero-extended (the inverse of
// from_raw; the form a value takes on an RTL port).
template <class T>
constexpr std::uint64_t to_raw(const T& t) {
  static_assert(T::width <= 64, "to_raw: the pattern must fit 64 bits");
  const std::uint64_t mask = T::width == 64 ? ~0ull : ((1ull << T::width) - 1);
  return static_cast<std::uint64_t>(t.template slc<T::width>(0).to_uint64()) & mask;
}

// The golden sources of every constant.
inline constexpr VehicleParams kVp{};
inline constexpr TyreParams kTyre{};
inline constexpr MpcConfig kMpc{};
// The swarm's size and iterations are the golden PsoConfig's. TVA_FX_PARTICLES,
// TVA_FX_MOVE_ITERATIONS and TVA_FX_PATTERN_ITERATIONS exist for one use only, as the word-length
// macros below: the synthesis of design variants (scripts/synth/synth_variant.py) compiles the RTL
// generator alone with them; nothing else is built with them.
inline constexpr PsoConfig kPso = [] {
  PsoConfig c{};
#ifdef TVA_FX_PARTICLES
  c.particles = TVA_FX_PARTICLES;
#endif
#ifdef TVA_FX_MOVE_ITERATIONS
  c.iterations = TVA_FX_MOVE_ITERATIONS;
#endif
#ifdef TVA_FX_PATTERN_ITERATIONS
  c.pattern_iterations = TVA_FX_PATTERN_ITERATIONS;
#endif
  return c;
}();

// Design parameters the sweep varies: fraction bits of the slip state, and width of the
// per-solve model coefficients Phi, Gamma and the yaw-moment gain. The chosen values are the
// defaults below. TVA_FX_SLIP_FRAC_BITS / TVA_FX_COEF_WIDTH exist for one use only: the synthesis
// of word-length variants (scripts/synth/synth_variant.py) compiles the RTL generator alone with
// them, to write the package of another word length; nothing else is built with them.
#ifndef TVA_FX_SLIP_FRAC_BITS
#define TVA_FX_SLIP_FRAC_BITS 18
#endif
#ifndef TVA_FX_COEF_WIDTH
#define TVA_FX_COEF_WIDTH 18
#endif
template <int kSlipFracBits = TVA_FX_SLIP_FRAC_BITS, int kCoefWidth = TVA_FX_COEF_WIDTH>
struct FxConfigT {
  static constexpr int slip_frac_bits = kSlipFracBits;
  static constexpr int coef_width = kCoefWidth;

  // ---------------------------------------------------------------- sizes
  static constexpr int wheels = kWheels;
  static constexpr int horizon = kHorizon;
  static constexpr int dims = 3 * kHorizon;                     // PSO coordinates (Hadamard)
  static constexpr int particles = kPso.particles;              // P
  static constexpr int move_iterations = kPso.iterations;       // I (swarm moves)
  static constexpr int pattern_iterations = kPso.pattern_iterations;  // N (pattern search)
  static constexpr int pattern_level_iterations = kPso.pattern_level_iterations;  // K
  static constexpr int iterations = move_iterations + pattern_iterations;  // after the initial swarm
  static constexpr int pattern_moves = kPatternMovesPerStep * kHorizon;  // 36 candidates, pso.hpp
  // Step sizes delta_0 2^-l of the pattern search, l = 0 .. pattern_levels - 1.
  static constexpr int pattern_levels =
      pattern_iterations == 0 ? 1 : (pattern_iterations + pattern_level_iterations - 1) / pattern_level_iterations;
  static constexpr int repair_passes = kRepairPasses;
  // Operand width of one Stratix III DSP multiplier (18x18): the limb of the RTL's exact
  // products (rtl/arith tva_mul_limbs, tva_fx_square; the set-up's product engine).
  static constexpr int limb_width = 18;
  static constexpr int warm_particles = 3;                      // pso.hpp kPsoWarmParticles
  static_assert(particles >= warm_particles, "the warm starts need 3 particles");
  static_assert((particles & (particles - 1)) == 0, "P is a power of two (mpc_config.hpp)");

  // ---------------------------------------------------------------- request (serial payload)
  // Field       type                         scaling / range
  // kappa[4]    KappaT  <20, 4, s>   [-]     LSB 2^-16,  +-8    (validated |kappa| <= 5)
  // fz[4]       FzT     <18, 14, u>  [N]     LSB 2^-4,   0..16384 (validated <= fz_max)
  // mu          MuT     <18, 2, u>   [-]     LSB 2^-16,  0..4   (validated (0, 2])
  // v           SpeedT  <18, 8, u>   [m/s]   LSB 2^-10,  0..256
  // mz_ref      MzRefT  <20, 16, s>  [Nm]    LSB 2^-4,   +-32768
  // tt          TotalT  <20, 12, s>  [Nm]    LSB 2^-8 (= torque LSB), +-2048 (> 4 Te_max)
  // t_prev[4]   TorqueT <18, 10, s>  [Nm]    LSB 2^-8,   +-512  (> Te_max)
  // All RND + SAT: the adapter's quantisation saturates anything beyond the range (validate()
  // has already rejected what the model must not see).
  static constexpr double fz_max = kRequestMaxLoadFactor * kVp.heaviest_static_load();
  using KappaT = ac_fixed<20, 4, true, AC_RND, AC_SAT>;
  using FzT = ac_fixed<18, cfg::int_bits(fz_max), false, AC_RND, AC_SAT>;
  using MuT = ac_fixed<18, cfg::int_bits(kRequestMuMax) + 0, false, AC_RND, AC_SAT>;
  using SpeedT = ac_fixed<18, 8, false, AC_RND, AC_SAT>;
  using MzRefT = ac_fixed<20, 16, true, AC_RND, AC_SAT>;
  // Torques: LSB 2^-8 Nm. Tt has the same LSB, so a rounded Tt is within half a torque LSB of
  // the request and the four torques can sum to it exactly.
  static constexpr int torque_frac_bits = 8;
  using TorqueT = ac_fixed<18, cfg::int_bits(kVp.te_max) + 1, true, AC_RND, AC_SAT>;
  using TotalT = ac_fixed<cfg::int_bits(4 * kVp.te_max) + 1 + torque_frac_bits,
                          cfg::int_bits(4 * kVp.te_max) + 1, true, AC_RND, AC_SAT>;
  static_assert(TorqueT::width - TorqueT::i_width == torque_frac_bits);
  static_assert(TotalT::width - TotalT::i_width == torque_frac_bits);
  static_assert(cfg::pow2(KappaT::i_width - 1) > kRequestKappaSat);
  // Saturation of the measured slip (allocator.hpp kRequestKappaSat): the largest pattern below
  // +kRequestKappaSat, and -kappa_sat_raw - 1 = -kRequestKappaSat exactly (two's complement,
  // as the protocol's 15-bit slip field, hls/link/protocol.hpp).
  static constexpr long long kappa_sat_raw = cfg::raw_of<KappaT>(kRequestKappaSat) - 1;
  static_assert(cfg::pow2(MuT::i_width) > kRequestMuMax);
  using StatusT = ac_int<2, false>;  // AllocStatus: 0 ok, 1 total clamped

  // ---------------------------------------------------------------- PSO
  // Positions (Hadamard coordinates, [-2 Te, 2 Te]): LSB 2^-7 Nm, so that (+-a+-b+-c)/2 lands on
  // the torque LSB exactly. Velocities: |V| <= vmax = vmax_frac 4 Te_max = 100 Nm, LSB 2^-10.
  using PosT = ac_fixed<18, cfg::int_bits(2 * kVp.te_max) + 1, true, AC_RND, AC_SAT>;
  using VelT = ac_fixed<18, cfg::int_bits(kPso.vmax_frac * 4 * kVp.te_max) + 1, true, AC_RND, AC_SAT>;
  static_assert(PosT::width - PosT::i_width == torque_frac_bits - 1);
  using RandT = ac_fixed<16, 0, false>;  // r1, r2, u: (w >> 16) / 2^16 and (w & 0xffff) / 2^16, exact
  using InertiaT = ac_fixed<18, 1, false, AC_RND, AC_SAT>;  // w
  using AccelT = ac_fixed<18, 2, false, AC_RND, AC_SAT>;    // c1, c2 and the products c r
  static constexpr long long inertia_raw = cfg::raw_of<InertiaT>(kPso.inertia);
  static constexpr long long c1_raw = cfg::raw_of<AccelT>(kPso.c1);
  static constexpr long long c2_raw = cfg::raw_of<AccelT>(kPso.c2);
  static constexpr long long pos_lo_raw = cfg::raw_of<PosT>(-2.0 * kVp.te_max);
  static constexpr long long pos_hi_raw = cfg::raw_of<PosT>(2.0 * kVp.te_max);
  static constexpr long long pos_range_int = static_cast<long long>(4.0 * kVp.te_max);  // R [Nm]
  static_assert(static_cast<double>(pos_range_int) == 4.0 * kVp.te_max, "R must be an integer");
  static constexpr long long vmax_raw = cfg::raw_of<VelT>(kPso.vmax_frac * 4.0 * kVp.te_max);
  // The pattern search's first step as a VelT (its offsets enter the evaluator in place of a
  // velocity); each level halves it by a right shift. DECISION: every step size must be exact,
  // on VelT's grid and on PosT's coarser one, so that gbest + delta is the golden point's
  // quantisation and the shift loses nothing: delta_0 raw is a multiple of 2^(levels - 1) times
  // the ratio of the two LSBs (48 Nm: 49,152 raw, 0.375 Nm at the last level = 48 PosT LSBs).
  static constexpr long long pattern_step_raw = cfg::raw_of<VelT>(kPso.pattern_step);
  static_assert(static_cast<double>(pattern_step_raw) == kPso.pattern_step * cfg::pow2(VelT::width - VelT::i_width),
                "the pattern step is exact in VelT");
  static_assert(pattern_step_raw <= cfg::pow2(VelT::width - 1) - 1, "the pattern step fits VelT");
  static_assert(pattern_step_raw % (1LL << (pattern_levels - 1 + (VelT::width - VelT::i_width) -
                                            (PosT::width - PosT::i_width))) == 0,
                "every pattern step size is exact on the position grid");
  static constexpr long long te_max_raw = cfg::raw_of<TorqueT>(kVp.te_max);
  static constexpr long long tt_max_raw = cfg::raw_of<TotalT>(4.0 * kVp.te_max);
  // 1/n of the repair for n = 1..4 free wheels, rounded DOWN (so r (1/n) never exceeds r / n).
  using RecipNT = ac_fixed<18, 1, false>;
  static constexpr std::array<long long, 5> recip_n_raw{
      0, static_cast<long long>(cfg::pow2(17)), static_cast<long long>(cfg::pow2(16)),
      static_cast<long long>(cfg::pow2(17) / 3.0), static_cast<long long>(cfg::pow2(15))};
  // Warm start of particle 2, the SCA allocation (basic_allocators.hpp) without a divider:
  // T_i = Tt_c/4 + side_i sgn(D) min(|D|, Te - |Tt_c/4|), D = Mz_ref Re / (2 d). This is exactly
  // the golden common + s diff_i with s = the largest feasible scale, since s |D| = Te - |Tt_c/4|
  // whenever s < 1.
  using ScaGainT = ac_fixed<18, cfg::int_bits(kVp.r_e / (2.0 * kVp.track)), false, AC_RND, AC_SAT>;
  static constexpr long long sca_gain_raw = cfg::raw_of<ScaGainT>(kVp.r_e / (2.0 * kVp.track));
  using ScaDiffT = ac_fixed<26, 14, true, AC_RND, AC_SAT>;  // D [Nm], LSB 2^-12
  // Initial states of the nine xoshiro128++ lanes (PsoConfig::seed through splitmix64, as
  // Pso::reseed): seeding is a host-side precomputation; the hardware loads these constants.
  // Computed by the RNG part's pso_lane_states (hls/rng), the one place that derives them.
  static constexpr std::array<Xoshiro128pp::State, 9> lane_seed_states =
      pso_lane_states(kPso.seed);

  // ---------------------------------------------------------------- model set-up (per solve)
  // V = max(v, kModelMinSpeed); 1/V by the reciprocal unit.
  static constexpr long long v_min_raw = cfg::raw_of<SpeedT>(kModelMinSpeed);
  using InvSpeedT = ac_fixed<24, 1, false, AC_RND, AC_SAT>;  // 1/V in (0, 1]
  // dfz = Fz / Fz0 - 1 = Fz (1/Fz0) - 1
  using InvFz0T = ac_fixed<18, cfg::int_bits(1.0 / kTyre.fz0), false, AC_RND, AC_SAT>;
  static constexpr long long inv_fz0_raw = cfg::raw_of<InvFz0T>(1.0 / kTyre.fz0);
  using DfzT = ac_fixed<20, 3, true, AC_RND, AC_SAT>;  // [-1, fz_max / Fz0 - 1]
  static constexpr double dfz_max = fz_max / kTyre.fz0 - 1.0;
  static_assert(cfg::pow2(DfzT::i_width - 1) > dfz_max);
  // eq. (10): Kx = Fz h(dfz), h = (pkx1 + pkx2 dfz) exp(pkx3 dfz)
  // pkx1, pkx2, pkx3: 18 significant bits each (signed), integer bits from the value.
  using Pkx1T = ac_fixed<18, cfg::int_bits(kTyre.pkx1) + 1, true, AC_RND, AC_SAT>;
  using Pkx2T = ac_fixed<18, cfg::int_bits(kTyre.pkx2) + 1, true, AC_RND, AC_SAT>;
  using Pkx3T = ac_fixed<18, cfg::int_bits(kTyre.pkx3) + 1, true, AC_RND, AC_SAT>;
  static constexpr long long pkx1_raw = cfg::raw_of<Pkx1T>(kTyre.pkx1);
  static constexpr long long pkx2_raw = cfg::raw_of<Pkx2T>(kTyre.pkx2);
  static constexpr long long pkx3_raw = cfg::raw_of<Pkx3T>(kTyre.pkx3);
  using ExpArgT = ac_fixed<20, 1, true, AC_RND, AC_SAT>;   // pkx3 dfz, in (-1, 1)
  static_assert(kTyre.pkx3 * dfz_max < 1.0 && kTyre.pkx3 > -1.0 && kTyre.pkx3 < 1.0);
  using ExpSmallT = ac_fixed<24, 2, false, AC_RND, AC_SAT>;  // exp(pkx3 dfz) in (0.36, 2.72)
  using LinT = ac_fixed<24, 6, false, AC_RND, AC_SAT>;       // pkx1 + pkx2 dfz > 0
  static_assert(kTyre.pkx1 + kTyre.pkx2 * dfz_max > 0.0 && kTyre.pkx1 + kTyre.pkx2 * -1.0 > 0.0,
                "eq. (10) must stay positive over the validated load range");
  using HT = ac_fixed<24, 7, false, AC_RND, AC_SAT>;         // Kx / Fz, about 17..44
  using InvHT = ac_fixed<24, -3, false, AC_RND, AC_SAT>;     // Fz / Kx, below 1/16
  using CkT = ac_fixed<28, 20, false, AC_RND, AC_SAT>;       // Ck [N] (Kx or the secant), below 2^20
  // Secant stiffness (golden SlipStiffness::kSecant): past the linear tyre's friction limit,
  // |kappa| h > mu (exact product), Ck = mu Fz / |kappa| = (mu Fz) (1/|kappa|) < Kx instead of Kx.
  // |kappa| in KappaMagT: KappaT's pattern unsigned, so |min KappaT| = 8 is exact.
  using KappaMagT = ac_fixed<KappaT::width, KappaT::i_width, false>;
  // 1/|kappa| by the reciprocal unit. The branch needs |kappa| h > mu >= 0, so |kappa| >= 1 LSB
  // of KappaT (2^-16) and 1/|kappa| <= 2^16: 17 integer bits; |kappa| <= 8 gives >= 1/8. 24
  // fraction bits: its rounding moves the secant by at most mu Fz 2^-25 < 2^-9 (mu Fz < 2^16
  // over the whole request types), half a CkT LSB; and its denormalisation drops as many bits
  // as InvHT's (the set-up RTL shares that step's operand shift).
  using InvKappaT = ac_fixed<17 + 24, 17, false, AC_RND, AC_SAT>;
  static_assert(cfg::pow2(InvKappaT::i_width) > cfg::pow2(KappaT::width - KappaT::i_width),
                "1/|kappa| for |kappa| = 1 LSB must fit");
  // slip limit min(kappa_max, mu Fz / Kx), kappa_max for Fz = 0 (as golden slip_limit)
  using KlimT = ac_fixed<18, cfg::int_bits(kVp.kappa_max), false, AC_RND, AC_SAT>;
  static constexpr long long kappa_max_raw = cfg::raw_of<KlimT>(kVp.kappa_max);
  // a Ts = (Ts Re^2 / J + Ts (4 / M) (kappa + 1)) Ck / V: the bracket is ACoefT, positive for
  // every kappa in the request type's range (static_assert below).
  using ATsCoefT = ac_fixed<24, -9, false, AC_RND, AC_SAT>;
  using ATsC1T = ac_fixed<24, -9, false, AC_RND, AC_SAT>;
  using ATsC2T = ac_fixed<24, -15, false, AC_RND, AC_SAT>;
  static constexpr double ats_c1 = kMpc.ts * kVp.r_e * kVp.r_e / kVp.j_wheel;
  static constexpr double ats_c2 = kMpc.ts * 4.0 / kVp.mass;  // 1 / (M V / 4) without the 1/V
  static_assert(ats_c1 < cfg::pow2(-9) && ats_c2 < cfg::pow2(-15));
  static_assert(ats_c1 + ats_c2 * (cfg::pow2(KappaT::i_width - 1) + 1.0) < cfg::pow2(-9));
  static_assert(ats_c1 - ats_c2 * (cfg::pow2(KappaT::i_width - 1) - 1.0) > 0.0,
                "a must stay positive for every representable kappa");
  static constexpr long long ats_c1_raw = cfg::raw_of<ATsC1T>(ats_c1);
  static constexpr long long ats_c2_raw = cfg::raw_of<ATsC2T>(ats_c2);
  using YT = ac_fixed<28, 11, false, AC_RND, AC_SAT>;        // y = a Ts, below 2048
  using PhiWideT = ac_fixed<26, 2, false, AC_RND, AC_SAT>;   // exp(-y) before PhiT
  static_assert(ats_c1 + ats_c2 * (cfg::pow2(KappaT::i_width - 1) + 1.0) <
                cfg::pow2(YT::i_width) / cfg::pow2(CkT::i_width));
  // Gamma = b Ts (1 - Phi) / y; for y < 2^small_y_log2 the series 1 - y/2 + y^2/6 - y^3/24
  // replaces (1 - Phi) / y (whose absolute error would grow as 1/y), error < y^4/120 < 2^-23.
  static constexpr int small_y_log2 = -4;
  using InvYT = ac_fixed<28, 5, false, AC_RND, AC_SAT>;      // 1/y for y >= 2^-4
  using GRatioT = ac_fixed<24, 1, false, AC_RND, AC_SAT>;    // (1 - Phi) / y in (0, 1]
  using BTsT = ac_fixed<18, -8, false, AC_RND, AC_SAT>;      // b Ts = Re Ts / (J V)
  using BTsCoefT = ac_fixed<18, -8, false, AC_RND, AC_SAT>;  // Re Ts / J
  static constexpr double bts_coef = kVp.r_e * kMpc.ts / kVp.j_wheel;
  static_assert(bts_coef < cfg::pow2(-8), "b Ts at V = 1 m/s must fit BTsT");
  static constexpr long long bts_coef_raw = cfg::raw_of<BTsCoefT>(bts_coef);
  // Yaw-moment gain (d/2) side_i Ck_i / kTorqueScale [kNm per unit slip]
  using HalfTrackT = ac_fixed<18, cfg::int_bits(0.5 * kVp.track / kTorqueScale), false, AC_RND, AC_SAT>;
  static constexpr long long half_track_raw = cfg::raw_of<HalfTrackT>(0.5 * kVp.track / kTorqueScale);
  using InvScaleT = ac_fixed<18, cfg::int_bits(1.0 / kTorqueScale), false, AC_RND, AC_SAT>;
  static constexpr long long inv_scale_raw = cfg::raw_of<InvScaleT>(1.0 / kTorqueScale);

  // Per-solve coefficients the cost evaluator reads (coef_width bits each).
  using PhiT = ac_fixed<kCoefWidth, 1, false, AC_RND, AC_SAT>;     // exp(-a Ts) in [0, 1]
  using GammaT = ac_fixed<kCoefWidth, -8, false, AC_RND, AC_SAT>;  // [1/Nm], <= b Ts < 2^-8
  using GainT = ac_fixed<kCoefWidth, 10, true, AC_RND, AC_SAT>;    // [kNm], |g| < 512
  static_assert(0.5 * kVp.track * fz_max * (kTyre.pkx1 + kTyre.pkx2 * dfz_max) *
                        cfg::exp_c(kTyre.pkx3 * dfz_max) / kTorqueScale <
                    cfg::pow2(GainT::i_width - 1),
                "yaw-moment gain range");
  static_assert(cfg::exp_c(kTyre.pkx3 * dfz_max) < cfg::pow2(ExpSmallT::i_width));

  // ---------------------------------------------------------------- cost evaluator
  // DECISION (response form of the prediction). The slip state and the yaw moment are linear in
  // the plan: x(k+j) = X_j + sum_{l<j} G_{j-1-l} u(k+l), X_j = Phi^j x0, G_m = Phi^m Gamma, and
  // Mz(k+j) = MzX_j + sum_{l<j} sum_i M_{j-1-l,i} u_i(k+l), M_m = g G_m, MzX_j = sum_i g_i X_{j,i}.
  // The set-up computes X, G, M and MzX once per solve (rounded once); the evaluator forms x and
  // Mz from exact 18 x 18 products, so the cost is an exact function of the plan up to the final
  // roundings of Mz_ref - Mz, the dead zone and x(k+3). The recursion x <- Phi x + Gamma u with
  // x rounded at every step made the cost a staircase in the plan (steps of 2 q e dMz with dMz
  // = g x its LSB: ~0.4 at 16 slip fraction bits, ~0.02 at 20), far coarser than the torque-rate
  // term (1e-3 per Nm^2): the PSO then picked among plans that differ by several Nm at random and
  // the commanded torques chattered (J3e of the mu = 0.3 run 58 % above the golden PSO's).
  // Slip state rounded for the dead zone of eq. (18): |x| < 16 for validated requests.
  using SlipT = ac_fixed<5 + kSlipFracBits, 5, true, AC_RND, AC_SAT>;
  using MzT = ac_fixed<28, 16, true, AC_RND, AC_SAT>;              // Mz_ref [kNm]
  // G_m = Phi^m Gamma (m = 1, 2), as Gamma.
  using GmT = GammaT;
  // M_m = g G_m [kNm per Nm]: |M| <= (d/2) Re / (1000 (Re^2 + 4 J (kappa + 1) / M)) < 2^-8.
  using MCoefT = ac_fixed<kCoefWidth, -7, true, AC_RND, AC_SAT>;
  static_assert(0.5 * kVp.track / kTorqueScale * kVp.r_e /
                        (kVp.r_e * kVp.r_e + 4.0 * kVp.j_wheel * (1.0 - cfg::pow2(KappaT::i_width - 1)) / kVp.mass) <
                    cfg::pow2(MCoefT::i_width - 1),
                "M = g Gamma must fit MCoefT for every representable kappa");
  // X_j and x(k+j) exactly: the LSB of Gamma x torque; |x| < 32 (|X| < 16, three |G u| <= 2).
  static constexpr int state_frac_bits = (GammaT::width - GammaT::i_width) + torque_frac_bits;
  using XAccT = ac_fixed<6 + state_frac_bits, 6, true, AC_RND, AC_SAT>;
  // MzX_j and Mz(k+j) exactly: the LSB of M x torque; |Mz| < 2^16 kNm.
  static constexpr int mz_frac_bits = (MCoefT::width - MCoefT::i_width) + torque_frac_bits;
  using MzAccT = ac_fixed<17 + mz_frac_bits, 17, true, AC_RND, AC_SAT>;
  // Mz_ref - Mz: LSB 2^-20 kNm (1e-3 Nm), saturating at +-512 kNm (far beyond any request the
  // plant makes; a saturated error only flattens the cost of hopeless plans).
  using ErrT = ac_fixed<30, 10, true, AC_RND, AC_SAT>;
  // x(k+3) for the terminal term: LSB 2^-24 (P_rear x^2 steps of 2 P x dx ~ 1e-4 at x ~ 0.01).
  using XTermT = ac_fixed<29, 5, true, AC_RND, AC_SAT>;
  using CostT = ac_fixed<56, 44, false, AC_TRN, AC_SAT>;           // J and its terms, LSB 2^-12
  // Weights: 18 significant bits each (unsigned), integer bits from the value.
  static constexpr double w_track = kMpc.w.q;
  static constexpr double w_energy = kMpc.w.r0 / (kTorqueScale * kTorqueScale);  // per Nm^2
  static constexpr double w_rate = kMpc.w.s0 / (kTorqueScale * kTorqueScale);    // per Nm^2
  static constexpr double w_slip = kMpc.w.w_slip / (kVp.kappa_max * kVp.kappa_max);
  static constexpr double w_term_front = kMpc.w.p_front;
  static constexpr double w_term_rear = kMpc.w.p_rear;
  using WTrackT = ac_fixed<18, cfg::int_bits(w_track), false, AC_RND, AC_SAT>;
  using WEnergyT = ac_fixed<18, cfg::int_bits(w_energy), false, AC_RND, AC_SAT>;
  using WRateT = ac_fixed<18, cfg::int_bits(w_rate), false, AC_RND, AC_SAT>;
  using WSlipT = ac_fixed<18, cfg::int_bits(w_slip), false, AC_RND, AC_SAT>;
  using WTermFT = ac_fixed<18, cfg::int_bits(w_term_front), false, AC_RND, AC_SAT>;
  using WTermRT = ac_fixed<18, cfg::int_bits(w_term_rear), false, AC_RND, AC_SAT>;
  static constexpr long long w_track_raw = cfg::raw_of<WTrackT>(w_track);
  static constexpr long long w_energy_raw = cfg::raw_of<WEnergyT>(w_energy);
  static constexpr long long w_rate_raw = cfg::raw_of<WRateT>(w_rate);
  static constexpr long long w_slip_raw = cfg::raw_of<WSlipT>(w_slip);
  static constexpr long long w_term_front_raw = cfg::raw_of<WTermFT>(w_term_front);
  static constexpr long long w_term_rear_raw = cfg::raw_of<WTermRT>(w_term_rear);
  // Sums of squares before their weight (exact: fraction bits = twice the operand's).
  using SumU2T = ac_fixed<24 + 2 * torque_frac_bits, 24, false>;   // 12 u^2 <= 12 x 512^2
  using SumDu2T = ac_fixed<26 + 2 * torque_frac_bits, 26, false>;  // 12 du^2 <= 12 x 1024^2
  using SumSlip2T = ac_fixed<14 + 2 * kSlipFracBits, 14, false>;   // 12 d^2 <= 12 x 32^2
  using SumErr2T = ac_fixed<2 * ErrT::i_width + 2 + 2 * (ErrT::width - ErrT::i_width), 2 * ErrT::i_width + 2, false>;

  // ---------------------------------------------------------------- schedule (cycle_model.hpp)
  // Latency of the pipelined move + repair + cost evaluator, stage by stage in cycle_model.hpp.
  static constexpr int eval_latency = 14;
  // Clocks between two particles entering the evaluator (its initiation interval T).
  // DECISION: T = 2 kHorizon = 6, half a horizon step of a particle per clock (rtl/swarm/
  // tva_pso_eval.sv: two move units take a step's three coordinates over two clocks, one c2t
  // and two repair units per step, the cost takes the step's wheels in two pairs FL FR | RL RR).
  // The resource budget of target.hpp (20,000 LUT6, 64 multipliers for the core) cannot hold
  // the evaluator at one step per clock (T = 3: 17,356 LUT6 and 81 multipliers for the evaluator
  // alone); two clocks per step halves the evaluator's per-step multipliers. The second wheel
  // pair of the last step comes one clock after the first, and the cost's weight products and
  // terminal squares share units over a particle's last clocks, so L is 14: a solve takes
  // setup_cycles() + (I + N + 1) P T + L + 2 cycles (cycle_model.hpp solve_cycles()): the particles
  // follow each other without a gap, the iterations too (the gbest is delayed, below).
  static constexpr int eval_interval = 2 * horizon;
  // G, the gbest delay in evaluations (golden mpc_config.hpp PsoConfig::gbest_delay): particle
  // e's result is written at slot T e + T + L - 2, and particle e' takes the gbest register at
  // the edge that ends slot T e' - 1 (rtl/swarm/tva_swarm.sv), so e' sees e when
  // T e + T + L - 2 <= T e' - 2, i.e. from e' - e >= (T + L) / T on.
  static constexpr int gbest_delay = (eval_interval + eval_latency + eval_interval - 1) / eval_interval;
  static_assert(gbest_delay == kPso.gbest_delay,
                "PsoConfig::gbest_delay (golden) must be the pipeline's ceil((T + L) / T)");
  static_assert(particles >= gbest_delay, "a particle's next move needs its own last result");
  // No memory address is read and written at one edge: a write (slot T e + T + L - 2) and a read
  // (slot T e' - 1) never share a slot.
  static_assert((eval_latency - 1) % eval_interval != 0, "reads and writes of the particle memories collide");
};

using FxConfig = FxConfigT<>;

}  // namespace tva::hls

#endif  // TVA_HLS_ALLOC_CONFIG_HPP
