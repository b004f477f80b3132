# psfc_mpi: the swarm's batches and psfc-eval's fields spread over MPI ranks (Open MPI), behind
# psfc::eval::PairDistributor. Built only with PSFC_MPI (top-level CMakeLists.txt); the tools
# link it then and behave as before when not started by mpirun.
add_library(psfc_mpi
  src/distributor.cpp
  src/session.cpp
  src/table.cpp)
add_library(psfc::mpi ALIAS psfc_mpi)
set_target_properties(psfc_mpi PROPERTIES EXPORT_NAME mpi)
target_compile_features(psfc_mpi PUBLIC cxx_std_20)
target_link_libraries(psfc_mpi PUBLIC psfc::eval MPI::MPI_CXX)
target_include_directories(psfc_mpi PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

install(TARGETS psfc_mpi EXPORT psfcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/psfc/mpi
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psfc)
