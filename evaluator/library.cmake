# psfc_eval: the simulator (geometry, kinematics, ray-cast grid, sonar, collisions), fields,
# rollouts of libcdb's controller, eq. 5 and the OpenMP batch evaluator.
add_library(psfc_eval
  ${CMAKE_CURRENT_LIST_DIR}/src/batch.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/field.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/fitness.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/rollout.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/collision.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/field_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/kinematics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/noise.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/raycast_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/sector_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/sonar.cpp)
add_library(psfc::eval ALIAS psfc_eval)
set_target_properties(psfc_eval PROPERTIES EXPORT_NAME eval)
target_compile_features(psfc_eval PUBLIC cxx_std_20)
target_link_libraries(psfc_eval PUBLIC psfc::cdb Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE OpenMP::OpenMP_CXX)
target_include_directories(psfc_eval PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

install(TARGETS psfc_eval EXPORT psfcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_LIST_DIR}/include/psfc/eval
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psfc)
