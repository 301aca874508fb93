# rtl/arith: pipelined fixed-point units of the set-up (README.md). The units are parameterised
# (input and output formats), so their Verilator tops are the wrappers in tests/rtl/arith/.
# TVA_RTL_ARITH_SOURCES lists the sources in compile order (after the package), including the
# generated ROMs, for the parts that instantiate the units.
# TVA_RTL_FX_SOURCES: the datapath primitives every part shares (conversion into a fixed-point
# type, delay line); listed before the parts' own sources.
set(TVA_RTL_FX_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_fx_quant.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_delay.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_fx_square.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_mul_limbs.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_fx_mul.sv
    CACHE INTERNAL "shared fixed-point datapath primitives")
set(TVA_RTL_ARITH_SOURCES
    ${TVA_RTL_GEN_DIR}/tva_fx_exp2_rom.sv
    ${TVA_RTL_GEN_DIR}/tva_fx_recip_seed_rom.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_fx_recip_core.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_fx_recip_denorm.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_fx_recip.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_fx_exp2_frac.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_fx_exp_neg.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_fx_exp_small.sv
    CACHE INTERNAL "rtl/arith sources")
