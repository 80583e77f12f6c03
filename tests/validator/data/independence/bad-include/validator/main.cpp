#include <vector>

#include "core/grid.hpp"

int main() { return 0; }
