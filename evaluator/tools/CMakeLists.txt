# Command-line tools: psfc-optimize, psfc-eval, psfc-baseline, psfc-bench. Each adds its own.
include(${CMAKE_CURRENT_SOURCE_DIR}/baseline.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/optimize.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/eval.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/bench.cmake OPTIONAL)
