# hls/uart: the link UART (8N1) as cycle-accurate, synthesizable C++ models (header-only, target
# tva_hls_uart; README.md). Headers are included as "uart/..." relative to hls/. The UART depends
# on hls/types only; its own numbers are in uart_format.hpp.
add_library(tva_hls_uart INTERFACE)
target_include_directories(tva_hls_uart INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tva_hls_uart INTERFACE tva_hls_types)
target_compile_features(tva_hls_uart INTERFACE cxx_std_20)
