// The low-level search of CBS: space-time A* over (cell, time) with the BFS
// true-distance heuristic, honouring the agent's constraint table and breaking
// ties toward fewer conflicts with the other agents (conflict-avoidance table).
// Finite: after the last time any constraint or the table mentions, states with the
// same cell are merged, so "no path" is detected and reported, never looped on.
#pragma once

#include <optional>
#include <vector>

#include "core/plan.hpp"
#include "low_level/conflict_avoidance.hpp"
#include "low_level/constraint.hpp"

namespace hocbs {

struct LowLevelStats {
    long long expanded = 0;
    long long generated = 0;
    long long calls = 0;
};

struct PathRequest {
    const Grid* grid = nullptr;
    Cell start = kNoCell;
    Cell goal = kNoCell;
    const std::vector<int>* distance_to_goal = nullptr;  // BFS distances to goal
    const ConstraintTable* constraints = nullptr;
    const ConflictAvoidanceTable* avoid = nullptr;  // may be null
    int min_cost = 0;  // a known lower bound on the cost (e.g. from the parent node)
};

// An optimal path (fewest time steps until the agent stays at its goal for good)
// satisfying the constraints, with fewest conflicts among the optimal ones (as far as
// the tie-breaking explores), or nullopt when none exists. The path ends when the
// agent reaches its goal for good (no trailing waits).
std::optional<Path> find_path(const PathRequest& request, LowLevelStats& stats);

}  // namespace hocbs
