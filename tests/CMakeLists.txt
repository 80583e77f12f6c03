# Test suites: Catch2 v2 (Debian) with RapidCheck for the property tests.
find_package(Catch2 REQUIRED)
find_package(rapidcheck REQUIRED)
include(Catch)

# Where the shared MovingAI benchmark data lives (tests that need it report SKIPPED if
# it is absent): $HOCBS_BENCHMARKS at configure time, the one variable hocbs bench and
# the scripts read too, else ../shared/benchmarks beside the clone. The tests get it as
# HOCBS_BENCHMARKS in their environment (and compiled in, for running them by hand).
if(DEFINED ENV{HOCBS_BENCHMARKS})
  set(_benchmarks_default "$ENV{HOCBS_BENCHMARKS}")
else()
  set(_benchmarks_default "${PROJECT_SOURCE_DIR}/../shared/benchmarks")
endif()
set(HOCBS_BENCHMARKS "${_benchmarks_default}" CACHE PATH
    "MovingAI maps and scenarios (download from movingai.com/benchmarks/mapf)")

# Labels of the tests that run a program (ctest -L; docs/testing.md): "cli" for every
# add_test of the calling folder (the Catch suites label themselves "unit" or
# "property"), and "slow" for those named (scripts/test --fast leaves them out).
# Called at the end of each folder's CMakeLists.txt.
function(hocbs_label_cli_tests)
  cmake_parse_arguments(L "" "" "SLOW" ${ARGN})
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS _tests)
    # (A name with a ';' would come apart in the list: test names avoid it.)
    if(NOT TEST "${t}")
      message(FATAL_ERROR "hocbs_label_cli_tests: no test '${t}' (a ';' in a test name?)")
    endif()
    set_property(TEST "${t}" APPEND PROPERTY LABELS cli)
  endforeach()
  foreach(t IN LISTS L_SLOW)
    set_property(TEST "${t}" APPEND PROPERTY LABELS slow)
  endforeach()
endfunction()

add_subdirectory(validator)

# RapidCheck cases per property in ctest (sized for the 2-core CI budget); configure
# with e.g. -DHOCBS_RC_PARAMS="max_success=1000" or run the binary with RC_PARAMS set.
set(HOCBS_RC_PARAMS "max_success=60" CACHE STRING "RC_PARAMS for the property tests under ctest")

# The RapidCheck seed under ctest comes from the commit being tested: every commit
# explores new cases, and the same commit always draws the same ones, so a failure in
# a CI log reproduces by hand with the seed it prints (docs/testing.md). Override with
# -DHOCBS_RC_SEED=N; outside a git checkout the seed is 1.
set(HOCBS_RC_SEED "" CACHE STRING "RapidCheck seed under ctest (empty: derived from the git commit)")
set(_rc_seed "${HOCBS_RC_SEED}")
if(_rc_seed STREQUAL "")
  set(_rc_seed 1)
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _git_rc ERROR_QUIET)
    if(_git_rc EQUAL 0 AND _commit MATCHES "^[0-9a-f]+$")
      # The first 13 hex digits (52 bits: an exact integer in CMake's math).
      string(SUBSTRING "${_commit}" 0 13 _hex)
      math(EXPR _rc_seed "0x${_hex}" OUTPUT_FORMAT DECIMAL)
      set(_rc_seed_from " (from commit ${_commit})")
    endif()
    # Configure again when HEAD moves, so that the seed follows the commit.
    foreach(_ref .git/HEAD .git/refs/heads/main .git/packed-refs)
      if(EXISTS ${PROJECT_SOURCE_DIR}/${_ref})
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${_ref})
      endif()
    endforeach()
  endif()
endif()
set(HOCBS_RC_ENV "seed=${_rc_seed} ${HOCBS_RC_PARAMS}")
message(STATUS "RapidCheck under ctest: RC_PARAMS=\"${HOCBS_RC_ENV}\"${_rc_seed_from}")

