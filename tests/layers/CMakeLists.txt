# The layer check (check_layers.cmake): the real src/ passes against the table the
# build writes from its targets; each planted violation must be caught with its
# file and line.
set(table ${PROJECT_BINARY_DIR}/layers.txt)
add_test(NAME layers.src
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/src -DTABLE=${table}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set(planted_include "src/ct/planted.cpp:3 includes \"reasoning/corridor.hpp\", but ct/ \\(hocbs_ct\\) may include only")
set(planted_process "src/core/planted.cpp:2 includes <sys/wait.h>.*src/core/planted.cpp:3 calls fork\\(\\)")
set(planted_folder "src/misc/planted.cpp: folder misc/ is in no layer")
set(layer_tests layers.src)
foreach(bad include process folder)
  add_test(NAME layers.detects_${bad}
    COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/data/bad-${bad}/src -DTABLE=${table}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
  set_tests_properties(layers.detects_${bad} PROPERTIES
    PASS_REGULAR_EXPRESSION "layers violated:[ \n]*${planted_${bad}}")
  list(APPEND layer_tests layers.detects_${bad})
endforeach()
set_tests_properties(${layer_tests} PROPERTIES LABELS unit)
