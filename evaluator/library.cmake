# psfc_eval: the simulator (geometry, kinematics, ray-cast grid, sonar, collisions). Phase 1
# needs no libcdb; the rollout, fitness and batch evaluator will link psfc::cdb later.
add_library(psfc_eval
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
target_include_directories(psfc_eval PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

install(TARGETS psfc_eval EXPORT psfcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_LIST_DIR}/include/psfc/eval
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psfc)
