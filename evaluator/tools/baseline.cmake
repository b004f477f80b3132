# psfc-baseline: libpso against reference optimisers (a benchmark tool, not a test).
add_executable(psfc-baseline
  ${CMAKE_CURRENT_LIST_DIR}/psfc_baseline.cpp
  ${CMAKE_CURRENT_LIST_DIR}/psfc_baseline_functions.cpp)
target_link_libraries(psfc-baseline PRIVATE psfc::pso NLopt::nlopt_cxx CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS psfc-baseline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
