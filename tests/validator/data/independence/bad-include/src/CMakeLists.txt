add_library(hocbs_lib STATIC core/grid.cpp)
