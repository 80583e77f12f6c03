// The conflict-avoidance table: where the other agents are, so that the low level
// can break ties toward paths with fewer conflicts (Standley 2010; used by all CBS
// variants). An agent occupies its last cell forever after its path ends.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/plan.hpp"

namespace hocbs {

class ConflictAvoidanceTable {
public:
    void add_path(const Path& path);

    // How many of the recorded agents are at v at time t.
    int vertex_conflicts(Cell v, int t) const;
    // How many of the recorded agents move v -> u arriving at t (a swap with u -> v).
    int edge_conflicts(Cell u, Cell v, int t) const;
    // The last time at which the table changes (after it, counts depend on cells only).
    int horizon() const { return horizon_; }
    bool empty() const { return at_.empty() && parked_.empty(); }

private:
    static std::uint64_t key(Cell v, int t) {
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) << 32) |
               static_cast<std::uint32_t>(t);
    }
    std::unordered_map<std::uint64_t, int> at_;             // (cell, t) -> count, t < end
    std::unordered_map<std::uint64_t, int> moves_;          // (to, t) -> from cells mixed
    std::unordered_map<Cell, std::vector<int>> parked_;     // cell -> times from which parked
    int horizon_ = 0;
};

}  // namespace hocbs
