# Scenarios, closed loop, metrics and the programs tva_sim and tva_report.
# rtl/: the Verilated allocator top behind tva::Allocator ("mpc_rtl_core", tva_tb_rtl).
# rtl/board_transport: the Verilated board top reached through the line model ("mpc_rtl").
if(TARGET tva_rtl_top)
  add_library(tva_tb_rtl STATIC rtl/rtl_allocator.cpp rtl/board_transport.cpp rtl/link_faults.cpp)
  target_include_directories(tva_tb_rtl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tva_tb_rtl PUBLIC tva_hls_alloc tva_tb_link
    PRIVATE tva_rtl_top tva_rtl_board tva_warnings)
endif()

add_library(tva_tb STATIC
  dlc.cpp
  scenario.cpp
  closed_loop.cpp
  metrics.cpp
  json.cpp
  trace_io.cpp
  report.cpp
  link/link_client.cpp
  link/serial_transport.cpp)
target_include_directories(tva_tb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tva_tb PUBLIC tva_control tva_plant tva_alloc tva_hls_alloc tva_hls_link
  tva_tb_link PRIVATE tva_warnings)
if(TARGET tva_tb_rtl)
  target_link_libraries(tva_tb PUBLIC tva_tb_rtl)
  target_compile_definitions(tva_tb PUBLIC TVA_HAVE_RTL=1)
endif()

# Programs land in <build>/tb/ (scripts/run.sh calls build/tb/tva_report).
if(TVA_BUILD_TOOLS)
add_executable(tva_sim apps/tva_sim.cpp apps/cli.cpp)
target_link_libraries(tva_sim PRIVATE tva_tb tva_warnings)
if(TARGET tva_tb_rtl)
  # The Verilated board served on a pseudo-terminal (tb/link/pty_serve.hpp).
  add_executable(tva_pty_serve apps/tva_pty_serve.cpp)
  target_link_libraries(tva_pty_serve PRIVATE tva_tb_rtl tva_tb_link tva_warnings)
endif()
add_executable(tva_report apps/tva_report.cpp apps/cli.cpp)
target_link_libraries(tva_report PRIVATE tva_tb tva_warnings)
target_compile_definitions(tva_report PRIVATE
  TVA_DEFAULT_REPORT_DIR="${PROJECT_BINARY_DIR}/report")
endif()

# link/: the virtual RS232 line, the pty bridge and the serial port (tva_tb_link).
add_subdirectory(link)

# bench/: the benchmarks and measurement programs (tva_bench_alloc, tva_wordlength_sweep,
# tva_uart_margin, ...), built with the other programs.
if(TVA_BUILD_TOOLS)
  add_subdirectory(bench)
endif()
