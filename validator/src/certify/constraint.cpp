// Constraints: constructors, their certificate text, barrier cells, the compiled
// per-agent table and the direct "does this path violate it" test.
#include "mapfv/certify/constraint.hpp"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <stdexcept>

#include "text.hpp"

namespace mapfv::cert {

std::string to_string(ConstraintKind kind) {
    switch (kind) {
        case ConstraintKind::vertex:
            return "vertex";
        case ConstraintKind::edge:
            return "edge";
        case ConstraintKind::range:
            return "range";
        case ConstraintKind::barrier:
            return "barrier";
        case ConstraintKind::length_max:
            return "length_max";
        case ConstraintKind::length_min:
            return "length_min";
    }
    return "?";
}

Constraint vertex(int agent, Cell v, std::int64_t t) {
    return {ConstraintKind::vertex, agent, v, {}, t, 0};
}
Constraint edge(int agent, Cell u, Cell v, std::int64_t t) {
    return {ConstraintKind::edge, agent, u, v, t, 0};
}
Constraint range(int agent, Cell v, std::int64_t t1, std::int64_t t2) {
    return {ConstraintKind::range, agent, v, {}, t1, t2};
}
Constraint barrier(int agent, Cell u, Cell v, std::int64_t t) {
    return {ConstraintKind::barrier, agent, u, v, t, 0};
}
Constraint length_max(int agent, std::int64_t t) {
    return {ConstraintKind::length_max, agent, {}, {}, t, 0};
}
Constraint length_min(int agent, std::int64_t t) {
    return {ConstraintKind::length_min, agent, {}, {}, t, 0};
}

std::string to_string(const Constraint& c) {
    std::string s = "[\"" + to_string(c.kind) + "\", " + std::to_string(c.agent) + ", ";
    switch (c.kind) {
        case ConstraintKind::vertex:
            s += cell_text(c.first) + ", " + std::to_string(c.t);
            break;
        case ConstraintKind::edge:
        case ConstraintKind::barrier:
            s += cell_text(c.first) + ", " + cell_text(c.second) + ", " + std::to_string(c.t);
            break;
        case ConstraintKind::range:
            s += cell_text(c.first) + ", " + std::to_string(c.t) + ", " +
                 (c.t_end == kForever ? std::string("null") : std::to_string(c.t_end));
            break;
        case ConstraintKind::length_max:
        case ConstraintKind::length_min:
            s += std::to_string(c.t);
            break;
    }
    return s + "]";
}

std::vector<TimedCell> barrier_cells(const Constraint& b) {
    const int dx = b.first.x > b.second.x ? 1 : b.first.x < b.second.x ? -1 : 0;
    const int dy = b.first.y > b.second.y ? 1 : b.first.y < b.second.y ? -1 : 0;
    const int n = std::abs(b.first.x - b.second.x) + std::abs(b.first.y - b.second.y);
    std::vector<TimedCell> out;
    for (int d = 0; d <= n && b.t - d >= 0; ++d)
        out.push_back({{b.second.x + d * dx, b.second.y + d * dy}, b.t - d});
    return out;
}

std::uint64_t hash_of(const Constraint& c) noexcept {
    // splitmix64 over the fields.
    auto mix = [](std::uint64_t h, std::uint64_t v) {
        h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
        h ^= h >> 30;
        h *= 0xbf58476d1ce4e5b9ULL;
        h ^= h >> 27;
        h *= 0x94d049bb133111ebULL;
        return h ^ (h >> 31);
    };
    std::uint64_t h = static_cast<std::uint64_t>(c.kind);
    h = mix(h, static_cast<std::uint64_t>(c.agent));
    h = mix(h, (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.first.x)) << 32) |
                   static_cast<std::uint32_t>(c.first.y));
    h = mix(h, (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.second.x)) << 32) |
                   static_cast<std::uint32_t>(c.second.y));
    h = mix(h, static_cast<std::uint64_t>(c.t));
    h = mix(h, static_cast<std::uint64_t>(c.t_end));
    return h;
}

// ---- ConstraintTable ---------------------------------------------------------------

