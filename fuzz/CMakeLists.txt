# libFuzzer harnesses (docs/testing.md). Each harness is one LLVMFuzzerTestOneInput that checks
# a property (round trip, agreement with a reference or with the oracle) and aborts
# when it fails. Two ways to run them:
#  * replay drivers (any compiler, with the tests): replay_<harness> feeds every file
#    of corpus/<harness>/ and regressions/<harness>/ to the harness; ctest runs them
#    as fuzz_replay.<harness>;
#  * libFuzzer binaries fuzz_<harness> (HOCBS_BUILD_FUZZ=ON with clang), run by
#    scripts/fuzz on a scratch copy of the corpus.

# name -> source file and libraries. The four plan-format harnesses share one source,
# compiled once per format.
set(HOCBS_FUZZ_HARNESSES
  map_roundtrip scen_roundtrip plan_json plan_lacam plan_cbsh plan_tracker
  validator certificate differential generators)

function(hocbs_fuzz_sources name out_src out_defs out_libs)
  set(defs "")
  if(name MATCHES "^plan_(.*)$")
    set(src plan_roundtrip.cpp)
    set(defs HOCBS_FUZZ_PLAN_FORMAT=${CMAKE_MATCH_1})
    set(libs hocbs::mapfv)
  elseif(name STREQUAL "validator" OR name STREQUAL "certificate")
    set(src ${name}.cpp)
    set(libs hocbs::mapfv)
  elseif(name STREQUAL "differential")
    set(src ${name}.cpp)
    set(libs hocbs::audit hocbs::mapfv)
  else()  # only the grid, the MovingAI readers/writers and the generators
    set(src ${name}.cpp)
    set(libs hocbs::gen hocbs::mapfv)
  endif()
  set(${out_src} ${src} PARENT_SCOPE)
  set(${out_defs} ${defs} PARENT_SCOPE)
  set(${out_libs} ${libs} PARENT_SCOPE)
endfunction()

# Replay drivers: built with the tests, whatever the compiler.
if(HOCBS_BUILD_TESTS AND BUILD_TESTING)
  foreach(h IN LISTS HOCBS_FUZZ_HARNESSES)
    hocbs_fuzz_sources(${h} src defs libs)
    add_executable(replay_${h} ${src} replay_main.cpp)
    target_compile_definitions(replay_${h} PRIVATE ${defs})
    target_include_directories(replay_${h} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(replay_${h} PRIVATE ${libs})
    add_test(NAME fuzz_replay.${h}
             COMMAND replay_${h} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
    set_tests_properties(fuzz_replay.${h} PROPERTIES TIMEOUT 600 LABELS fuzz-replay)
  endforeach()
endif()

# libFuzzer binaries: clang only. They link instrumented copies of the two libraries
# (coverage + ASan + UBSan), built from the source lists of the layers the harnesses use
# (core and gen; the solver, process and audit layers; not bench, render or convert),
# so that the real targets stay as configured and only what the harnesses use is
# compiled.
if(HOCBS_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(WARNING "HOCBS_BUILD_FUZZ needs clang (e.g. CXX=clang++-14); "
                    "the libFuzzer harnesses are not built with ${CMAKE_CXX_COMPILER_ID}")
    return()
  endif()
  find_package(nlohmann_json 3 REQUIRED)
  set(HOCBS_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined
      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

  get_target_property(mapfv_sources mapfv SOURCES)
  list(TRANSFORM mapfv_sources PREPEND ${PROJECT_SOURCE_DIR}/validator/)
  add_library(hocbs_fuzz_mapfv STATIC ${mapfv_sources})
  target_include_directories(hocbs_fuzz_mapfv PUBLIC ${PROJECT_SOURCE_DIR}/validator/include
                             PRIVATE ${PROJECT_SOURCE_DIR}/validator/src)
  target_link_libraries(hocbs_fuzz_mapfv PRIVATE nlohmann_json::nlohmann_json)

  # hocbs in two parts: core/io/gen (what the parser and generator harnesses need) and
  # the solver with the audit layer (for the differential harness), from the layers'
  # source lists.
  set(io_sources "")
  set(hocbs_sources "")
  foreach(layer hocbs_core hocbs_gen)
    get_target_property(s ${layer} SOURCES)
    list(APPEND io_sources ${s})
  endforeach()
  foreach(layer hocbs_low_level hocbs_ct hocbs_reasoning hocbs_heuristics hocbs_search
                hocbs_process hocbs_audit)
    get_target_property(s ${layer} SOURCES)
    list(APPEND hocbs_sources ${s})
  endforeach()
  list(TRANSFORM io_sources PREPEND ${PROJECT_SOURCE_DIR}/src/)
  list(TRANSFORM hocbs_sources PREPEND ${PROJECT_SOURCE_DIR}/src/)
  add_library(hocbs_fuzz_io STATIC ${io_sources})
  target_include_directories(hocbs_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(hocbs_fuzz_io PUBLIC nlohmann_json::nlohmann_json)
  add_library(hocbs_fuzz_lib STATIC ${hocbs_sources})
  target_link_libraries(hocbs_fuzz_lib PUBLIC hocbs_fuzz_io hocbs_fuzz_mapfv)

  foreach(lib hocbs_fuzz_mapfv hocbs_fuzz_io hocbs_fuzz_lib)
    target_compile_features(${lib} PUBLIC cxx_std_20)
    target_compile_options(${lib} PRIVATE ${HOCBS_FUZZ_FLAGS})
  endforeach()

  add_custom_target(fuzz_all)
  foreach(h IN LISTS HOCBS_FUZZ_HARNESSES)
    hocbs_fuzz_sources(${h} src defs libs)
    list(TRANSFORM libs REPLACE "^hocbs::audit$" hocbs_fuzz_lib)
    list(TRANSFORM libs REPLACE "^hocbs::gen$" hocbs_fuzz_io)
    list(TRANSFORM libs REPLACE "^hocbs::mapfv$" hocbs_fuzz_mapfv)
    add_executable(fuzz_${h} ${src})
    target_compile_definitions(fuzz_${h} PRIVATE ${defs})
    target_include_directories(fuzz_${h} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(fuzz_${h} PRIVATE ${HOCBS_FUZZ_FLAGS})
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${h} PRIVATE ${libs})
    add_dependencies(fuzz_all fuzz_${h})
  endforeach()
endif()
