# hocbs bench end to end, through the program: the smoke suite (rows, statuses, every
# plan validated), report, --resume, and the job list run by GNU parallel + merge.
set(BENCH_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli.cmake)
set(BENCH_OUT ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set(SMOKE ${PROJECT_SOURCE_DIR}/instances/suites/smoke.json)

function(hocbs_bench_test name mode)
  add_test(NAME "bench: ${name}" COMMAND ${CMAKE_COMMAND} -DHOCBS=$<TARGET_FILE:hocbs> -DSUITE=${SMOKE}
           -DOUT=${BENCH_OUT} -DMODE=${mode} -P ${BENCH_SCRIPT})
  set_tests_properties("bench: ${name}" PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "SKIPPED:" ${ARGN})
endfunction()

hocbs_bench_test("the smoke suite runs, every row optimal and validated" run
  FIXTURES_SETUP bench_smoke)
hocbs_bench_test("report writes plots and the Table 1 style comparison" report
  FIXTURES_REQUIRED bench_smoke)
hocbs_bench_test("--resume runs only the missing rows" resume
  FIXTURES_REQUIRED bench_smoke)
hocbs_bench_test("the job list runs under GNU parallel and merges to the same results" parallel
  FIXTURES_REQUIRED bench_smoke)
hocbs_bench_test("a suite with a missing benchmark folder exits 2 and says where to get the data" missing
  )
add_test(NAME "bench: --cbsh2rtc runs it side by side, validates its plans and compares (a stand-in)"
         COMMAND ${CMAKE_COMMAND} -DHOCBS=$<TARGET_FILE:hocbs> -DSUITE=${CMAKE_CURRENT_SOURCE_DIR}/data/vs-suite.json
                 -DFAKE=${PROJECT_SOURCE_DIR}/tests/support/fake_cbsh2rtc.sh -DOUT=${CMAKE_CURRENT_BINARY_DIR}/vs
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/vs_cbsh2rtc.cmake)
set_tests_properties("bench: --cbsh2rtc runs it side by side, validates its plans and compares (a stand-in)"
                     PROPERTIES TIMEOUT 600)

add_test(NAME "bench: make-wide-suite calibrates k per map, skips scens unsolved at a smaller k, resumes from its cache (a stand-in)"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_wide_suite_test.sh ${PROJECT_SOURCE_DIR}/scripts/make-wide-suite
                 ${CMAKE_CURRENT_BINARY_DIR}/make-wide-suite $<TARGET_FILE:hocbs>)
set_tests_properties("bench: make-wide-suite calibrates k per map, skips scens unsolved at a smaller k, resumes from its cache (a stand-in)"
                     PROPERTIES TIMEOUT 300)

# hocbs gen and bench run-one through the command line (hocbs_cli_test: tests/cli).
set(EXPECT ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
hocbs_cli_test("gen random writes the paper's 20x20 grid with 30% obstacles" 0
  COMMAND $<TARGET_FILE:hocbs> gen random --width 20 --height 20 --obstacles 0.3 --agents 30 --seed 1
          -o ${CMAKE_CURRENT_BINARY_DIR}/gen/r20
  STDOUT "^random-20x20-o30-k30-s1: 20x20, 280 free cells, 30 agents -> ")
hocbs_cli_test("gen output reads back as an instance" 0
  COMMAND $<TARGET_FILE:hocbs> info -m ${CMAKE_CURRENT_BINARY_DIR}/gen/r20.map -a ${CMAKE_CURRENT_BINARY_DIR}/gen/r20.scen -k 30
  STDOUT "agents: 30")
set_tests_properties("cli: gen output reads back as an instance" PROPERTIES
  DEPENDS "cli: gen random writes the paper's 20x20 grid with 30% obstacles")
hocbs_cli_test("gen with more agents than cells exits 2 and says why" 2
  COMMAND $<TARGET_FILE:hocbs> gen empty --width 3 --height 3 -k 9 -o ${CMAKE_CURRENT_BINARY_DIR}/gen/full
  STDERR "^hocbs: gen empty: 9 agents need at least 10 free cells in the grid, there are 9\n$")
hocbs_cli_test("bench run-one prints a validated CSV row" 0
  COMMAND $<TARGET_FILE:hocbs> bench run-one --map ${PROJECT_SOURCE_DIR}/instances/swap-2x3.map
          --scen ${PROJECT_SOURCE_DIR}/instances/swap-2x3.scen -k 2 --solver CBS
  STDOUT "^suite,map,scen,.*\nadhoc,swap-2x3,[^\n]*,2,CBS,optimal,1,")
hocbs_cli_test("bench with a malformed suite exits 2 naming the file and line" 2
  COMMAND $<TARGET_FILE:hocbs> bench ${PROJECT_SOURCE_DIR}/tests/bench/data/bad-suite.json -o x.csv
  STDERR "^hocbs: [^\n]*bad-suite.json:4: invalid JSON: ")

hocbs_label_cli_tests(SLOW
  "bench: --cbsh2rtc runs it side by side, validates its plans and compares (a stand-in)"
  "bench: the job list runs under GNU parallel and merges to the same results"
)
