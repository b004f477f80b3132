# psfc-eval run small through its command line: table and JSON output, pictures.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_executable(test-eval-tool ${CMAKE_CURRENT_LIST_DIR}/test_eval.cpp)
target_link_libraries(test-eval-tool PRIVATE Catch2::Catch2WithMain nlohmann_json::nlohmann_json PkgConfig::CAIRO)
target_compile_definitions(test-eval-tool PRIVATE
  PSFC_EVAL_EXE="$<TARGET_FILE:psfc-eval>"
  PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test-eval-tool psfc-eval)
catch_discover_tests(test-eval-tool TEST_PREFIX "tools/eval: ")
