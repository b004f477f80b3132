# Tests of libpso: real outcomes (convergence, integer coding, cache, determinism, stopping).
add_executable(test-pso
  test_convergence.cpp
  test_integer.cpp
  test_learning.cpp
  test_cache.cpp
  test_exhaustive.cpp
  test_determinism.cpp
  test_state.cpp
  test_stopping.cpp
  test_record.cpp
  test_mutation.cpp
  test_local_search.cpp
  test_options_json.cpp
  test_fitness_cache.cpp)
target_link_libraries(test-pso PRIVATE psfc::pso Catch2::Catch2WithMain OpenMP::OpenMP_CXX)
catch_discover_tests(test-pso TEST_PREFIX "pso/")

# Counts malloc, so in an executable of its own.
add_executable(test-pso-allocation test_allocation.cpp)
target_link_libraries(test-pso-allocation PRIVATE psfc::pso Catch2::Catch2WithMain)
catch_discover_tests(test-pso-allocation TEST_PREFIX "pso/")
