# Install test: `cmake --install` this build into a fresh prefix, then configure, build and run
# a tiny consumer project that uses find_package(psfc), links every exported library and runs a
# short staged experiment through psfc::run. A sanitizer build's
# libraries need the sanitizer runtime, so the consumer is compiled and linked with the same
# -fsanitize flags (and then runs instrumented too).
set(_psfc_consumer_flags "")
if(PSFC_SANITIZE)
  set(_psfc_consumer_flags "-fsanitize=${PSFC_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all")
endif()
add_test(NAME "install: consumer builds against the installed tree"
  COMMAND ${CMAKE_COMMAND}
    -DPSFC_BUILD_DIR=${CMAKE_BINARY_DIR}
    -DPSFC_CONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DPSFC_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DPSFC_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DPSFC_GENERATOR=${CMAKE_GENERATOR}
    -DPSFC_BUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DPSFC_CONSUMER_FLAGS=${_psfc_consumer_flags}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties("install: consumer builds against the installed tree" PROPERTIES TIMEOUT 600)
