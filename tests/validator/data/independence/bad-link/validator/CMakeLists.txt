add_library(mapfv STATIC src/check.cpp)
target_link_libraries(mapfv
  PRIVATE $<BUILD_INTERFACE:hocbs_lib>)
