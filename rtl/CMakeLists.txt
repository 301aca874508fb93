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
    gen/emit_swarm.cpp gen/emit_link.cpp gen/emit_target.cpp)
set(_gen_includes ${CMAKE_SOURCE_DIR}/hls ${CMAKE_SOURCE_DIR}/golden)
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(APPEND _gen_includes ${_eigen_inc})
list(TRANSFORM _gen_includes PREPEND "-I" OUTPUT_VARIABLE _gen_iflags)
list(TRANSFORM _gen_sources PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/" OUTPUT_VARIABLE _gen_paths)
set(_gen_flags -std=c++20 -O1 ${_gen_iflags})
set(_gen_cfg_exe ${CMAKE_CURRENT_BINARY_DIR}/tva_gen_rtl_cfg_configure)
execute_process(
  COMMAND ${CMAKE_CXX_COMPILER} ${_gen_flags} ${_gen_paths} -o ${_gen_cfg_exe}
  RESULT_VARIABLE _rc ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "rtl: compiling the configuration generator failed:\n${_err}")
endif()
execute_process(COMMAND ${_gen_cfg_exe} ${TVA_RTL_GEN_DIR} RESULT_VARIABLE _rc ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "rtl: the configuration generator failed:\n${_err}")
endif()
# The generator's compile command as JSON, for the synthesis of word-length variants
# (scripts/synth/synth_variant.py compiles its own generator with -DTVA_FX_SLIP_FRAC_BITS=..).
list(JOIN _gen_flags "\", \"" _gen_flags_json)
list(JOIN _gen_paths "\", \"" _gen_paths_json)
file(WRITE ${TVA_RTL_GEN_DIR}/tva_gen_command.json
     "{\"compiler\": \"${CMAKE_CXX_COMPILER}\", \"flags\": [\"${_gen_flags_json}\"], "
     "\"sources\": [\"${_gen_paths_json}\"]}\n")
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
# tva_rtl_unit(<lib> TOP <module> SOURCES <sv files...> [LABELS <labels...>] [TRACE])
#   Declares a Verilated model of the package + SOURCES (PREFIX V<module>) and two ctest entries
#   on the same source set: rtl_lint_<module> (verilator --lint-only -Wall, must be clean) and
#   rtl_yosys_<module> (Yosys 0.23 reads and elaborates it: the subset Yosys and Quartus accept).
#   <lib> is an INTERFACE target to link. The models themselves are compiled into two shared
#   static libraries by tva_rtl_models_build() (called once, at the end of the top-level
#   CMakeLists.txt, after every part and test folder has declared its units): tva_rtl_models_units
#   (no tracing) and, for units declared with TRACE, tva_rtl_models_traced (FST tracing compiled
#   in, opened at run time only). Each Verilated library compiles its own copy of the Verilator
#   runtime and tracing code, about 25 s each: sharing two libraries instead of one per unit
#   keeps a fresh build within the CI budget. Set -DTVA_RTL_TRACE_ALL=ON to trace every unit.
#   Inside verilate() warnings are not fatal (configure stays usable); lint fails the suite.
option(TVA_RTL_TRACE_ALL "Compile FST tracing into every Verilated unit, not only the tops" OFF)
function(tva_rtl_unit lib)
  cmake_parse_arguments(U "TRACE" "TOP" "SOURCES;LABELS" ${ARGN})
  set(_srcs ${TVA_RTL_PKG} ${U_SOURCES})
  if(U_TRACE OR TVA_RTL_TRACE_ALL)
    set(_group traced)
  else()
    set(_group units)
  endif()
  add_library(${lib} INTERFACE)
  target_link_libraries(${lib} INTERFACE tva_rtl_models_${_group})
  set_property(GLOBAL APPEND PROPERTY TVA_RTL_TOPS_${_group} ${U_TOP})
  set_property(GLOBAL PROPERTY TVA_RTL_SRCS_${U_TOP} "${_srcs}")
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

# tva_rtl_models_build(): compiles every declared unit into its group's library (see above).
# verilate() attaches its custom commands to targets of the calling directory, so this runs in
# the directory that creates the libraries (the top level).
function(tva_rtl_models_build)
  foreach(_group units traced)
    add_library(tva_rtl_models_${_group} STATIC)
    get_property(_tops GLOBAL PROPERTY TVA_RTL_TOPS_${_group})
    set(_trace)
    set(_defs VM_TRACE=0 VM_TRACE_FST=0)
    if(_group STREQUAL traced)
      set(_trace TRACE_FST)
      set(_defs VM_TRACE=1 VM_TRACE_FST=1)
    endif()
    foreach(_top ${_tops})
      get_property(_srcs GLOBAL PROPERTY TVA_RTL_SRCS_${_top})
      # verilate() runs Verilator at configure time only when its command line changed, and
      # otherwise reads the file list of the last run; an edited source (or package) can change
      # that list, so a source newer than the list drops it and Verilator runs again here.
      set(_vlist ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/tva_rtl_models_${_group}.dir/V${_top}.dir/V${_top}_copy.cmake)
      if(EXISTS ${_vlist})
        foreach(_src ${_srcs})
          if(${_src} IS_NEWER_THAN ${_vlist})
            file(REMOVE ${_vlist})
            break()
          endif()
        endforeach()
      endif()
      verilate(tva_rtl_models_${_group}
        SOURCES ${_srcs}
        TOP_MODULE ${_top}
        PREFIX V${_top}
        ${_trace}
        # The "slow" code (construction, trace declarations) runs once: compiled without
        # optimisation it costs nothing at run time and a third of the models' compile time.
        OPT_SLOW -O0
        VERILATOR_ARGS -Wall -Wno-fatal -O3 --x-assign fast --x-initial fast -I${TVA_RTL_GEN_DIR})
      # verilate() lists the C++ files Verilator writes when CMake configures; an edit of the RTL
      # can change that list (modules, generate blocks), so an edited source configures again
      # (otherwise the build compiles the stale list and fails on members that are gone).
      set_property(DIRECTORY ${CMAKE_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_srcs})
    endforeach()
    if(NOT _tops)
      # An empty group still has to be a valid library (nothing links it then).
      target_sources(tva_rtl_models_${_group} PRIVATE ${TVA_RTL_DIR}/gen/empty_models.cpp)
    endif()
    add_dependencies(tva_rtl_models_${_group} tva_rtl_generated)
    # The Verilator runtime headers do not compile under the project's -Wextra -Werror:
    # consumers see the models' include folders as SYSTEM.
    get_target_property(_inc tva_rtl_models_${_group} INTERFACE_INCLUDE_DIRECTORIES)
    if(_inc)
      set_target_properties(tva_rtl_models_${_group} PROPERTIES
        INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_inc}")
    endif()
    # Consumers see the trace switches the models were built with.
    target_compile_definitions(tva_rtl_models_${_group} INTERFACE ${_defs})
  endforeach()
endfunction()

# ---- parts (each folder's CMakeLists.txt calls tva_rtl_unit for its unit tops and exports its
# source list as TVA_RTL_<PART>_SOURCES, CACHE INTERNAL, submodules first)
foreach(_part rng arith setup swarm top uart link board)
  add_subdirectory(${_part})
endforeach()
