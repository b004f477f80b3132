# tests/io: libio's strict JSON reader and atomic writes.
add_executable(test-io test_json_reader.cpp)
target_link_libraries(test-io PRIVATE psfc::io Catch2::Catch2WithMain)
catch_discover_tests(test-io TEST_PREFIX "io: ")
