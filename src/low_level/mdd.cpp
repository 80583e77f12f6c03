// MDD construction by forward reachability (pruned by the distance heuristic) and
// a backward pass keeping only nodes from which (goal, cost) is reachable.
#include "low_level/mdd.hpp"

#include <algorithm>
#include <unordered_map>

#include "core/distance_table.hpp"

namespace hocbs {

Mdd Mdd::build(const Grid& grid, Cell start, Cell goal, int cost, const std::vector<int>& dist,
               const ConstraintTable& ct) {
    Mdd mdd;
    mdd.cost_ = cost;
    mdd.goal_ = goal;
    mdd.goal_level_ = {goal};
    if (cost < 0 || dist[start] > cost || !ct.can_finish_at(cost) || !ct.vertex_allowed(start, 0))
        return mdd;

    // States are (cell, left): `left` records that the path has been off its goal at
    // some time >= min_cost - 1, which a length constraint "cost >= min_cost" needs
    // (the cost is one more than the last time off the goal). Without such a
    // constraint every state counts as `left`.
    const int lm = ct.min_cost();
    auto left_after = [&](bool left, Cell v, int t) { return left || lm <= 0 || (t >= lm - 1 && v != goal); };
    using State = std::pair<Cell, bool>;
    std::vector<std::vector<State>> levels(cost + 1);
    std::vector<std::vector<std::vector<int>>> children(cost);
    levels[0] = {{start, left_after(false, start, 0)}};
    for (int t = 1; t <= cost; ++t) {
        std::unordered_map<long long, int> index;
        std::vector<State>& next = levels[t];
        children[t - 1].resize(levels[t - 1].size());
        for (std::size_t i = 0; i < levels[t - 1].size(); ++i) {
            const Cell u = levels[t - 1][i].first;  // (not a structured binding: clang 14
            const bool left = levels[t - 1][i].second;  // cannot capture those in a lambda)
            auto consider = [&](Cell v) {
                if (dist[v] > cost - t) return;
                if (t == cost && v != goal) return;
                if (!ct.move_allowed(u, v, t)) return;
                const bool l = left_after(left, v, t);
                if (t == cost && !l) return;
                auto [it, fresh] = index.emplace(2LL * v + l, static_cast<int>(next.size()));
                if (fresh) next.push_back({v, l});
                children[t - 1][i].push_back(it->second);
            };
            consider(u);
            for (Cell v : grid.neighbours(u)) consider(v);
        }
        if (next.empty()) return mdd;
    }
    if (cost == 0 && !levels[0][0].second) return mdd;
    // Backward: keep states with a path to the last level.
    std::vector<std::vector<char>> alive(cost + 1);
    alive[cost].assign(levels[cost].size(), 1);
    for (int t = cost - 1; t >= 0; --t) {
        alive[t].assign(levels[t].size(), 0);
        for (std::size_t i = 0; i < levels[t].size(); ++i) {
            for (int c : children[t][i]) {
                if (alive[t + 1][c]) {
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
        for (std::size_t i = 0; i < levels[t].size(); ++i)
            if (alive[t][i]) mdd.levels_[t].push_back(levels[t][i].first);
        std::sort(mdd.levels_[t].begin(), mdd.levels_[t].end());
        mdd.levels_[t].erase(std::unique(mdd.levels_[t].begin(), mdd.levels_[t].end()),
                             mdd.levels_[t].end());
    }
    mdd.children_.resize(cost);
    for (int t = 0; t < cost; ++t) {
        mdd.children_[t].resize(mdd.levels_[t].size());
        for (std::size_t i = 0; i < levels[t].size(); ++i) {
            if (!alive[t][i]) continue;
            const int from = mdd.index_of(levels[t][i].first, t);
            for (int c : children[t][i]) {
                if (alive[t + 1][c]) mdd.children_[t][from].push_back(mdd.index_of(levels[t + 1][c].first, t + 1));
            }
        }
        for (auto& c : mdd.children_[t]) {
            std::sort(c.begin(), c.end());
            c.erase(std::unique(c.begin(), c.end()), c.end());
        }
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
    const auto& c = children_[t - 1][i];
    return std::binary_search(c.begin(), c.end(), j);
}

std::vector<Cell> Mdd::successors(Cell v, int t) const {
    if (empty()) return {};
    if (t >= cost_) return v == goal_ ? std::vector<Cell>{goal_} : std::vector<Cell>{};
    const int i = index_of(v, t);
    if (i < 0) return {};
    std::vector<Cell> out;
    for (int j : children_[t][i]) out.push_back(levels_[t + 1][j]);
    return out;
}

long long Mdd::size() const {
    long long n = 0;
    for (const auto& l : levels_) n += static_cast<long long>(l.size());
    return n;
}

}  // namespace hocbs
