# hls/: the synthesizable C++ allocator. Parts, in build order (each includes only golden/,
# itself and the parts listed before it; tests/structure checks this):
#   types/  - bit-accurate ac_int / ac_fixed (tva_hls_types, header-only)
#   rng/    - cycle-accurate xoshiro128++ lanes of the PSO (tva_hls_rng), tva_rng_stream
#   alloc/  - the fixed-point PSO-MPC allocator, its cycle model, the target device and mpc_csim
#             (tva_hls_alloc)
#   uart/   - the link UART's cycle-accurate models (tva_hls_uart, header-only; types/ only)
#   link/   - the serial protocol, CRC, payload packing, framing and frame codec models
#             (tva_hls_link)
# directives/ holds the Catapult scripts (no build target).

# Path to a folder holding the real hlslibs ac_types headers (ac_int.h, ac_fixed.h). Empty (the
# default): the project's own clean-room implementation in hls/types is used.
set(TVA_AC_TYPES_DIR "" CACHE PATH
  "Folder with the hlslibs ac_types headers (ac_int.h, ac_fixed.h); empty = use hls/types")

add_library(tva_hls_types INTERFACE)
target_include_directories(tva_hls_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(tva_hls_types INTERFACE cxx_std_20)
if(TVA_AC_TYPES_DIR)
  if(NOT EXISTS "${TVA_AC_TYPES_DIR}/ac_fixed.h" OR NOT EXISTS "${TVA_AC_TYPES_DIR}/ac_int.h")
    message(FATAL_ERROR "TVA_AC_TYPES_DIR=${TVA_AC_TYPES_DIR} does not contain ac_int.h and ac_fixed.h")
  endif()
  # SYSTEM: third-party headers are not held to the project's -Werror warning set.
  target_include_directories(tva_hls_types SYSTEM INTERFACE ${TVA_AC_TYPES_DIR})
  target_compile_definitions(tva_hls_types INTERFACE TVA_USE_AC_TYPES)
  message(STATUS "hls: using ac_types headers from ${TVA_AC_TYPES_DIR}")
endif()

add_subdirectory(rng)
add_subdirectory(alloc)
# The serial link: UART models (uart/), protocol, codec and host framing (link/).
add_subdirectory(uart)
add_subdirectory(link)
