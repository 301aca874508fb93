// emit_setup.cpp - section "setup" of tva_cfg_pkg (see sv_emitter.hpp): the internal types and
// constants of setup_model(), sca_allocation() and response_coefficients() (hls/alloc/pso_mpc.hpp
// SetupInternalsT) that the set-up RTL (rtl/setup/) needs beyond the config section, and the
// indices of the set-up's engine steps (hls/alloc/cycle_model.hpp kSetupPrologueSteps,
// kSetupWheelBodySteps): step "v_normalise" of the prologue is SetupPVNormalise, step "es_t2" of
// the wheel body SetupWEsT2.
#include <cctype>
#include <string>
#include <string_view>

#include "alloc/cycle_model.hpp"
#include "alloc/pso_mpc.hpp"
#include "sv_emitter.hpp"

namespace tva::rtlgen {

namespace {

// "dfz_k_normalise" -> "DfzKNormalise" (UpperCamelCase, the RTL's parameter style).
std::string upper_camel(std::string_view snake) {
  std::string out;
  bool up = true;
  for (const char c : snake) {
    if (c == '_') {
      up = true;
      continue;
    }
    out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    up = false;
  }
  return out;
}

template <class Table>
void step_indices(SvEmitter& e, const std::string& prefix, const Table& steps) {
  int k = 0;
  for (const auto& s : steps) e.int_param(prefix + upper_camel(s.name), k++, std::string(s.what));
}

}  // namespace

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

  e.comment("engine steps (hls/alloc/cycle_model.hpp): prologue step p written at edge 2 + p");
  step_indices(e, "SetupP", hls::kSetupPrologueSteps);
  e.comment("engine steps of a wheel's body, then the response form from SetupWheelBodySteps on");
  step_indices(e, "SetupW", hls::kSetupWheelBodySteps);
  e.int_param("SetupWheelBodySteps", static_cast<long long>(hls::kSetupWheelBodySteps.size()),
              "the response form's first step (Gamma = G_0)");
}

}  // namespace tva::rtlgen
