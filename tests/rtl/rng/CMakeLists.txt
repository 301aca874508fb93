# tests/rtl/rng: the xoshiro128++ lane and bank RTL cycle by cycle against hls/rng and golden.
foreach(_t lane bank)
  tva_add_test(test_rtl_rng_${_t} SOURCES test_rng_${_t}.cpp
    LIBS tva_rtl_rng_${_t} tva_hls_alloc LABELS rtl rng)
  target_include_directories(test_rtl_rng_${_t} PRIVATE ${CMAKE_SOURCE_DIR}/tb/rtl)
endforeach()
