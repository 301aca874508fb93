# rtl/rng: the PSO's xoshiro128++ lanes (README.md). TVA_RTL_RNG_SOURCES lists the sources in
# compile order (after the package) for the parts that instantiate tva_rng_bank.
set(TVA_RTL_RNG_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_xoshiro128pp_lane.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_rng_bank.sv
    CACHE INTERNAL "rtl/rng sources")
# Lane with its default seed (PSO lane 0), and the bank (tests/rtl/rng).
tva_rtl_unit(tva_rtl_rng_lane TOP tva_xoshiro128pp_lane
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tva_xoshiro128pp_lane.sv LABELS rng)
tva_rtl_unit(tva_rtl_rng_bank TOP tva_rng_bank SOURCES ${TVA_RTL_RNG_SOURCES} LABELS rng)
