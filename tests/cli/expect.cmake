# Runs a command and checks its exit code and, optionally, its stdout/stderr.
# Usage: cmake -DCMD="a@@b@@c" -DEXIT=2 [-DSTDERR_MATCHES=regex] [-DSTDOUT_MATCHES=regex]
#              [-DWORKDIR=dir] -P expect.cmake
if(NOT DEFINED WORKDIR)
  set(WORKDIR ".")
endif()
string(REPLACE "@@" ";" CMD "${CMD}")
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                WORKING_DIRECTORY "${WORKDIR}")
message("exit code: ${rc}\n--- stdout ---\n${out}--- stderr ---\n${err}")
if(NOT rc STREQUAL "${EXIT}")
  message(FATAL_ERROR "expected exit code ${EXIT}, got ${rc}")
endif()
if(DEFINED STDERR_MATCHES AND NOT err MATCHES "${STDERR_MATCHES}")
  message(FATAL_ERROR "stderr does not match: ${STDERR_MATCHES}")
endif()
if(DEFINED STDOUT_MATCHES AND NOT out MATCHES "${STDOUT_MATCHES}")
  message(FATAL_ERROR "stdout does not match: ${STDOUT_MATCHES}")
endif()
