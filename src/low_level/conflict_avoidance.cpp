// Conflict-avoidance table built from the other agents' current paths.
#include "low_level/conflict_avoidance.hpp"

#include <algorithm>

namespace hocbs {

void ConflictAvoidanceTable::add(Cell v, Event e) {
    if (v >= static_cast<Cell>(slot_.size())) slot_.resize(v + 1, -1);
    if (slot_[v] < 0) {
        slot_[v] = static_cast<int>(lists_.size());
        lists_.emplace_back();
    }
    lists_[slot_[v]].push_back(e);
}

void ConflictAvoidanceTable::remove(Cell v, Event e) {
    if (v < 0 || v >= static_cast<Cell>(slot_.size()) || slot_[v] < 0) return;
    std::vector<Event>& list = lists_[slot_[v]];
    if (auto it = std::find(list.begin(), list.end(), e); it != list.end()) {
        *it = list.back();
        list.pop_back();
    }
}

template <class Apply>
void ConflictAvoidanceTable::for_each_event(const Path& path, Apply apply) {
    const int end = static_cast<int>(path.size()) - 1;
    for (int t = 0; t < end; ++t) {
        apply(path[t], Event{t, kOccupied});
        if (path[t + 1] != path[t]) apply(path[t + 1], Event{t + 1, path[t]});
    }
    apply(path.back(), Event{end, kParked});
}

void ConflictAvoidanceTable::add_path(const Path& path) {
    if (path.empty()) return;
    for_each_event(path, [this](Cell v, Event e) { add(v, e); });
    ++ends_[static_cast<int>(path.size()) - 1];
}

void ConflictAvoidanceTable::remove_path(const Path& path) {
    if (path.empty()) return;
    for_each_event(path, [this](Cell v, Event e) { remove(v, e); });
    if (auto it = ends_.find(static_cast<int>(path.size()) - 1); it != ends_.end() && --it->second == 0)
        ends_.erase(it);
}

int ConflictAvoidanceTable::vertex_conflicts(Cell v, int t) const {
    const std::vector<Event>* list = events(v);
    if (!list) return 0;
    int n = 0;
    for (const Event& e : *list) {
        n += (e.from == kOccupied && e.t == t) || (e.from == kParked && t >= e.t);
    }
    return n;
}

int ConflictAvoidanceTable::edge_conflicts(Cell u, Cell v, int t) const {
    if (u == v) return 0;
    const std::vector<Event>* list = events(u);  // agents entering u from v at t
    if (!list) return 0;
    int n = 0;
    for (const Event& e : *list) n += (e.from == v && e.t == t);
    return n;
}

}  // namespace hocbs
