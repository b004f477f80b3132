# The Python module psfc (pybind11): build/python/psfc/ holds __init__.py and the compiled
# _psfc, so PYTHONPATH=build/python imports it; `cmake --install` puts the package into
# PSFC_PYTHON_INSTALL_DIR under the prefix. The libraries are static, so the module carries them.
# NO_EXTRAS: no link-time optimisation (nor stripping), like the rest of the build.
pybind11_add_module(_psfc MODULE NO_EXTRAS
  src/module.cpp
  src/json_convert.cpp
  src/pso.cpp
  src/fields.cpp
  src/controller.cpp
  src/evaluate.cpp
  src/experiment.cpp)
target_link_libraries(_psfc PRIVATE psfc::run psfc::eval psfc::cdb psfc::pso psfc::io)
set_target_properties(_psfc PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/psfc)
configure_file(psfc/__init__.py ${PROJECT_BINARY_DIR}/python/psfc/__init__.py COPYONLY)

set(PSFC_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
  CACHE STRING "Where cmake --install puts the Python package psfc (relative: under the prefix)")
install(TARGETS _psfc LIBRARY DESTINATION ${PSFC_PYTHON_INSTALL_DIR}/psfc COMPONENT python)
install(FILES psfc/__init__.py DESTINATION ${PSFC_PYTHON_INSTALL_DIR}/psfc COMPONENT python)

# The pytest suite (tests/python) as one ctest: the module from this build, and the build's
# tools (PSFC_BIN_DIR) to compare against psfc-eval --json and psfc-optimize.
if(BUILD_TESTING AND NOT PSFC_FUZZ)
  add_test(NAME "python: pytest tests/python"
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("python: pytest tests/python" PROPERTIES
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${PROJECT_BINARY_DIR}/python;PSFC_BIN_DIR=${PROJECT_BINARY_DIR}/bin;PSFC_SOURCE_DIR=${PROJECT_SOURCE_DIR};PSFC_BUILD_DIR=${PROJECT_BINARY_DIR};PSFC_CMAKE=${CMAKE_COMMAND};PSFC_PYTHON_INSTALL_DIR=${PSFC_PYTHON_INSTALL_DIR}"
    TIMEOUT 300)
endif()
