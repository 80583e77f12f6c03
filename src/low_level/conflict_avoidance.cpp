// Conflict-avoidance table built from the other agents' current paths.
#include "low_level/conflict_avoidance.hpp"

#include <algorithm>

namespace hocbs {

namespace {
std::uint64_t move_key(Cell from, Cell to, int t) {
    std::uint64_t h = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(to)) << 32) |
                      static_cast<std::uint32_t>(t);
    return h * 31 + static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) * 0x9E3779B97F4A7C15ULL;
}
}  // namespace

void ConflictAvoidanceTable::add_path(const Path& path) {
    if (path.empty()) return;
    const int end = static_cast<int>(path.size()) - 1;
    for (int t = 0; t < end; ++t) {
        ++at_[key(path[t], t)];
        if (path[t + 1] != path[t]) ++moves_[move_key(path[t], path[t + 1], t + 1)];
    }
    parked_[path.back()].push_back(end);
    horizon_ = std::max(horizon_, end);
}

int ConflictAvoidanceTable::vertex_conflicts(Cell v, int t) const {
    int n = 0;
    if (auto it = at_.find(key(v, t)); it != at_.end()) n += it->second;
    if (auto it = parked_.find(v); it != parked_.end()) {
        for (int from : it->second) n += (t >= from);
    }
    return n;
}

int ConflictAvoidanceTable::edge_conflicts(Cell u, Cell v, int t) const {
    if (u == v) return 0;
    auto it = moves_.find(move_key(v, u, t));
    return it == moves_.end() ? 0 : it->second;
}

}  // namespace hocbs
