# tests/docs (label docs): README.md's results block (scripts/readme_results.py) against a fresh
# report: the closed loops of every scenario (tva_report without the exact optimum, the RTL, the
# link and the quality sections) and, with the RTL configured, the Yosys synthesis of the board
# with the report merge; every figure those give (cycles, resources, closed-loop indices and
# states) must equal the committed block's. A copy of the README with one figure altered must
# fail the same check.
if(NOT TARGET tva_report)
  return()
endif()
if(NOT TVA_PYTHON3)
  message(FATAL_ERROR "tests/docs: /usr/bin/python3 not found (scripts/setup.sh installs it)")
endif()
set(_args --repo ${CMAKE_SOURCE_DIR} --report-program $<TARGET_FILE:tva_report>
          --work ${CMAKE_CURRENT_BINARY_DIR}/readme_results)
if(TVA_BUILD_RTL AND TVA_YOSYS_EXE)
  list(APPEND _args --gen ${TVA_RTL_GEN_DIR})
endif()
add_test(NAME readme_results COMMAND ${TVA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_readme_results.py ${_args})
set_tests_properties(readme_results PROPERTIES LABELS docs TIMEOUT 900)
