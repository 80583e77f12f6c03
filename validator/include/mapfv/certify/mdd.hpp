// Multi-valued decision diagrams (MDDs) of one agent under its effective constraints,
// and the pair test behind a `dependent` heuristic edge: do two agents have a pair of
// conflict-free paths of exactly their optimal costs? (docs/certificates.md, "The
// heuristic: h".)
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mapfv/certify/constraint.hpp"
#include "mapfv/certify/search.hpp"
#include "mapfv/grid.hpp"

namespace mapfv::cert {

/// The states (cell, t), t = 0 .. cost, of the walks from the start at time 0 that obey
/// the agent's per-time constraints (vertex, edge, range, barrier), are at the goal at
/// time `cost` and not at time cost - 1, with their allowed steps; after `cost` the
/// agent stays at its goal. For cost >= the table's least allowed cost these are
/// exactly the agent's paths of cost exactly `cost` that obey all its constraints
/// (length_min and length_max hold for every path of that cost). Empty when there is
/// no such walk.
struct Mdd {
    std::int64_t cost = -1;
    int goal = -1;
    std::vector<std::vector<int>> layers;  ///< layers[t]: sorted cell indices
    /// next_begin[t][i] .. next_begin[t][i+1]: indices into layers[t+1] of the
    /// successors of layers[t][i] (t < cost).
    std::vector<std::vector<std::uint32_t>> next_begin;
    std::vector<std::vector<std::uint32_t>> next;
    bool empty() const noexcept { return layers.empty(); }
    std::size_t size() const noexcept;  ///< number of (cell, t) states
};

/// The MDD of cost `cost` (>= 0) from `start` to `goal` under `table`; empty if the
/// cost is below what the table's goal and length constraints allow. `to_goal`: BFS
/// distances to the goal. Charges the budget per state; throws WorkLimit past it.
Mdd build_mdd(const Grid& grid, const ConstraintTable& table, int start, int goal,
              std::int64_t cost, std::span<const int> to_goal, WorkBudget& budget);

/// True if some path through `a` and some path through `b` (each agent at its goal
/// after its cost) have no vertex conflict and no swap at any time. Requires distinct
/// goals. A joint BFS over pairs of MDD states, layer by layer; charges the budget per
/// joint state.
bool conflict_free_pair_exists(const Mdd& a, const Mdd& b, WorkBudget& budget);

}  // namespace mapfv::cert
