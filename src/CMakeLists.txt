# The solver library (hocbs::hocbs), the tools on top of it, and the `hocbs` program.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Layers, lowest first; each links only the layers below it, so the link order is the
# architecture (docs/architecture.md), and tests/layers checks every #include against it.
#   hocbs_core       core/, io/           grid, instance, plans, conflicts, results, readers/writers
#   hocbs_low_level  low_level/           constraints, space-time A*, MDDs
#   hocbs_ct         ct/                  CT node, search context, splits, limits, proof log
#   hocbs_reasoning  reasoning/           head-on, rectangle, generalised rectangle, corridor,
#                                         target (on ct/ only)
#   hocbs_heuristics heuristics/          CG/DG/WDG (on ct/ only; WDG's pair search is handed in)
#   hocbs_search     cbs/                 the high level, the split-rule registry, classification
# hocbs_search is the solver library, hocbs::hocbs: no process, plotting or SVG code.
# The tools sit on top of it, and the CLI on top of them.
#   hocbs_process    process/             running programs (the one fork/exec/wait helper), stop with hocbs
#   hocbs_gen        gen/                 instance generators
#   hocbs_render     render/              SVG pictures
#   hocbs_audit      audit/               validation bridge, oracle, lemma checks, audits, lint
#   hocbs_convert    convert/             plan conversion between formats
#   hocbs_bench      bench/               suites, runner, side-by-side runs, reports
function(hocbs_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;LINKS" ${ARGN})
  add_library(${name} STATIC ${L_SOURCES})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hocbs>)
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_link_libraries(${name} PUBLIC ${L_LINKS})
  set_property(GLOBAL APPEND PROPERTY HOCBS_LAYERS ${name})
  set_property(TARGET ${name} PROPERTY HOCBS_LAYER_LINKS ${L_LINKS})
endfunction()

hocbs_layer(hocbs_core
  SOURCES core/grid.cpp core/instance.cpp core/distance_table.cpp core/feasibility.cpp
          core/plan.cpp core/conflict.cpp core/result.cpp core/budget.cpp
          io/input_error.cpp io/movingai.cpp io/plan_writers.cpp io/output_files.cpp io/text_files.cpp
  LINKS nlohmann_json::nlohmann_json)
hocbs_layer(hocbs_low_level
  SOURCES low_level/constraint.cpp low_level/conflict_avoidance.cpp
          low_level/space_time_astar.cpp low_level/mdd.cpp
  LINKS hocbs_core)
hocbs_layer(hocbs_ct
  SOURCES ct/classification.cpp ct/split.cpp ct/solver_config.cpp ct/search_context.cpp
          ct/proof_log.cpp
  LINKS hocbs_low_level)
hocbs_layer(hocbs_reasoning
  SOURCES reasoning/head_on.cpp reasoning/rectangle.cpp reasoning/generalised_rectangle.cpp reasoning/corridor.cpp reasoning/target.cpp
  LINKS hocbs_ct)
hocbs_layer(hocbs_heuristics
  SOURCES heuristics/vertex_cover.cpp heuristics/heuristic.cpp
  LINKS hocbs_ct)
hocbs_layer(hocbs_search
  SOURCES cbs/classify.cpp cbs/split_rules.cpp cbs/search.cpp
  LINKS hocbs_reasoning hocbs_heuristics)
add_library(hocbs::hocbs ALIAS hocbs_search)
set_target_properties(hocbs_search PROPERTIES OUTPUT_NAME hocbs EXPORT_NAME hocbs)

hocbs_layer(hocbs_process SOURCES process/child_processes.cpp process/subprocess.cpp)
hocbs_layer(hocbs_gen SOURCES gen/generators.cpp LINKS hocbs_core)
hocbs_layer(hocbs_render SOURCES render/svg.cpp LINKS hocbs_core hocbs::mapfv)
hocbs_layer(hocbs_audit
  SOURCES audit/validation.cpp audit/lemma_check.cpp audit/rule_spec.cpp
          audit/tiny_generators.cpp audit/shrink.cpp audit/command_template.cpp audit/lint.cpp
          audit/generator_audit.cpp audit/solver_audit.cpp audit/command_solver.cpp
          audit/answer_check.cpp audit/campaign.cpp audit/claim.cpp
  LINKS hocbs_search hocbs_gen hocbs_process hocbs::mapfv)
