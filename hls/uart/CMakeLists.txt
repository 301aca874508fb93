# hls/uart: the link UART (8N1) as cycle-accurate, synthesizable C++ models (header-only, target
# tva_hls_uart; README.md). Headers are included as "uart/..." relative to hls/. The constants
# come from hls/link/protocol.hpp, which includes hls/alloc/config.hpp and through it golden
# headers: tva_alloc provides that include root (as for tva_hls_rng).
add_library(tva_hls_uart INTERFACE)
target_include_directories(tva_hls_uart INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tva_hls_uart INTERFACE tva_hls_types tva_alloc)
target_compile_features(tva_hls_uart INTERFACE cxx_std_20)

# Baud-mismatch margin of the receiver model (a long run, not a test): README.md.
if(TVA_BUILD_TOOLS)
  add_executable(tva_uart_margin tools/tva_uart_margin.cpp)
  target_link_libraries(tva_uart_margin PRIVATE tva_hls_uart tva_warnings)
endif()
