# tb/link: the host side of the serial link - the virtual RS232 line (line_model), the line of
# real-valued bit times for the UART benches (uart_line.hpp, header-only target
# tva_tb_uart_line), the software
# board (soft_board), the pty bridge that serves a simulated board as a serial device
# (pty_bridge, pty_serve) and the host's termios serial port (serial_port). Library
# tva_tb_link (include root tb/link), program tva_pty_echo (<build>/tb/link/).
add_library(tva_tb_link STATIC
  line_model.cpp
  soft_board.cpp
  pty_bridge.cpp
  pty_serve.cpp
  serial_port.cpp)
target_include_directories(tva_tb_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# tva_hls_alloc brings the include root hls/ for link/protocol.hpp (and the config it includes).
target_link_libraries(tva_tb_link PUBLIC tva_hls_alloc util PRIVATE tva_warnings)

add_library(tva_tb_uart_line INTERFACE)
target_include_directories(tva_tb_uart_line INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tva_tb_uart_line INTERFACE tva_hls_uart)

add_executable(tva_pty_echo tva_pty_echo.cpp)
target_link_libraries(tva_pty_echo PRIVATE tva_tb_link tva_warnings)