namespace {

std::size_t slot_hash(int cell) noexcept {
    std::uint64_t x = static_cast<std::uint32_t>(cell);
    x *= 0x9e3779b97f4a7c15ULL;
    return static_cast<std::size_t>(x >> 17);
}

}  // namespace

ConstraintTable::ConstraintTable(const Grid& grid, int goal,
                                 std::span<const Constraint> constraints)
    : goal_(goal), num_constraints_(constraints.size()) {
    struct Fact {
        int cell;
        std::int64_t from, to;
    };
    struct EdgeFact {
        int to, from;
        std::int64_t t;
    };
    std::vector<Fact> facts;
    std::vector<EdgeFact> edge_facts;
    std::int64_t wait_at_goal =
        0;  // the latest t of an edge constraint forbidding a wait at the goal
    auto note_time = [&](std::int64_t t) { last_time_ = std::max(last_time_, t); };
    for (const Constraint& c : constraints) {
        switch (c.kind) {
            case ConstraintKind::vertex:
                facts.push_back({static_cast<int>(grid.index(c.first)), c.t, c.t});
                note_time(c.t);
                break;
            case ConstraintKind::range:
                if (c.t_end == kForever) {
                    facts.push_back({static_cast<int>(grid.index(c.first)), c.t, kForever});
                    note_time(c.t);
                } else if (c.t_end >= c.t) {
                    facts.push_back({static_cast<int>(grid.index(c.first)), c.t, c.t_end});
                    note_time(c.t_end);
                }
                break;
            case ConstraintKind::barrier:
                for (const TimedCell& tc : barrier_cells(c))
                    facts.push_back({static_cast<int>(grid.index(tc.cell)), tc.t, tc.t});
                note_time(c.t);
                break;
            case ConstraintKind::edge:
                if (c.t >= 1) {
                    const int from = static_cast<int>(grid.index(c.first));
                    const int to = static_cast<int>(grid.index(c.second));
                    edge_facts.push_back({to, from, c.t});
                    if (from == goal && to == goal) wait_at_goal = std::max(wait_at_goal, c.t);
                }
                note_time(c.t);
                break;
            case ConstraintKind::length_max:
                length_max_ = std::min(length_max_, c.t);
                note_time(c.t);
                break;
            case ConstraintKind::length_min:
                length_min_ = std::max(length_min_, c.t);
                note_time(c.t);
                break;
        }
    }
    std::sort(facts.begin(), facts.end(), [](const Fact& a, const Fact& b) {
        return a.cell != b.cell   ? a.cell < b.cell
               : a.from != b.from ? a.from < b.from
                                  : a.to < b.to;
    });
    std::sort(edge_facts.begin(), edge_facts.end(), [](const EdgeFact& a, const EdgeFact& b) {
        return a.to != b.to ? a.to < b.to : a.from != b.from ? a.from < b.from : a.t < b.t;
    });
    // Distinct cells with facts.
    std::vector<int> cells;
    for (const Fact& f : facts) cells.push_back(f.cell);
    for (const EdgeFact& e : edge_facts) cells.push_back(e.to);
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    if (!cells.empty()) slots_.resize(std::bit_ceil(cells.size() * 2 + 2));
    const std::size_t mask = slots_.size() - 1;
    std::size_t fi = 0, ei = 0;
    for (int cell : cells) {
        std::size_t s = slot_hash(cell) & mask;
        while (slots_[s].cell != -1) s = (s + 1) & mask;
        Slot& slot = slots_[s];
        slot.cell = cell;
        slot.intervals_begin = static_cast<std::uint32_t>(intervals_.size());
        for (; fi < facts.size() && facts[fi].cell == cell; ++fi) {
            // Merge overlapping or touching intervals (sorted by start).
            if (intervals_.size() > slot.intervals_begin &&
                (intervals_.back().to == kForever || facts[fi].from <= intervals_.back().to + 1))
                intervals_.back().to = std::max(intervals_.back().to, facts[fi].to);
            else
                intervals_.push_back({facts[fi].from, facts[fi].to});
        }
        slot.intervals_end = static_cast<std::uint32_t>(intervals_.size());
        slot.edges_begin = static_cast<std::uint32_t>(edges_.size());
        for (; ei < edge_facts.size() && edge_facts[ei].to == cell; ++ei)
            edges_.push_back({edge_facts[ei].from, edge_facts[ei].t});
        slot.edges_end = static_cast<std::uint32_t>(edges_.size());
    }
    // When the agent may stay at its goal for good.
    earliest_stay_ = wait_at_goal;
    if (const Slot* s = find(goal)) {
        for (std::uint32_t i = s->intervals_begin; i < s->intervals_end; ++i) {
            if (intervals_[i].to == kForever) {
                earliest_stay_ = kInfinite;
                break;
            }
            earliest_stay_ = std::max(earliest_stay_, intervals_[i].to + 1);
        }
    }
}

