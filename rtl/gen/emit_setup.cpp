// emit_setup.cpp - section "setup" of tva_cfg_pkg (see sv_emitter.hpp).
#include "sv_emitter.hpp"

namespace tva::rtlgen {

void emit_setup(SvEmitter& e) {
  e.section("setup");
}

}  // namespace tva::rtlgen
