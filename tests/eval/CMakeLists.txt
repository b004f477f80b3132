# tests/eval: the simulator's geometry (phase 1: kinematics, grid, sonar, noise, collisions).
add_executable(test-eval
  test_collision.cpp
  test_geometry.cpp
  test_kinematics.cpp
  test_noise.cpp
  test_raycast_grid.cpp
  test_sector_table.cpp
  test_sonar.cpp)
target_link_libraries(test-eval PRIVATE psfc::eval Catch2::Catch2WithMain)
target_include_directories(test-eval PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
catch_discover_tests(test-eval TEST_PREFIX "eval: ")

# field-report: visited bbcs per field and trajectory plots (a development aid, not a test).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_executable(field-report field_report.cpp)
target_link_libraries(field-report PRIVATE psfc::eval CLI11::CLI11 PkgConfig::CAIRO)
