add_executable(mapf-validate main.cpp)
