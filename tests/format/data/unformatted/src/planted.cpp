// A planted badly formatted file for the format check (tests/CMakeLists.txt).
int   planted( int x ){return x;}
