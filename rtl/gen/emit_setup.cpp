// emit_setup.cpp - section "setup" of tva_cfg_pkg (see sv_emitter.hpp): the internal types and
// constants of setup_model(), sca_allocation() and response_coefficients() (hls/alloc/pso_mpc.hpp
// SetupInternalsT) that the set-up RTL (rtl/setup/) needs beyond the config section.
#include "alloc/pso_mpc.hpp"
#include "sv_emitter.hpp"

namespace tva::rtlgen {

void emit_setup(SvEmitter& e) {
  using Si = hls::SetupInternalsT<hls::FxConfig>;
  e.section("setup");
  e.fixed_type<Si::ScaCommonT>("ScaCommon", "Tt_c / 4 (SCA warm start), exact");
  e.fixed_type<Si::ScaSumT>("ScaSum", "Tt_c / 4 +- min(|D|, room) before the box clamp, exact");
  e.fixed_type<Si::Y2T>("SerY2", "y^2 of the Gamma series (RND, WRAP)");
  e.fixed_type<Si::Y3T>("SerY3", "y^3 of the Gamma series (RND, WRAP)");
  e.fixed_type<Si::SixthT>("SerSixth", "1/6 of the Gamma series");
  e.raw("SerSixthRaw", Si::SixthT::width, Si::sixth_raw);
  e.fixed_type<Si::TwentyFourthT>("SerTwentyFourth", "1/24 of the Gamma series");
  e.raw("SerTwentyFourthRaw", Si::TwentyFourthT::width, Si::twentyfourth_raw);
  e.fixed_type<Si::MzXSumT>("MzXSum", "MzX_j before its rounding: sum of the four g_i X_{j,i}, exact");
  e.fixed_type<Si::KappaHT>("KappaH", "|kappa| h, exact (friction-limit test of the secant stiffness)");
  e.fixed_type<Si::MuFzT>("MuFz", "mu Fz, exact (numerator of the secant stiffness)");
}

}  // namespace tva::rtlgen
