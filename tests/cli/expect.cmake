# Runs a command and checks its exit code (EXIT: a number, or a regex such as "0|3")
# and, optionally, its stdout/stderr; CLEAN names a path removed first, so that a test
# that must not overwrite files can run again.
# Usage: cmake -DCMD="a@@b@@c" -DEXIT=2 [-DSTDERR_MATCHES=regex] [-DSTDOUT_MATCHES=regex]
#              [-DCLEAN=path] [-DWORKDIR=dir] -P expect.cmake
# Tests declare it through hocbs_expect_test (tests/CMakeLists.txt).
if(NOT DEFINED WORKDIR)
  set(WORKDIR ".")
endif()
if(DEFINED CLEAN)
  file(REMOVE_RECURSE "${CLEAN}")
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
