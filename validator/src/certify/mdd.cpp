// MDDs by a forward pass (reachable under the constraints, within the distance
// bound), the goal dropped from the layer before the last (the cost is exact), and a
// backward pass (can still reach the goal at the cost); the joint layer-by-layer
// search over pairs of MDD states.
#include "mapfv/certify/mdd.hpp"

#include <algorithm>

namespace mapfv::cert {

std::size_t Mdd::size() const noexcept {
    std::size_t n = 0;
    for (const auto& l : layers) n += l.size();
    return n;
}

Mdd build_mdd(const Grid& grid, const ConstraintTable& table, int start, int goal,
              std::int64_t cost, std::span<const int> to_goal, WorkBudget& budget) {
    Mdd mdd;
    const std::int64_t c0 =
        std::max({table.earliest_stay(), table.length_min() + 1, std::int64_t{0}});
    if (cost < 0 || table.earliest_stay() == kInfinite || cost < c0 || cost > table.length_max())
        return mdd;
    const int w = grid.width(), h = grid.height();
    auto fits = [&](int cell, std::int64_t t) {
        const int d = to_goal[static_cast<std::size_t>(cell)];
        return d != kUnreachable && t + d <= cost;
    };
    if (!fits(start, 0) || !table.allowed(start, 0)) return mdd;
    // Forward: layers of reachable states.
    std::vector<std::vector<int>> layers(static_cast<std::size_t>(cost) + 1);
    layers[0] = {start};
    for (std::int64_t t = 1; t <= cost; ++t) {
        auto& cur = layers[static_cast<std::size_t>(t)];
        for (int x : layers[static_cast<std::size_t>(t - 1)]) {
            const int cx = x % w, cy = x / w;
            const int cand[5] = {x, cx + 1 < w ? x + 1 : -1, cx > 0 ? x - 1 : -1,
                                 cy + 1 < h ? x + w : -1, cy > 0 ? x - w : -1};
            for (int y : cand) {
                if (y < 0 || grid.blocked(grid.cell(static_cast<std::size_t>(y)))) continue;
                if (!fits(y, t) || !table.allowed(y, t) || !table.move_allowed(x, y, t)) continue;
                cur.push_back(y);
            }
        }
        std::sort(cur.begin(), cur.end());
        cur.erase(std::unique(cur.begin(), cur.end()), cur.end());
        budget.charge(cur.size() + 1);
        if (cur.empty()) return mdd;
    }
    auto& last = layers.back();
    if (!std::binary_search(last.begin(), last.end(), goal)) return mdd;
    last = {goal};
    // Exactly `cost`: not at the goal one step before (such a walk costs less).
    if (cost >= 1) {
        auto& before = layers[static_cast<std::size_t>(cost) - 1];
        before.erase(std::remove(before.begin(), before.end(), goal), before.end());
        if (before.empty()) return mdd;
    }
    // Backward: keep the states with a successor kept in the next layer.
    std::vector<std::vector<std::uint32_t>> next_begin(static_cast<std::size_t>(cost));
    std::vector<std::vector<std::uint32_t>> next(static_cast<std::size_t>(cost));
    for (std::int64_t t = cost - 1; t >= 0; --t) {
        const auto ti = static_cast<std::size_t>(t);
        const auto& after = layers[ti + 1];
        std::vector<int> kept;
        std::vector<std::uint32_t> begin{0}, succ;
        for (int x : layers[ti]) {
            const std::size_t before = succ.size();
            // Successors in ascending cell order (after is sorted).
            const int cx = x % w, cy = x / w;
            int cand[5] = {x, cx + 1 < w ? x + 1 : -1, cx > 0 ? x - 1 : -1, cy + 1 < h ? x + w : -1,
                           cy > 0 ? x - w : -1};
            std::sort(std::begin(cand), std::end(cand));
            for (int y : cand) {
                if (y < 0) continue;
                const auto it = std::lower_bound(after.begin(), after.end(), y);
                if (it == after.end() || *it != y) continue;
                if (!table.move_allowed(x, y, t + 1)) continue;
                succ.push_back(static_cast<std::uint32_t>(it - after.begin()));
            }
            if (succ.size() > before) {
                kept.push_back(x);
                begin.push_back(static_cast<std::uint32_t>(succ.size()));
            }
        }
        budget.charge(kept.size() + 1);
        if (kept.empty()) return mdd;
        layers[ti] = std::move(kept);
        next_begin[ti] = std::move(begin);
        next[ti] = std::move(succ);
    }
    mdd.cost = cost;
    mdd.goal = goal;
    mdd.layers = std::move(layers);
    mdd.next_begin = std::move(next_begin);
    mdd.next = std::move(next);
    return mdd;
}

namespace {

// Agent a's state at time t as (layer index), with staying at the goal after its cost.
struct Walker {
    const Mdd& m;
    int cell(std::int64_t t, std::uint32_t i) const {
        return t >= m.cost ? m.goal : m.layers[static_cast<std::size_t>(t)][i];
    }
    // Successor indices of state i at t (in layer t + 1).
    std::span<const std::uint32_t> next(std::int64_t t, std::uint32_t i,
                                        std::uint32_t& stay) const {
        if (t >= m.cost) {
            stay = 0;
            return {&stay, 1};
        }
        const auto ti = static_cast<std::size_t>(t);
        const auto& b = m.next_begin[ti];
        return {m.next[ti].data() + b[i], m.next[ti].data() + b[i + 1]};
    }
};

}  // namespace

bool conflict_free_pair_exists(const Mdd& a, const Mdd& b, WorkBudget& budget) {
    if (a.empty() || b.empty()) return false;
    const Walker wa{a}, wb{b};
    const std::int64_t end = std::max(a.cost, b.cost);
    std::vector<std::uint64_t> cur{0}, nxt;  // (index in a's layer) << 32 | index in b's layer
    if (wa.cell(0, 0) == wb.cell(0, 0)) return false;
    for (std::int64_t t = 0; t < end; ++t) {
        nxt.clear();
        for (std::uint64_t s : cur) {
            const auto ia = static_cast<std::uint32_t>(s >> 32), ib = static_cast<std::uint32_t>(s);
            const int xa = wa.cell(t, ia), xb = wb.cell(t, ib);
            std::uint32_t stay_a = 0, stay_b = 0;
            for (std::uint32_t na : wa.next(t, ia, stay_a)) {
                const int ya = wa.cell(t + 1, na);
                for (std::uint32_t nb : wb.next(t, ib, stay_b)) {
                    const int yb = wb.cell(t + 1, nb);
                    if (ya == yb) continue;                          // vertex conflict
                    if (ya == xb && yb == xa && ya != xa) continue;  // swap
                    nxt.push_back((std::uint64_t{na} << 32) | nb);
                }
            }
        }
        std::sort(nxt.begin(), nxt.end());
        nxt.erase(std::unique(nxt.begin(), nxt.end()), nxt.end());
        budget.charge(nxt.size() + 1);
        if (nxt.empty()) return false;
        cur.swap(nxt);
    }
    return true;  // both at their (distinct) goals from `end` on
}

}  // namespace mapfv::cert