const ConstraintTable::Slot* ConstraintTable::find(int cell) const noexcept {
    if (slots_.empty()) return nullptr;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t s = slot_hash(cell) & mask;; s = (s + 1) & mask) {
        if (slots_[s].cell == cell) return &slots_[s];
        if (slots_[s].cell == -1) return nullptr;
    }
}

bool ConstraintTable::allowed(int cell, std::int64_t t) const noexcept {
    const Slot* s = find(cell);
    if (s == nullptr) return true;
    // Intervals are sorted by start and disjoint: the last one starting at or before t.
    const Interval* b = intervals_.data() + s->intervals_begin;
    const Interval* e = intervals_.data() + s->intervals_end;
    const Interval* it =
        std::upper_bound(b, e, t, [](std::int64_t v, const Interval& i) { return v < i.from; });
    if (it == b) return true;
    --it;
    return !(it->to == kForever || t <= it->to);
}

bool ConstraintTable::move_allowed(int from, int to, std::int64_t t) const noexcept {
    const Slot* s = find(to);
    if (s == nullptr) return true;
    for (std::uint32_t i = s->edges_begin; i < s->edges_end; ++i)
        if (edges_[i].from == from && edges_[i].t == t) return false;
    return true;
}

bool ConstraintTable::blocked_for_good(int cell) const noexcept {
    const Slot* s = find(cell);
    if (s == nullptr || s->intervals_begin == s->intervals_end) return false;
    return intervals_[s->intervals_end - 1].to == kForever;
}

// ---- violates ----------------------------------------------------------------------

bool violates(const Grid& grid, std::span<const int> path, int goal, const Constraint& c) {
    const auto n = static_cast<std::int64_t>(path.size());
    auto at = [&](std::int64_t t) {
        return t < n ? path[static_cast<std::size_t>(t)] : path.back();
    };
    std::int64_t cost = n - 1;
    while (cost > 0 && path[static_cast<std::size_t>(cost - 1)] == goal) --cost;
    switch (c.kind) {
        case ConstraintKind::vertex:
            return at(c.t) == static_cast<int>(grid.index(c.first));
        case ConstraintKind::edge:
            return c.t >= 1 && at(c.t - 1) == static_cast<int>(grid.index(c.first)) &&
                   at(c.t) == static_cast<int>(grid.index(c.second));
        case ConstraintKind::range: {
            if (c.t_end != kForever && c.t_end < c.t) return false;
            const int v = static_cast<int>(grid.index(c.first));
            // Times from n on all see the last cell.
            const std::int64_t listed_end = c.t_end == kForever ? n - 1 : std::min(c.t_end, n - 1);
            for (std::int64_t s = c.t; s <= listed_end; ++s)
                if (path[static_cast<std::size_t>(s)] == v) return true;
            const bool reaches_tail = c.t_end == kForever || c.t_end >= n;
            return reaches_tail && path.back() == v;
        }
        case ConstraintKind::barrier:
            for (const TimedCell& tc : barrier_cells(c))
                if (at(tc.t) == static_cast<int>(grid.index(tc.cell))) return true;
            return false;
        case ConstraintKind::length_max:
            return cost > c.t;
        case ConstraintKind::length_min:
            return cost <= c.t;
    }
    return false;
}

}  // namespace mapfv::cert
