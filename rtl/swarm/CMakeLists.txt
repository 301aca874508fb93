# rtl/swarm: the pipelined particle evaluator (move, repair, cost) and the PSO control with the
# particle memories (README.md). One tva_rtl_unit per unit top (see rtl/CMakeLists.txt).

# ---- evaluator: one horizon step of a particle per clock, EvalLatency - 1 register stages
set(TVA_RTL_EVAL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_eval_move.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_eval_c2t.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_eval_repair_pass.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_eval_t2c.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_eval_cost.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_pso_eval.sv
  CACHE INTERNAL "evaluator sources (submodules first, tva_pso_eval.sv last)")
tva_rtl_unit(tva_rtl_eval TOP tva_pso_eval SOURCES ${TVA_RTL_FX_SOURCES} ${TVA_RTL_EVAL_SOURCES}
             LABELS swarm)

# ---- swarm: PSO control, particle memories, personal / global bests around the evaluator
set(TVA_RTL_SWARM_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_ram_1w1r.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_swarm.sv
  CACHE INTERNAL "swarm sources after the evaluator's (tva_swarm.sv last)")
tva_rtl_unit(tva_rtl_swarm TOP tva_swarm
             SOURCES ${TVA_RTL_FX_SOURCES} ${TVA_RTL_EVAL_SOURCES} ${TVA_RTL_SWARM_SOURCES}
             LABELS swarm)