# Solver-side suites: one executable per area, each test a ctest entry.
function(hocbs_add_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hocbs_tools Catch2::Catch2WithMain rapidcheck rapidcheck_catch)
  target_compile_definitions(${name} PRIVATE
    HOCBS_BENCHMARKS="${HOCBS_BENCHMARKS}"
    HOCBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # A test that needs the benchmark data and finds none says "SKIPPED:" (a Catch
  # warning, printed even when it passes): ctest reports it as skipped, not passed.
  # Labels (docs/testing.md): the property suite is "property", the rest "unit".
  if(name STREQUAL "property_tests")
    set(_label property)
  else()
    set(_label unit)
  endif()
  # Test cases tagged [slow] (the longest, 10 s or more under ASan) are labelled
  # "unit-slow" or "property-slow" instead (one label: Catch's discovery cannot give a
  # test two), which `-L property` still selects and `-LE slow` (--fast) leaves out.
  # ("~[.]": a test spec of exclusions alone would also select the hidden [.] cases.)
  set(_slow FALSE)
  foreach(_src IN LISTS ARGN)
    file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${_src} _text)
    if(_text MATCHES "\\[slow\\]")
      set(_slow TRUE)
    endif()
  endforeach()
  set(_props TIMEOUT 900 ENVIRONMENT "RC_PARAMS=${HOCBS_RC_ENV}" SKIP_REGULAR_EXPRESSION "SKIPPED:")
  if(_slow)
    catch_discover_tests(${name} TEST_SPEC "~[slow]~[.]" TEST_PREFIX "${name}: "
      PROPERTIES ${_props} LABELS ${_label})
    catch_discover_tests(${name} TEST_SPEC "[slow]" TEST_PREFIX "${name}: "
      PROPERTIES ${_props} LABELS ${_label}-slow)
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES ${_props} LABELS ${_label})
  endif()
endfunction()

hocbs_add_test_suite(core_tests core/grid_test.cpp core/plan_test.cpp core/feasibility_test.cpp)
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The timing program of scripts/bench-feasibility (a benchmark, not a test).
add_executable(feasibility-bench core/feasibility_bench.cpp)
target_link_libraries(feasibility-bench PRIVATE hocbs::gen)
# Its own binary: it replaces the global operator new with one that can be made to fail.
hocbs_add_test_suite(alloc_tests core/alloc_failure_test.cpp)
hocbs_add_test_suite(process_tests process/subprocess_test.cpp)
hocbs_add_test_suite(io_tests io/movingai_test.cpp io/malformed_test.cpp io/benchmarks_test.cpp
  io/text_conventions_test.cpp)

# A command-line test "PREFIX: NAME": runs COMMAND and checks its exit code (a number or
# a regex such as "0|3") and optionally STDOUT/STDERR regexes; CLEAN is removed first.
function(hocbs_expect_test prefix name exit_code)
  cmake_parse_arguments(T "" "STDERR;STDOUT;CLEAN" "COMMAND" ${ARGN})
  set(defs "-DEXIT=${exit_code}")
  foreach(opt STDERR STDOUT)
    if(T_${opt})
      list(APPEND defs "-D${opt}_MATCHES=${T_${opt}}")
    endif()
  endforeach()
  if(T_CLEAN)
    list(APPEND defs "-DCLEAN=${T_CLEAN}")
  endif()
  string(REPLACE ";" "@@" cmd "${T_COMMAND}")
  add_test(NAME "${prefix}: ${name}" COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${defs}
           -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
endfunction()

# The command line: exit codes and messages.
add_subdirectory(cli)
hocbs_add_test_suite(cbs_tests cbs/low_level_test.cpp cbs/mdd_test.cpp cbs/cbs_test.cpp
  cbs/heuristics_test.cpp cbs/head_on_test.cpp cbs/reasoning_test.cpp cbs/registry_test.cpp)
target_include_directories(cbs_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
hocbs_add_test_suite(property_tests properties/split_lemmas_test.cpp properties/optimality_test.cpp
  properties/theorem1_test.cpp properties/validator_rejects_test.cpp
  properties/reasoning_splits_test.cpp properties/regression_test.cpp properties/certificate_test.cpp
  properties/gr_crossing_test.cpp)
target_include_directories(property_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
hocbs_add_test_suite(gen_tests gen/generators_test.cpp)
hocbs_add_test_suite(bench_tests bench/suite_test.cpp bench/results_test.cpp bench/side_by_side_test.cpp)
target_include_directories(bench_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# hocbs bench end to end: the smoke suite, report, resume, the GNU parallel path.
add_subdirectory(bench)
# hocbs audit solver|crosscheck|claim: the C++ API and the command line.
add_subdirectory(audit)
add_subdirectory(render)
add_subdirectory(layers)
add_subdirectory(format)
add_subdirectory(install)

hocbs_label_cli_tests()
