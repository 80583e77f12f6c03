// The conflict-avoidance table: where the other agents are, so that the low level
// can break ties toward paths with fewer conflicts (Standley 2010; used by all CBS
// variants). An agent occupies its last cell forever after its path ends. Paths can
// be added and removed again, so that one table follows the high level from node to
// node with only the paths that changed. Per cell it keeps a short list of events
// (occupied at t, entered at t from a cell, parked from t): queries scan one list.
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
    static constexpr Cell kOccupied = -2;  // Event::from of "at the cell at t"
    static constexpr Cell kParked = -3;    // Event::from of "at the cell from t on"
    struct Event {
        int t;
        Cell from;  // a cell: entered from it at t; or kOccupied / kParked
        bool operator==(const Event&) const = default;
    };
    // Calls apply(cell, event) for every event of the path.
    template <class Apply>
    static void for_each_event(const Path& path, Apply apply);
    void add(Cell v, Event e);
    void remove(Cell v, Event e);
    const std::vector<Event>* events(Cell v) const {
        if (v < 0 || v >= static_cast<Cell>(slot_.size()) || slot_[v] < 0) return nullptr;
        return &lists_[slot_[v]];
    }
    std::vector<int> slot_;                  // cell -> index in lists_, -1 if none yet
    std::vector<std::vector<Event>> lists_;  // events per touched cell
    std::map<int, int> ends_;                // path end -> count
};

}  // namespace hocbs
