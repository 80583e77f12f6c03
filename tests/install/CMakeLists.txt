# The installed CMake package (find_package(hocbs) -> hocbs::hocbs, the tool libraries,
# hocbs::mapfv) from another project.
set(_flags "")
if(HOCBS_SANITIZE)
  set(_flags "-fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
add_test(NAME "install: find_package(hocbs) from another project solves and validates"
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DINSTANCE=${PROJECT_SOURCE_DIR}/instances
          "-DFLAGS=${_flags}" -DCONFIG=${CMAKE_BUILD_TYPE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties("install: find_package(hocbs) from another project solves and validates"
  PROPERTIES LABELS "cli;slow" TIMEOUT 600)
