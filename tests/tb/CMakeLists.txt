tva_add_test(test_tb_units
  SOURCES test_dlc.cpp test_metrics.cpp test_json.cpp
  LIBS tva_tb
  LABELS closed_loop)
tva_add_test(test_closed_loop
  SOURCES test_closed_loop.cpp
  LIBS tva_tb
  LABELS closed_loop)
# The Verilated board on a pty, driven by pyserial and by tva_sim (pty/pty_board_test.sh).
if(TARGET tva_pty_serve)
  add_test(NAME pty_board_serial_clients
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pty/pty_board_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(pty_board_serial_clients PROPERTIES LABELS "rtl;board;link" TIMEOUT 120)
endif()
# tva_wordlength_sweep one configuration per process (--slip-frac --coef-width --json) on 150
# requests recorded with tva_sim, and tb/bench/merge_sweep_runs.py on the runs (sweep_merge_test.py).
if(TARGET tva_wordlength_sweep AND TARGET tva_sim AND TVA_PYTHON3)
  add_test(NAME tb_wordlength_sweep_merge
    COMMAND ${TVA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_merge_test.py
            --build ${PROJECT_BINARY_DIR} --src ${PROJECT_SOURCE_DIR})
  set_tests_properties(tb_wordlength_sweep_merge PROPERTIES LABELS sweep TIMEOUT 120)
endif()
