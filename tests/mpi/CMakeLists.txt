# psfc-optimize and psfc-eval under mpirun (tests/mpi/run): bytes equal to the single process for
# 1, 2 and 3 ranks, checkpoints across rank counts, a rank killed or silent mid-run, a bad input
# on one rank only, psfc-eval, SIGTERM on mpirun. Each a few seconds; every mpirun inside is
# bounded by `timeout`, the test by TIMEOUT.
foreach(_case bytes behaviours resume killed silent bad-input eval sigterm)
  add_test(NAME "mpi: ${_case}"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run ${_case} ${PROJECT_BINARY_DIR}/bin ${CMAKE_CURRENT_BINARY_DIR}/${_case})
  # Root in CI containers, more ranks than the 2 cores here, no core binding (each rank's OpenMP
  # threads may use every core), no single-copy mechanism (containers refuse ptrace's CMA).
  set_tests_properties("mpi: ${_case}" PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_hwloc_base_binding_policy=none;OMPI_MCA_btl_vader_single_copy_mechanism=none"
    TIMEOUT 180
    PROCESSORS 2)
endforeach()
