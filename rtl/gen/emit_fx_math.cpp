// emit_fx_math.cpp - section "fx_math" of tva_cfg_pkg (see sv_emitter.hpp).
#include "sv_emitter.hpp"

namespace tva::rtlgen {

void emit_fx_math(SvEmitter& e) {
  e.section("fx_math");
}

}  // namespace tva::rtlgen
