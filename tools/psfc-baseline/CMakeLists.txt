# psfc-baseline functions|rules|behaviours: libpso against reference optimisers (a benchmark, not a test).
# psfc_rule_search: the rule-search methods over a generic integer objective, shared by
# psfc-baseline rules and its tests.
add_library(psfc_rule_search STATIC rule_search.cpp)
target_include_directories(psfc_rule_search PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(psfc_rule_search PUBLIC psfc::pso NLopt::nlopt_cxx)
add_executable(psfc-baseline psfc_baseline.cpp psfc_baseline_functions.cpp psfc_baseline_rules.cpp psfc_baseline_behaviours.cpp)
target_link_libraries(psfc-baseline PRIVATE psfc_rule_search psfc::run psfc::tool_common NLopt::nlopt_cxx)
install(TARGETS psfc-baseline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# pagmo2's CMA-ES joins psfc-baseline behaviours when pagmo is found (scripts/setup installs
# libpagmo-dev).
if(PSFC_PAGMO)
  target_link_libraries(psfc-baseline PRIVATE Pagmo::pagmo)
  target_compile_definitions(psfc-baseline PRIVATE PSFC_HAVE_PAGMO=1)
else()
  target_compile_definitions(psfc-baseline PRIVATE PSFC_HAVE_PAGMO=0)
endif()
