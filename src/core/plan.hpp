// Paths and plans, and their costs as defined in docs/formats.md: an agent's
// cost is the first time after which it stays at its goal forever (trailing waits
// at the goal are free); SOC sums the costs, makespan is the largest.
#pragma once

#include <vector>

#include "core/grid.hpp"

namespace hocbs {

using Path = std::vector<Cell>;  // path[t] = cell at time t; the agent stays at path.back() after
using Plan = std::vector<Path>;

// Cell of a path at time t, extended by its last cell after it ends.
inline Cell cell_at(const Path& path, int t) {
    return t < static_cast<int>(path.size()) ? path[t] : path.back();
}

// The first time after which the path stays at goal forever, or -1 when it does not
// end at goal. Requires a non-empty path.
int path_cost(const Path& path, Cell goal);

// Sum of costs (-1 if some path does not end at its goal).
long long sum_of_costs(const Plan& plan, const std::vector<Cell>& goals);
// Largest cost (-1 if some path does not end at its goal).
int makespan(const Plan& plan, const std::vector<Cell>& goals);

}  // namespace hocbs
