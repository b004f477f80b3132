# tests/eval: the simulator's geometry (kinematics, grid, sonar, noise, collisions), fields,
# rollouts, fitness (eq. 5), the batch evaluator and the shipped fields.
add_executable(test-eval
  test_batch.cpp
  test_collision.cpp
  test_field.cpp
  test_generator.cpp
  test_planner.cpp
  test_rollout.cpp
  test_shipped_fields.cpp
  test_geometry.cpp
  test_kinematics.cpp
  test_noise.cpp
  test_raycast_grid.cpp
  test_sector_table.cpp
  test_sonar.cpp
  test_trace.cpp)
target_link_libraries(test-eval PRIVATE psfc::eval Catch2::Catch2WithMain)
target_include_directories(test-eval PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test-eval PRIVATE PSFC_FIELDS_DIR="${PROJECT_SOURCE_DIR}/experiments/fields")
catch_discover_tests(test-eval TEST_PREFIX "eval: ")

# Its own executable: it replaces the global operator new to count allocations.
add_executable(test-eval-allocation test_no_allocation.cpp)
target_link_libraries(test-eval-allocation PRIVATE psfc::eval Catch2::Catch2WithMain)
target_include_directories(test-eval-allocation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test-eval-allocation PRIVATE PSFC_FIELDS_DIR="${PROJECT_SOURCE_DIR}/experiments/fields")
catch_discover_tests(test-eval-allocation TEST_PREFIX "eval: ")

# field-report: visited bbcs per field and trajectory plots (a development aid, not a test).
# Optional: skipped (with a message) where cairo is not installed.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(CAIRO IMPORTED_TARGET cairo)
endif()
if(CAIRO_FOUND)
  add_executable(field-report field_report.cpp)
  target_link_libraries(field-report PRIVATE psfc::eval CLI11::CLI11 PkgConfig::CAIRO)
else()
  message(STATUS "psfc: cairo not found, field-report is not built")
endif()
