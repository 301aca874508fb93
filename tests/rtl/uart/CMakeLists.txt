# tests/rtl/uart (labels "rtl", "uart"): tva_uart_rx / tva_uart_tx against hls/uart at every
# output after every edge, plus the functional scenarios of tests/hls_uart on the RTL (README.md).
foreach(_t rx tx)
  tva_add_test(test_rtl_uart_${_t} SOURCES test_rtl_uart_${_t}.cpp
    LIBS tva_rtl_uart_rx tva_rtl_uart_tx tva_hls_uart tva_hls_link tva_tb_uart_line LABELS rtl)
  target_include_directories(test_rtl_uart_${_t} PRIVATE ${CMAKE_SOURCE_DIR}/tb/rtl
                             ${CMAKE_SOURCE_DIR}/tests/hls_uart)
endforeach()
# gtest_discover_tests passes only the first element of a label list through to the discovered
# tests; the directory property adds both labels to every test of this folder.
set_property(DIRECTORY PROPERTY LABELS rtl uart)
