// Vertex covers for the CBSH heuristics: the minimum vertex cover of the cardinal
// conflict graph (CG) or the dependency graph (DG), and the minimum edge-weighted
// vertex cover of the weighted dependency graph (WDG): non-negative integer values x_v
// with x_u + x_v >= w(u, v) on every edge, of least total.
#pragma once

#include <vector>

#include "core/budget.hpp"

namespace hocbs {

struct WeightedEdge {
    int u;
    int v;
    int weight;  // >= 1
};

// Both poll `budget` (if given) in their search (Budget::poll throws LimitReached).

// Size of a minimum vertex cover of an undirected graph on n vertices (exact:
// branch and bound per connected component).
int minimum_vertex_cover(int n, const std::vector<std::pair<int, int>>& edges,
                         Budget* budget = nullptr);

// Exact minimum edge-weighted vertex cover, per connected component, by branch and
// bound (vertices heaviest first, bounded below by the vertices' remaining needs plus
// a greedy weighted matching of the rest). A component whose search takes more than
// `step_budget` steps contributes its root bound (the greedy weighted matching)
// instead: vertex-disjoint edges each need their own weight, so the value stays a
// lower bound, i.e. admissible.
inline constexpr long long kWeightedCoverSteps = 200000;
int minimum_weighted_vertex_cover(int n, const std::vector<WeightedEdge>& edges,
                                  long long step_budget = kWeightedCoverSteps,
                                  Budget* budget = nullptr);

}  // namespace hocbs
