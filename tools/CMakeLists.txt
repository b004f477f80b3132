# The command-line tools: thin front ends over the libraries (a tool parses its arguments, shows
# progress and writes files; everything else is library code). All land in <build>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_subdirectory(common)
add_subdirectory(psfc-optimize)
add_subdirectory(psfc-eval)
add_subdirectory(psfc-sweep-plot)
add_subdirectory(psfc-baseline)
add_subdirectory(psfc-bench)
add_subdirectory(psfc-fields)
