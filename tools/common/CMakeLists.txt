# What every tool shares: the command line's conventions, the mapping of errors to exit
# statuses, the progress display. Header-only, not installed.
add_library(psfc_tool_common INTERFACE)
add_library(psfc::tool_common ALIAS psfc_tool_common)
target_include_directories(psfc_tool_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(psfc_tool_common INTERFACE psfc::io CLI11::CLI11)
