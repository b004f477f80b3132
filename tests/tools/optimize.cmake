# psfc-optimize run small through its command line; the committed tables re-evaluated.
add_executable(test-optimize
  ${CMAKE_CURRENT_LIST_DIR}/test_optimize.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_optimize_tables.cpp)
target_link_libraries(test-optimize PRIVATE psfc::experiment Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(test-optimize PRIVATE
  PSFC_OPTIMIZE_EXE="$<TARGET_FILE:psfc-optimize>"
  PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test-optimize psfc-optimize)
catch_discover_tests(test-optimize TEST_PREFIX "tools/optimize: ")
