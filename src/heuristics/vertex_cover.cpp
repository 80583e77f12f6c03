// Exact (and, for big components, admissible) vertex covers, per connected component.
#include "heuristics/vertex_cover.hpp"

#include <algorithm>
#include <functional>
#include <numeric>
#include <optional>

namespace hocbs {

namespace {

std::vector<std::vector<int>> components(int n, const std::vector<std::pair<int, int>>& edges) {
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> find = [&](int x) {
        return parent[x] == x ? x : parent[x] = find(parent[x]);
    };
    for (auto [u, v] : edges) parent[find(u)] = find(v);
    std::vector<std::vector<int>> by_root(n);
    std::vector<char> touched(n, 0);
    for (auto [u, v] : edges) touched[u] = touched[v] = 1;
    for (int x = 0; x < n; ++x)
        if (touched[x]) by_root[find(x)].push_back(x);
    std::vector<std::vector<int>> out;
    for (auto& c : by_root)
        if (!c.empty()) out.push_back(std::move(c));
    return out;
}

// Minimum vertex cover of one component (vertices renumbered 0..m-1, adjacency bits).
int mvc_component(const std::vector<std::vector<int>>& adj, Budget* budget) {
    const int m = static_cast<int>(adj.size());
    int best = m;  // all vertices cover everything
    std::vector<char> in_cover(m, 0), removed(m, 0);
    std::function<void(int)> search = [&](int size) {
        if (size >= best) return;
        if (budget) budget->poll();
        // The uncovered vertex of highest remaining degree.
        int pick = -1, pick_degree = 0;
        for (int v = 0; v < m; ++v) {
            if (removed[v]) continue;
            int d = 0;
            for (int w : adj[v]) d += !removed[w];
            if (d > pick_degree) {
                pick = v;
                pick_degree = d;
            }
        }
        if (pick < 0) {
            best = size;
            return;
        }
        // Lower bound: a greedy matching among remaining edges.
        {
            std::vector<char> used(m, 0);
            int matching = 0;
            for (int v = 0; v < m; ++v) {
                if (removed[v] || used[v]) continue;
                for (int w : adj[v]) {
                    if (!removed[w] && !used[w]) {
                        used[v] = used[w] = 1;
                        ++matching;
                        break;
                    }
                }
            }
            if (size + matching >= best) return;
        }
        // Branch 1: pick is in the cover.
        removed[pick] = 1;
        search(size + 1);
        // Branch 2: all of pick's remaining neighbours are in the cover.
        std::vector<int> taken;
        for (int w : adj[pick])
            if (!removed[w]) taken.push_back(w);
        for (int w : taken) removed[w] = 1;
        search(size + static_cast<int>(taken.size()));
        for (int w : taken) removed[w] = 0;
        removed[pick] = 0;
    };
    search(0);
    return best;
}

}  // namespace

int minimum_vertex_cover(int n, const std::vector<std::pair<int, int>>& edges, Budget* budget) {
    int total = 0;
    for (const std::vector<int>& comp : components(n, edges)) {
        std::vector<int> index(n, -1);
        for (std::size_t i = 0; i < comp.size(); ++i) index[comp[i]] = static_cast<int>(i);
        std::vector<std::vector<int>> adj(comp.size());
        for (auto [u, v] : edges) {
            if (index[u] < 0 || u == v) continue;
            adj[index[u]].push_back(index[v]);
            adj[index[v]].push_back(index[u]);
        }
        total += mvc_component(adj, budget);
    }
    return total;
}

namespace {

// A lower bound on the weighted cover of the vertices >= from (in `order`), given
// that each still needs x_w >= need[w]: the needs, plus, over a greedy matching of
// the edges among those vertices, what each matched edge still misses (matched edges
// are vertex-disjoint, so their shortfalls add up).
int residual_bound(int from, const std::vector<int>& need,
                   const std::vector<WeightedEdge>& by_weight, std::vector<char>& used) {
    const int m = static_cast<int>(need.size());
    int bound = 0;
    for (int w = from; w < m; ++w) bound += need[w];
    std::fill(used.begin(), used.end(), 0);
    for (const WeightedEdge& e : by_weight) {  // heaviest first
        if (e.u < from || e.v < from || used[e.u] || used[e.v]) continue;
        const int miss = e.weight - need[e.u] - need[e.v];
        if (miss <= 0) continue;
        used[e.u] = used[e.v] = 1;
        bound += miss;
    }
    return bound;
}

// Exact minimum weighted vertex cover of one component (vertices 0..m-1) by branch
// and bound; nullopt when the step budget runs out first.
std::optional<int> wmvc_component(int m, std::vector<WeightedEdge> local, long long budget,
                                  Budget* limits) {
    // Heaviest vertices first: their values decide the most.
    std::vector<int> load(m, 0);
    for (const WeightedEdge& e : local) load[e.u] += e.weight, load[e.v] += e.weight;
    std::vector<int> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return load[a] > load[b]; });
    std::vector<int> rank(m);
    for (int i = 0; i < m; ++i) rank[order[i]] = i;
    for (WeightedEdge& e : local) {
        e.u = rank[e.u];
        e.v = rank[e.v];
        if (e.u > e.v) std::swap(e.u, e.v);
    }
    std::vector<WeightedEdge> by_weight = local;
    std::stable_sort(
        by_weight.begin(), by_weight.end(),
        [](const WeightedEdge& a, const WeightedEdge& b) { return a.weight > b.weight; });
    std::vector<std::vector<std::pair<int, int>>> earlier(m), later(m);  // (other, weight)
    for (const WeightedEdge& e : local) {
        later[e.u].emplace_back(e.v, e.weight);
        earlier[e.v].emplace_back(e.u, e.weight);
    }
    // Upper bound to start from: every vertex at its heaviest edge.
    int best = 0;
    for (int v = 0; v < m; ++v) {
        int mx = 0;
        for (auto [w, wt] : earlier[v]) mx = std::max(mx, wt);
        for (auto [w, wt] : later[v]) mx = std::max(mx, wt);
        best += mx;
    }
    std::vector<int> x(m, 0), need(m, 0);
    std::vector<char> used(m, 0);
    bool exhausted = false;
    std::function<void(int, int)> assign = [&](int v, int sum) {
        if (exhausted || --budget < 0) {
            exhausted = true;
            return;
        }
        if (limits) limits->poll();
        if (v == m) {
            best = std::min(best, sum);
            return;
        }
        for (int w = v; w < m; ++w) {
            need[w] = 0;
            for (auto [u, wt] : earlier[w])
                if (u < v) need[w] = std::max(need[w], wt - x[u]);
        }
        if (sum + residual_bound(v, need, by_weight, used) >= best) return;
        // x_v never needs to exceed the larger of its need and its heaviest later edge.
        int top = need[v];
        for (auto [w, wt] : later[v]) top = std::max(top, wt);
        const int lo = need[v];
        for (int value = top; value >= lo && !exhausted; --value) {
            x[v] = value;
            assign(v + 1, sum + value);
        }
        x[v] = 0;
    };
    assign(0, 0);
    if (exhausted) return std::nullopt;
    return best;
}

}  // namespace

