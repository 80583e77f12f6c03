// Space-time A* for one agent (Silver 2005; the CBS low level of Sharon et al. 2015).
#include "low_level/space_time_astar.hpp"

#include <algorithm>
#include <cassert>
#include <queue>
#include <unordered_map>

#include "core/distance_table.hpp"

namespace hocbs {

namespace {

struct Node {
    Cell cell;
    int t;
    int f;
    int conflicts;
    int parent;
    bool waited_at_goal;
    bool closed = false;
    bool stale = false;
};

}  // namespace

std::optional<Path> find_path(const PathRequest& req, LowLevelStats& stats) {
    assert(req.grid && req.distance_to_goal && req.constraints);
    ++stats.calls;
    const Grid& grid = *req.grid;
    const std::vector<int>& dist = *req.distance_to_goal;
    const ConstraintTable& ct = *req.constraints;
    if (!grid.is_free(req.start) || dist[req.start] >= DistanceTable::kUnreachable) return {};
    const int earliest_finish = ct.earliest_finish();
    if (earliest_finish >= kForever) return {};
    if (!ct.vertex_allowed(req.start, 0)) return {};

    // After `settle`, neither the constraints nor the avoidance table depend on time.
    const int settle = std::max({ct.last_constrained_time(), req.avoid ? req.avoid->horizon() : 0,
                                 earliest_finish}) + 1;
    auto heuristic = [&](Cell c, int t) { return std::max(dist[c], earliest_finish - t); };
    // A state is (cell, time, waited-at-goal): whether the agent reached the goal cell
    // by waiting there. Only an arrival (or the start) can be the time after which the
    // agent stays at its goal, i.e. its cost (which length constraints bound).
    auto state_key = [&](Cell c, int t, bool waited) {
        return ((static_cast<std::uint64_t>(c) * static_cast<std::uint64_t>(settle + 1) +
                 static_cast<std::uint64_t>(std::min(t, settle)))
                << 1) |
               static_cast<std::uint64_t>(waited);
    };

    std::vector<Node> nodes;
    nodes.reserve(1024);
    auto worse = [&nodes](int a, int b) {  // priority-queue order: true if a after b
        const Node& x = nodes[a];
        const Node& y = nodes[b];
        if (x.f != y.f) return x.f > y.f;
        if (x.conflicts != y.conflicts) return x.conflicts > y.conflicts;
        if (x.t != y.t) return x.t < y.t;  // deeper first
        return a > b;                      // older first
    };
    std::priority_queue<int, std::vector<int>, decltype(worse)> open(worse);
    std::unordered_map<std::uint64_t, int> seen;

    auto push = [&](Cell c, int t, int conflicts, int parent, bool waited) {
        const std::uint64_t k = state_key(c, t, waited);
        if (auto it = seen.find(k); it != seen.end()) {
            Node& old = nodes[it->second];
            if (old.closed || old.t < t || (old.t == t && old.conflicts <= conflicts)) return;
            old.stale = true;
        }
        const int f = std::max(t + heuristic(c, t), req.min_cost);
        nodes.push_back({c, t, f, conflicts, parent, waited});
        const int id = static_cast<int>(nodes.size()) - 1;
        seen[k] = id;
        open.push(id);
        ++stats.generated;
    };

    push(req.start, 0, 0, -1, false);
    while (!open.empty()) {
        const int id = open.top();
        open.pop();
        if (nodes[id].stale) continue;
        nodes[id].closed = true;
        const Node cur = nodes[id];
        ++stats.expanded;
        if (cur.cell == req.goal && !cur.waited_at_goal && ct.can_finish_at(cur.t)) {
            Path path(cur.t + 1);
            for (int n = id; n >= 0; n = nodes[n].parent) path[nodes[n].t] = nodes[n].cell;
            return path;
        }
        const int t = cur.t + 1;
        auto expand = [&](Cell next) {
            if (!ct.move_allowed(cur.cell, next, t)) return;
            if (t + heuristic(next, t) > ct.latest_finish() && ct.latest_finish() < kForever) return;
            int conflicts = cur.conflicts;
            if (req.avoid) {
                conflicts += req.avoid->vertex_conflicts(next, t) +
                             req.avoid->edge_conflicts(cur.cell, next, t);
            }
            push(next, t, conflicts, id, next == req.goal && cur.cell == req.goal);
        };
        expand(cur.cell);  // wait
        for (Cell n : grid.neighbours(cur.cell)) expand(n);
    }
    return {};
}

}  // namespace hocbs
