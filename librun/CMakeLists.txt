# librun: an experiment from file to rule table (SPEC §7): the experiment file (parse, validate,
# hash), the stage objective with its protection, checkpoints, and the staged run that
# psfc-optimize, an MPI driver or the Python module drive step by step.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(psfc_run
  src/build_info.cpp
  src/checkpoint.cpp
  src/experiment.cpp
  src/field_source.cpp
  src/stage_objective.cpp
  src/stage_summary.cpp
  src/staged_run.cpp)
add_library(psfc::run ALIAS psfc_run)
set_target_properties(psfc_run PROPERTIES EXPORT_NAME run OUTPUT_NAME psfc_run)
target_include_directories(psfc_run PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(psfc_run PUBLIC cxx_std_20)
target_link_libraries(psfc_run
  PUBLIC psfc::eval psfc::cdb psfc::pso psfc::io nlohmann_json::nlohmann_json
  PRIVATE OpenSSL::Crypto OpenMP::OpenMP_CXX)
# build_info.cpp: the version, and the sources' folder whose git commit goes into provenance.
target_compile_definitions(psfc_run PRIVATE
  PSFC_VERSION="${PROJECT_VERSION}" PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

install(TARGETS psfc_run EXPORT psfcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/psfc/run DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psfc)
