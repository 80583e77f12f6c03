// A planted violation: a folder that no layer of src/CMakeLists.txt builds.
int planted() { return 0; }
