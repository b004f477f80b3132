# Benchmarks (Google Benchmark / psfc-bench), never wall-time assertions.
find_package(benchmark REQUIRED)

# bench-pso: one swarm update step (Google Benchmark; not run by ctest).
add_executable(bench-pso pso_step.cpp)
target_link_libraries(bench-pso PRIVATE psfc::pso benchmark::benchmark)

# bench-cdb: the controller step against fuzzylite engines for the same behaviours (not a test).
find_library(FUZZYLITE_LIBRARY NAMES fuzzylite REQUIRED)
find_path(FUZZYLITE_INCLUDE_DIR NAMES fl/Headers.h PATHS /usr/include REQUIRED)
add_executable(bench-cdb cdb_bench.cpp)
target_link_libraries(bench-cdb PRIVATE psfc::cdb benchmark::benchmark ${FUZZYLITE_LIBRARY})
target_include_directories(bench-cdb SYSTEM PRIVATE ${FUZZYLITE_INCLUDE_DIR})
target_include_directories(bench-cdb PRIVATE ../cdb)  # toy_world.hpp

# bench-eval: Google Benchmarks of the simulator's geometry (ray, sonar sweep, collision, and
# their growth with the segment count). Not run by ctest.
add_executable(bench-eval eval_geometry.cpp)
target_link_libraries(bench-eval PRIVATE psfc::eval benchmark::benchmark benchmark::benchmark_main)
target_include_directories(bench-eval PRIVATE ../eval)

# bench-eval-rollout: whole rollouts on the shipped fields and one batch evaluation.
add_executable(bench-eval-rollout eval_rollout.cpp)
target_link_libraries(bench-eval-rollout PRIVATE psfc::eval benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bench-eval-rollout PRIVATE PSFC_FIELDS_DIR="${PROJECT_SOURCE_DIR}/experiments/fields")
