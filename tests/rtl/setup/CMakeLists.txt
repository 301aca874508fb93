# tests/rtl/setup (labels "rtl", "setup"): tva_setup against setup_model() of
# hls/alloc/pso_mpc.hpp, bit for bit, and its latency against hls/alloc/cycle_model.hpp.
tva_add_test(test_rtl_setup SOURCES test_setup.cpp LIBS tva_rtl_setup tva_hls_alloc LABELS rtl setup)
target_include_directories(test_rtl_setup PRIVATE ${CMAKE_SOURCE_DIR}/tb/rtl)
