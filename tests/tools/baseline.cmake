# psfc-baseline run tiny: JSON shape, non-negative errors, exit status 2 on a bad command line.
add_executable(test-baseline ${CMAKE_CURRENT_LIST_DIR}/test_baseline.cpp)
target_link_libraries(test-baseline PRIVATE Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(test-baseline PRIVATE PSFC_BASELINE_EXE="$<TARGET_FILE:psfc-baseline>")
add_dependencies(test-baseline psfc-baseline)
catch_discover_tests(test-baseline TEST_PREFIX "tools/")
