# Allocators: none, sca, mpc_golden (PSO) and mpc_exact (NLopt SLSQP), the MPC cost they share,
# request CSV I/O and the quality evaluation (PSO vs exact).
add_library(tva_alloc STATIC
  allocator.cpp
  basic_allocators.cpp
  torque_space.cpp
  mpc_model.cpp
  pso.cpp
  exact.cpp
  mpc_allocators.cpp
  request_io.cpp
  quality.cpp
  condensed_cost.cpp)
# Headers are included relative to golden/ ("alloc/...", "model/...").
target_include_directories(tva_alloc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Only the header-only golden/model/vehicle_params.hpp is used (make_tyre is not called); link the
# plant library for its parameter headers when it is part of the build.
if(TARGET tva_plant)
  target_link_libraries(tva_alloc PUBLIC tva_plant)
endif()
target_link_libraries(tva_alloc PUBLIC Eigen3::Eigen ${NLOPT_LIBRARIES} PRIVATE tva_warnings)
