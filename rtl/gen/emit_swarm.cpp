// emit_swarm.cpp - section "swarm" of tva_cfg_pkg (see sv_emitter.hpp): the internal types of the
// particle evaluator (rtl/swarm/tva_pso_eval.sv and its tva_eval_* submodules), named next to
// their use in hls/alloc/pso_mpc.hpp (init_position, coords_to_torques, repair, cost).
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include "alloc/pso_mpc.hpp"
#include "sv_emitter.hpp"

namespace tva::rtlgen {

void emit_swarm(SvEmitter& e) {
  using C = hls::FxConfig;
  // The RTL applies 1/2 and 1/4 as exact rescalings (more fraction bits, same pattern).
  if (hls::detail::kHalf.to_double() != 0.5 || hls::C2tTypesT<C>::FourthT(0.25).to_double() != 0.25)
    throw std::runtime_error("swarm: the constants 1/2 and 1/4 must be exact (raw 1)");
  e.section("swarm");
  e.comment("evaluator (rtl/swarm/tva_pso_eval.sv)");
  e.int_param("EvalWordW", 8 * static_cast<long long>(sizeof(std::uint32_t)),
              "lane word per coordinate: r1 = high RandW bits, r2 = low RandW bits");
  e.comment("evaluator input modes (in_mode_i): the particle moves, takes lo + R u, or its given x");
  e.int_param("EvalModeMove", 0, "move_particle");
  e.int_param("EvalModeInitRandom", 1, "init_position");
  e.int_param("EvalModeInitGiven", 2, "warm start: x as given (coordinates), v = 0");
  e.int_type<hls::InitTypes::RangeT>("Range", "init_position: R as an integer operand");
  e.fixed_type<std::remove_const_t<decltype(hls::detail::kHalf)>>(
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
