# Runs a command and checks its exit code (EXIT, a regex such as "0|3") and, optionally,
# its stdout/stderr (as tests/cli/expect.cmake), after removing CLEAN, so that a test
# that must not overwrite files can run again.
# Usage: cmake -DCMD="a@@b" -DEXIT=1 [-DSTDOUT_MATCHES=re] [-DSTDERR_MATCHES=re] [-DCLEAN=path]
#              [-DWORKDIR=dir] -P expect_fresh.cmake
if(DEFINED CLEAN)
  file(REMOVE_RECURSE "${CLEAN}")
endif()
if(NOT DEFINED WORKDIR)
  set(WORKDIR ".")
endif()
string(REPLACE "@@" ";" CMD "${CMD}")
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                WORKING_DIRECTORY "${WORKDIR}")
message("exit code: ${rc}\n--- stdout ---\n${out}--- stderr ---\n${err}")
if(NOT rc MATCHES "^(${EXIT})$")
  message(FATAL_ERROR "expected exit code ${EXIT}, got ${rc}")
endif()
if(DEFINED STDERR_MATCHES AND NOT err MATCHES "${STDERR_MATCHES}")
  message(FATAL_ERROR "stderr does not match: ${STDERR_MATCHES}")
endif()
if(DEFINED STDOUT_MATCHES AND NOT out MATCHES "${STDOUT_MATCHES}")
  message(FATAL_ERROR "stdout does not match: ${STDOUT_MATCHES}")
endif()
