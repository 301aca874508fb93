# tests/rtl/top (labels "rtl", "top"): the allocator top against the C simulation.
if(TARGET tva_tb_rtl)
  tva_add_test(test_rtl_top SOURCES test_top.cpp LIBS tva_tb_rtl tva_tb LABELS rtl top)
  target_include_directories(test_rtl_top PRIVATE ${PROJECT_SOURCE_DIR}/tests/alloc)  # request generators
endif()
