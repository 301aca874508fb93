# rtl/arith: fixed-point datapath primitives (README.md). The units are parameterised, so the
# Verilator top of their bench is a wrapper in tests/rtl/arith/.
# TVA_RTL_FX_SOURCES: the datapath primitives every part shares (conversion into a fixed-point
# type, delay line, exact products); listed before the parts' own sources.
# TVA_RTL_ARITH_SOURCES: the generated ROMs of the set-up's reciprocal and 2^f (tva_fx_recip_seed_rom,
# tva_fx_exp2_rom), in compile order after the package.
set(TVA_RTL_FX_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_fx_quant.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_delay.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_fx_square.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/tva_mul_limbs.sv
    CACHE INTERNAL "shared fixed-point datapath primitives")
set(TVA_RTL_ARITH_SOURCES
    ${TVA_RTL_GEN_DIR}/tva_fx_exp2_rom.sv
    ${TVA_RTL_GEN_DIR}/tva_fx_recip_seed_rom.sv
    CACHE INTERNAL "rtl/arith sources")