int minimum_weighted_vertex_cover(int n, const std::vector<WeightedEdge>& edges,
                                  long long step_budget, Budget* budget) {
    std::vector<std::pair<int, int>> plain;
    for (const WeightedEdge& e : edges) plain.emplace_back(e.u, e.v);
    int total = 0;
    for (const std::vector<int>& comp : components(n, plain)) {
        std::vector<int> index(n, -1);
        for (std::size_t i = 0; i < comp.size(); ++i) index[comp[i]] = static_cast<int>(i);
        const int m = static_cast<int>(comp.size());
        std::vector<WeightedEdge> local;
        for (const WeightedEdge& e : edges) {
            if (index[e.u] >= 0 && e.u != e.v) local.push_back({index[e.u], index[e.v], e.weight});
        }
        if (const std::optional<int> exact = wmvc_component(m, local, step_budget, budget)) {
            total += *exact;
            continue;
        }
        // Out of budget: the root bound (a weighted matching), admissible.
        std::vector<WeightedEdge> by_weight = local;
        std::stable_sort(
            by_weight.begin(), by_weight.end(),
            [](const WeightedEdge& a, const WeightedEdge& b) { return a.weight > b.weight; });
        std::vector<int> need(m, 0);
        std::vector<char> used(m, 0);
        total += residual_bound(0, need, by_weight, used);
    }
    return total;
}

}  // namespace hocbs
