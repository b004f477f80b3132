# psfc-optimize: experiment JSON -> rule table + per-iteration log (issue 5).
include(${CMAKE_CURRENT_LIST_DIR}/../experiment.cmake)
add_executable(psfc-optimize ${CMAKE_CURRENT_LIST_DIR}/psfc_optimize.cpp)
target_link_libraries(psfc-optimize PRIVATE psfc::experiment CLI11::CLI11)
install(TARGETS psfc-optimize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
