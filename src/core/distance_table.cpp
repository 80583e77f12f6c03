// BFS distance tables (the "true-distance heuristic" of CBS papers).
#include "core/distance_table.hpp"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <queue>
#include <tuple>

namespace hocbs {

std::vector<int> bfs_distances(const Grid& grid, Cell source) {
    std::vector<int> dist(grid.num_cells(), DistanceTable::kUnreachable);
    if (!grid.is_free(source)) return dist;
    std::vector<Cell> queue;
    queue.reserve(grid.num_free());
    queue.push_back(source);
    dist[source] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const Cell c = queue[head];
        for (Cell n : grid.neighbours(c)) {
            if (dist[n] == DistanceTable::kUnreachable) {
                dist[n] = dist[c] + 1;
                queue.push_back(n);
            }
        }
    }
    return dist;
}

DistanceTable::DistanceTable(const Instance& instance, Budget* budget) {
    const int k = instance.num_agents();
    dist_.reserve(k);
    start_dist_.reserve(k);
    for (int a = 0; a < k; ++a) {
        if (budget) budget->check();
        dist_.push_back(bfs_distances(instance.grid, instance.goals[a]));
        const Cell s = instance.starts[a];
        start_dist_.push_back(instance.grid.is_free(s) ? dist_.back()[s] : kUnreachable);
    }
}

long long manhattan_lower_bound(const Instance& instance) {
    long long sum = 0;
    for (int a = 0; a < instance.num_agents(); ++a) {
        const Point s = instance.grid.point(instance.starts[a]);
        const Point g = instance.grid.point(instance.goals[a]);
        sum += std::abs(s.x - g.x) + std::abs(s.y - g.y);
    }
    return sum;
}

PointDistances::PointDistances(const Grid& grid)
    : grid_(grid),
      stamp_(static_cast<std::size_t>(grid.num_cells()), 0),
      g_(static_cast<std::size_t>(grid.num_cells()), 0) {}

int PointDistances::operator()(Cell from, Cell to) {
    if (!grid_.is_free(from) || !grid_.is_free(to)) return DistanceTable::kUnreachable;
    if (++query_ == 0) {  // wrapped around: forget every stamp
        std::fill(stamp_.begin(), stamp_.end(), 0);
        query_ = 1;
    }
    const Point target = grid_.point(to);
    auto h = [&](Cell c) {
        const Point p = grid_.point(c);
        return std::abs(p.x - target.x) + std::abs(p.y - target.y);
    };
    // (f, -g, cell): least f first, deeper first among equals.
    using Entry = std::tuple<int, int, Cell>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    stamp_[from] = query_;
    g_[from] = 0;
    open.emplace(h(from), 0, from);
    while (!open.empty()) {
        const auto [f, neg_g, c] = open.top();
        open.pop();
        if (-neg_g != g_[c]) continue;  // stale
        if (c == to) return g_[c];
        for (Cell n : grid_.neighbours(c)) {
            const int g = g_[c] + 1;
            if (stamp_[n] == query_ && g_[n] <= g) continue;
            stamp_[n] = query_;
            g_[n] = g;
            open.emplace(g + h(n), -g, n);
        }
    }
    return DistanceTable::kUnreachable;
}

DistanceTable DistanceTable::select(const std::vector<int>& agents) const {
    DistanceTable out;
    for (int a : agents) {
        out.dist_.push_back(dist_[a]);
        out.start_dist_.push_back(start_dist_[a]);
    }
    return out;
}

int DistanceTable::first_unreachable_agent() const {
    for (std::size_t a = 0; a < start_dist_.size(); ++a) {
        if (start_dist_[a] >= kUnreachable) return static_cast<int>(a);
    }
    return -1;
}

long long DistanceTable::sum_of_distances() const {
    long long sum = 0;
    for (int d : start_dist_) sum += d;
    return sum;
}

int bfs_distance_without_move(const Grid& grid, Cell from, Cell to, Cell skip_from) {
    if (from == to) return 0;
    std::vector<int> dist(static_cast<std::size_t>(grid.num_cells()), -1);
    std::vector<Cell> queue{from};
    dist[from] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const Cell u = queue[head];
        for (Cell w : grid.neighbours(u)) {
            if (dist[w] >= 0 || (u == skip_from && w == to)) continue;
            dist[w] = dist[u] + 1;
            if (w == to) return dist[w];
            queue.push_back(w);
        }
    }
    return DistanceTable::kUnreachable;
}

}  // namespace hocbs
