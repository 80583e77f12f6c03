# hocbs: optimal MAPF with CBS and the head-on technique, plus an independent
# validator, an exact oracle, property tests, fuzzers and Coq proofs.
# This file only declares options and adds the subdirectories.
cmake_minimum_required(VERSION 3.25)
project(hocbs VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Conflict-Based Search with the head-on technique, audited")

option(HOCBS_BUILD_TESTS "Build the Catch2/RapidCheck test suites" ON)
option(HOCBS_BUILD_FUZZ "Build libFuzzer harnesses (needs clang-14)" OFF)
option(HOCBS_SANITIZE "Build everything with ASan and UBSan" OFF)
option(HOCBS_WERROR "Treat compiler warnings as errors" OFF)
option(HOCBS_BUILD_PROOFS "Check the Coq proofs in proofs/ as a test (needs coqc)" ON)
option(HOCBS_UNITY_BUILD "Compile each target's sources in batches (unity build)" ON)
set(HOCBS_UNITY_BATCH 6 CACHE STRING "Files per unity batch (0: a whole target at once)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Unity build: a batch compiles the heavy headers (CLI11, nlohmann/json, Catch2) once
# instead of once per file; the test build's compile time falls by about 40 %
# (docs/testing.md). Names in anonymous namespaces must then be unique across the
# files of a target (-DHOCBS_UNITY_BATCH=0 checks that for all of them at once);
# -DHOCBS_UNITY_BUILD=OFF compiles file by file.
if(HOCBS_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${HOCBS_UNITY_BATCH})
endif()

add_compile_options(-Wall -Wextra)
# GCC 12 reports a false -Wrestrict on `"(" + std::to_string(x)` at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(HOCBS_WERROR)
  add_compile_options(-Werror)
endif()
if(HOCBS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Executables not position-independent: an instrumented PIE program spends most of
  # its start relocating ASan's metadata (`hocbs --help` took 0.34 s as a PIE, 0.13 s
  # without), and the CLI tests start the programs thousands of times.
  add_link_options($<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-no-pie>)
endif()

include(GNUInstallDirs)
include(CTest)

add_subdirectory(validator)
add_subdirectory(src)
if(HOCBS_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(tests)
  if(HOCBS_BUILD_PROOFS)
    add_subdirectory(proofs)
  endif()
endif()
add_subdirectory(fuzz)
