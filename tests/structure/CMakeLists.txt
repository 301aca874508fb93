# tests/structure (label structure): the include structure of the layers (check_includes.py on the
# source tree: hls/ on golden/ only, no cycle between hls packages, hls/uart on hls/types only,
# golden/ on itself) and the check's self-test on a fixture tree that breaks each rule once.
# Debian's Python (/usr/bin/python3), standard library only.
if(NOT TVA_PYTHON3)
  message(FATAL_ERROR "tests/structure: /usr/bin/python3 not found (scripts/setup.sh installs it)")
endif()
add_test(NAME structure_includes
  COMMAND ${TVA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py
          --root ${CMAKE_SOURCE_DIR})
add_test(NAME structure_includes_selftest
  COMMAND ${TVA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_includes.py
          --check ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py)
set_tests_properties(structure_includes structure_includes_selftest PROPERTIES
  LABELS structure TIMEOUT 60)
