# The loaders' fuzz targets (issue 7), one source per loader. Two ways to build them:
#  - PSFC_FUZZ=ON (clang; the top-level CMakeLists.txt then instruments everything with
#    fuzzer-no-link + ASan + UBSan and adds only this folder): libFuzzer executables
#    fuzz-<loader>, built by the target psfc-fuzzers and run by tests/fuzz/run (scripts/test).
#  - otherwise (any compiler, part of the test suite): replay-<loader> executables that feed
#    the same target the shipped files and tests/bad-inputs/<kind>/ (ctest "fuzz replay: ...").
set(_psfc_fuzz_sources
  "rule-table|fuzz_rule_table.cpp|psfc::cdb"
  "field|fuzz_field.cpp|psfc::eval"
  "world|fuzz_world.cpp|psfc::eval"
  "experiment|fuzz_experiment.cpp|psfc::run"
  "checkpoint|fuzz_checkpoint.cpp|psfc::run")
set(_psfc_replay_inputs_rule-table ${PROJECT_SOURCE_DIR}/results/ffcr.json ${PROJECT_SOURCE_DIR}/results/bbc7.json)
set(_psfc_replay_inputs_field ${PROJECT_SOURCE_DIR}/experiments/fields)
set(_psfc_replay_inputs_world ${PROJECT_SOURCE_DIR}/experiments/fields)
set(_psfc_replay_inputs_experiment ${PROJECT_SOURCE_DIR}/experiments)
# Findings that need this folder's staged experiment (the corpus's checkpoints belong to another).
set(_psfc_replay_inputs_checkpoint ${CMAKE_CURRENT_SOURCE_DIR}/findings/checkpoint)

set(_psfc_fuzzers)
foreach(entry IN LISTS _psfc_fuzz_sources)
  string(REPLACE "|" ";" entry "${entry}")
  list(GET entry 0 kind)
  list(GET entry 1 source)
  list(GET entry 2 library)
  if(PSFC_FUZZ)
    set(name fuzz-${kind})
    add_executable(${name} ${source})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    list(APPEND _psfc_fuzzers ${name})
  else()
    set(name replay-${kind})
    add_executable(${name} ${source} replay_main.cpp)
    # world fuzzes make_world on fields: its bad inputs are the field corpus.
    set(bad_kind ${kind})
    if(kind STREQUAL "world")
      set(bad_kind field)
    endif()
    add_test(NAME "fuzz replay: fuzz-${kind} on the shipped files and tests/bad-inputs/${bad_kind}"
      COMMAND ${name} ${_psfc_replay_inputs_${kind}} ${PROJECT_SOURCE_DIR}/tests/bad-inputs/${bad_kind})
  endif()
  target_link_libraries(${name} PRIVATE ${library})
  target_compile_definitions(${name} PRIVATE PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
if(PSFC_FUZZ)
  add_custom_target(psfc-fuzzers DEPENDS ${_psfc_fuzzers})
else()
  # Regression tests of the fuzzers' findings (Catch2 is found in tests/, a sibling scope).
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_executable(test-fuzz-findings test_fuzz_findings.cpp)
  target_link_libraries(test-fuzz-findings PRIVATE psfc::run Catch2::Catch2WithMain)
  target_compile_definitions(test-fuzz-findings PRIVATE PSFC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(test-fuzz-findings TEST_PREFIX "fuzz findings: ")
endif()
