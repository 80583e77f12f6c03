// The exact minimum weighted vertex cover of a heuristic's edges (docs/
// certificates.md, "The heuristic: h"): whole values x_v >= 0 with x_i + x_j >= w on
// every edge, of least sum. Branch and bound on each connected component.
#pragma once

#include <cstdint>
#include <vector>

namespace mapfv::cert {

struct WeightedEdge {
    int a = 0, b = 0;    ///< vertices in [0, num_vertices), a != b
    std::int64_t w = 0;  ///< weight >= 1
};

struct CoverResult {
    std::int64_t value = 0;  ///< the minimum (a lower bound of it when !exact)
    bool exact = true;       ///< false: a component's search hit the work limit
    std::uint64_t work = 0;  ///< search nodes times the size of their component
};

/// The largest weight taken as is; heavier edges count with this weight (a smaller
/// weight only lowers the cover, so the result stays a lower bound; sums cannot
/// overflow).
inline constexpr std::int64_t kMaxCoverWeight = std::int64_t{1} << 40;

/// The minimum sum of x over covers of `edges` (parallel edges count with their
/// largest weight). When a component needs more than `max_work` (search nodes times
/// the component's vertices plus edges), its value is replaced by a lower bound, the
/// larger of a greedy matching and the LP bound (lp_cover_bound), and `exact` is
/// false: never above the true minimum. Requires a != b and w >= 1.
CoverResult min_weighted_vertex_cover(int num_vertices, const std::vector<WeightedEdge>& edges,
                                      std::uint64_t max_work);

/// The LP relaxation's bound on the minimum: ceil of the least fractional cover,
/// which equals the largest fractional matching (half the largest matching of the
/// bipartite double cover). At most the minimum, at least every matching's weight.
/// O(n^3) for n vertices (all in one call; components need not be separated).
std::int64_t lp_cover_bound(int num_vertices, const std::vector<WeightedEdge>& edges);

}  // namespace mapfv::cert
