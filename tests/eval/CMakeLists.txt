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
