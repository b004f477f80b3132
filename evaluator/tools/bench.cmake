# psfc-bench: the evaluator's speed (steps/s per core, rollouts/s, thread speed-up, segment
# scaling). A benchmark tool; ctest does not time it.
add_executable(psfc-bench ${CMAKE_CURRENT_LIST_DIR}/psfc_bench.cpp)
target_link_libraries(psfc-bench PRIVATE psfc::eval OpenMP::OpenMP_CXX CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS psfc-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
