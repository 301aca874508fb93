// emit_swarm.cpp - section "swarm" of tva_cfg_pkg (see sv_emitter.hpp).
#include "sv_emitter.hpp"

namespace tva::rtlgen {

void emit_swarm(SvEmitter& e) {
  e.section("swarm");
}

}  // namespace tva::rtlgen
