// A MAPF instance: a grid plus one start and one goal cell per agent.
#pragma once

#include <string>
#include <vector>

#include "core/grid.hpp"

namespace hocbs {

struct Instance {
    Grid grid;
    std::vector<Cell> starts;
    std::vector<Cell> goals;
    std::string map_file;   // where the grid came from ("" when built in code)
    std::string scen_file;  // where the agents came from ("" when built in code)

    int num_agents() const { return static_cast<int>(starts.size()); }

    // Why the instance cannot be solved without search, or "" when nothing is wrong
    // on its face: a start or goal off the map or blocked, two agents sharing a start
    // or a goal. (Unreachable goals are found by the distance table.)
    std::string structural_problem() const;
};

}  // namespace hocbs
