// Single-agent true distances: one BFS from each agent's goal over the free cells.
// These are the low-level heuristic and the root lower bound (sum of distances).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/budget.hpp"
#include "core/instance.hpp"

namespace hocbs {

class DistanceTable {
  public:
    static constexpr int kUnreachable = std::numeric_limits<int>::max() / 4;

    DistanceTable() = default;
    // One BFS per agent; checks `budget` (if given) before each (Budget::check throws).
    explicit DistanceTable(const Instance& instance, Budget* budget = nullptr);

    // Shortest number of moves from cell c to the goal of agent a (kUnreachable if none).
    int operator()(int agent, Cell c) const { return dist_[agent][c]; }
    const std::vector<int>& of(int agent) const { return dist_[agent]; }

    // The rows of the given agents, in that order (for sub-problems).
    DistanceTable select(const std::vector<int>& agents) const;

    // Distance from each agent's start to its goal.
    int start_distance(int agent) const { return start_dist_[agent]; }
    // The first agent whose goal cannot be reached from its start, or -1.
    int first_unreachable_agent() const;
    // Sum over agents of the start distances (a lower bound on the optimal SOC);
    // meaningless when some goal is unreachable.
    long long sum_of_distances() const;

  private:
    std::vector<std::vector<int>> dist_;
    std::vector<int> start_dist_;
};

// Sum over agents of the Manhattan distances from start to goal: a lower bound on the
// optimal SOC on a 4-connected grid, known before any search.
long long manhattan_lower_bound(const Instance& instance);

// Point-to-point distances on one grid, for many queries (e.g. the optimal-length
// column of a written scenario): A* with the Manhattan distance (consistent on a
// 4-connected grid, so the first arrival is exact), with buffers kept across queries,
// so memory stays O(cells) however many agents ask.
class PointDistances {
  public:
    explicit PointDistances(const Grid& grid);
    // Shortest number of moves from `from` to `to`; DistanceTable::kUnreachable if none.
    int operator()(Cell from, Cell to);

  private:
    const Grid& grid_;
    std::vector<std::uint32_t> stamp_;  // == query_: g_ is valid for this query
    std::vector<int> g_;
    std::uint32_t query_ = 0;
};

// BFS distances from one cell to every cell of the grid.
std::vector<int> bfs_distances(const Grid& grid, Cell source);

// BFS distance from `from` to `to` without the move skip_from -> to (kNoCell: no move
// excluded); DistanceTable::kUnreachable if there is no such path.
int bfs_distance_without_move(const Grid& grid, Cell from, Cell to, Cell skip_from);

}  // namespace hocbs
