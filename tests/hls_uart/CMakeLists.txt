# tests/hls_uart (label "uart"): the UART models of hls/uart against their written timing and
# behaviour (README.md). uart_line.hpp and uart_scenarios.hpp are shared with tests/rtl/uart.
tva_add_test(test_hls_uart_rx SOURCES test_uart_rx.cpp LIBS tva_hls_uart LABELS uart)
tva_add_test(test_hls_uart_tx SOURCES test_uart_tx.cpp LIBS tva_hls_uart LABELS uart)
