find_package(Catch2 2 REQUIRED)
include(Catch)

# catch_discover_tests hands each test's name to ctest as a list and a command line: a ';' splits
# the name (ctest then runs nothing under either half and reports a pass) and a leading '-' is
# read as an option. Refuse such names here rather than lose their tests silently.
file(GLOB_RECURSE _psfc_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_source IN LISTS _psfc_test_sources)
  file(STRINGS ${_source} _cases REGEX "TEST_CASE\\(\"([-]|[^\"]*[;])")
  if(_cases)
    message(FATAL_ERROR "psfc: ${_source}: a test name with ';' or a leading '-' never runs under ctest: ${_cases}")
  endif()
endforeach()

# One folder per part of the pipeline; benchmarks apart in bench/.
add_subdirectory(io)
add_subdirectory(pso)
add_subdirectory(cdb)
add_subdirectory(eval)
add_subdirectory(run)
add_subdirectory(tools)
add_subdirectory(bench)
add_subdirectory(install)
if(PSFC_MPI)
  add_subdirectory(mpi)
endif()
