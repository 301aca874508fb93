# PSO-MPC torque allocator for four-wheel-drive electric vehicles.
# Data flow, folder by folder: golden/plant (the vehicle) -> golden/control (driver, reference
# model, upper controller) -> golden/alloc (allocators) -> back to the plant; tb/ closes the loop,
# runs the scenarios and writes the report; hls/ and rtl/ hold the hardware allocator.
cmake_minimum_required(VERSION 3.25)
project(pso_mpc_tva VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TVA_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TVA_BUILD_RTL "Build the RTL (generated package, Verilator models) and its tests" ON)
# The programs (tva_sim, tva_report, benchmarks, sweeps, the fuzz target): no test needs them
# except where noted; the sanitizer configuration of scripts/test.sh leaves them out.
option(TVA_BUILD_TOOLS "Build the programs and long-run tools, not only libraries and tests" ON)
if(TVA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for project code only (third-party headers come in as SYSTEM).
add_library(tva_warnings INTERFACE)
target_compile_options(tva_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Debian ships two NLoptConfig.cmake; the C++ one lives apart.
find_package(NLopt CONFIG REQUIRED
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

enable_testing()
include(GoogleTest)

add_subdirectory(golden)
add_subdirectory(hls)
if(TVA_BUILD_RTL)
  add_subdirectory(rtl)
endif()
add_subdirectory(tb)
add_subdirectory(tests)

# The Verilated models of every RTL unit declared above (rtl/CMakeLists.txt, tva_rtl_unit).
if(TVA_BUILD_RTL)
  tva_rtl_models_build()
endif()
