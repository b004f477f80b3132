# Tests of the command-line tools, one file per tool.

# psfc-baseline run tiny: JSON shape, non-negative errors, exit status 2 on a bad command line.
add_executable(test-baseline test_baseline.cpp)
target_link_libraries(test-baseline PRIVATE Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(test-baseline PRIVATE PSFC_BASELINE_EXE="$<TARGET_FILE:psfc-baseline>"
  PSFC_FIELDS_DIR="${PROJECT_SOURCE_DIR}/experiments/fields" PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PSFC_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}" PSFC_HAVE_PAGMO=$<BOOL:${PSFC_PAGMO}>)
add_dependencies(test-baseline psfc-baseline)
catch_discover_tests(test-baseline TEST_PREFIX "tools/")

# The rule-search methods on synthetic objectives (budget, codes, memo, bookkeeping).
add_executable(test-rule-search test_rule_search.cpp)
target_link_libraries(test-rule-search PRIVATE psfc_rule_search Catch2::Catch2WithMain)
catch_discover_tests(test-rule-search TEST_PREFIX "tools/")

# psfc-baseline rules run tiny: exhaustive optimum vs brute force, JSON shape, exit status 2.
add_executable(test-baseline-rules test_baseline_rules.cpp)
target_link_libraries(test-baseline-rules PRIVATE psfc::run Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(test-baseline-rules PRIVATE PSFC_BASELINE_EXE="$<TARGET_FILE:psfc-baseline>")
add_dependencies(test-baseline-rules psfc-baseline)
catch_discover_tests(test-baseline-rules TEST_PREFIX "tools/rules: ")

# psfc-optimize run small through its command line; the committed tables re-evaluated.
add_executable(test-optimize
  test_optimize.cpp
  test_optimize_tables.cpp)
target_link_libraries(test-optimize PRIVATE psfc::run Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(test-optimize PRIVATE
  PSFC_OPTIMIZE_EXE="$<TARGET_FILE:psfc-optimize>"
  PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test-optimize psfc-optimize)
catch_discover_tests(test-optimize TEST_PREFIX "tools/optimize: ")

# psfc-eval run small through its command line: table and JSON output, pictures.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_executable(test-eval-tool test_eval.cpp)
target_link_libraries(test-eval-tool PRIVATE Catch2::Catch2WithMain nlohmann_json::nlohmann_json PkgConfig::CAIRO)
target_compile_definitions(test-eval-tool PRIVATE
  PSFC_EVAL_EXE="$<TARGET_FILE:psfc-eval>"
  PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test-eval-tool psfc-eval)
catch_discover_tests(test-eval-tool TEST_PREFIX "tools/eval: ")

# Issue 7: the bad-input corpus (tests/bad-inputs/) through every tool that reads each kind of
# file, command-line misuse of every tool, and SIGKILL at random moments of psfc-optimize.
add_executable(test-bad-inputs test_bad_inputs.cpp)
target_link_libraries(test-bad-inputs PRIVATE psfc::run Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(test-bad-inputs PRIVATE
  PSFC_OPTIMIZE_EXE="$<TARGET_FILE:psfc-optimize>"
  PSFC_EVAL_EXE="$<TARGET_FILE:psfc-eval>"
  PSFC_BASELINE_EXE="$<TARGET_FILE:psfc-baseline>"
  PSFC_BENCH_EXE="$<TARGET_FILE:psfc-bench>"
  PSFC_SWEEP_PLOT_EXE="$<TARGET_FILE:psfc-sweep-plot>"
  PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test-bad-inputs psfc-optimize psfc-eval psfc-baseline psfc-bench psfc-sweep-plot)
catch_discover_tests(test-bad-inputs TEST_PREFIX "tools/bad-inputs: ")

add_executable(test-kill test_kill.cpp)
target_link_libraries(test-kill PRIVATE Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(test-kill PRIVATE
  PSFC_OPTIMIZE_EXE="$<TARGET_FILE:psfc-optimize>"
  PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test-kill psfc-optimize)
catch_discover_tests(test-kill TEST_PREFIX "tools/kill: ")

# psfc-fields run through its command line: generate (same bytes for any --count, --first),
# check (exit 0 / 1 / 2), draw (real PNGs), misuse.
add_executable(test-fields-tool test_fields.cpp)
target_link_libraries(test-fields-tool PRIVATE psfc::eval Catch2::Catch2WithMain nlohmann_json::nlohmann_json PkgConfig::CAIRO)
target_compile_definitions(test-fields-tool PRIVATE
  PSFC_FIELDS_EXE="$<TARGET_FILE:psfc-fields>"
  PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test-fields-tool psfc-fields)
catch_discover_tests(test-fields-tool TEST_PREFIX "tools/fields: ")
