# rtl/top: tva_pso_mpc, the allocator top (request -> set-up -> swarm -> response). Its sources
# are the parts' source lists (each part's CMakeLists.txt exports TVA_RTL_<PART>_SOURCES).
foreach(_part RNG FX ARITH SETUP EVAL SWARM)
  if(NOT TVA_RTL_${_part}_SOURCES)
    message(STATUS "rtl/top: TVA_RTL_${_part}_SOURCES is not defined yet; the top is not built")
    return()
  endif()
endforeach()
set(TVA_RTL_TOP_SOURCES
  ${TVA_RTL_RNG_SOURCES}
  ${TVA_RTL_FX_SOURCES}
  ${TVA_RTL_ARITH_SOURCES}
  ${TVA_RTL_SETUP_SOURCES}
  ${TVA_RTL_EVAL_SOURCES}
  ${TVA_RTL_SWARM_SOURCES}
  ${CMAKE_CURRENT_SOURCE_DIR}/tva_pso_mpc.sv
  CACHE INTERNAL "allocator top sources")
tva_rtl_unit(tva_rtl_top TOP tva_pso_mpc SOURCES ${TVA_RTL_TOP_SOURCES} LABELS top TRACE)
