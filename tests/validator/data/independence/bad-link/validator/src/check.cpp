#include "mapfv/check.hpp"
