# psfc-eval: a rule table on fields -> fitness per field (table or JSON), PNG pictures (cairo).
include(${CMAKE_CURRENT_LIST_DIR}/../experiment.cmake)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_executable(psfc-eval
  ${CMAKE_CURRENT_LIST_DIR}/psfc_eval.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pictures.cpp)
target_link_libraries(psfc-eval PRIVATE psfc::experiment CLI11::CLI11 PkgConfig::CAIRO)
install(TARGETS psfc-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# psfc-sweep-plot: the plot of scripts/sweep (how each weight moves the four terms).
add_executable(psfc-sweep-plot ${CMAKE_CURRENT_LIST_DIR}/psfc_eval_sweep_plot.cpp)
target_link_libraries(psfc-sweep-plot PRIVATE psfc::cdb CLI11::CLI11 PkgConfig::CAIRO)
install(TARGETS psfc-sweep-plot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
