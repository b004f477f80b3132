# Issue 7: the bad-input corpus (tests/bad-inputs/) through every tool that reads each kind of
# file, command-line misuse of every tool, and SIGKILL at random moments of psfc-optimize.
add_executable(test-bad-inputs ${CMAKE_CURRENT_LIST_DIR}/test_bad_inputs.cpp)
target_link_libraries(test-bad-inputs PRIVATE psfc::experiment Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(test-bad-inputs PRIVATE
  PSFC_OPTIMIZE_EXE="$<TARGET_FILE:psfc-optimize>"
  PSFC_EVAL_EXE="$<TARGET_FILE:psfc-eval>"
  PSFC_BASELINE_EXE="$<TARGET_FILE:psfc-baseline>"
  PSFC_BENCH_EXE="$<TARGET_FILE:psfc-bench>"
  PSFC_SWEEP_PLOT_EXE="$<TARGET_FILE:psfc-sweep-plot>"
  PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test-bad-inputs psfc-optimize psfc-eval psfc-baseline psfc-bench psfc-sweep-plot)
catch_discover_tests(test-bad-inputs TEST_PREFIX "tools/bad-inputs: ")

add_executable(test-kill ${CMAKE_CURRENT_LIST_DIR}/test_kill.cpp)
target_link_libraries(test-kill PRIVATE Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(test-kill PRIVATE
  PSFC_OPTIMIZE_EXE="$<TARGET_FILE:psfc-optimize>"
  PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test-kill psfc-optimize)
catch_discover_tests(test-kill TEST_PREFIX "tools/kill: ")
