// mapfv: the independent MAPF plan validator and exact oracle (everything at once).
#pragma once

#include "mapfv/cell.hpp"
#include "mapfv/check.hpp"
#include "mapfv/grid.hpp"
#include "mapfv/input_error.hpp"
#include "mapfv/oracle.hpp"
#include "mapfv/plan.hpp"
#include "mapfv/scenario.hpp"
