# psfc-baseline: libpso against reference optimisers (a benchmark tool, not a test).
add_executable(psfc-baseline
  ${CMAKE_CURRENT_LIST_DIR}/psfc_baseline.cpp
  ${CMAKE_CURRENT_LIST_DIR}/psfc_baseline_functions.cpp)
# The top-level find_package(NLopt) finds Debian's C package (NLopt::nlopt); nlopt.hpp is a
# header-only wrapper over it, so either target serves.
if(TARGET NLopt::nlopt_cxx)
  set(_psfc_nlopt NLopt::nlopt_cxx)
else()
  set(_psfc_nlopt NLopt::nlopt)
endif()
target_link_libraries(psfc-baseline PRIVATE psfc::pso ${_psfc_nlopt} CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS psfc-baseline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
