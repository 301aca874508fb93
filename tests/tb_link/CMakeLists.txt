# tb_link tests (label link): the line model, the software board, the pty bridge with real serial
# clients (pyserial under /usr/bin/python3, socat, SerialPort), tva_pty_echo, the serial port.
tva_add_test(tb_link_line
  SOURCES test_line_model.cpp test_soft_board.cpp
  LIBS tva_tb_link
  LABELS link)
target_include_directories(tb_link_line PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

tva_add_test(tb_link_pty
  SOURCES test_pty_bridge.cpp test_serial_port.cpp
  LIBS tva_tb_link Threads::Threads
  LABELS link)
target_compile_definitions(tb_link_pty PRIVATE TVA_PTY_ECHO_EXE="$<TARGET_FILE:tva_pty_echo>")
add_dependencies(tb_link_pty tva_pty_echo)
