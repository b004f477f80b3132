# evaluator: simulator, fields, fitness, batch evaluator (filled by its issue), then the tools.
include(${CMAKE_CURRENT_SOURCE_DIR}/library.cmake OPTIONAL)
add_subdirectory(tools)
