# The installed package works from another project: installs the build into a scratch
# prefix, configures and builds tests/install/consumer against it with
# find_package(hocbs), and runs it on a bundled instance.
# Usage: cmake -DBUILD=<build dir> -DWORK=<scratch dir> -DCONSUMER=<consumer dir>
#              -DINSTANCE=<dir with corridor-pocket.map/.scen> [-DFLAGS=<compiler flags>]
#              [-DCONFIG=<build type>] -P check_install.cmake
cmake_minimum_required(VERSION 3.25)
foreach(v BUILD WORK CONSUMER INSTANCE)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "check_install.cmake: -D${v}=... is missing")
  endif()
endforeach()
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install check: ${what} failed (exit ${rc}):\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
endfunction()
file(REMOVE_RECURSE ${WORK})
step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
step("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER} -B ${WORK}/build
     -DCMAKE_PREFIX_PATH=${WORK}/prefix "-DCMAKE_CXX_FLAGS=${FLAGS}"
     "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}" -DCMAKE_BUILD_TYPE=${CONFIG})
step("building the consumer" ${CMAKE_COMMAND} --build ${WORK}/build)
step("running the consumer" ${WORK}/build/consumer ${INSTANCE}/corridor-pocket.map
     ${INSTANCE}/corridor-pocket.scen 2)
if(NOT last_out MATCHES "^optimal 15 valid")
  message(FATAL_ERROR "install check: expected 'optimal 15 valid', got: ${last_out}")
endif()
string(STRIP "${last_out}" last_out)
file(REMOVE_RECURSE ${WORK})  # a few hundred MB under ASan
message(STATUS "install check: find_package(hocbs) from another project works (${last_out})")
