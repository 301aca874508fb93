# hls/alloc: the fixed-point PSO-MPC allocator (synthesizable C++: config.hpp, fx_math.hpp,
# pso_mpc.hpp, cycle_model.hpp) and its C-simulation adapter (csim_allocator, "mpc_csim").
# Headers are included as "alloc/..." relative to hls/ (hls/alloc/config.hpp -> "alloc/config.hpp";
# the golden headers keep their own "alloc/..." names under golden/, no file name is shared).
add_library(tva_hls_alloc STATIC pso_mpc.cpp csim_allocator.cpp csim_quality.cpp)
target_include_directories(tva_hls_alloc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tva_hls_alloc PUBLIC tva_hls_types tva_hls_rng tva_alloc PRIVATE tva_warnings)

# The word-length sweep of FxConfigT: tb/bench/tva_wordlength_sweep.cpp (tb/bench/README.md).