hocbs_layer(hocbs_convert SOURCES convert/plan_convert.cpp LINKS hocbs_audit)
hocbs_layer(hocbs_bench
  SOURCES bench/suite.cpp bench/jobs.cpp bench/results.cpp bench/runner.cpp bench/external.cpp
          bench/side_by_side.cpp bench/distribute.cpp bench/report.cpp
  LINKS hocbs_audit hocbs_gen hocbs_process)
foreach(t hocbs_core hocbs_low_level hocbs_ct hocbs_reasoning hocbs_heuristics hocbs_process
          hocbs_gen hocbs_render hocbs_audit hocbs_convert hocbs_bench)
  string(REPLACE "hocbs_" "" short ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
  add_library(hocbs::${short} ALIAS ${t})
endforeach()
# Everything above the solver, for the CLI and the tests.
add_library(hocbs_tools INTERFACE)
target_link_libraries(hocbs_tools INTERFACE hocbs_render hocbs_convert hocbs_bench)

# The layer table tests/layers checks the sources against, made from the targets above:
# per folder, the folders its #includes may name (its own layer's and those of every
# layer it links, "mapfv" for the validator's headers), and whether it is part of the
# solver library (no processes, plotting or SVG there).
function(hocbs_layer_closure target out)
  set(seen ${target})
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    get_target_property(links ${t} HOCBS_LAYER_LINKS)
    foreach(l IN LISTS links)
      if(l STREQUAL "hocbs::mapfv")
        set(l mapfv)
      elseif(NOT TARGET ${l} OR NOT l MATCHES "^hocbs_")
        continue()
      endif()
      if(NOT l IN_LIST seen)
        list(APPEND seen ${l})
        if(NOT l STREQUAL "mapfv")
          list(APPEND todo ${l})
        endif()
      endif()
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()
function(hocbs_layer_folders target out)
  set(folders "")
  if(target STREQUAL "mapfv")
    set(folders mapfv)
  else()
    get_target_property(sources ${target} SOURCES)
    foreach(f IN LISTS sources)
      string(REGEX REPLACE "/.*" "" d "${f}")
      list(APPEND folders ${d})
    endforeach()
  endif()
  list(REMOVE_DUPLICATES folders)
  set(${out} ${folders} PARENT_SCOPE)
endfunction()
get_property(hocbs_layers GLOBAL PROPERTY HOCBS_LAYERS)
hocbs_layer_closure(hocbs_search solver_layers)
set(layer_table "# folder layer solver|tool allowed-folders... (written by src/CMakeLists.txt)\n")
set(all_folders mapfv)
foreach(t IN LISTS hocbs_layers)
  hocbs_layer_closure(${t} closure)
  set(allowed "")
  foreach(c IN LISTS closure)
    hocbs_layer_folders(${c} f)
    list(APPEND allowed ${f})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  list(JOIN allowed " " allowed)
  set(kind tool)
  if(t IN_LIST solver_layers)
    set(kind solver)
  endif()
  hocbs_layer_folders(${t} own)
  list(APPEND all_folders ${own})
  foreach(d IN LISTS own)
    string(APPEND layer_table "${d} ${t} ${kind} ${allowed}\n")
  endforeach()
endforeach()
list(JOIN all_folders " " all_folders)
string(APPEND layer_table "cli hocbs tool cli ${all_folders}\n")
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/layers.txt CONTENT "${layer_table}")

add_executable(hocbs
  cli/main.cpp
  cli/numbers.cpp
  cli/watchdog.cpp
  cli/info.cpp
  cli/solve.cpp
  cli/gen.cpp
  cli/bench.cpp
  cli/audit.cpp
  cli/audit_campaign.cpp
  cli/audit_lemmas.cpp
  cli/audit_solver.cpp
  cli/audit_crosscheck.cpp
  cli/audit_claim.cpp
  cli/render.cpp
  cli/convert.cpp
  cli/lint.cpp
  cli/audit_generator.cpp
)
target_link_libraries(hocbs PRIVATE hocbs_tools CLI11::CLI11)

# Installation and the CMake package (find_package(hocbs) -> hocbs::hocbs, the layers
# below it and the tools as hocbs::core ... hocbs::bench, and hocbs::mapfv).
get_property(hocbs_layers GLOBAL PROPERTY HOCBS_LAYERS)
install(TARGETS ${hocbs_layers} hocbs_tools EXPORT hocbsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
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
