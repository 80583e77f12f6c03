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
