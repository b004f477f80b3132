# bench-pso: one swarm update step (Google Benchmark; not run by ctest).
add_executable(bench-pso ${CMAKE_CURRENT_LIST_DIR}/pso_step.cpp)
target_link_libraries(bench-pso PRIVATE psfc::pso benchmark::benchmark)
