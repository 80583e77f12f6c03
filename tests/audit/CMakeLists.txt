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

# Real solvers' behaviours (docs/auditing.md): a solver's own timeout, a
# slow start, a crash on infeasible instances, a solver that ignores {time}, two
# failure classes at once, and the presets.
hocbs_audit_cli_test("audit solver: a solver's own timeout ('Timeout,') is a timeout, not a failure, not shrunk" 3
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/own_timeout.sh ${ARGS}" --count 30 -q
  STDOUT "TIMEOUTS: 30 instances: [0-9]+ passed, [1-9][0-9]* timeouts, 0 skipped, 0 failed;")
hocbs_audit_cli_test("audit solver: a slow start without a plan ('solved=0') is a timeout" 3
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/slow_start.sh ${ARGS} {time}" --count 3 --timeout-per-run 0.5 -q
  STDOUT "TIMEOUTS: 3 instances: 0 passed, 3 timeouts, 0 skipped, 0 failed")
hocbs_audit_cli_test("audit solver: the slow starter passes with time enough ({time} exact)" "0|3"
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/slow_start.sh ${ARGS} {time}" --count 3 --timeout-per-run 1.5 -q
  STDOUT ": 3 instances: [1-3] passed, .* 0 failed")
hocbs_audit_cli_test("audit solver: a segfault on an instance without solution is a crash, with the solver's stderr" 1
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/segv_infeasible.sh ${ARGS}" --count 40 --no-shrink -q
  STDOUT "FAILED: .*crash: .*(SIGSEGV|signal 11)")
hocbs_audit_cli_test("audit solver --feasible-only skips the instances without solution" 0
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/segv_infeasible.sh ${ARGS}" --count 40 --feasible-only -q
  STDOUT "PASSED: 40 instances: [0-9]+ passed, 0 timeouts, [1-9][0-9]* skipped \\([1-9][0-9]* without solution\\), 0 failed")
hocbs_audit_cli_test("audit solver: a solver that ignores {time} is killed after the grace: a timeout" 3
  COMMAND ${HOCBS} audit solver --cmd "sh ${AUDIT_DATA}/ignores_time.sh {map} {scen} {k} {out}" --count 2
          --timeout-per-run 0.2 --json -q
  STDOUT "\"cases\": \\[.*\"outcome\": \"timeout\",.*\"outcome\": \"timeout\",.*\"result\": \"timeouts\"")
hocbs_audit_cli_test("audit solver --keep-going: one shrunk counterexample per failure class" 1
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/two_faults.sh ${ARGS}" --count 60 --keep-going --json -q
  STDOUT "\"counterexamples\": \\[.*\"verdict\": \"(crash|garbage)\".*\"verdict\": \"(crash|garbage)\".*\"failures_by_class\": {[^}]*\"crash\": [0-9]+,[^}]*\"garbage\": [0-9]+")
hocbs_audit_cli_test("audit solver --json: per-case results a CI job keeps" 0
  COMMAND ${HOCBS} audit solver --cmd "${TOY}/own_timeout.sh ${ARGS}" --count 2 --max-agents 2 --json -q
  STDOUT "\"cases\": \\[.*\"case\": 0,.*\"digest\": \"[0-9a-f]+\",.*\"optimum\": [0-9]+,.*\"outcome\": \"passed\",.*\"runtime_s\": .*\"seed\": 1,.*\"soc\": [0-9]+.*\"instances_per_s\"")
hocbs_audit_cli_test("audit solver --preset cbsh2rtc: its options, paths and Timeout stats" "0|3"
  COMMAND env HOCBS=${HOCBS} FAKE_CBSH2RTC_NODE_LIMIT=300 ${HOCBS} audit solver --preset cbsh2rtc
          --bin ${PROJECT_SOURCE_DIR}/tests/support/fake_cbsh2rtc.sh
          --count 25 --timeout-per-run 2 -q
  STDOUT ": 25 instances: [0-9]+ passed, .* 0 failed")
hocbs_audit_cli_test("audit solver --preset needs --bin" 2
  COMMAND ${HOCBS} audit solver --preset lacam3 STDERR "^hocbs: --bin: ")
hocbs_audit_cli_test("audit solver: an unknown preset is refused with the known ones" 2
  COMMAND ${HOCBS} audit solver --preset cbs --bin x STDERR "^hocbs: --preset: unknown solver 'cbs' \\(known: cbsh2rtc, eecbs, lacam3\\)")
hocbs_audit_cli_test("audit solver: an unknown placeholder is refused before any run" 2
  COMMAND ${HOCBS} audit solver --cmd "solver {map} {scen} {out} -n {n}"
  STDERR "^hocbs: --cmd: unknown placeholder \\{n\\} in the command template")
hocbs_audit_cli_test("audit solver: neither --cmd nor --preset" 2
  COMMAND ${HOCBS} audit solver STDERR "--cmd.*--preset")
