# tests/run: librun in-process: the staged run's steps, stop requests, checkpoints and resume.
add_executable(test-run test_staged_run.cpp test_stage_objective.cpp test_behaviour_stage.cpp)
target_link_libraries(test-run PRIVATE psfc::run Catch2::Catch2WithMain)
target_compile_definitions(test-run PRIVATE PSFC_FIELDS_DIR="${PROJECT_SOURCE_DIR}/experiments/fields")
catch_discover_tests(test-run TEST_PREFIX "run: ")
