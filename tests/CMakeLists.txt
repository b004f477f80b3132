find_package(Catch2 2 REQUIRED)
include(Catch)

# One folder per part of the pipeline; benchmarks apart in bench/.
add_subdirectory(io)
add_subdirectory(pso)
add_subdirectory(cdb)
add_subdirectory(eval)
add_subdirectory(run)
add_subdirectory(tools)
add_subdirectory(bench)
add_subdirectory(install)
