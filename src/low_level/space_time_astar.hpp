// The low-level search of CBS: space-time A* over (cell, time) with the BFS
// true-distance heuristic, honouring the agent's constraint table and breaking
// ties toward fewer conflicts with the other agents (conflict-avoidance table).
// Finite: after the last time any constraint or the table mentions, states with the
// same cell are merged, so "no path" is detected and reported, never looped on.
#pragma once

#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "core/budget.hpp"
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
    // Paths costing more are not wanted: the search stops (no path) once every path
    // left would cost more (for questions such as "is there a path of cost <= c?").
    int max_cost = kForever;
    // deadlines(grid, goal, earliest_blocks(*constraints)) if the caller has it (it is
    // computed here otherwise, when some cell is blocked for good).
    const std::vector<int>* deadlines = nullptr;
    // Polled once per expansion when given (Budget::poll throws LimitReached).
    Budget* budget = nullptr;
};

// The earliest time at which the agent (from `start` at time 0, obeying `constraints`
// up to that time) can be at `target`, never using the move skip_from -> target
// (kNoCell: no move excluded); DistanceTable::kUnreachable if it never can.
// `dist_to_target` are plain BFS distances to the target (the A* heuristic). Past
// `max_expansions` the search gives up and returns `fallback`, which must be a lower
// bound itself (e.g. the plain distance): the result is always a lower bound on the
// first arrival of any path that obeys the constraints.
int earliest_arrival(const Grid& grid, Cell start, Cell target, Cell skip_from,
                     const ConstraintTable& constraints, const std::vector<int>& dist_to_target,
                     long long max_expansions, int fallback);

// Deadlines from the cells blocked for good (ranges to kForever: other agents' goals
// that length constraints reserve). deadline[c] is the latest time the agent can be
// at c and still reach `goal` when only those blocks count, a cell being usable
// before its block's time only (kNoDeadline: no limit; -1: never). It is a relaxation
// of the constraints, so the low level prunes every state after its cell's deadline:
// a child that an agent cannot get past a block in time otherwise costs a search
// through every state up to the last constrained time. Computed as a max-min path
// problem from the goal: deadline[goal] is unbounded (unless the goal itself is
// blocked), deadline[n] = min(until[n] - 1, max over neighbours c of deadline[c] - 1).
inline constexpr int kNoDeadline = std::numeric_limits<int>::max();
std::vector<int> deadlines(const Grid& grid, Cell goal,
                           const std::vector<std::pair<Cell, int>>& blocks);
// The table's blocked-for-good cells, each once with its earliest time, sorted.
std::vector<std::pair<Cell, int>> earliest_blocks(const ConstraintTable& table);

// An optimal path (fewest time steps until the agent stays at its goal for good)
// satisfying the constraints, with fewest conflicts among the optimal ones (as far as
// the tie-breaking explores), or nullopt when none exists. The path ends when the
// agent reaches its goal for good (no trailing waits).
std::optional<Path> find_path(const PathRequest& request, LowLevelStats& stats);

}  // namespace hocbs
