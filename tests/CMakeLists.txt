# Test suites: Catch2 v2 (Debian) with RapidCheck for the property tests.
find_package(Catch2 REQUIRED)
find_package(rapidcheck REQUIRED)
include(Catch)

# Where the shared MovingAI benchmark data lives (tests skip with a message if absent).
set(HOCBS_BENCHMARKS_DIR "${PROJECT_SOURCE_DIR}/../shared/benchmarks" CACHE PATH
    "MovingAI maps and scenarios (download from movingai.com/benchmarks/mapf)")

add_subdirectory(validator)
