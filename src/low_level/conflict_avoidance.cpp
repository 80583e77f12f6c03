// Conflict-avoidance table built from the other agents' current paths.
#include "low_level/conflict_avoidance.hpp"

#include <algorithm>

namespace hocbs {

namespace {

// Removes one occurrence of x (order is not kept).
template <class T>
void erase_one(std::vector<T>& list, const T& x) {
    if (auto it = std::find(list.begin(), list.end(), x); it != list.end()) {
        *it = list.back();
        list.pop_back();
    }
}

}  // namespace

ConflictAvoidanceTable::CellEvents& ConflictAvoidanceTable::events_for_update(Cell v) {
    if (v >= static_cast<Cell>(slot_.size())) slot_.resize(v + 1, -1);
    if (slot_[v] < 0) {
        slot_[v] = static_cast<int>(lists_.size());
        lists_.emplace_back();
    }
    return lists_[slot_[v]];
}

template <class At, class Enter, class Park>
void ConflictAvoidanceTable::for_each_event(const Path& path, At on_at, Enter on_enter,
                                            Park on_park) {
    const int end = static_cast<int>(path.size()) - 1;
    for (int t = 0; t < end; ++t) {
        on_at(path[t], t);
        if (path[t + 1] != path[t]) on_enter(path[t + 1], t + 1, path[t]);
    }
    on_park(path.back(), end);
}

void ConflictAvoidanceTable::add_path(const Path& path) {
    if (path.empty()) return;
    for_each_event(
        path, [this](Cell v, int t) { events_for_update(v).at.push_back(t); },
        [this](Cell v, int t, Cell from) { events_for_update(v).entered.emplace_back(t, from); },
        [this](Cell v, int t) { events_for_update(v).parked.push_back(t); });
    ++ends_[static_cast<int>(path.size()) - 1];
}

void ConflictAvoidanceTable::remove_path(const Path& path) {
    if (path.empty()) return;
    // A path added before touched every cell it visits, so the lists exist.
    auto list = [this](Cell v) -> CellEvents* {
        if (v < 0 || v >= static_cast<Cell>(slot_.size()) || slot_[v] < 0) return nullptr;
        return &lists_[slot_[v]];
    };
    for_each_event(
        path,
        [&](Cell v, int t) {
            if (CellEvents* e = list(v)) erase_one(e->at, t);
        },
        [&](Cell v, int t, Cell from) {
            if (CellEvents* e = list(v)) erase_one(e->entered, std::pair<int, Cell>(t, from));
        },
        [&](Cell v, int t) {
            if (CellEvents* e = list(v)) erase_one(e->parked, t);
        });
    if (auto it = ends_.find(static_cast<int>(path.size()) - 1);
        it != ends_.end() && --it->second == 0)
        ends_.erase(it);
}

int ConflictAvoidanceTable::vertex_conflicts(Cell v, int t) const {
    const CellEvents* e = events(v);
    if (!e) return 0;
    int n = 0;
    for (const int at : e->at) n += at == t;
    for (const int from : e->parked) n += t >= from;
    return n;
}

int ConflictAvoidanceTable::edge_conflicts(Cell u, Cell v, int t) const {
    if (u == v) return 0;
    const CellEvents* e = events(u);  // agents entering u from v at t
    if (!e) return 0;
    int n = 0;
    for (const auto& [at, from] : e->entered) n += at == t && from == v;
    return n;
}

}  // namespace hocbs
