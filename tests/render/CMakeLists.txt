# hocbs render and hocbs convert: the library (Catch2) and the command line.
hocbs_add_test_suite(render_tests svg_test.cpp convert_test.cpp)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The command line: exit codes and messages (tests/cli/expect.cmake), and multi-step
# checks (cli_steps.cmake) that parse the SVG with python3's XML parser when present.
find_program(HOCBS_PYTHON3 python3)
set(RENDER_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(RENDER_INST ${PROJECT_SOURCE_DIR}/instances)

function(hocbs_render_cli_test name exit_code)
  hocbs_expect_test("render-cli" "${name}" "${exit_code}" ${ARGN})
endfunction()

function(hocbs_render_cli_steps name case)
  add_test(NAME "render-cli: ${name}" COMMAND ${CMAKE_COMMAND} -DCASE=${case}
           -DHOCBS=$<TARGET_FILE:hocbs> -DMAPFV=$<TARGET_FILE:mapf-validate>
           -DINST=${RENDER_INST} -DDATA=${RENDER_DATA} -DPYTHON=${HOCBS_PYTHON3}
           -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/${case}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_steps.cmake)
endfunction()

set(H $<TARGET_FILE:hocbs>)
set(CP -m ${RENDER_INST}/corridor-pocket.map -a ${RENDER_INST}/corridor-pocket.scen)

hocbs_render_cli_steps("render: static, at a time, animated: well-formed XML, one path per agent" render)
hocbs_render_cli_steps("convert: json, lacam, cbsh, tracker and back give the same plan" convert-chain)
hocbs_render_cli_steps("render and convert never overwrite an input file" no-overwrite)

hocbs_render_cli_test("render of an invalid plan marks the conflict and says so" 0
  COMMAND ${H} render ${CP} -k 2 --plan ${RENDER_DATA}/corridor-pocket-swap.json -o swap.svg
  STDOUT "^wrote swap.svg \\([0-9]+ bytes\\): 1 violation\\(s\\), highlighted; the first: vertex conflict: agents 0 and 1 both at \\(3,1\\) at t=3\n$")
hocbs_render_cli_test("render: a missing plan file exits 2 naming it" 2
  COMMAND ${H} render ${CP} -k 2 --plan missing.json -o out.svg
  STDERR "^hocbs: missing.json: cannot open file: No such file or directory\n$")
hocbs_render_cli_test("render: a missing map exits 2 naming it" 2
  COMMAND ${H} render -m missing.map -a x.scen -k 2 -o out.svg
  STDERR "^hocbs: missing.map: cannot open file")
hocbs_render_cli_test("render: a plan for a different number of agents exits 2" 2
  COMMAND ${H} render ${CP} -k 1 --plan ${RENDER_DATA}/corridor-pocket.cbsh.txt -o out.svg
  STDERR "corridor-pocket.cbsh.txt: the plan has 2 paths but the instance has 1 agent \\(-k\\)\n$")
hocbs_render_cli_test("render: content in no known plan format exits 2 with its line" 2
  COMMAND ${H} render ${CP} -k 2 --plan ${RENDER_DATA}/not-a-plan.txt -o out.svg
  STDERR "not-a-plan.txt:1: cannot tell the plan format from 'hello world'")
hocbs_render_cli_test("render: a malformed plan exits 2 with its line" 2
  COMMAND ${H} render ${CP} -k 2 --plan ${RENDER_DATA}/broken.lacam.txt -o out.svg
  STDERR "broken.lacam.txt:4: ")
hocbs_render_cli_test("render: an unknown plan format exits 2" 2
  COMMAND ${H} render ${CP} -k 2 --plan ${RENDER_DATA}/corridor-pocket.cbsh.txt --from yaml -o out.svg
  STDERR "--from: yaml not in")
hocbs_render_cli_test("render: --time and --animate exclude each other" 2
  COMMAND ${H} render ${CP} -k 2 -o out.svg --time 3 --animate STDERR "excludes")
hocbs_render_cli_test("render: the output may not be the map" 2
  COMMAND ${H} render ${CP} -k 2 -o ${RENDER_INST}/corridor-pocket.map
  STDERR "refusing to overwrite the input file")
hocbs_render_cli_test("convert prints CBSH2-RTC paths in (row, column) order" 0
  COMMAND ${H} convert ${RENDER_DATA}/corridor-pocket.tracker.txt --to cbsh ${CP} -k 2
  STDOUT "^Agent 0: \\(1,0\\)->\\(1,1\\)->\\(1,2\\)->\\(1,2\\)->\\(1,3\\)->")
hocbs_render_cli_test("convert: tracker input without the instance exits 2" 2
  COMMAND ${H} convert ${RENDER_DATA}/corridor-pocket.tracker.txt --to json
  STDERR "corridor-pocket.tracker.txt: MAPF Tracker action strings are relative to the agents' starts: give the instance \\(-m MAP -a SCEN -k K\\)\n$")
hocbs_render_cli_test("convert: an unknown output format exits 2" 2
  COMMAND ${H} convert ${RENDER_DATA}/corridor-pocket.cbsh.txt --to png STDERR "--to: png not in")
hocbs_render_cli_test("convert: a missing plan file exits 2 naming it" 2
  COMMAND ${H} convert missing.txt --to json
  STDERR "^hocbs: missing.txt: cannot open file: No such file or directory\n$")
hocbs_render_cli_test("convert: a plan for a different number of agents exits 2" 2
  COMMAND ${H} convert ${RENDER_DATA}/corridor-pocket.cbsh.txt --to lacam ${CP} -k 1
  STDERR "the plan has 2 paths but the instance has 1 agent \\(-k\\)")
hocbs_render_cli_test("convert: -m needs -a and -k" 2
  COMMAND ${H} convert ${RENDER_DATA}/corridor-pocket.cbsh.txt --to lacam -m ${RENDER_INST}/corridor-pocket.map
  STDERR "requires")
hocbs_render_cli_test("convert: a malformed plan exits 2 with its line" 2
  COMMAND ${H} convert ${RENDER_DATA}/broken.lacam.txt --to json STDERR "broken.lacam.txt:4: ")
# convert checks the plan with the validator: a warning by default, a refusal with --check.
set(SWAP ${RENDER_DATA}/corridor-pocket-swap.json)
set(OBSTACLE ${RENDER_DATA}/corridor-pocket-obstacle.json)
hocbs_render_cli_test("convert warns about an invalid plan and still writes it" 0
  COMMAND ${H} convert ${SWAP} --to cbsh ${CP} -k 2
  STDOUT "^Agent 0: \\(1,0\\)->"
  STDERR "^hocbs: warning: [^\n]*corridor-pocket-swap.json is not a valid plan for the instance: vertex conflict: agents 0 and 1 both at \\(3,1\\) at t=3; converted anyway \\(--check refuses invalid plans\\)\n$")
hocbs_render_cli_test("convert --check refuses an invalid plan with exit 1 and writes nothing" 1
  COMMAND ${H} convert ${SWAP} --to cbsh ${CP} -k 2 --check
  STDOUT "^$"
  STDERR "^hocbs: [^\n]*corridor-pocket-swap.json is not a valid plan for the instance: vertex conflict: agents 0 and 1 both at \\(3,1\\) at t=3; nothing written \\(--check\\)\n$")
hocbs_render_cli_test("convert without the instance still finds a conflict between agents" 0
  COMMAND ${H} convert ${SWAP} --to lacam
  STDOUT "^agents=2\n"
  STDERR "^hocbs: warning: [^\n]*corridor-pocket-swap.json is not a valid plan: vertex conflict: agents 0 and 1 both at \\(3,1\\) at t=3 \\(found without the instance\\); converted anyway")
hocbs_render_cli_test("convert --check finds an obstacle with the instance" 1
  COMMAND ${H} convert ${OBSTACLE} --to cbsh ${CP} -k 2 --check
  STDERR "is not a valid plan for the instance: obstacle: agent 1 at \\(5,0\\) at t=2 is on a blocked cell '@'; nothing written")
hocbs_render_cli_test("convert --check without the instance says what it checked" 0
  COMMAND ${H} convert ${OBSTACLE} --to cbsh --check
  STDOUT "^Agent 0: \\(1,0\\)->"
  STDERR "^hocbs: note: without the instance \\(-m MAP -a SCEN -k K\\), --check checked only the moves, the conflicts between agents and the plan's own claims\n$")
hocbs_render_cli_test("convert of a valid plan says nothing on stderr" 0
  COMMAND ${H} convert ${RENDER_DATA}/corridor-pocket.cbsh.txt --to json ${CP} -k 2 --check
  STDOUT "\"paths\"" STDERR "^$")
hocbs_render_cli_steps("convert --check -o leaves no file for an invalid plan" convert-check)

hocbs_label_cli_tests()
