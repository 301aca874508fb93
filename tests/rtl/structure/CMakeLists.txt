# tests/rtl/structure (labels rtl, structure): every module under rtl/ is part of the design,
# reached by instances from the FPGA top (board_top of tva_target.json, named once in
# rtl/gen/emit_target.cpp), and the check's self-test on temporary fixture folders.
if(NOT TVA_PYTHON3)
  message(STATUS "tests/rtl/structure: python3 not found; the hierarchy check is skipped")
  return()
endif()
add_test(NAME rtl_hierarchy
  COMMAND ${TVA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_rtl_hierarchy.py
          --rtl ${TVA_RTL_DIR} --target ${TVA_RTL_GEN_DIR}/tva_target.json)
add_test(NAME rtl_hierarchy_selftest
  COMMAND ${TVA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_rtl_hierarchy.py)
set_tests_properties(rtl_hierarchy rtl_hierarchy_selftest PROPERTIES LABELS "rtl;structure" TIMEOUT 60)