set(SCELLS -m ${AUDIT_DATA}/s-cells.map -a ${AUDIT_DATA}/s-cells.scen -k 1 --plan ${AUDIT_DATA}/s-cells.cbsh2rtc.cbsh)
hocbs_audit_cli_test("audit claim: a CBSH2-RTC plan that avoids S cells is refuted under hocbs's blocked set" 1
  COMMAND ${HOCBS} audit claim ${SCELLS} --witness ${AUDIT_OUT}/s-cells.witness.cbsh CLEAN ${AUDIT_OUT}/s-cells.witness.cbsh
  STDOUT "refuted: SOC 6 is not optimal"
  STDERR "^hocbs: warning: a cbsh-format plan .* judged with 3 cells free that they block \\(3 'S'\\); use --preset cbsh2rtc")
hocbs_audit_cli_test("audit claim --preset cbsh2rtc judges it with CBSH2-RTC's blocked cells: confirmed" 0
  COMMAND ${HOCBS} audit claim ${SCELLS} --preset cbsh2rtc STDOUT "confirmed: SOC 6 is optimal")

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

# hocbs lint: every problem with its line; clean, errors, unreadable.
set(LINT ${AUDIT_DATA}/lint)
hocbs_audit_cli_test("lint: a clean instance exits 0" 0
  COMMAND ${HOCBS} lint ${LINT}/pocket.map ${LINT}/pocket.scen
  STDOUT "map: 7x2, 8 free cells.*sum of distances 12.*clean: 0 errors, 0 warnings")
hocbs_audit_cli_test("lint: every problem of every row, with its line" 1
  COMMAND ${HOCBS} lint ${LINT}/pocket.map ${LINT}/many-problems.scen
  STDOUT "many-problems.scen:2: warning: the scenario names the map 'x.map'.*many-problems.scen:3: warning: the same row as line 2.*many-problems.scen:4: error: the row is for a 8x2 map.*many-problems.scen:4: error: start \\(0,0\\) is on an obstacle.*many-problems.scen:4: error: goal \\(9,9\\) is outside the 7x2 map.*many-problems.scen:5: error: field 9.*many-problems.scen:5: info: agent 3 starts at its goal.*many-problems.scen:3: error: start \\(0,1\\) is also the start of agent 0 \\(line 2\\).*errors: 6 errors, 2 warnings")
hocbs_audit_cli_test("lint: rows after the first k are warnings" 0
  COMMAND ${HOCBS} lint ${LINT}/pocket.map ${LINT}/many-problems.scen -k 1
  STDOUT "warning: start \\(0,0\\) is on an obstacle \\(a row after the first 1\\).*clean: 0 errors, 6 warnings")
hocbs_audit_cli_test("lint: an instance without solution, with the reason" 1
  COMMAND ${HOCBS} lint ${LINT}/line.map ${LINT}/swap.scen
  STDOUT "error: no plan exists: agents 0 and 1 must pass each other on the corridor \\(0,0\\)-\\(4,0\\) and can reach no cell off it \\[infeasible\\]")
hocbs_audit_cli_test("lint: a rotation on a full 2x2 ring is feasible in hocbs's model" 0
  COMMAND ${HOCBS} lint ${LINT}/ring.map ${LINT}/ring-rotate.scen STDOUT "clean: 0 errors")
hocbs_audit_cli_test("lint --forbid-rotations: the validator's model, where nothing can move" 1
  COMMAND ${HOCBS} lint ${LINT}/ring.map ${LINT}/ring-rotate.scen --forbid-rotations
  STDOUT "error: no plan exists without rotations: the connected component of \\(0,0\\) is full")
hocbs_audit_cli_test("lint: an unreachable goal" 1
  COMMAND ${HOCBS} lint ${LINT}/split.map ${LINT}/split.scen
  STDOUT "split.scen:2: error: the goal \\(4,0\\) of agent 0 is in another connected component.*2 connected components")
hocbs_audit_cli_test("lint --json has findings and statistics" 1
  COMMAND ${HOCBS} lint ${LINT}/pocket.map ${LINT}/many-problems.scen --json
  STDOUT "\"verdict\": \"errors\".*\"code\": \"duplicate-row\".*\"stats\": {.*\"free_cells\": 8,.*\"components\": 1")
hocbs_audit_cli_test("lint: a missing file is unreadable (exit 2)" 2
  COMMAND ${HOCBS} lint ${LINT}/pocket.map ${LINT}/nope.scen
  STDOUT "nope.scen: error: cannot open file")
hocbs_audit_cli_test("lint: a malformed map is reported with its line" 1
  COMMAND ${HOCBS} lint ${PROJECT_SOURCE_DIR}/tests/io/text/reject-leading-blank-row.map ${LINT}/pocket.scen
  STDOUT "reject-leading-blank-row.map:6: error: ")

