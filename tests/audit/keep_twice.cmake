# Runs `hocbs audit solver --keep DIR` twice on a broken toy solver: the second run must
# pick fresh names (counterexample-2.*) instead of overwriting the first.
# Usage: cmake -DHOCBS=path -DTOY=script.sh -DDIR=dir -P keep_twice.cmake
file(REMOVE_RECURSE "${DIR}")
foreach(run 1 2)
  execute_process(COMMAND ${HOCBS} audit solver --cmd "sh ${TOY} ${HOCBS} {map} {scen} {k} {out}" --count 3 -q
                          --keep ${DIR}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("run ${run}: exit ${rc}\n${out}${err}")
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "run ${run}: expected exit code 1, got ${rc}")
  endif()
endforeach()
foreach(f counterexample.map counterexample.scen counterexample.plan.txt counterexample.txt
          counterexample-2.map counterexample-2.scen counterexample-2.plan.txt counterexample-2.txt)
  if(NOT EXISTS "${DIR}/${f}")
    message(FATAL_ERROR "missing ${DIR}/${f}")
  endif()
endforeach()
