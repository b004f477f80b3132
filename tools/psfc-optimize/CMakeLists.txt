# psfc-optimize EXPERIMENT.json: the main job, a front end over psfc::run's staged run.
add_executable(psfc-optimize psfc_optimize.cpp)
target_link_libraries(psfc-optimize PRIVATE psfc::run psfc::tool_common)
if(PSFC_MPI)
  target_link_libraries(psfc-optimize PRIVATE psfc::mpi)
  target_compile_definitions(psfc-optimize PRIVATE PSFC_HAVE_MPI=1)
endif()
install(TARGETS psfc-optimize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
