// The checker's own single-agent searches over (cell, time) under one agent's
// effective constraints (docs/certificates.md, "Constraints"): the optimal constrained
// cost c_a(N) with a witness path, the earliest arrival at a cell (optionally never
// using one move), and plain BFS distances on the map. All are exact, and all
// terminate: after the table's last constrained time the problem is static, so later
// times of a cell merge into one state that keeps its EARLIEST time (proofs/README.md,
// "FINDING: earliest_arrival is not a lower bound").
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mapfv/certify/constraint.hpp"
#include "mapfv/grid.hpp"

namespace mapfv::cert {

/// Thrown when a search, an MDD, a pair check or a vertex cover needs more work than
/// the budget allows (the certificate is then refused, not run for hours).
class WorkLimit : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Work units (expanded search states, MDD nodes, joint states, cover branches),
/// counted per piece of work and in total. Not thread-safe; one per check.
class WorkBudget {
  public:
    WorkBudget(std::uint64_t total, std::uint64_t per_piece)
        : total_(total), per_piece_(per_piece) {}
    /// Starts a new piece of work (a search, an MDD, ...) named `what` for messages.
    void begin(std::string what) {
        piece_ = 0;
        what_ = std::move(what);
    }
    /// Charges n units; throws WorkLimit naming the piece when a limit is passed.
    void charge(std::uint64_t n = 1);
    std::uint64_t used() const noexcept { return used_; }
    std::uint64_t per_piece() const noexcept { return per_piece_; }

  private:
    std::uint64_t total_, per_piece_;
    std::uint64_t used_ = 0, piece_ = 0;
    std::string what_;
};

/// Distance value of an unreachable cell.
inline constexpr int kUnreachable = -1;

/// Static BFS distances (4-neighbour moves between passable cells, no constraints)
/// from `source` (a passable cell index) to every cell; kUnreachable elsewhere.
std::vector<int> bfs_distances(const Grid& grid, int source);

/// BFS distance arrays by source cell, computed on demand; keeps at most `capacity`
/// arrays (least recently used dropped first). Deterministic.
class DistanceCache {
  public:
    DistanceCache(const Grid& grid, std::size_t capacity) : grid_(&grid), capacity_(capacity) {}
    /// The distances from `source`; the array stays valid while the pointer is held.
    std::shared_ptr<const std::vector<int>> from(int source);
    std::uint64_t computed() const noexcept { return computed_; }

  private:
    const Grid* grid_;
    std::size_t capacity_;
    using Entry = std::pair<int, std::shared_ptr<const std::vector<int>>>;
    std::list<Entry> entries_;  // most recent first
    std::unordered_map<int, std::list<Entry>::iterator> index_;
    std::uint64_t computed_ = 0;
};

/// Reusable memory of the searches (hash table, heap, state arena), so that 10^5
/// searches do not allocate 10^5 times. One per check; not shared between threads.
class SearchWorkspace {
  public:
    SearchWorkspace();
    ~SearchWorkspace();
    SearchWorkspace(const SearchWorkspace&) = delete;
    SearchWorkspace& operator=(const SearchWorkspace&) = delete;
    struct Impl;
    Impl& impl() noexcept { return *impl_; }

  private:
    std::unique_ptr<Impl> impl_;
};

struct CostResult {
    std::int64_t cost = kInfinite;  ///< c_a(N); kInfinite if no path obeys the constraints
    std::vector<int> path;          ///< a witness of that cost: cells at times 0 .. cost
    std::uint64_t expanded = 0;
};

/// The optimal cost of an agent from `start` at time 0 to `goal` under `table` (its
/// effective constraints): the least c such that some path obeys every constraint,
/// is at the goal at every time >= c and not at time c - 1 (so its cost is exactly
/// c, which length_min needs), with c <= length_max. `to_goal` are the BFS distances
/// to the goal (the A* heuristic). A* over states (cell, min(t, T + 1)), T = the
/// table's last time; f = max(t + dist, c_0) with c_0 = max(earliest stay,
/// length_min + 1). Throws WorkLimit past the budget.
CostResult optimal_cost(const Grid& grid, const ConstraintTable& table, int start, int goal,
                        std::span<const int> to_goal, WorkBudget& budget, SearchWorkspace& ws);

/// The earliest arrival at `target` (docs/certificates.md): the least s such that a
/// walk from `start` at time 0 is at target at s, never takes the move skip_from ->
/// target (skip_from = -1: no skipped move), obeys the vertex, edge, range and barrier
/// constraints of `table` at every time 0 .. s and its length_max (at `goal` from
/// then on) within 0 .. s. kInfinite if none. `to_target` are the BFS distances to the
/// target. Throws WorkLimit past the budget.
std::int64_t earliest_arrival(const Grid& grid, const ConstraintTable& table, int start, int goal,
                              int target, int skip_from, std::span<const int> to_target,
                              WorkBudget& budget, SearchWorkspace& ws);

}  // namespace mapfv::cert
