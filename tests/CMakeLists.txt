# tva_add_test(<name> SOURCES <files...> LIBS <targets...> [LABELS <labels...>])
# One GoogleTest executable; every TEST() in it becomes its own ctest entry.
function(tva_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main tva_warnings)
  # gtest_discover_tests keeps only the first element of a list given through PROPERTIES, so the
  # labels are given to the folder instead: every test of the folder carries them (CMake's
  # directory LABELS property).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  set_property(DIRECTORY APPEND PROPERTY LABELS ${T_LABELS})
endfunction()

# Debian's Python (/usr/bin/python3: the one that sees python3-matplotlib and python3-serial, see
# scripts/setup.sh), found once for every script check below.
find_program(TVA_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(alloc)
# The ac_int / ac_fixed exhaustive and randomised suites (tests/hls) run in the Release
# configuration only: under the sanitizers their template-heavy executables take several minutes
# to compile, and the types' code runs under the sanitizers anyway inside every fixed-point test
# (hls_rng, hls_alloc, hls_link, hls_uart).
if(NOT TVA_SANITIZE)
  add_subdirectory(hls)
endif()
add_subdirectory(hls_rng)
add_subdirectory(hls_alloc)
foreach(_part hls_uart hls_link tb_link)
  add_subdirectory(${_part})
endforeach()
add_subdirectory(tb)
add_subdirectory(ac_compare)
# Built against the real ac_types headers (-DTVA_AC_TYPES_DIR): the fixed-point suites carry the
# label ac_types (scripts/test.sh runs them in a tree of their own).
if(TVA_AC_TYPES_DIR)
  # tests/hls is not part of the sanitizer configuration (above).
  set(_ac_parts hls_rng hls_alloc hls_uart hls_link)
  if(NOT TVA_SANITIZE)
    list(PREPEND _ac_parts hls)
  endif()
  foreach(_part ${_ac_parts})
    set_property(DIRECTORY ${_part} APPEND PROPERTY LABELS ac_types)
  endforeach()
endif()
if(TVA_BUILD_RTL)
  add_subdirectory(rtl)
endif()
# The checks of the vendor scripts, the synthesis table, the plots and the include structure (Tcl
# and Python, no project C++ to sanitize) run in the Release configuration only.
if(NOT TVA_SANITIZE)
  foreach(_part quartus hls_directives synth scripts campaign structure docs)
    add_subdirectory(${_part})
  endforeach()
endif()