# hocbs audit generator: a fake generator broken in each way, and hocbs's own generators.
set(FAKE "sh ${AUDIT_DATA}/generators/fake_generator.sh")
set(GEN_ARGS {seed} {map} {scen})
function(hocbs_generator_test name mode exit_code stdout)
  hocbs_audit_cli_test("audit generator: ${name}" ${exit_code}
    COMMAND ${HOCBS} audit generator --cmd "${FAKE} ${mode} {seed} {map} {scen}" --seeds 1..6
            --timeout-per-run 2 --expect solvable --expect-size 6x6 -q ${ARGN}
    STDOUT "${stdout}")
endfunction()
hocbs_generator_test("a good generator is clean" good 0 "CLEAN: 6 seeds: 6 clean, 0 with defects, 0 timeouts")
hocbs_generator_test("different bytes for one seed" random-bytes 1
  "DEFECTS: 6 seeds: 0 clean, 6 with defects.*nondeterministic: 6 seeds, first seed 1: a second run of seed 1 wrote a different scenario")
hocbs_generator_test("a start on an obstacle (lint)" blocked-start 1
  "lint: [0-9] seeds, first seed 1: instance.scen:2: start \\(1,3\\) is on an obstacle")
hocbs_generator_test("instances without solution, and a wrong size" swap 1
  "size: 2 seeds, first seed 3: 4x1, expected 6x6.*unsolvable: 2 seeds, first seed 3: agents 0 and 1 must pass each other")
hocbs_generator_test("a crash keeps its stderr" crash 1
  "crash: 2 seeds, first seed 4: exit code 1; stderr: generator: seed 4 is broken")
hocbs_generator_test("a hang is a timeout, not a defect (exit 3)" hang 3 "TIMEOUTS: 6 seeds: 5 clean, 0 with defects, 1 timeouts")
hocbs_generator_test("no scenario written" no-scen 1 "no_output: 1 seed, first seed 3: no scenario written at \\{scen\\}")
hocbs_generator_test("--json has per-seed results" crash 1
  "\"result\": \"defects\".*\"defects\": {.*\"crash\": {.*\"first_seed\": 4.*\"per_seed\": \\[.*\"seed\": 5,.*\"outcome\": \"defective\"" --json)
hocbs_audit_cli_test("audit generator: --keep keeps the failing instances, never overwriting" 1
  COMMAND sh -c "rm -rf '${AUDIT_OUT}/genkeep' && (${HOCBS} audit generator --cmd '${FAKE} swap {seed} {map} {scen}' --seeds 1..3 --expect solvable -q --keep '${AUDIT_OUT}/genkeep' || true) && (${HOCBS} audit generator --cmd '${FAKE} swap {seed} {map} {scen}' --seeds 1..3 --expect solvable -q --keep '${AUDIT_OUT}/genkeep' || true) && LC_ALL=C ls '${AUDIT_OUT}/genkeep' && exit 1"
  STDOUT "seed-3-2.map.*seed-3-2.scen.*seed-3-2.txt.*seed-3.map.*seed-3.scen.*seed-3.txt")
hocbs_audit_cli_test("audit generator: an unknown placeholder is refused" 2
  COMMAND ${HOCBS} audit generator --cmd "${FAKE} good {seed} {map} {scen} {n}" --seeds 1..2
  STDERR "^hocbs: --cmd: unknown placeholder \\{n\\}")
hocbs_audit_cli_test("audit generator: {k} needs --agents" 2
  COMMAND ${HOCBS} audit generator --cmd "${FAKE} good {seed} {map} {scen} {k}" --seeds 1..2
  STDERR "needs|give --agents")
hocbs_audit_cli_test("audit generator: bad seeds are refused" 2
  COMMAND ${HOCBS} audit generator --cmd "${FAKE} good {seed} {map} {scen}" --seeds 5..2
  STDERR "--seeds: expected A..B")
foreach(kind "random --width 10 --height 10 --obstacles 0.2" "empty --width 7 --height 7"
        "warehouse --side-columns 2 --shelf-columns 2 --shelf-rows 2 --shelf-length 3"
        "corridor --length 12 --pocket-every 3")
  string(REGEX MATCH "^[a-z]+" name "${kind}")
  hocbs_audit_cli_test("audit generator: hocbs gen ${name} is clean and deterministic" 0
    COMMAND ${HOCBS} audit generator --cmd "${HOCBS} gen ${kind} --seed {seed} -k {k} --map {map} --scen {scen} -q"
            --agents 4 --seeds 1..25 --expect any -q
    STDOUT "CLEAN: 25 seeds: 25 clean")
endforeach()

hocbs_label_cli_tests(SLOW
  "audit cli: audit solver --keep-going: one shrunk counterexample per failure class"
  "audit cli: audit solver catches a solver that ignores conflicts, small counterexample"
  "audit cli: audit generator: hocbs gen empty is clean and deterministic"
  "audit cli: audit generator: hocbs gen random is clean and deterministic"
  "audit cli: audit generator: hocbs gen corridor is clean and deterministic"
  "audit cli: audit generator: hocbs gen warehouse is clean and deterministic"
)
