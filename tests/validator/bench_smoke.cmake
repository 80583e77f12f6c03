# validator.bench_gen.smoke: a small benchmark instance is generated and validated
# (JSON and lacam) by mapf-validate, exit code 0.
execute_process(COMMAND ${GEN} ${OUT} --agents 50 --steps 120 --check RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "validator-bench-gen failed (${rc})")
endif()
foreach(plan bench.json bench-lacam.txt)
  execute_process(COMMAND ${EXE} -m ${OUT}/bench.map -a ${OUT}/bench.scen ${OUT}/${plan}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mapf-validate ${plan}: exit ${rc}\n${out}${err}")
  endif()
  message(STATUS "${plan}: ${out}")
endforeach()
