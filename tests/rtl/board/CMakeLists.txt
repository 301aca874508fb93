# tests/rtl/board: the Verilated board top over the virtual RS232 line (README.md).
tva_add_test(test_rtl_board SOURCES test_board.cpp
  LIBS tva_tb tva_tb_rtl tva_rtl_board tva_hls_link LABELS rtl board link)
