# The solver audit: the C++ API suite, and `hocbs audit solver|crosscheck|claim` end to
# end with the toy solvers of data/ (shell scripts; one broken in each way).
hocbs_add_test_suite(audit_tests solver_audit_test.cpp)

set(AUDIT_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(AUDIT_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
set(AUDIT_INST ${PROJECT_SOURCE_DIR}/instances)

# Like tests/cli: exit code (a regex: "0|3" when runs may time out) and regexes on
# stdout/stderr; CLEAN names a path removed first.
function(hocbs_audit_cli_test name exit_code)
  hocbs_expect_test("audit cli" "${name}" "${exit_code}" ${ARGN})
  set_tests_properties("audit cli: ${name}" PROPERTIES TIMEOUT 300)
endfunction()

set(HOCBS $<TARGET_FILE:hocbs>)
set(TOY "sh ${AUDIT_DATA}")
set(ARGS "${HOCBS} {map} {scen} {k} {out}")

# hocbs solve cannot prove the infeasible instances infeasible: it runs to its node
# limit there (which passes, as no plan is returned), so the limit is kept small.
hocbs_audit_cli_test("audit solver passes hocbs solve through its CLI" "0|3"
  COMMAND ${HOCBS} audit solver --cmd "${HOCBS} solve -m {map} -a {scen} -k {k} --paths {out} --format json --solver ICBS+h --node-limit 300 -q -t {time}"
          --count 20 --seed 1 -q
  STDOUT "(PASSED|TIMEOUTS): 20 instances: .* 0 failed")
hocbs_audit_cli_test("audit solver catches garbage output and shrinks it to one agent" 1
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/garbage.sh ${ARGS}" --count 5 --json -q
  STDOUT "\"agents\": 1,.*\"verdict\": \"garbage\"")
hocbs_audit_cli_test("audit solver catches a suboptimal plan" 1
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/suboptimal.sh ${ARGS}" --count 30 --json -q
  STDOUT "\"agents\": 1,.*\"free_cells\": 2,.*\"verdict\": \"suboptimal\"")
hocbs_audit_cli_test("audit solver --expect feasible accepts the suboptimal plans" "0|3"
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/suboptimal.sh ${ARGS}" --expect feasible --count 15 -q
  STDOUT ": 15 instances: .* 0 failed")
hocbs_audit_cli_test("audit solver catches a solver that ignores conflicts, small counterexample" 1
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/ignores_conflicts.sh ${ARGS}" --count 40 --json -q
  STDOUT "\"agents\": [23],.*\"free_cells\": ([2-9]|1[012]),.*\"verdict\": \"(invalid|plan_for_infeasible)\"")
hocbs_audit_cli_test("audit solver catches a crash on 1-row maps" 1
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/crash_one_row.sh ${ARGS}" --count 40 --json -q
  STDOUT "\"height\": 1,.*\"verdict\": \"crash\"")
hocbs_audit_cli_test("audit solver catches a plan for an infeasible instance" 1
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/plan_for_infeasible.sh ${ARGS}" --count 60 -q
  STDOUT "FAILED: .*plan_for_infeasible: returned a plan for an instance without solution")
add_test(NAME "audit cli: audit solver --keep saves the counterexample, never overwriting"
  COMMAND ${CMAKE_COMMAND} -DHOCBS=${HOCBS} -DTOY=${AUDIT_DATA}/garbage.sh -DDIR=${AUDIT_OUT}/keep
          -P ${CMAKE_CURRENT_SOURCE_DIR}/keep_twice.cmake)
hocbs_audit_cli_test("audit solver rejects a template without {out}" 2
  COMMAND ${HOCBS} audit solver --cmd "solver {map} {scen}"
  STDERR "^hocbs: --cmd: the command template has no \\{out\\} placeholder")
hocbs_audit_cli_test("audit solver rejects --max-size 7x7" 2
  COMMAND ${HOCBS} audit solver --cmd "s {map} {scen} {out}" --max-size 7x7 STDERR "--max-size")
hocbs_audit_cli_test("audit solver rejects --expect bounded:0.5" 2
  COMMAND ${HOCBS} audit solver --cmd "s {map} {scen} {out}" --expect bounded:0.5 STDERR "--expect")

hocbs_audit_cli_test("audit crosscheck: safe variants agree with the oracle" 0
  COMMAND ${HOCBS} audit crosscheck --solvers ICBS,ICBS+h --count 25 --node-limit 500 -q --keep ${AUDIT_OUT}/regression
  STDOUT "PASSED: 25 instances")
hocbs_audit_cli_test("audit crosscheck catches the split without additional nodes" 1
  COMMAND ${HOCBS} audit crosscheck --solvers ICBS+h!unsafe:no-additional-nodes --count 300 --node-limit 1000 -q
          --keep ${AUDIT_OUT}/regression
  STDOUT "suboptimal.*kept: [^ ]*crosscheck-ICBS-h-unsafe-no-additional-nodes[-0-9]*\\.map")
hocbs_audit_cli_test("audit crosscheck --complete catches the dropped constraint" 1
  COMMAND ${HOCBS} audit crosscheck --solvers CBS!unsafe:dropped-constraint --complete --count 100 --node-limit 300 -q
          --max-agents 3 --keep ${AUDIT_OUT}/regression
  STDOUT "incomplete")
hocbs_audit_cli_test("audit crosscheck rejects an unknown variant" 2
  COMMAND ${HOCBS} audit crosscheck --solvers ICBS,XYZ STDERR "unknown solver variant 'XYZ'")

set(CP -m ${AUDIT_INST}/corridor-pocket.map -a ${AUDIT_INST}/corridor-pocket.scen -k 2)
hocbs_audit_cli_test("audit claim confirms an optimal plan" 0
  COMMAND ${HOCBS} audit claim ${CP} --plan ${AUDIT_DATA}/corridor-pocket.optimal.cbsh
  STDOUT "confirmed: SOC [0-9]+ is optimal")
hocbs_audit_cli_test("audit claim refutes a suboptimal plan and writes a cheaper witness" 1
  COMMAND ${HOCBS} audit claim ${CP} --plan ${AUDIT_DATA}/corridor-pocket.slow.tracker --witness ${AUDIT_OUT}/witness.tracker
  CLEAN ${AUDIT_OUT}/witness.tracker
  STDOUT "refuted: .*witness \\(a cheaper plan\\): ")
hocbs_audit_cli_test("audit claim rejects a wrong claimed SOC" 1
  COMMAND ${HOCBS} audit claim ${CP} --plan ${AUDIT_DATA}/corridor-pocket.optimal.cbsh --claimed-soc 5
  STDOUT "invalid: the plan is invalid: .*claimed")
hocbs_audit_cli_test("audit claim rejects a colliding plan" 1
  COMMAND ${HOCBS} audit claim ${CP} --plan ${AUDIT_DATA}/corridor-pocket.collision.json --json
  STDOUT "\"verdict\": \"invalid\"")
hocbs_audit_cli_test("audit claim: an unreadable plan exits 2 with file and line" 2
  COMMAND ${HOCBS} audit claim ${CP} --plan ${AUDIT_DATA}/garbage.sh
  STDERR "^hocbs: .*garbage.sh(:[0-9]+)?: ")
