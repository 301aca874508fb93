# rtl/swarm: the pipelined particle evaluator (move, repair, cost) and the PSO control with the
# particle memories (README.md). One tva_rtl_unit per unit top (see rtl/CMakeLists.txt).

# ---- evaluator: one particle per clock, EvalLatency - 1 register stages
set(TVA_RTL_EVAL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_pso_eval.sv
  CACHE INTERNAL "evaluator sources (submodules first, tva_pso_eval.sv last)")
tva_rtl_unit(tva_rtl_eval TOP tva_pso_eval SOURCES ${TVA_RTL_EVAL_SOURCES} LABELS swarm)
