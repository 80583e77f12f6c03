// MDD construction by forward reachability (pruned by the distance heuristic) and
// a backward pass keeping only nodes from which (goal, cost) is reachable.
#include "low_level/mdd.hpp"

#include <algorithm>
#include <cstdint>

#include "core/distance_table.hpp"

namespace hocbs {

Mdd Mdd::build(const Grid& grid, Cell start, Cell goal, int cost, const std::vector<int>& dist,
               const ConstraintTable& ct, Budget* budget) {
    Mdd mdd;
    mdd.cost_ = cost;
    mdd.goal_ = goal;
    mdd.goal_level_ = {goal};
    if (cost < 0 || dist[start] > cost || !ct.can_finish_at(cost) || !ct.vertex_allowed(start, 0))
        return mdd;

    // States are (cell, left): `left` records that the path has been off its goal at
    // some time >= min_cost - 1, which a length constraint "cost >= min_cost" needs
    // (the cost is one more than the last time off the goal). Without such a
    // constraint every state counts as `left`. A state is coded as 2 * cell + left.
    const int lm = ct.min_cost();
    auto left_after = [&](bool left, Cell v, int t) {
        return left || lm <= 0 || (t >= lm - 1 && v != goal);
    };
    // Scratch per thread: the index of a state in the level being built, -1 if absent.
    thread_local std::vector<int> mark;
    if (mark.size() < 2 * static_cast<std::size_t>(grid.num_cells()))
        mark.assign(2 * grid.num_cells(), -1);

    std::vector<std::vector<int>> levels(cost + 1);          // state codes
    std::vector<std::vector<int>> begin(cost), edges(cost);  // CSR of the moves, per level
    levels[0] = {2 * start + static_cast<int>(left_after(false, start, 0))};
    for (int t = 1; t <= cost; ++t) {
        std::vector<int>& next = levels[t];
        begin[t - 1].reserve(levels[t - 1].size() + 1);
        for (const int code : levels[t - 1]) {
            const Cell u = code >> 1;
            const bool left = code & 1;
            begin[t - 1].push_back(static_cast<int>(edges[t - 1].size()));
            auto consider = [&](Cell v) {
                if (dist[v] > cost - t) return;
                if (t == cost && v != goal) return;
                if (!ct.move_allowed(u, v, t)) return;
                const bool l = left_after(left, v, t);
                if (t == cost && !l) return;
                const int c = 2 * v + static_cast<int>(l);
                if (mark[c] < 0) {
                    mark[c] = static_cast<int>(next.size());
                    next.push_back(c);
                }
                edges[t - 1].push_back(mark[c]);
            };
            consider(u);
            for (Cell v : grid.neighbours(u)) consider(v);
        }
        begin[t - 1].push_back(static_cast<int>(edges[t - 1].size()));
        for (const int c : next) mark[c] = -1;
        if (next.empty()) return mdd;
        if (budget) budget->check();  // here, where `mark` is clean again
    }
    if (cost == 0 && !(levels[0][0] & 1)) return mdd;
    // Backward: keep states with a path to the last level.
    std::vector<std::vector<char>> alive(cost + 1);
    alive[cost].assign(levels[cost].size(), 1);
    for (int t = cost - 1; t >= 0; --t) {
        alive[t].assign(levels[t].size(), 0);
        for (std::size_t i = 0; i < levels[t].size(); ++i) {
            for (int e = begin[t][i]; e < begin[t][i + 1]; ++e) {
                if (alive[t + 1][edges[t][e]]) {
                    alive[t][i] = 1;
                    break;
                }
            }
        }
    }
    if (!alive[0][0]) return mdd;
    // Project the live states onto cells: levels of sorted cells and the moves.
    mdd.levels_.resize(cost + 1);
    for (int t = 0; t <= cost; ++t) {
        std::vector<Cell>& cells = mdd.levels_[t];
        for (std::size_t i = 0; i < levels[t].size(); ++i)
            if (alive[t][i]) cells.push_back(levels[t][i] >> 1);
        std::sort(cells.begin(), cells.end());
        cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    }
    mdd.child_begin_.resize(cost);
    mdd.child_.resize(cost);
    std::vector<std::uint64_t> moves;  // (from index << 32) | to index
    for (int t = 0; t < cost; ++t) {
        moves.clear();
        for (std::size_t i = 0; i < levels[t].size(); ++i) {
            if (!alive[t][i]) continue;
            const auto from = static_cast<std::uint64_t>(mdd.index_of(levels[t][i] >> 1, t));
            for (int e = begin[t][i]; e < begin[t][i + 1]; ++e) {
                const int c = edges[t][e];
                if (alive[t + 1][c])
                    moves.push_back(from << 32 | static_cast<std::uint32_t>(
                                                     mdd.index_of(levels[t + 1][c] >> 1, t + 1)));
            }
        }
        std::sort(moves.begin(), moves.end());
        moves.erase(std::unique(moves.begin(), moves.end()), moves.end());
        std::vector<int>& cb = mdd.child_begin_[t];
        std::vector<int>& ch = mdd.child_[t];
        cb.assign(mdd.levels_[t].size() + 1, 0);
        ch.reserve(moves.size());
        for (const std::uint64_t m : moves) {
            ++cb[(m >> 32) + 1];
            ch.push_back(static_cast<int>(m & 0xFFFFFFFFU));
        }
        for (std::size_t i = 1; i < cb.size(); ++i) cb[i] += cb[i - 1];
    }
    return mdd;
}

const std::vector<Cell>& Mdd::level(int t) const {
    return t < static_cast<int>(levels_.size()) ? levels_[t] : goal_level_;
}

int Mdd::index_of(Cell v, int t) const {
    const std::vector<Cell>& l = level(t);
    auto it = std::lower_bound(l.begin(), l.end(), v);
    return (it != l.end() && *it == v) ? static_cast<int>(it - l.begin()) : -1;
}

bool Mdd::contains(Cell v, int t) const { return !empty() && index_of(v, t) >= 0; }

bool Mdd::singleton_at(Cell v, int t) const {
    if (empty()) return false;
    const std::vector<Cell>& l = level(t);
    return l.size() == 1 && l[0] == v;
}

bool Mdd::has_move(Cell u, Cell v, int t) const {
    if (empty() || t <= 0) return false;
    if (t > cost_) return u == goal_ && v == goal_;
    const int i = index_of(u, t - 1);
    const int j = index_of(v, t);
    if (i < 0 || j < 0) return false;
    const std::span<const int> c = child_indices(t - 1, i);
    return std::binary_search(c.begin(), c.end(), j);
}

bool Mdd::unchanged_by(const Constraint& c) const {
    if (empty()) return false;
    switch (c.kind) {
        case ConstraintKind::kVertex:
            return !contains(c.cell, c.t);
        case ConstraintKind::kEdge:
            return !has_move(c.cell, c.cell2, c.t);
        case ConstraintKind::kRange: {
            // Past cost + 1 every level is the goal's, as at cost + 1: a range starting
            // later is checked there.
            const int last = std::min(c.t2, cost_ + 1);
            for (int t = std::min(std::max(0, c.t), cost_ + 1); t <= last; ++t) {
                if (contains(c.cell, t)) return false;
            }
            return true;
        }
        default:
            return false;
    }
}

long long Mdd::size() const {
    long long n = 0;
    for (const auto& l : levels_) n += static_cast<long long>(l.size());
    return n;
}

}  // namespace hocbs
