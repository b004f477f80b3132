# bench-eval: Google Benchmarks of the simulator's geometry (ray, sonar sweep, collision, and
# their growth with the segment count). Not run by ctest.
add_executable(bench-eval ${CMAKE_CURRENT_LIST_DIR}/eval_geometry.cpp)
target_link_libraries(bench-eval PRIVATE psfc::eval benchmark::benchmark benchmark::benchmark_main)
target_include_directories(bench-eval PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../eval)

# bench-eval-rollout: whole rollouts on the shipped fields and one batch evaluation.
add_executable(bench-eval-rollout ${CMAKE_CURRENT_LIST_DIR}/eval_rollout.cpp)
target_link_libraries(bench-eval-rollout PRIVATE psfc::eval benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bench-eval-rollout PRIVATE PSFC_FIELDS_DIR="${PROJECT_SOURCE_DIR}/experiments/fields")
