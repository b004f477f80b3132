# tests/cdb: libcdb's tests. fuzzylite is a test-only dependency (the oracle and the FLL check).
find_library(FUZZYLITE_LIBRARY NAMES fuzzylite REQUIRED)
find_path(FUZZYLITE_INCLUDE_DIR NAMES fl/Headers.h PATHS /usr/include REQUIRED)

add_executable(test-cdb
  test_context.cpp
  test_weights.cpp
  test_behaviours.cpp
  test_behaviour_coding.cpp
  test_rule_table.cpp
  test_fuzzylite_oracle.cpp)
target_link_libraries(test-cdb PRIVATE psfc::cdb Catch2::Catch2WithMain ${FUZZYLITE_LIBRARY})
target_include_directories(test-cdb SYSTEM PRIVATE ${FUZZYLITE_INCLUDE_DIR})
# The oracle also covers the committed tuned table (scripts/behaviours, issue 16).
target_compile_definitions(test-cdb PRIVATE PSFC_TUNED_TABLE="${PROJECT_SOURCE_DIR}/results/behaviours.json")
catch_discover_tests(test-cdb TEST_PREFIX "cdb: ")

# Its own executable: it replaces the global operator new to count allocations.
add_executable(test-cdb-alloc test_no_allocation.cpp)
target_link_libraries(test-cdb-alloc PRIVATE psfc::cdb Catch2::Catch2WithMain)
catch_discover_tests(test-cdb-alloc TEST_PREFIX "cdb: ")
