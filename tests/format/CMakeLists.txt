# The sources are as .clang-format formats them (SKIPPED without clang-format 14); a
# planted badly formatted file must be caught.
add_test(NAME format COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
add_test(NAME format.detects_unformatted COMMAND ${CMAKE_COMMAND}
         -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/unformatted
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(format PROPERTIES LABELS unit SKIP_REGULAR_EXPRESSION "SKIPPED:")
set_tests_properties(format.detects_unformatted PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "format check: [0-9]+ places differ.*src/planted.cpp:2:[0-9]+: error"
  SKIP_REGULAR_EXPRESSION "SKIPPED:")
