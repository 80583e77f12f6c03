// Structural checks of a MAPF instance, shared by the solver and the generators.
#include "core/instance.hpp"

#include <unordered_map>

namespace hocbs {

namespace {
std::string describe(const Grid& grid, Cell c) {
    const Point p = grid.point(c);
    return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
}
}  // namespace

std::string Instance::structural_problem() const {
    if (starts.size() != goals.size()) return "different numbers of starts and goals";
    std::unordered_map<Cell, int> start_of, goal_of;
    for (int i = 0; i < num_agents(); ++i) {
        if (!grid.is_free(starts[i]))
            return "the start of agent " + std::to_string(i) + " is not a free cell";
        if (!grid.is_free(goals[i]))
            return "the goal of agent " + std::to_string(i) + " is not a free cell";
        if (auto [it, fresh] = start_of.emplace(starts[i], i); !fresh)
            return "agents " + std::to_string(it->second) + " and " + std::to_string(i) +
                   " share the start " + describe(grid, starts[i]);
        if (auto [it, fresh] = goal_of.emplace(goals[i], i); !fresh)
            return "agents " + std::to_string(it->second) + " and " + std::to_string(i) +
                   " share the goal " + describe(grid, goals[i]);
    }
    return "";
}

}  // namespace hocbs
