# libcdb: the Context Dependent Blending controller (SPEC §2 zones, §4, §7). Knows no swarm.
add_library(psfc_cdb
  src/behaviour_coding.cpp
  src/behaviours.cpp
  src/context.cpp
  src/controller.cpp
  src/fll.cpp
  src/rule_codes.cpp
  src/rule_coding.cpp
  src/rule_table.cpp)
add_library(psfc::cdb ALIAS psfc_cdb)
target_include_directories(psfc_cdb PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(psfc_cdb PUBLIC cxx_std_20)
target_link_libraries(psfc_cdb PUBLIC psfc::io nlohmann_json::nlohmann_json)
set_target_properties(psfc_cdb PROPERTIES EXPORT_NAME cdb OUTPUT_NAME psfc_cdb)

install(TARGETS psfc_cdb EXPORT psfcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/psfc/cdb DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psfc)
