# hocbs bench --cbsh2rtc end to end, with a stand-in for CBSH2-RTC
# (tests/support/fake_cbsh2rtc.sh, which solves with hocbs and writes CBSH2-RTC's files).
# Usage: cmake -DHOCBS=exe -DSUITE=smoke.json -DFAKE=fake_cbsh2rtc.sh -DOUT=dir -P vs_cbsh2rtc.cmake

function(run expect_rc)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env HOCBS=${HOCBS} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  message("$ ${ARGN}\nexit ${rc}\n${out}${err}")
  if(NOT rc STREQUAL "${expect_rc}")
    message(FATAL_ERROR "expected exit code ${expect_rc}, got ${rc}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
  set(last_err "${err}" PARENT_SCOPE)
endfunction()

function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: no match for '${regex}' in:\n${text}")
  endif()
endfunction()

# Exactly `count` rows of `csv` match `regex`; their number goes to `n_rows`.
function(expect_rows csv regex count what)
  file(STRINGS ${csv} rows REGEX "${regex}")
  list(LENGTH rows n)
  if(NOT "${count}" STREQUAL "" AND NOT n EQUAL count)
    message(FATAL_ERROR "expected ${count} ${what}, got ${n}")
  endif()
  set(n_rows ${n} PARENT_SCOPE)
  set(matching_rows "${rows}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(BENCH ${HOCBS} bench ${SUITE} --variants WDG+hrct --work-dir ${OUT}/work -t 20)

# The runs alternate per instance: CBSH2-RTC after hocbs on the first, before it on the second.
run(0 ${BENCH} --cbsh2rtc ${FAKE} --list)
expect_match("${last_out}" "^[^\n]*\\|WDG\\+hrct\n[^\n]*\\|CBSH2-RTC\n[^\n]*\\|CBSH2-RTC\n[^\n]*\\|WDG\\+hrct\n" "the order of runs")

# Solved by both, every plan validated, the SOCs agree.
run(0 ${BENCH} --cbsh2rtc ${FAKE} -o ${OUT}/vs.csv)
expect_rows(${OUT}/vs.csv ",CBSH2-RTC," 4 "CBSH2-RTC rows (one per instance)")
set(n ${n_rows})
foreach(row IN LISTS matching_rows)
  expect_match("${row}" ",CBSH2-RTC,optimal,1,," "a CBSH2-RTC row")
  expect_match("${row}" ",[1-9][0-9]*,,[^,]*$" "its peak memory (from wait4) and host")
endforeach()
run(0 ${HOCBS} bench report ${OUT}/vs.csv -o ${OUT}/report --no-plots)
file(READ ${OUT}/report/report.md md)
expect_match("${md}" "## WDG\\+hrct vs CBSH2-RTC \\(side by side\\)" "the report")
expect_match("${md}" "\\| \\*\\*total\\*\\* \\| ${n} \\| \\*\\*${n}\\*\\* \\| \\*\\*${n}\\*\\* \\| ${n} \\|" "the totals")
expect_match("${md}" "the SOC agrees on ${n};" "SOC agreement")
if(NOT EXISTS ${OUT}/report/WDG_hrct-vs-CBSH2-RTC.csv)
  message(FATAL_ERROR "no per-instance CSV")
endif()

# A wrong SOC claim is caught by the validator: rows with valid 0, exit 1.
run(1 ${CMAKE_COMMAND} -E env FAKE_CBSH2RTC_MODE=wrong-soc ${BENCH} --cbsh2rtc ${FAKE} -o ${OUT}/wrong.csv)
expect_rows(${OUT}/wrong.csv ",CBSH2-RTC,optimal,0," ${n} "rejected CBSH2-RTC plans")
# No solution at the limit is a timeout; a crash is a crash, with its signal.
run(0 ${CMAKE_COMMAND} -E env FAKE_CBSH2RTC_MODE=timeout ${BENCH} --cbsh2rtc ${FAKE} -o ${OUT}/timeout.csv)
expect_rows(${OUT}/timeout.csv ",CBSH2-RTC,timeout,," ${n} "CBSH2-RTC timeouts")
run(1 ${CMAKE_COMMAND} -E env FAKE_CBSH2RTC_MODE=segv ${BENCH} --cbsh2rtc ${FAKE} -o ${OUT}/segv.csv)
expect_rows(${OUT}/segv.csv ",CBSH2-RTC,crashed,.*killed by signal 11" ${n} "CBSH2-RTC crashes")

# A program that is not there: exit 2 before any run.
run(2 ${BENCH} --cbsh2rtc ${OUT}/no-such-cbs -o ${OUT}/none.csv)
expect_match("${last_err}" "no-such-cbs: --cbsh2rtc: not an executable file" "the message")
