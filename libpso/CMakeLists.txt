# libpso: a generic particle swarm (SPEC §5), no robot knowledge.
add_library(psfc_pso
  src/diversity.cpp
  src/evaluation.cpp
  src/exhaustive.cpp
  src/fitness_cache.cpp
  src/learning.cpp
  src/local_search.cpp
  src/mutation.cpp
  src/names.cpp
  src/options_check.cpp
  src/options_json.cpp
  src/particles.cpp
  src/problem.cpp
  src/search_box.cpp
  src/state.cpp
  src/state_json.cpp
  src/stopping.cpp
  src/swarm.cpp
  src/topology.cpp
  src/velocity.cpp
  src/velocity_move.cpp)
add_library(psfc::pso ALIAS psfc_pso)
set_target_properties(psfc_pso PROPERTIES EXPORT_NAME pso OUTPUT_NAME psfc_pso)
target_include_directories(psfc_pso PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(psfc_pso PUBLIC cxx_std_20)
target_link_libraries(psfc_pso PUBLIC psfc::io Eigen3::Eigen nlohmann_json::nlohmann_json)

install(TARGETS psfc_pso EXPORT psfcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/psfc/pso DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psfc)
