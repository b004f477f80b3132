# psfc_experiment: the experiment file (SPEC §7), the tools' shared stage objective and the
# checkpoint reader. A tools library (not installed or exported: it is what the tools share).
# Included once, from evaluator/tools/optimize.cmake and eval.cmake.
include_guard(GLOBAL)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(psfc_experiment STATIC
  ${CMAKE_CURRENT_LIST_DIR}/src/experiment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tools/stage_objective.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tools/checkpoint.cpp)
add_library(psfc::experiment ALIAS psfc_experiment)
target_include_directories(psfc_experiment PUBLIC
  ${CMAKE_CURRENT_LIST_DIR}/include
  ${CMAKE_CURRENT_LIST_DIR}/tools)
target_link_libraries(psfc_experiment
  PUBLIC psfc::eval psfc::cdb psfc::pso nlohmann_json::nlohmann_json
  PRIVATE OpenSSL::Crypto)
target_compile_definitions(psfc_experiment PUBLIC
  PSFC_VERSION="${PROJECT_VERSION}" PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
