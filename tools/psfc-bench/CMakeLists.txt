# psfc-bench: the evaluator's speed and memory (steps/s per core, rollouts/s, thread speed-up,
# segment scaling, geometry memory). A benchmark tool; ctest does not time it.
add_executable(psfc-bench psfc_bench.cpp)
target_link_libraries(psfc-bench PRIVATE psfc::eval psfc::tool_common OpenMP::OpenMP_CXX)
install(TARGETS psfc-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
