# Tests of the command-line tools, one file per tool.
include(${CMAKE_CURRENT_SOURCE_DIR}/baseline.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/optimize.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/eval.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.cmake OPTIONAL)
