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

    // The forward levels, flat (scratch per thread, no allocation once warm): the
    // states of level t are codes[first[t] .. first[t + 1]); the moves of state s go to
    // the states targets[out[s] .. out[s + 1]) (indices into `codes`).
    thread_local std::vector<int> codes, first, out, targets;
    thread_local std::vector<char> alive;
    codes.clear(), first.clear(), out.clear(), targets.clear();
    codes.push_back(2 * start + static_cast<int>(left_after(false, start, 0)));
    first.push_back(0);
    first.push_back(1);
    for (int t = 1; t <= cost; ++t) {
        const int from = first[t - 1], to = first[t];
        for (int s = from; s < to; ++s) {
            const Cell u = codes[s] >> 1;
            const bool left = codes[s] & 1;
            out.push_back(static_cast<int>(targets.size()));
            auto consider = [&](Cell v) {
                if (dist[v] > cost - t) return;
                if (t == cost && v != goal) return;
                if (!ct.move_allowed(u, v, t)) return;
                const bool l = left_after(left, v, t);
                if (t == cost && !l) return;
                const int c = 2 * v + static_cast<int>(l);
                if (mark[c] < 0) {
                    mark[c] = static_cast<int>(codes.size());
                    codes.push_back(c);
                }
                targets.push_back(mark[c]);
            };
            consider(u);
            for (Cell v : grid.neighbours(u)) consider(v);
        }
        for (std::size_t i = static_cast<std::size_t>(to); i < codes.size(); ++i)
            mark[codes[i]] = -1;
        first.push_back(static_cast<int>(codes.size()));
        if (first[t + 1] == first[t]) return mdd;
        if (budget) budget->check();  // here, where `mark` is clean again
    }
    out.push_back(static_cast<int>(targets.size()));
    if (cost == 0 && !(codes[0] & 1)) return mdd;
    // Backward: keep states with a path to the last level.
    alive.assign(codes.size(), 0);
    std::fill(alive.begin() + first[cost], alive.end(), 1);
    for (int s = first[cost] - 1; s >= 0; --s) {
        for (int e = out[s]; e < out[s + 1]; ++e) {
            if (alive[targets[e]]) {
                alive[s] = 1;
                break;
            }
        }
    }
    if (!alive[0]) return mdd;
    // Project the live states onto cells: levels of sorted cells and the moves.
    // `index[s]`: the index of live state s's cell in its level (`mark` is all -1 here
    // and serves as the cell -> index map of one level at a time).
    thread_local std::vector<int> index;
    index.assign(codes.size(), -1);
    mdd.level_start_.reserve(static_cast<std::size_t>(cost) + 2);
    mdd.level_start_.push_back(0);
    for (int t = 0; t <= cost; ++t) {
        std::vector<Cell>& cells = mdd.cells_;
        const std::size_t from = cells.size();
        for (int s = first[t]; s < first[t + 1]; ++s)
            if (alive[s]) cells.push_back(codes[s] >> 1);
        std::sort(cells.begin() + static_cast<long>(from), cells.end());
        cells.erase(std::unique(cells.begin() + static_cast<long>(from), cells.end()), cells.end());
        for (std::size_t i = from; i < cells.size(); ++i)
            mark[cells[i]] = static_cast<int>(i - from);
        for (int s = first[t]; s < first[t + 1]; ++s)
            if (alive[s]) index[s] = mark[codes[s] >> 1];
        for (std::size_t i = from; i < cells.size(); ++i) mark[cells[i]] = -1;
        mdd.level_start_.push_back(static_cast<int>(cells.size()));
    }
    // Successor counts per node, then their prefix sums: the moves of each level come
    // sorted by source, so the children go in node order.
    mdd.child_begin_.assign(static_cast<std::size_t>(mdd.level_start_[cost]) + 1, 0);
    thread_local std::vector<std::uint64_t> moves;  // (from index << 32) | to index
    for (int t = 0; t < cost; ++t) {
        moves.clear();
        for (int s = first[t]; s < first[t + 1]; ++s) {
            if (!alive[s]) continue;
            const auto from = static_cast<std::uint64_t>(index[s]);
            for (int e = out[s]; e < out[s + 1]; ++e) {
                const int c = targets[e];
                if (alive[c]) moves.push_back(from << 32 | static_cast<std::uint32_t>(index[c]));
            }
        }
        std::sort(moves.begin(), moves.end());
        moves.erase(std::unique(moves.begin(), moves.end()), moves.end());
        const auto base = static_cast<std::size_t>(mdd.level_start_[t]);
        for (const std::uint64_t m : moves) {
            ++mdd.child_begin_[base + (m >> 32) + 1];
            mdd.child_.push_back(static_cast<int>(m & 0xFFFFFFFFU));
        }
    }
    for (std::size_t g = 1; g < mdd.child_begin_.size(); ++g)
        mdd.child_begin_[g] += mdd.child_begin_[g - 1];
    return mdd;
}

int Mdd::index_of(Cell v, int t) const {
    const std::span<const Cell> l = level(t);
    auto it = std::lower_bound(l.begin(), l.end(), v);
    return (it != l.end() && *it == v) ? static_cast<int>(it - l.begin()) : -1;
}

bool Mdd::contains(Cell v, int t) const { return !empty() && index_of(v, t) >= 0; }

bool Mdd::singleton_at(Cell v, int t) const {
    if (empty()) return false;
    const std::span<const Cell> l = level(t);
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

long long Mdd::size() const { return static_cast<long long>(cells_.size()); }

}  // namespace hocbs
