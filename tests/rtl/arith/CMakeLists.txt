# tests/rtl/arith: the exact squares and limb products of the evaluator (combinational;
# test_tb_fx_limbs.cpp compares them with 128-bit integer products). The wrapper top tb_fx_limbs.sv
# gives a verilated library, the ctests rtl_lint_tb_fx_limbs / rtl_yosys_tb_fx_limbs and the bench.
tva_rtl_unit(tva_rtl_tb_fx_limbs TOP tb_fx_limbs
  SOURCES ${TVA_RTL_FX_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/tb_fx_limbs.sv LABELS arith)
tva_add_test(test_rtl_tb_fx_limbs SOURCES test_tb_fx_limbs.cpp
  LIBS tva_rtl_tb_fx_limbs tva_hls_alloc LABELS rtl arith)
target_include_directories(test_rtl_tb_fx_limbs PRIVATE ${CMAKE_SOURCE_DIR}/tb/rtl)
