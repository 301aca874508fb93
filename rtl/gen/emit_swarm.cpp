// emit_swarm.cpp - section "swarm" of tva_cfg_pkg (see sv_emitter.hpp): the internal types of the
// particle evaluator (rtl/swarm/tva_pso_eval.sv and its tva_eval_* submodules), named next to
// their use in hls/alloc/pso_mpc.hpp (init_position, coords_to_torques, repair, cost), and the
// compile-time bounds that let tva_eval_cost.sv sum x and Mz exactly (below).
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include "alloc/pso_mpc.hpp"
#include "sv_emitter.hpp"

namespace tva::rtlgen {

namespace {

// tva_eval_cost.sv forms x(k+j) and Mz(k+j) as exact sums, where cost() saturates at every
// `x += G u` (XAccT) and `mz += M u` (MzAccT). Both give the same cost for every model and plan
// in the types' ranges if, once an addition has saturated, the remaining products cannot bring
// x -+ klim back inside SlipT's or XTermT's range, nor Mz_ref - Mz inside ErrT's: then the
// AC_SAT of those conversions gives the same value for the C++ x, Mz and the exact ones (beyond
// that point both lie on the same side, at least this far out). Bounds from the types alone
// (any raw pattern): |G u| <= 2^(GammaI + TorqueI - 1) (Gamma unsigned), |M u| <= 2^(MCoefI - 1 +
// TorqueI - 1), klim < 2^KlimI, |Mz_ref| <= 2^(MzI - 1).
using C = hls::FxConfig;
constexpr double kGuMax = hls::cfg::pow2(C::GammaT::i_width + C::TorqueT::i_width - 1);
constexpr double kMuMax = hls::cfg::pow2(C::MCoefT::i_width - 1 + C::TorqueT::i_width - 1);
// |x| after a saturation and the remaining H - 1 additions of a step at most, minus klim.
constexpr double kXAfterSat = hls::cfg::pow2(C::XAccT::i_width - 1) -
                              hls::cfg::pow2(-(C::XAccT::width - C::XAccT::i_width)) -
                              (C::horizon - 1) * kGuMax - hls::cfg::pow2(C::KlimT::i_width);
static_assert(C::GmT::width == C::GammaT::width && C::GmT::i_width == C::GammaT::i_width && !C::GammaT::sign &&
              !C::KlimT::sign && C::TorqueT::sign && C::MCoefT::sign);
static_assert(kXAfterSat >= hls::cfg::pow2(C::SlipT::i_width - 1) &&
                  kXAfterSat >= hls::cfg::pow2(C::XTermT::i_width - 1),
              "tva_eval_cost.sv: a saturated x must stay beyond SlipT and XTermT (exact sums)");
// |Mz| after a saturation and the remaining H Wheels - 1 additions at most, minus |Mz_ref|.
constexpr double kErrAfterSat = hls::cfg::pow2(C::MzAccT::i_width - 1) -
                                hls::cfg::pow2(-(C::MzAccT::width - C::MzAccT::i_width)) -
                                (C::horizon * C::wheels - 1) * kMuMax - hls::cfg::pow2(C::MzT::i_width - 1);
static_assert(kErrAfterSat >= hls::cfg::pow2(C::ErrT::i_width - 1),
              "tva_eval_cost.sv: a saturated Mz must leave Mz_ref - Mz beyond ErrT (exact sums)");

}  // namespace

void emit_swarm(SvEmitter& e) {
  // The RTL applies 1/2 and 1/4 as exact rescalings (more fraction bits, same pattern).
  if (hls::detail::half().to_double() != 0.5 || hls::C2tTypesT<C>::FourthT(0.25).to_double() != 0.25)
    throw std::runtime_error("swarm: the constants 1/2 and 1/4 must be exact (raw 1)");
  e.section("swarm");
  e.comment("evaluator (rtl/swarm/tva_pso_eval.sv)");
  e.int_param("EvalWordW", 8 * static_cast<long long>(sizeof(std::uint32_t)),
              "lane word per coordinate: r1 = high RandW bits, r2 = low RandW bits");
  e.comment("evaluator input modes (in_mode_i): the particle moves, takes lo + R u, its given x,");
  e.comment("or the global best plus the offsets given as its velocity");
  e.int_param("EvalModeMove", 0, "move_particle");
  e.int_param("EvalModeInitRandom", 1, "init_position");
  e.int_param("EvalModeInitGiven", 2, "warm start: x as given (coordinates), v = 0");
  e.int_param("EvalModePattern", 3, "offset_position: x = clamp(xg + v), v as given");
  e.comment("pattern search (golden/alloc/pso.hpp, torque_space.hpp): the move of candidate");
  e.comment("(step j, pair k, sign s) puts (s1, s2) delta on coordinates 3 j + (d1, d2) of pair k");
  e.int_param("PatternMovesPerStep", kPatternMovesPerStep);
  e.int_param("PatternPairsN", 3, "coordinate pairs (d1, d2) per step");
  e.int_param("PatternSignsN", 4, "sign pairs (s1, s2)");
  {
    long long pairs = 0, negs = 0;
    for (int k = 0; k < 3; ++k)
      for (int q = 0; q < 2; ++q) pairs |= static_cast<long long>(kPatternPairs[k][q]) << (2 * (2 * k + q));
    for (int k = 0; k < 4; ++k)
      for (int q = 0; q < 2; ++q) negs |= static_cast<long long>(kPatternSigns[k][q] < 0) << (2 * k + q);
    e.raw("PatternPairs", 12, pairs, "d of pair k, end q at bits [2 (2 k + q) +: 2]");
    e.raw("PatternNeg", 8, negs, "bit 2 k + q: sign q of sign pair k is -1");
  }
  e.int_type<hls::InitTypes::RangeT>("Range", "init_position: R as an integer operand");
  e.fixed_type<decltype(hls::detail::half())>(
      "Half", "the constant 1/2 of the Hadamard basis (raw 1): x 1/2 adds HalfF fraction bits");
  e.fixed_type<hls::C2tTypesT<C>::FourthT>(
      "Fourth", "the constant 1/4 of coords_to_torques (raw 1): x 1/4 adds FourthF fraction bits");
  e.fixed_type<hls::C2tTypesT<C>::QuarterT>("Quarter", "Tt_c / 4");
  e.fixed_type<hls::C2tTypesT<C>::RawT>("C2tRaw", "FL FR RL RR before the box clamp");
  e.fixed_type<hls::RepairTypesT<C>::RT>("RepR", "repair: residual r and the first wheel's share");
  e.fixed_type<hls::RepairTypesT<C>::DeltaT>("RepDelta", "repair: delta = r (1/n), toward zero");
  e.fixed_type<hls::RepairTypesT<C>::StepT>("RepStep", "repair: t + share before the clamp");
  e.int_type<hls::RepairTypesT<C>::CountT>("RepCount", "repair: n - 1");
}

}  // namespace tva::rtlgen
