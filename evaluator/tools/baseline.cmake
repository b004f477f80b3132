# psfc-baseline: libpso against reference optimisers (a benchmark tool, not a test).
# psfc_rule_search: the rule-search methods over a generic integer objective (issue 6), shared
# by psfc-baseline rules and its tests.
include(${CMAKE_CURRENT_LIST_DIR}/../experiment.cmake)
add_library(psfc_rule_search STATIC ${CMAKE_CURRENT_LIST_DIR}/rule_search.cpp)
target_include_directories(psfc_rule_search PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(psfc_rule_search PUBLIC psfc::pso NLopt::nlopt_cxx)
add_executable(psfc-baseline
  ${CMAKE_CURRENT_LIST_DIR}/psfc_baseline.cpp
  ${CMAKE_CURRENT_LIST_DIR}/psfc_baseline_functions.cpp
  ${CMAKE_CURRENT_LIST_DIR}/psfc_baseline_rules.cpp)
target_link_libraries(psfc-baseline PRIVATE psfc_rule_search psfc::experiment psfc::pso NLopt::nlopt_cxx CLI11::CLI11
  nlohmann_json::nlohmann_json)
install(TARGETS psfc-baseline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
