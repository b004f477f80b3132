# bench-cdb: the controller step against fuzzylite engines for the same behaviours (not a test).
find_library(FUZZYLITE_LIBRARY NAMES fuzzylite REQUIRED)
find_path(FUZZYLITE_INCLUDE_DIR NAMES fl/Headers.h PATHS /usr/include REQUIRED)
add_executable(bench-cdb ${CMAKE_CURRENT_LIST_DIR}/cdb_bench.cpp)
target_link_libraries(bench-cdb PRIVATE psfc::cdb benchmark::benchmark ${FUZZYLITE_LIBRARY})
target_include_directories(bench-cdb SYSTEM PRIVATE ${FUZZYLITE_INCLUDE_DIR})
target_include_directories(bench-cdb PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../cdb)  # toy_world.hpp
