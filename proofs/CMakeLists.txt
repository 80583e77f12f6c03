# proofs/: machine-checked Coq proofs of the paper's split lemmas.
# Registers ctest tests (prefix "proofs") that compile every .v file with coqc in
# dependency order (into the build tree, never the source tree), forbid unfinished
# proofs and unproved assumptions, and check `Print Assumptions` output.

# Dependency order; every .v file in this directory must be listed here
# (the test proofs_no_unfinished fails otherwise).
set(HOCBS_PROOF_FILES
    Model.v
    Splits.v
    Theorem1.v
    Counterexamples.v
    Extended.v
    Target.v
    Chain.v
    Corridor.v
    Rectangle.v
    GeneralisedRectangle.v
    Assumptions.v)

set(_check "${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_proofs.cmake")
string(REPLACE ";" "," _files "${HOCBS_PROOF_FILES}")

find_program(HOCBS_COQC coqc DOC "Coq compiler used to check proofs/")

if(NOT HOCBS_COQC)
  message(WARNING
    "proofs/: coqc not found, so the Coq proofs cannot be checked. Install Coq "
    "(Debian: apt-get install --no-install-recommends coq) and re-run cmake. "
    "The test proofs_coqc_missing will fail until then.")
  add_test(NAME proofs_coqc_missing
           COMMAND ${CMAKE_COMMAND} -DMODE=missing -P ${_check})
  set_tests_properties(proofs_coqc_missing PROPERTIES LABELS proofs)
else()
  message(STATUS "proofs/: checking Coq proofs with ${HOCBS_COQC}")
  add_test(NAME proofs_compile
           COMMAND ${CMAKE_COMMAND} -DMODE=compile -DCOQC=${HOCBS_COQC}
                   -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/coq_compile
                   -DFILES=${_files} -P ${_check})
  add_test(NAME proofs_closed
           COMMAND ${CMAKE_COMMAND} -DMODE=closed -DCOQC=${HOCBS_COQC}
                   -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/coq_closed
                   -DFILES=${_files} -P ${_check})
  set_tests_properties(proofs_compile proofs_closed PROPERTIES LABELS proofs TIMEOUT 600)
endif()

# Needs no coqc: a plain text check of the sources.
add_test(NAME proofs_no_unfinished
         COMMAND ${CMAKE_COMMAND} -DMODE=lint -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
                 -DFILES=${_files} -P ${_check})
set_tests_properties(proofs_no_unfinished PROPERTIES LABELS proofs)
