cmake_minimum_required(VERSION 3.25)
project(psfc
  VERSION 0.1.0
  DESCRIPTION "Fuzzy context rules for behaviour blending, tuned by particle swarm optimisation"
  LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(CTest)
include(GNUInstallDirs)

option(PSFC_WERROR "Treat warnings as errors" OFF)
set(PSFC_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")

# Determinism: the same seed gives the same bits on every machine of this kind. No fused
# multiply-add contraction, no -ffast-math, no -march=native.
string(FIND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}" "fast-math" _psfc_fast_math)
if(NOT _psfc_fast_math EQUAL -1)
  message(FATAL_ERROR "psfc: -ffast-math breaks bit-identical results; remove it from CMAKE_CXX_FLAGS")
endif()
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(PSFC_WERROR)
  add_compile_options(-Werror)
endif()
# Sanitizer builds (scripts/test runs the whole suite with address,undefined in build-asan):
# -fno-sanitize-recover=all makes every UBSan report fatal, so a report fails its test.
if(PSFC_SANITIZE)
  add_compile_options(-fsanitize=${PSFC_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PSFC_SANITIZE})
endif()
# Fuzz builds: clang only, every library instrumented for libFuzzer with ASan + UBSan, and only
# the targets of tests/fuzz/ instead of the test suite (build the target psfc-fuzzers).
option(PSFC_FUZZ "Build the libFuzzer targets of tests/fuzz (clang) instead of the tests" OFF)
if(PSFC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "psfc: PSFC_FUZZ=ON needs clang++ (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(PSFC_SANITIZE)
    message(FATAL_ERROR "psfc: PSFC_FUZZ=ON brings its own sanitizers; leave PSFC_SANITIZE empty")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# Debian installs the C++ flavour under its own folder: ask for it by that name.
find_package(NLopt REQUIRED CONFIG NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)
find_package(CLI11 REQUIRED)
# An optional dependency's option: on by default when its package was found; asked for without
# it, an error that names the package.
macro(psfc_option_when_found name found doc packages)
  if(${found})
    option(${name} "${doc}" ON)
  else()
    option(${name} "${doc}" OFF)
    if(${name})
      message(FATAL_ERROR "psfc: ${name}=ON needs ${packages}")
    endif()
    message(STATUS "psfc: ${name} off: no ${packages} found (scripts/setup installs it)")
  endif()
endmacro()

# pagmo2 (libpagmo-dev): CMA-ES as one more baseline of psfc-baseline behaviours, on when found.
# Off in sanitizer and fuzz builds: Eigen frees memory by another rule under ASan
# (__SANITIZE_ADDRESS__ turns off its "glibc malloc is aligned" shortcut), and pagmo's inline
# destructors then free, the ASan way, Eigen vectors that the uninstrumented libpagmo allocated
# the other way (measured: a heap-buffer-overflow report in ~cmaes). Release builds agree.
if(PSFC_SANITIZE OR PSFC_FUZZ)
  message(STATUS "psfc: PSFC_PAGMO off: pagmo's Eigen members do not cross into a sanitizer build (see CMakeLists.txt)")
  set(PSFC_PAGMO OFF)
else()
  find_package(Pagmo CONFIG QUIET)
  psfc_option_when_found(PSFC_PAGMO Pagmo_FOUND "psfc-baseline behaviours offers pagmo2's CMA-ES" "pagmo2 (libpagmo-dev)")
endif()

# The Python module (python/): on when pybind11 and Python's headers are found. Debian's
# interpreter by default (/usr/bin/python3, with python3-numpy and pybind11-dev), not whatever
# python3 comes first on PATH. Off in sanitizer and fuzz builds: an instrumented extension cannot
# be loaded into the uninstrumented interpreter.
if(EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the psfc module and its tests")
endif()
if(PSFC_SANITIZE OR PSFC_FUZZ)
  message(STATUS "psfc: PSFC_PYTHON off: the Python module of a sanitizer or fuzz build could not load into the uninstrumented python")
  set(PSFC_PYTHON OFF)
else()
  find_package(Python3 COMPONENTS Interpreter Development)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  set(_psfc_python_found OFF)
  if(Python3_FOUND AND pybind11_FOUND)
    set(_psfc_python_found ON)
  endif()
  psfc_option_when_found(PSFC_PYTHON _psfc_python_found "Build the Python module psfc (pybind11)"
                         "pybind11 (pybind11-dev) and Python 3 headers (python3-dev)")
endif()

# MPI (libmpi/, the target psfc_mpi; psfc-optimize and psfc-eval under mpirun): on when MPI's
# C++ compiler support is found (scripts/setup installs Open MPI). Only MPI's C API is used, so
# the deprecated C++ bindings are skipped. Off in fuzz builds: they build only the loaders'
# fuzz targets, which never talk MPI. Off in sanitizer builds: Open MPI's plugins (MCA
# components, loaded with dlopen and closed by MPI_Finalize) leak, and LeakSanitizer reports
# them from "<unknown module>", which no suppression by library name can match (measured:
# psfc-eval under mpirun -np 2 in build-asan, 122,410 bytes in 3,359 allocations, every test
# failing). The MPI code paths are the Release suite's "mpi: ..." tests.
if(PSFC_FUZZ OR PSFC_SANITIZE)
  message(STATUS "psfc: PSFC_MPI off: Open MPI's plugins leak under the sanitizers (see CMakeLists.txt)")
  set(PSFC_MPI OFF)
else()
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX QUIET)
  psfc_option_when_found(PSFC_MPI MPI_CXX_FOUND "Build the MPI driver (libmpi, psfc-optimize and psfc-eval under mpirun)"
                         "MPI (libopenmpi-dev, openmpi-bin)")
endif()

add_subdirectory(libio)
add_subdirectory(libpso)
add_subdirectory(libcdb)
add_subdirectory(evaluator)
add_subdirectory(librun)
if(PSFC_MPI)
  add_subdirectory(libmpi)
endif()
add_subdirectory(tools)
if(PSFC_PYTHON)
  add_subdirectory(python)
endif()

if(PSFC_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(BUILD_TESTING)
  add_subdirectory(tests)
  # The fuzz targets as ctest replays of the shipped files and the bad-input corpus.
  add_subdirectory(tests/fuzz)
endif()

# --- Install: libraries, public headers, tools and a CMake package for find_package(psfc) ---
# Every library target joins the export set psfcTargets (install(TARGETS ... EXPORT psfcTargets)).
install(EXPORT psfcTargets
  NAMESPACE psfc::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/psfc)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/psfcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/psfcConfig.cmake CONTENT [[
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(nlohmann_json 3.10)
find_dependency(OpenMP COMPONENTS CXX)
find_dependency(OpenSSL COMPONENTS Crypto)
if(@PSFC_MPI@)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_dependency(MPI COMPONENTS CXX)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/psfcTargets.cmake)
]] @ONLY)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/psfcConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/psfcConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/psfc)
