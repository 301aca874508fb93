# rtl/: the allocator in SystemVerilog. Parts (one folder each, see README.md):
#   gen/    - tva_gen_rtl_cfg: writes the package tva_cfg_pkg and the ROMs from hls/alloc/config.hpp
#   rng/    - xoshiro128++ lanes
#   arith/  - fixed-point units (reciprocal, exp)
#   setup/  - per-solve model set-up
#   swarm/  - pipelined evaluator, particle memories, PSO control
#   top/    - tva_pso_mpc: request -> set-up -> swarm -> response
find_package(verilator 5.0 REQUIRED)
find_program(TVA_VERILATOR_EXE verilator REQUIRED)
find_program(TVA_YOSYS_EXE yosys)

set(TVA_RTL_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "rtl sources")
set(TVA_RTL_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated CACHE INTERNAL "generated rtl")
set(TVA_RTL_PKG ${TVA_RTL_GEN_DIR}/tva_cfg_pkg.sv CACHE INTERNAL "generated package")

# ---- generated package and ROMs
# verilate() runs Verilator at configure time, so the generated files must exist then: the
# generator is compiled and run once during configure, and again at build time whenever it (that
# is, the C++ configuration) changes. It writes only files whose text changed.
set(_gen_sources gen/main.cpp gen/emit_config.cpp gen/emit_fx_math.cpp gen/emit_setup.cpp
    gen/emit_swarm.cpp)
set(_gen_includes ${CMAKE_SOURCE_DIR}/hls ${CMAKE_SOURCE_DIR}/golden)
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(APPEND _gen_includes ${_eigen_inc})
list(TRANSFORM _gen_includes PREPEND "-I" OUTPUT_VARIABLE _gen_iflags)
list(TRANSFORM _gen_sources PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/" OUTPUT_VARIABLE _gen_paths)
set(_gen_cfg_exe ${CMAKE_CURRENT_BINARY_DIR}/tva_gen_rtl_cfg_configure)
execute_process(
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -O1 ${_gen_iflags} ${_gen_paths} -o ${_gen_cfg_exe}
  RESULT_VARIABLE _rc ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "rtl: compiling the configuration generator failed:\n${_err}")
endif()
execute_process(COMMAND ${_gen_cfg_exe} ${TVA_RTL_GEN_DIR} RESULT_VARIABLE _rc ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "rtl: the configuration generator failed:\n${_err}")
endif()
# Re-configure when a header the generator reads changes (its sources, hls/, golden/).
file(GLOB_RECURSE _gen_deps CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen/*
     ${CMAKE_SOURCE_DIR}/hls/*.hpp ${CMAKE_SOURCE_DIR}/golden/alloc/*.hpp
     ${CMAKE_SOURCE_DIR}/golden/model/*.hpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_gen_deps})

add_executable(tva_gen_rtl_cfg ${_gen_sources})
target_link_libraries(tva_gen_rtl_cfg PRIVATE tva_hls_alloc tva_warnings)
add_custom_command(
  OUTPUT ${TVA_RTL_GEN_DIR}/generated.stamp
  COMMAND tva_gen_rtl_cfg ${TVA_RTL_GEN_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${TVA_RTL_GEN_DIR}/generated.stamp
  DEPENDS tva_gen_rtl_cfg
  COMMENT "Generating tva_cfg_pkg.sv and ROMs from the C++ configuration")
add_custom_target(tva_rtl_generated DEPENDS ${TVA_RTL_GEN_DIR}/generated.stamp)

# ---- helpers for the parts
# tva_rtl_unit(<lib> TOP <module> SOURCES <sv files...> [LABELS <labels...>])
#   A Verilated static library (PREFIX V<module>, FST tracing compiled in, opened at run time
#   only) of the package + SOURCES, and two ctest entries on the same source set:
#   rtl_lint_<module> (verilator --lint-only -Wall, must be clean) and rtl_yosys_<module>
#   (Yosys 0.23 reads and elaborates it: the subset Yosys and Quartus accept).
#   Inside verilate() warnings are not fatal (configure stays usable); lint fails the suite.
function(tva_rtl_unit lib)
  cmake_parse_arguments(U "" "TOP" "SOURCES;LABELS" ${ARGN})
  set(_srcs ${TVA_RTL_PKG} ${U_SOURCES})
  add_library(${lib} STATIC)
  verilate(${lib}
    SOURCES ${_srcs}
    TOP_MODULE ${U_TOP}
    PREFIX V${U_TOP}
    TRACE_FST
    VERILATOR_ARGS -Wall -Wno-fatal -O3 --x-assign fast --x-initial fast -I${TVA_RTL_GEN_DIR})
  add_dependencies(${lib} tva_rtl_generated)
  # The Verilator runtime headers do not compile under the project's -Wextra -Werror: consumers
  # see the model's include folders as SYSTEM.
  get_target_property(_inc ${lib} INTERFACE_INCLUDE_DIRECTORIES)
  set_target_properties(${lib} PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_inc}")
  # Consumers see the trace switches the model was built with.
  target_compile_definitions(${lib} INTERFACE VM_TRACE=1 VM_TRACE_FST=1)
  set(_labels rtl ${U_LABELS})
  add_test(NAME rtl_lint_${U_TOP}
    COMMAND ${TVA_VERILATOR_EXE} --lint-only -Wall -I${TVA_RTL_GEN_DIR} ${_srcs} --top-module ${U_TOP})
  set_tests_properties(rtl_lint_${U_TOP} PROPERTIES LABELS "${_labels}")
  if(TVA_YOSYS_EXE)
    list(JOIN _srcs " " _src_list)
    add_test(NAME rtl_yosys_${U_TOP}
      COMMAND ${TVA_YOSYS_EXE} -q -p "read_verilog -sv -I${TVA_RTL_GEN_DIR} ${_src_list}; hierarchy -check -top ${U_TOP}; proc")
    set_tests_properties(rtl_yosys_${U_TOP} PROPERTIES LABELS "${_labels}")
  endif()
endfunction()

# ---- parts (each folder's CMakeLists.txt calls tva_rtl_unit for its unit tops and exports its
# source list as TVA_RTL_<PART>_SOURCES, CACHE INTERNAL, submodules first)
foreach(_part rng arith setup swarm top)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_part}/CMakeLists.txt)
    add_subdirectory(${_part})
  endif()
endforeach()
