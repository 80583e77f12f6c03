# A project that uses an installed hocbs (tests/install): the solver library and a tool
# library above it, found with find_package.
cmake_minimum_required(VERSION 3.25)
project(hocbs_consumer CXX)
find_package(hocbs REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hocbs::hocbs hocbs::audit hocbs::mapfv)
