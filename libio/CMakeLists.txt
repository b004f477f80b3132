# libio: the bottom of the toolkit: the one input error type (file + JSON path + message), the
# strict JSON reader and atomic file writes. Every other library and tool reads through it.
add_library(psfc_io
  src/atomic_file.cpp
  src/json_reader.cpp)
add_library(psfc::io ALIAS psfc_io)
set_target_properties(psfc_io PROPERTIES EXPORT_NAME io OUTPUT_NAME psfc_io)
target_include_directories(psfc_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(psfc_io PUBLIC cxx_std_20)
target_link_libraries(psfc_io PUBLIC nlohmann_json::nlohmann_json)

install(TARGETS psfc_io EXPORT psfcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/psfc/io DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psfc)
