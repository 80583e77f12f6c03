# Command-line tests: exit codes and the one-line error messages.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
set(INST ${PROJECT_SOURCE_DIR}/instances)

function(hocbs_cli_test name exit_code)
  cmake_parse_arguments(T "" "STDERR;STDOUT" "COMMAND" ${ARGN})
  set(defs -DEXIT=${exit_code})
  if(T_STDERR)
    list(APPEND defs "-DSTDERR_MATCHES=${T_STDERR}")
  endif()
  if(T_STDOUT)
    list(APPEND defs "-DSTDOUT_MATCHES=${T_STDOUT}")
  endif()
  string(REPLACE ";" "@@" cmd "${T_COMMAND}")
  add_test(NAME "cli: ${name}" COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${defs}
           -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${EXPECT})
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
