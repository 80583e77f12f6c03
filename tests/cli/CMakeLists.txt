# Command-line tests: exit codes and the one-line error messages.
set(INST ${PROJECT_SOURCE_DIR}/instances)

function(hocbs_cli_test name exit_code)
  hocbs_expect_test("cli" "${name}" "${exit_code}" ${ARGN})
endfunction()

hocbs_cli_test("info prints the summary of the demo instance" 0
  COMMAND $<TARGET_FILE:hocbs> info -m ${INST}/corridor-pocket.map -a ${INST}/corridor-pocket.scen -k 2
  STDOUT "free cells.*agents: 2.*lower bound \\(sum of individual shortest paths\\): 12")
hocbs_cli_test("a missing map exits 2 naming the file" 2
  COMMAND $<TARGET_FILE:hocbs> info -m missing.map -a x.scen -k 3
  STDERR "^hocbs: missing.map: cannot open file: No such file or directory\n$")
hocbs_cli_test("a start on an obstacle exits 2 with its line" 2
  COMMAND $<TARGET_FILE:hocbs> info -m ${CMAKE_CURRENT_SOURCE_DIR}/data/obstacle.map -a ${CMAKE_CURRENT_SOURCE_DIR}/data/start-on-obstacle.scen -k 2
  STDERR "start-on-obstacle.scen:3: start \\(1,1\\) is on an obstacle")
hocbs_cli_test("an unknown option exits 2" 2
  COMMAND $<TARGET_FILE:hocbs> info --frobnicate)
hocbs_cli_test("no subcommand exits 2" 2 COMMAND $<TARGET_FILE:hocbs>)
hocbs_cli_test("--help exits 0" 0 COMMAND $<TARGET_FILE:hocbs> --help STDOUT "info")

# The hostile-input suite (docs/input.md): a table of malformed, adversarial and unlucky
# inputs and faults, for every subcommand each class applies to, run by hostile_runner
# (one ctest entry per class; `hostile_runner CASES --list` prints every case).
find_package(nlohmann_json 3 REQUIRED)
add_executable(hostile_runner hostile_runner.cpp)
target_link_libraries(hostile_runner PRIVATE nlohmann_json::nlohmann_json)
set(HOCBS_HOSTILE_GROUPS overwrite limits numbers special-files text faults zero-cases output)
string(REPLACE ";" "," _hostile_groups "${HOCBS_HOSTILE_GROUPS}")
set(_hostile_sanitized "")
if(HOCBS_SANITIZE)
  set(_hostile_sanitized --sanitized)
endif()
# The numbers group (every numeric option x every bad value, some 900 processes) runs
# in four interleaved shards, so that ctest -j spreads it.
function(hocbs_hostile_test name group)
  add_test(NAME "hostile: ${name}"
           COMMAND hostile_runner ${CMAKE_CURRENT_SOURCE_DIR}/hostile/cases.json
                   --hocbs $<TARGET_FILE:hocbs> --validate $<TARGET_FILE:mapf-validate>
                   --fixtures ${CMAKE_CURRENT_SOURCE_DIR}/hostile/fixtures
                   --group ${group} --groups ${_hostile_groups} ${_hostile_sanitized} ${ARGN})
  set_tests_properties("hostile: ${name}" PROPERTIES TIMEOUT 900 LABELS cli)
endfunction()
foreach(group ${HOCBS_HOSTILE_GROUPS})
  if(group STREQUAL "numbers")
    foreach(shard 1 2 3 4)
      hocbs_hostile_test("numbers (${shard}/4)" numbers --shard ${shard}/4)
    endforeach()
  else()
    hocbs_hostile_test("${group}" ${group})
  endif()
endforeach()

hocbs_label_cli_tests(SLOW
  "hostile: text"
  "hostile: special-files"
  "hostile: overwrite"
  "hostile: limits"
  "hostile: faults"
  "hostile: numbers (1/4)"
  "hostile: numbers (2/4)"
  "hostile: numbers (3/4)"
  "hostile: numbers (4/4)"
)
