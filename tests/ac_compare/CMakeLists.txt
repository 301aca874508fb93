# tests/ac_compare: the fixed-point C++ built against the project's types and against the real
# ac_types gives the same results (tva_ac_dump's parts: 40,000 allocator responses, three closed
# loops, random operations over every quantisation and overflow mode).
#
# tva_ac_dump is built in every tree. In the tree built against the real headers
# (-DTVA_AC_TYPES_DIR), -DTVA_AC_COMPARE_WITH=<tva_ac_dump of a tree built with the project's
# types> adds the comparison (label ac_types; scripts/test.sh passes the Release tree's).
add_executable(tva_ac_dump ac_dump.cpp ${PROJECT_SOURCE_DIR}/tb/apps/cli.cpp)
target_link_libraries(tva_ac_dump PRIVATE tva_hls_alloc tva_tb tva_warnings)
# tb/apps/cli.hpp (the programs' option parser), tests/alloc's request generators
target_include_directories(tva_ac_dump PRIVATE ${PROJECT_SOURCE_DIR}/tb ${PROJECT_SOURCE_DIR}/tests/alloc)
if(TVA_AC_TYPES_DIR)
  # ac_int.h's division (iv_udiv) leaves its quotient array unset on paths GCC cannot rule out;
  # inlined into the random operations it warns in this file, not in the (system) header.
  target_compile_options(tva_ac_dump PRIVATE -Wno-maybe-uninitialized)
endif()

set(TVA_AC_COMPARE_WITH "" CACHE FILEPATH
  "tva_ac_dump of a build with the project's types, compared with this build's (ac_types trees)")
if(TVA_AC_TYPES_DIR AND TVA_AC_COMPARE_WITH)
  if(NOT EXISTS "${TVA_AC_COMPARE_WITH}")
    message(FATAL_ERROR "TVA_AC_COMPARE_WITH=${TVA_AC_COMPARE_WITH} does not exist")
  endif()
  set(_dir ${CMAKE_CURRENT_BINARY_DIR})
  foreach(part responses loops ops)
    # The responses part also writes its time per solve (scripts/merge_ac_types.py reads it).
    set(_json_ac "")
    set(_json_project "")
    if(part STREQUAL "responses")
      set(_json_ac --json ${_dir}/responses_ac_types.json)
      set(_json_project --json ${_dir}/responses_project_types.json)
    endif()
    add_test(NAME ac_compare_dump_${part}_ac_types
      COMMAND tva_ac_dump --part ${part} --time --out ${_dir}/${part}_ac_types.txt ${_json_ac})
    add_test(NAME ac_compare_dump_${part}_project_types
      COMMAND ${TVA_AC_COMPARE_WITH} --part ${part} --time --out ${_dir}/${part}_project_types.txt ${_json_project})
    set_tests_properties(ac_compare_dump_${part}_ac_types ac_compare_dump_${part}_project_types
      PROPERTIES FIXTURES_SETUP ac_dump_${part} LABELS ac_types TIMEOUT 600)
    add_test(NAME ac_compare_${part}
      COMMAND tva_ac_dump --compare ${_dir}/${part}_project_types.txt --with ${_dir}/${part}_ac_types.txt)
    set_tests_properties(ac_compare_${part} PROPERTIES FIXTURES_REQUIRED ac_dump_${part} LABELS ac_types)
  endforeach()
endif()
