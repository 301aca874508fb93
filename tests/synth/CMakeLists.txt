# tests/synth: the synthesis table's scripts (scripts/synth/): logic levels on hand-built
# netlists, Yosys on a fixture block of known structure (fixture_mul_ram.sv), the report merge
# with the generated target (tva_target.json). Label "synth".
if(NOT TVA_BUILD_RTL)
  return()
endif()
if(NOT TVA_PYTHON3)
  message(STATUS "tests/synth: python3 not found; the synthesis-script tests are skipped")
  return()
endif()
add_test(NAME synth_scripts
  COMMAND ${TVA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_synth_scripts.py
          --repo ${CMAKE_SOURCE_DIR} --gen ${TVA_RTL_GEN_DIR})
set_tests_properties(synth_scripts PROPERTIES LABELS synth TIMEOUT 120)
# A word-length variant (scripts/synth/synth_variant.py): its generator, package and source list,
# elaborated by Yosys (the full synthesis is the main job's, run.sh --full).
if(TVA_YOSYS_EXE)
  add_test(NAME synth_variant_elaborates
    COMMAND ${TVA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_synth_variant.py
            --repo ${CMAKE_SOURCE_DIR} --build ${CMAKE_BINARY_DIR})
  set_tests_properties(synth_variant_elaborates PROPERTIES LABELS synth TIMEOUT 300)
endif()
