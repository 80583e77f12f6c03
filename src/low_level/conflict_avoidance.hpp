// The conflict-avoidance table: where the other agents are, so that the low level
// can break ties toward paths with fewer conflicts (Standley 2010; used by all CBS
// variants). An agent occupies its last cell forever after its path ends. Paths can
// be added and removed again, so that one table follows the high level from node to
// node with only the paths that changed. Per cell it keeps short lists of events
// (occupied at t; entered at t from a cell; parked from t): a query scans the lists
// of one cell that it needs.
#pragma once

#include <map>
#include <vector>

#include "core/plan.hpp"

namespace hocbs {

class ConflictAvoidanceTable {
  public:
    explicit ConflictAvoidanceTable(int num_cells = 0) : slot_(num_cells, -1) {}

    void add_path(const Path& path);
    // Removes a path added before (the same cells and times).
    void remove_path(const Path& path);

    // How many of the recorded agents are at v at time t.
    int vertex_conflicts(Cell v, int t) const;
    // How many of the recorded agents move v -> u arriving at t (a swap with u -> v).
    int edge_conflicts(Cell u, Cell v, int t) const;
    // The last time at which the table changes (after it, counts depend on cells only).
    int horizon() const { return ends_.empty() ? 0 : ends_.rbegin()->first; }
    bool empty() const { return ends_.empty(); }

  private:
    // Per touched cell: the times agents are at it before their paths end, the moves
    // into it (time, from), and the end times of the paths parked on it. Unsorted;
    // removal swaps with the last entry.
    struct CellEvents {
        std::vector<int> at;
        std::vector<std::pair<int, Cell>> entered;
        std::vector<int> parked;
    };
    // Calls on_at(cell, t), on_enter(cell, t, from) and on_park(cell, t) for the path.
    template <class At, class Enter, class Park>
    static void for_each_event(const Path& path, At on_at, Enter on_enter, Park on_park);
    CellEvents& events_for_update(Cell v);
    const CellEvents* events(Cell v) const {
        if (v < 0 || v >= static_cast<Cell>(slot_.size()) || slot_[v] < 0) return nullptr;
        return &lists_[slot_[v]];
    }
    std::vector<int> slot_;          // cell -> index in lists_, -1 if none yet
    std::vector<CellEvents> lists_;  // events per touched cell
    std::map<int, int> ends_;        // path end -> count
};

}  // namespace hocbs
