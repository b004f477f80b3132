# psfc-baseline run tiny: JSON shape, non-negative errors, exit status 2 on a bad command line.
add_executable(test-baseline ${CMAKE_CURRENT_LIST_DIR}/test_baseline.cpp)
target_link_libraries(test-baseline PRIVATE Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(test-baseline PRIVATE PSFC_BASELINE_EXE="$<TARGET_FILE:psfc-baseline>")
add_dependencies(test-baseline psfc-baseline)
catch_discover_tests(test-baseline TEST_PREFIX "tools/")

# The rule-search methods on synthetic objectives (budget, codes, memo, bookkeeping).
add_executable(test-rule-search ${CMAKE_CURRENT_LIST_DIR}/test_rule_search.cpp)
target_link_libraries(test-rule-search PRIVATE psfc_rule_search Catch2::Catch2WithMain)
catch_discover_tests(test-rule-search TEST_PREFIX "tools/")

# psfc-baseline rules run tiny: exhaustive optimum vs brute force, JSON shape, exit status 2.
add_executable(test-baseline-rules ${CMAKE_CURRENT_LIST_DIR}/test_baseline_rules.cpp)
target_link_libraries(test-baseline-rules PRIVATE psfc::experiment Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(test-baseline-rules PRIVATE PSFC_BASELINE_EXE="$<TARGET_FILE:psfc-baseline>")
add_dependencies(test-baseline-rules psfc-baseline)
catch_discover_tests(test-baseline-rules TEST_PREFIX "tools/rules: ")
