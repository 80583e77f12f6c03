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

void ConflictAvoidanceTable::add_path(const Path& path) {
    if (path.empty()) return;
    const int end = static_cast<int>(path.size()) - 1;
    for (int t = 0; t < end; ++t) {
        add(path[t], {t, kOccupied});
        if (path[t + 1] != path[t]) add(path[t + 1], {t + 1, path[t]});
    }
    add(path.back(), {end, kParked});
    ++ends_[end];
}

void ConflictAvoidanceTable::remove_path(const Path& path) {
    if (path.empty()) return;
    const int end = static_cast<int>(path.size()) - 1;
    for (int t = 0; t < end; ++t) {
        remove(path[t], {t, kOccupied});
        if (path[t + 1] != path[t]) remove(path[t + 1], {t + 1, path[t]});
    }
    remove(path.back(), {end, kParked});
    if (auto it = ends_.find(end); it != ends_.end() && --it->second == 0) ends_.erase(it);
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
