# mapfv: the independent plan validator, exact reference solver and
# certificate checker, and the mapf-validate and mapf-certify programs. Shares no
# code with src/ (checked by the test validator.independence, see
# cmake/check_independence.cmake).
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(mapfv STATIC
  src/input_error.cpp
  src/text.cpp
  src/grid.cpp
  src/scenario.cpp
  src/plan.cpp
  src/plan_json.cpp
  src/plan_lacam.cpp
  src/plan_cbsh.cpp
  src/plan_tracker.cpp
  src/check.cpp
  src/report_json.cpp
  src/oracle.cpp
  # mapf-certify (docs/certificates.md): digests, constraints, searches, MDDs, vertex
  # covers, the reader, the rule checks, the tree verifier, the entry point.
  src/certify/sha256.cpp
  src/certify/constraint.cpp
  src/certify/search.cpp
  src/certify/mdd.cpp
  src/certify/vertex_cover.cpp
  src/certify/reader.cpp
  src/certify/rules.cpp
  src/certify/verify.cpp
  src/certify/certify.cpp
)
add_library(hocbs::mapfv ALIAS mapfv)
set_target_properties(mapfv PROPERTIES EXPORT_NAME mapfv)
target_include_directories(mapfv
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(mapfv PUBLIC cxx_std_20)
# nlohmann_json is header-only and used only inside the .cpp files: no link dependency
# for users of the installed library.
target_link_libraries(mapfv PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

add_executable(mapf-validate main.cpp)
target_link_libraries(mapf-validate PRIVATE mapfv CLI11::CLI11)

# mapf-certify: checks a hocbs certificate (docs/certificates.md).
add_executable(mapf-certify certify_main.cpp)
target_link_libraries(mapf-certify PRIVATE mapfv CLI11::CLI11)

install(TARGETS mapfv mapf-validate mapf-certify EXPORT hocbsTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION include)
install(DIRECTORY include/mapfv DESTINATION include)
