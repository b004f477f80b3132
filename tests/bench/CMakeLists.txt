# Benchmarks (Google Benchmark / psfc-bench), never wall-time assertions. Each part adds its own.
find_package(benchmark REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/pso.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/cdb.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/eval.cmake OPTIONAL)
