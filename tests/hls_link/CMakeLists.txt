# hls_link tests (label link): the CRC, payload packing, host framing and the cycle models of
# hls/link (README.md), and the libFuzzer target on FrameParser + unpack_response.
# tva_add_test passes one label through gtest_discover_tests (a second one would be read as a
# property name): "link" there, "hls" for every test of this folder as a directory label.
set_property(DIRECTORY APPEND PROPERTY LABELS hls)
foreach(_t crc16 wire frame_parser frame_models)
  tva_add_test(hls_link_${_t} SOURCES test_${_t}.cpp LIBS tva_hls_link LABELS link)
  target_include_directories(hls_link_${_t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# ---- fuzz target (clang++ only: libFuzzer is not part of g++)
# Built outside the project's g++ toolchain by a custom command: clang++ with
# -fsanitize=fuzzer,address,undefined on the target and the two hls/link sources it exercises
# (frame.cpp, response.cpp; they need only the configuration headers, no request types). The
# ctest fuzz_frame_parser runs a bounded, deterministic amount of work (-runs, -seed, -max_len)
# from the seed corpus written at build time by tva_link_fuzz_seeds.
add_executable(tva_link_fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(tva_link_fuzz_seeds PRIVATE tva_hls_link tva_warnings)

find_program(TVA_CLANGXX_EXE NAMES clang++ clang++-14 clang++-15 clang++-16)
set(TVA_FUZZ_RUNS 300000 CACHE STRING "libFuzzer -runs of the ctest fuzz_frame_parser")
if(TVA_CLANGXX_EXE AND TVA_BUILD_TOOLS)
  set(_fz_dir ${CMAKE_CURRENT_BINARY_DIR})
  set(_fz_exe ${_fz_dir}/fuzz_frame_parser)
  set(_fz_srcs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_frame_parser.cpp
      ${CMAKE_SOURCE_DIR}/hls/link/frame.cpp ${CMAKE_SOURCE_DIR}/hls/link/response.cpp)
  get_target_property(_fz_eigen Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  file(GLOB _fz_headers CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/hls/link/*.hpp
       ${CMAKE_SOURCE_DIR}/hls/alloc/config.hpp ${CMAKE_SOURCE_DIR}/hls/types/*.h
       ${CMAKE_SOURCE_DIR}/hls/types/*.hpp ${CMAKE_SOURCE_DIR}/hls/rng/*.hpp
       ${CMAKE_SOURCE_DIR}/golden/alloc/*.hpp ${CMAKE_SOURCE_DIR}/golden/model/*.hpp)
  add_custom_command(
    OUTPUT ${_fz_exe}
    COMMAND ${TVA_CLANGXX_EXE} -std=c++20 -O1 -g -fno-omit-frame-pointer
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -Wall -Wextra -Wpedantic -Werror
            -I${CMAKE_SOURCE_DIR}/hls -I${CMAKE_SOURCE_DIR}/golden -isystem ${_fz_eigen}
            ${_fz_srcs} -o ${_fz_exe}
    DEPENDS ${_fz_srcs} ${_fz_headers}
    COMMENT "Building the libFuzzer target fuzz_frame_parser with ${TVA_CLANGXX_EXE}"
    VERBATIM)
  add_custom_command(
    OUTPUT ${_fz_dir}/fuzz_seeds/seeds.txt
    COMMAND tva_link_fuzz_seeds --out ${_fz_dir}/fuzz_seeds
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_fz_dir}/fuzz_artifacts
    DEPENDS tva_link_fuzz_seeds
    COMMENT "Writing the seed corpus of fuzz_frame_parser"
    VERBATIM)
  add_custom_target(fuzz_frame_parser_build ALL DEPENDS ${_fz_exe} ${_fz_dir}/fuzz_seeds/seeds.txt)
  add_test(NAME fuzz_frame_parser
    COMMAND ${_fz_exe} -runs=${TVA_FUZZ_RUNS} -seed=1 -max_len=256
            -seed_inputs=@${_fz_dir}/fuzz_seeds/seeds.txt
            -artifact_prefix=${_fz_dir}/fuzz_artifacts/ -print_final_stats=1)
  set_tests_properties(fuzz_frame_parser PROPERTIES LABELS "link;fuzz" TIMEOUT 120)
else()
  message(STATUS "tests/hls_link: clang++ not found or TVA_BUILD_TOOLS=OFF, the fuzz target fuzz_frame_parser is not built")
endif()
