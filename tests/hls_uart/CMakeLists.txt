# tests/hls_uart (label "uart"): the UART models of hls/uart against their written timing and
# behaviour (README.md). uart_scenarios.hpp is shared with tests/rtl/uart; the line is
# tb/link/uart_line.hpp (tva_tb_uart_line), the link settings come from hls/link/protocol.hpp.
foreach(_t rx tx)
  tva_add_test(test_hls_uart_${_t} SOURCES test_uart_${_t}.cpp
    LIBS tva_hls_uart tva_hls_link tva_tb_uart_line LABELS uart)
endforeach()
