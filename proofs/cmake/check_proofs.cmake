# check_proofs.cmake: the commands behind the proofs_* ctest tests (cmake -P).
#   MODE=missing  fail, saying that coqc is missing
#   MODE=lint     fail if a .v file contains a forbidden word or is not in FILES
#   MODE=compile  copy the .v files to OUT and compile them in FILES order
#   MODE=closed   compile as above, then check that every `Print Assumptions`
#                 in Assumptions.v reports "Closed under the global context"
# FILES is a comma-separated list of .v files in dependency order.

cmake_minimum_required(VERSION 3.16)

if(MODE STREQUAL "missing")
  message(FATAL_ERROR "coqc is missing: install Coq (Debian: apt-get install "
                      "--no-install-recommends coq) and re-run cmake to check proofs/.")
endif()

string(REPLACE "," ";" FILES "${FILES}")

if(MODE STREQUAL "lint")
  file(GLOB _present RELATIVE "${SRC}" "${SRC}/*.v")
  set(_bad "")
  foreach(f IN LISTS _present)
    if(NOT f IN_LIST FILES)
      string(APPEND _bad "  ${f}: not listed in HOCBS_PROOF_FILES (it would not be checked)\n")
    endif()
  endforeach()
  # The forbidden words, assembled so that this file does not contain them.
  set(_words "Admit" "ted|ad" "mit|Axi" "om|Param" "eter")
  string(CONCAT _re ${_words})
  foreach(f IN LISTS FILES)
    if(NOT EXISTS "${SRC}/${f}")
      string(APPEND _bad "  ${f}: listed but missing\n")
      continue()
    endif()
    file(STRINGS "${SRC}/${f}" _lines)
    set(_n 0)
    foreach(line IN LISTS _lines)
      math(EXPR _n "${_n} + 1")
      if(line MATCHES "(${_re})")
        string(APPEND _bad "  ${f}:${_n}: forbidden word '${CMAKE_MATCH_1}'\n")
      endif()
    endforeach()
  endforeach()
  if(_bad)
    message(FATAL_ERROR "proofs/ lint failed:\n${_bad}")
  endif()
  message(STATUS "proofs/ lint: ${FILES} clean")
  return()
endif()

if(NOT (MODE STREQUAL "compile" OR MODE STREQUAL "closed"))
  message(FATAL_ERROR "check_proofs.cmake: unknown MODE '${MODE}'")
endif()

file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
foreach(f IN LISTS FILES)
  file(COPY "${SRC}/${f}" DESTINATION "${OUT}")
endforeach()

foreach(f IN LISTS FILES)
  execute_process(COMMAND "${COQC}" -Q . HOCBS "${f}"
                  WORKING_DIRECTORY "${OUT}"
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "coqc failed on ${f} (exit ${_rc}):\n${_out}${_err}")
  endif()
  message(STATUS "coqc ${f}: ok")
  if(f STREQUAL "Assumptions.v")
    set(_assumptions "${_out}${_err}")
  endif()
endforeach()

if(MODE STREQUAL "closed")
  if(NOT DEFINED _assumptions)
    message(FATAL_ERROR "Assumptions.v is not in FILES")
  endif()
  file(STRINGS "${SRC}/Assumptions.v" _asked REGEX "^Print Assumptions ")
  list(LENGTH _asked _n_asked)
  string(REGEX MATCHALL "Closed under the global context" _closed "${_assumptions}")
  list(LENGTH _closed _n_closed)
  if(_n_asked EQUAL 0 OR NOT _n_asked EQUAL _n_closed)
    message(FATAL_ERROR "Print Assumptions: ${_n_closed} of ${_n_asked} theorems are "
                        "closed under the global context. Output:\n${_assumptions}")
  endif()
  message(STATUS "Print Assumptions: all ${_n_asked} theorems closed under the global context")
endif()
