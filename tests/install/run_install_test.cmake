# cmake -P script: install, configure + build the consumer, run it. Every step in a fresh,
# unique directory so parallel or repeated runs cannot see each other's leftovers.
foreach(var PSFC_BUILD_DIR PSFC_CONSUMER_DIR PSFC_WORK_DIR PSFC_CXX_COMPILER PSFC_GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_install_test.cmake: ${var} is not set")
  endif()
endforeach()
if(NOT PSFC_BUILD_TYPE)
  set(PSFC_BUILD_TYPE Release)
endif()
string(RANDOM LENGTH 8 _tag)
set(_root ${PSFC_WORK_DIR}/${_tag})
file(REMOVE_RECURSE ${_root})
file(MAKE_DIRECTORY ${_root})
set(_prefix ${_root}/prefix)
set(_build ${_root}/build)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${what} failed (${rc})\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("cmake --install" ${CMAKE_COMMAND} --install ${PSFC_BUILD_DIR} --prefix ${_prefix})
if(NOT EXISTS ${_prefix}/include/psfc/pso/pso.hpp)
  message(FATAL_ERROR "install test: headers missing under ${_prefix}/include/psfc/pso")
endif()
run_step("configuring the consumer" ${CMAKE_COMMAND} -S ${PSFC_CONSUMER_DIR} -B ${_build}
  -G ${PSFC_GENERATOR}
  -DCMAKE_CXX_COMPILER=${PSFC_CXX_COMPILER}
  -DCMAKE_BUILD_TYPE=${PSFC_BUILD_TYPE}
  "-DCMAKE_CXX_FLAGS=${PSFC_CONSUMER_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${PSFC_CONSUMER_FLAGS}"
  -DCMAKE_PREFIX_PATH=${_prefix}
  -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
run_step("building the consumer" ${CMAKE_COMMAND} --build ${_build})
run_step("running the consumer" ${_build}/psfc-consumer)
message(STATUS "${step_output}")
file(REMOVE_RECURSE ${_root})
