# Allocator tests (label alloc): contract on hostile requests, validation, SCA, the MPC model and
# cost, the PSO against its specification, the exact solver and the PSO-vs-exact quality.
set(_alloc_tests
  test_rng
  test_validate
  test_contract
  test_sca
  test_mpc_model
  test_pso
  test_exact
  test_request_io
  test_quality
  test_condensed_cost)
foreach(t IN LISTS _alloc_tests)
  tva_add_test(alloc_${t} SOURCES ${t}.cpp LIBS tva_alloc LABELS alloc)
  target_include_directories(alloc_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
