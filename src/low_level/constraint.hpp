// Constraints a CT node imposes on one agent, and the per-agent table the low level
// queries. Kinds: vertex and edge (CBS), positive/landmark (the agent must be at a
// cell at a time), range (a cell forbidden during [t1, t2], corridor reasoning),
// barrier (a straight segment of cells forbidden at times counted back from its
// end, rectangle reasoning), and length (target reasoning: the agent's cost is at
// most / more than t).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "core/plan.hpp"

namespace hocbs {

inline constexpr int kForever = std::numeric_limits<int>::max() / 4;

enum class ConstraintKind : std::uint8_t {
    kVertex,     // agent not at `cell` at time t
    kEdge,       // agent does not move from `cell` (at t-1) to `cell2` (at t)
    kPositive,   // agent is at `cell` at time t
    kRange,      // agent not at `cell` at any time in [t, t2]
    kBarrier,    // agent not at the cell of the segment cell..cell2 that is d steps
                 // before cell2 at time t - d (d = 0 .. length of the segment)
    kLengthMax,  // agent's cost is at most t: it is at its goal at every time >= t
    kLengthMin,  // agent's cost is more than t: it is not at its goal for good at t
};

struct Constraint {
    int agent = -1;
    ConstraintKind kind = ConstraintKind::kVertex;
    Cell cell = kNoCell;
    Cell cell2 = kNoCell;
    int t = 0;
    int t2 = 0;

    static Constraint vertex(int a, Cell v, int t) {
        return {a, ConstraintKind::kVertex, v, kNoCell, t, t};
    }
    static Constraint edge(int a, Cell u, Cell v, int t) {
        return {a, ConstraintKind::kEdge, u, v, t, t};
    }
    static Constraint positive(int a, Cell v, int t) {
        return {a, ConstraintKind::kPositive, v, kNoCell, t, t};
    }
    static Constraint range(int a, Cell v, int t1, int t2) {
        return {a, ConstraintKind::kRange, v, kNoCell, t1, t2};
    }
    static Constraint barrier(int a, Cell from, Cell to, int t_at_to) {
        return {a, ConstraintKind::kBarrier, from, to, t_at_to, t_at_to};
    }
    static Constraint length_max(int a, Cell goal, int t) {
        return {a, ConstraintKind::kLengthMax, goal, kNoCell, t, t};
    }
    static Constraint length_min(int a, Cell goal, int t) {
        return {a, ConstraintKind::kLengthMin, goal, kNoCell, t, t};
    }

    bool operator==(const Constraint&) const = default;
};

// What constraint c means for `agent`: c itself when it is on that agent; for another
// agent's length constraint "cost <= t" (it holds its goal from t on), a range
// constraint keeping `agent` off that goal from t on; otherwise nothing.
std::optional<Constraint> constraint_for(const Constraint& c, int agent);

// "vertex(a3, (4,5), t=7)" and the like, for logs and test messages.
std::string describe(const Constraint& c, const Grid& grid);

// All constraints on one agent, indexed for the low level's and the MDDs' queries:
// sorted flat vectors searched by binary search, behind a 256-bit cell filter.
class ConstraintTable {
  public:
    ConstraintTable() = default;
    ConstraintTable(const Grid& grid, Cell goal);

    void add(const Constraint& c);

    // May the agent be at cell v at time t?
    bool vertex_allowed(Cell v, int t) const;
    // May the agent move from u (at t-1) to v (at t)? (Also checks v at t.)
    bool move_allowed(Cell u, Cell v, int t) const;
    // May the agent arrive at its goal at time t and stay there forever?
    bool can_finish_at(int t) const;
    // The earliest time at which the agent may stay at its goal for good
    // (kForever if never).
    int earliest_finish() const;
    // The last time step mentioned by any constraint (0 if none): after it, the
    // constraints no longer depend on time.
    int last_constrained_time() const { return last_time_; }
    // The cost must be at most this (kForever if unbounded).
    int latest_finish() const { return length_max_; }
    // The cost must be at least this (from length constraints; 0 if none). A path whose
    // agent sits at its goal from before this time on is too short even if it is
    // still at the goal at a later time.
    int min_cost() const { return length_min_; }
    // Cells blocked from some time on for good (ranges to kForever: other agents' goals
    // reserved by length constraints), with that time.
    const std::vector<std::pair<Cell, int>>& forever_blocked() const { return forever_; }
    bool empty() const { return count_ == 0; }
    int size() const { return count_; }

  private:
    static std::uint64_t key(Cell v, int t) {
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) << 32) |
               static_cast<std::uint32_t>(t);
    }
    // A 256-bit filter of the cells that have vertex (or barrier) constraints, range
    // constraints or edge constraints out of them: most queries are for cells with
    // none, and the filter answers those without searching the sorted lists.
    struct CellFilter {
        std::uint64_t words[4] = {0, 0, 0, 0};
        void set(Cell v) { words[(v >> 6) & 3] |= std::uint64_t{1} << (v & 63); }
        bool may_contain(Cell v) const { return (words[(v >> 6) & 3] >> (v & 63)) & 1; }
    };
    const Grid* grid_ = nullptr;
    Cell goal_ = kNoCell;
    CellFilter vertex_cells_, range_cells_, edge_cells_;
    int count_ = 0;
    int last_time_ = 0;
    int length_min_ = 0;           // cost must be >= this
    int length_max_ = kForever;    // cost must be <= this
    int goal_blocked_until_ = -1;  // last time the goal cell itself is forbidden
    // Sorted flat vectors (a table holds tens of constraints and is built for every
    // low-level call, so node-based hash containers cost more in allocation than they
    // save in look-ups).
    std::vector<std::uint64_t> vertex_;  // key(cell, t)
    struct Range {
        Cell cell;
        int t1;
        int t2;
        auto operator<=>(const Range&) const = default;
    };
    std::vector<Range> ranges_;
    struct EdgeKey {
        Cell from;
        Cell to;
        int t;
        auto operator<=>(const EdgeKey&) const = default;
    };
    std::vector<EdgeKey> edge_;
    std::vector<std::pair<int, Cell>> positive_;  // (time, required cell), one per time
    std::vector<std::pair<Cell, int>> forever_;
    int last_positive_elsewhere_ = -1;
    bool contradictory_ = false;  // positive constraints that no path can meet
};

// Does the path (ending at the agent's goal, where it then stays) satisfy every
// constraint of the table?
bool path_satisfies(const Path& path, const ConstraintTable& table);

}  // namespace hocbs
