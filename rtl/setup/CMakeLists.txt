# rtl/setup: the per-solve model set-up tva_setup (README.md). Uses the datapath primitives and
# the generated ROMs of rtl/arith (TVA_RTL_FX_SOURCES, TVA_RTL_ARITH_SOURCES, defined before this
# folder is added).
set(TVA_RTL_SETUP_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_setup_sca.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_setup.sv
  CACHE INTERNAL "set-up sources without the arith units (tva_setup.sv last)")
tva_rtl_unit(tva_rtl_setup TOP tva_setup
             SOURCES ${TVA_RTL_FX_SOURCES} ${TVA_RTL_ARITH_SOURCES} ${TVA_RTL_SETUP_SOURCES}
             LABELS setup)
