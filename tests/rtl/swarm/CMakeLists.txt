# tests/rtl/swarm (labels "rtl", "swarm"): the evaluator and the swarm against hls/alloc/pso_mpc.hpp,
# bit for bit and cycle by cycle.

# ---- evaluator (rtl/swarm/tva_pso_eval.sv)
tva_add_test(test_rtl_eval SOURCES test_eval.cpp LIBS tva_rtl_eval tva_hls_alloc LABELS rtl swarm)
target_include_directories(test_rtl_eval PRIVATE ${CMAKE_SOURCE_DIR}/tb/rtl)

# ---- swarm (rtl/swarm/tva_swarm.sv) against PsoMpcT::swarm()
tva_add_test(test_rtl_swarm SOURCES test_swarm.cpp LIBS tva_rtl_swarm tva_hls_alloc LABELS rtl swarm)
target_include_directories(test_rtl_swarm PRIVATE ${CMAKE_SOURCE_DIR}/tb/rtl)
