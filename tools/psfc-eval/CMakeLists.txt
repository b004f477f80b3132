# psfc-eval TABLE [FIELD...]: a rule table on fields -> fitness per field (table or JSON) and
# PNG pictures of the paths and weights (cairo).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_executable(psfc-eval psfc_eval.cpp pictures.cpp)
target_link_libraries(psfc-eval PRIVATE psfc::run psfc::tool_common PkgConfig::CAIRO)
if(PSFC_MPI)
  target_link_libraries(psfc-eval PRIVATE psfc::mpi)
  target_compile_definitions(psfc-eval PRIVATE PSFC_HAVE_MPI=1)
endif()
install(TARGETS psfc-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
