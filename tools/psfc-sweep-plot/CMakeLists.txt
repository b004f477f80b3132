# psfc-sweep-plot SWEEP.csv OUT.png: the plot of scripts/sweep (how each weight moves the terms).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_executable(psfc-sweep-plot psfc_eval_sweep_plot.cpp)
target_link_libraries(psfc-sweep-plot PRIVATE psfc::tool_common PkgConfig::CAIRO)
install(TARGETS psfc-sweep-plot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
