# Allocator benchmarks: solve time per call (Google Benchmark) and PSO quality vs the optimum.
# Targets only, not ctest tests (timings are printed, never asserted).
add_executable(tva_bench_alloc bench_alloc.cpp)
target_link_libraries(tva_bench_alloc PRIVATE tva_alloc tva_hls_alloc benchmark::benchmark tva_warnings)

add_executable(tva_alloc_quality tva_alloc_quality.cpp)
target_link_libraries(tva_alloc_quality PRIVATE tva_alloc tva_warnings)

# The word-length sweep of the fixed-point allocator against the golden PSO (sweep.csv, sweep.md;
# plot_sweep.py draws sweep.png, merge_sweep_runs.py merges runs of one configuration each). A
# full run takes minutes; tests/tb runs one configuration on a few requests and the merge.
add_executable(tva_wordlength_sweep tva_wordlength_sweep.cpp ../apps/cli.cpp)
target_link_libraries(tva_wordlength_sweep PRIVATE tva_hls_alloc tva_tb tva_warnings)

# Baud-mismatch margin of the UART receiver model (a long run, not a test): hls/uart/README.md.
add_executable(tva_uart_margin tva_uart_margin.cpp)
target_link_libraries(tva_uart_margin PRIVATE tva_hls_uart tva_hls_link tva_tb_uart_line tva_warnings)

# RTL cycles per solve against the model and the paper, Verilator speed (when the RTL is built).
if(TARGET tva_tb_rtl)
  add_executable(tva_bench_rtl tva_bench_rtl.cpp ../apps/cli.cpp)
  target_include_directories(tva_bench_rtl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(tva_bench_rtl PRIVATE tva_tb tva_tb_rtl tva_warnings)
  # The fault campaign on the board top over the line model (tb/rtl/link_faults.hpp).
  add_executable(tva_link_faults tva_link_faults.cpp ../apps/cli.cpp)
  target_include_directories(tva_link_faults PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(tva_link_faults PRIVATE tva_tb tva_tb_rtl tva_warnings)
endif()
