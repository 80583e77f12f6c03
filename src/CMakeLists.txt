# The solver library (hocbs::hocbs) and the `hocbs` command-line program.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(hocbs_lib STATIC
  core/grid.cpp
  core/instance.cpp
  core/distance_table.cpp
  core/feasibility.cpp
  core/plan.cpp
  core/budget.cpp
  core/child_processes.cpp
  io/input_error.cpp
  io/movingai.cpp
  io/plan_writers.cpp
  io/output_files.cpp
  low_level/constraint.cpp
  low_level/conflict_avoidance.cpp
  low_level/space_time_astar.cpp
  low_level/mdd.cpp
  cbs/conflict.cpp
  cbs/classification.cpp
  cbs/split.cpp
  cbs/split_rules.cpp
  cbs/solver_config.cpp
  cbs/search_context.cpp
  cbs/search.cpp
  cbs/proof_log.cpp
  reasoning/head_on.cpp
  reasoning/rectangle.cpp
  reasoning/corridor.cpp
  reasoning/target.cpp
  heuristics/vertex_cover.cpp
  heuristics/heuristic.cpp
  gen/generators.cpp
  bench/suite.cpp
  bench/results.cpp
  bench/runner.cpp
  bench/external.cpp
  bench/side_by_side.cpp
  bench/distribute.cpp
  bench/report.cpp
  audit/validation.cpp
  audit/lemma_check.cpp
  audit/rule_spec.cpp
  audit/tiny_generators.cpp
  audit/shrink.cpp
  audit/process.cpp
  audit/lint.cpp
  audit/generator_audit.cpp
  audit/solver_audit.cpp
  audit/campaign.cpp
  audit/claim.cpp
  render/svg.cpp
  convert/plan_convert.cpp
)
add_library(hocbs::hocbs ALIAS hocbs_lib)
set_target_properties(hocbs_lib PROPERTIES OUTPUT_NAME hocbs EXPORT_NAME hocbs)
target_include_directories(hocbs_lib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hocbs>)
target_compile_features(hocbs_lib PUBLIC cxx_std_20)
target_link_libraries(hocbs_lib PUBLIC nlohmann_json::nlohmann_json hocbs::mapfv)

add_executable(hocbs
  cli/main.cpp
  cli/numbers.cpp
  cli/watchdog.cpp
  cli/info.cpp
  cli/solve.cpp
  cli/gen.cpp
  cli/bench.cpp
  cli/audit.cpp
  cli/render.cpp
  cli/convert.cpp
  cli/lint.cpp
  cli/audit_generator.cpp
)
target_link_libraries(hocbs PRIVATE hocbs_lib CLI11::CLI11)

# Installation and the CMake package (find_package(hocbs) -> hocbs::hocbs, hocbs::mapfv).
install(TARGETS hocbs_lib EXPORT hocbsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The program is installed but not exported (its name would clash with hocbs::hocbs).
install(TARGETS hocbs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hocbs
  FILES_MATCHING PATTERN "*.hpp" PATTERN "cli" EXCLUDE)
include(CMakePackageConfigHelpers)
set(HOCBS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hocbs)
install(EXPORT hocbsTargets NAMESPACE hocbs:: DESTINATION ${HOCBS_CMAKE_DIR})
configure_package_config_file(hocbsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hocbsConfig.cmake INSTALL_DESTINATION ${HOCBS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hocbsConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hocbsConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/hocbsConfigVersion.cmake DESTINATION ${HOCBS_CMAKE_DIR})
