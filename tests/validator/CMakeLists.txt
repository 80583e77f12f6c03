# Tests of the independent validator: `ctest -R validator` runs them all.
#   validator-tests   Catch2 + RapidCheck unit and property tests (one ctest each)
#   validator.cli.*   mapf-validate on the files in data/, with exact exit codes
#   validator.certify.cli.*  mapf-certify on the certificates in data/cert/, likewise
#   validator.independence*  validator/ shares no code with src/ (and the check can fail)
set(MAPFV_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

add_executable(validator-tests
  test_map.cpp
  test_scen.cpp
  test_plan_formats.cpp
  test_check.cpp
  test_oracle.cpp
  test_benchmarks.cpp
  test_certify_sha256.cpp
  test_certify_search.cpp
  test_certify_mdd.cpp
  test_certify_cover.cpp
  test_certify_certificates.cpp
  test_certify_soundness.cpp
)
target_link_libraries(validator-tests PRIVATE mapfv Catch2::Catch2WithMain rapidcheck
                      rapidcheck_catch)
target_compile_definitions(validator-tests PRIVATE MAPFV_TEST_DATA="${MAPFV_TEST_DATA}")
# The cases tagged [slow] are labelled "unit-slow" (scripts/test --fast leaves them out).
foreach(spec "~[slow]~[.]" "[slow]")
  set(labels unit)
  if(spec STREQUAL "[slow]")
    set(labels unit-slow)
  endif()
  catch_discover_tests(validator-tests TEST_SPEC "${spec}"
    TEST_PREFIX "validator."
    PROPERTIES ENVIRONMENT "HOCBS_BENCHMARKS=${HOCBS_BENCHMARKS}" LABELS ${labels}
               SKIP_REGULAR_EXPRESSION "SKIPPED:")
endforeach()

# The generator of the speed benchmark (scripts/bench-validator), also smoke-tested.
add_executable(validator-bench-gen bench_gen.cpp)
target_link_libraries(validator-bench-gen PRIVATE mapfv)
add_test(NAME validator.bench_gen.smoke
  COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:validator-bench-gen>
          -DEXE=$<TARGET_FILE:mapf-validate> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bench-smoke
          -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke.cmake)

# CLI tests: mapf-validate ARGS... must exit with EXIT and print what matches (and,
# with ABSENT, must not print that on stdout).
function(validator_cli name exit_code stdout_regex)
  cmake_parse_arguments(CLI "" "STDERR;ABSENT" "ARGS" ${ARGN})
  add_test(NAME validator.cli.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:mapf-validate> "-DARGS=${CLI_ARGS}"
            -DEXPECT_EXIT=${exit_code} "-DEXPECT_STDOUT=${stdout_regex}"
            "-DEXPECT_STDERR=${CLI_STDERR}" "-DEXPECT_ABSENT=${CLI_ABSENT}"
            -DWORKDIR=${MAPFV_TEST_DATA}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  set_tests_properties(validator.cli.${name} PROPERTIES LABELS validator)
endfunction()
include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)

# The same for mapf-certify, run in data/cert/ (certificates written by hand).
function(certify_cli name exit_code stdout_regex)
  cmake_parse_arguments(CLI "" "STDERR" "ARGS" ${ARGN})
  add_test(NAME validator.certify.cli.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:mapf-certify> "-DARGS=${CLI_ARGS}"
            -DEXPECT_EXIT=${exit_code} "-DEXPECT_STDOUT=${stdout_regex}"
            "-DEXPECT_STDERR=${CLI_STDERR}" -DWORKDIR=${MAPFV_TEST_DATA}/cert
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  set_tests_properties(validator.certify.cli.${name} PROPERTIES LABELS validator)
endfunction()
include(${CMAKE_CURRENT_SOURCE_DIR}/certify_cli_tests.cmake)

# Independence: the real tree passes; two planted violations must be caught.
get_filename_component(MAPFV_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
add_test(NAME validator.independence
  COMMAND ${CMAKE_COMMAND} -DROOT=${MAPFV_ROOT} -P ${MAPFV_ROOT}/validator/cmake/check_independence.cmake)
set(planted_include "validator/main.cpp:3 includes \"core/grid.hpp\", which is a header of src/")
set(planted_link "validator/CMakeLists.txt links hocbs_lib, a target of src/")
foreach(bad include link)
  add_test(NAME validator.independence.detects_${bad}
    COMMAND ${CMAKE_COMMAND} -DROOT=${MAPFV_TEST_DATA}/independence/bad-${bad}
            -P ${MAPFV_ROOT}/validator/cmake/check_independence.cmake)
  # Passes only if the check fails with its own message about the planted violation.
  set_tests_properties(validator.independence.detects_${bad} PROPERTIES
    PASS_REGULAR_EXPRESSION "validator independence violated:[ \n]*${planted_${bad}}")
endforeach()
set_tests_properties(validator.independence validator.independence.detects_include
  validator.independence.detects_link PROPERTIES LABELS validator)

hocbs_label_cli_tests()
