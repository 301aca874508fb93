# hls/: the synthesizable C++ allocator. Parts, in build order:
#   types/  - bit-accurate ac_int / ac_fixed (tva_hls_types, header-only)
#   rng/    - cycle-accurate xoshiro128++ lanes of the PSO (tva_hls_rng), tva_rng_stream
#   alloc/  - the fixed-point PSO-MPC allocator, its cycle model and mpc_csim (tva_hls_alloc)
# Later parts (random-number generator, fixed-point arithmetic, PSO-MPC top function) are added
# below the "further hls parts" marker, each as its own target linking tva_hls_types.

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

# ---- further hls parts (add_subdirectory(...) of later hls/ folders) go here ----
add_subdirectory(rng)
add_subdirectory(alloc)
# The serial link: UART models (uart/), protocol, codec and host framing (link/).
foreach(_part uart link)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_part}/CMakeLists.txt)
    add_subdirectory(${_part})
  endif()
endforeach()
