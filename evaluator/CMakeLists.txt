# psfc_eval: the simulator (geometry, kinematics, ray-cast grid, sonar, collisions), fields,
# rollouts of libcdb's controller, eq. 5 and the OpenMP batch evaluator.
add_library(psfc_eval
  src/batch.cpp
  src/field.cpp
  src/fitness.cpp
  src/rollout.cpp
  src/collision.cpp
  src/field_geometry.cpp
  src/generator.cpp
  src/generator_corridor.cpp
  src/generator_layout.cpp
  src/generator_office.cpp
  src/generator_pillars.cpp
  src/generator_rooms.cpp
  src/generator_traps.cpp
  src/geometry.cpp
  src/kinematics.cpp
  src/noise.cpp
  src/planner.cpp
  src/raycast_grid.cpp
  src/sector_table.cpp
  src/sonar.cpp
  src/trace.cpp)
add_library(psfc::eval ALIAS psfc_eval)
set_target_properties(psfc_eval PROPERTIES EXPORT_NAME eval)
target_compile_features(psfc_eval PUBLIC cxx_std_20)
target_link_libraries(psfc_eval PUBLIC psfc::cdb Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE OpenMP::OpenMP_CXX)
target_include_directories(psfc_eval PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

install(TARGETS psfc_eval EXPORT psfcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/psfc/eval
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psfc)
