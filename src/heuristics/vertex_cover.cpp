// Exact (and, for big components, admissible) vertex covers, per connected component.
#include "heuristics/vertex_cover.hpp"

#include <algorithm>
#include <functional>
#include <numeric>

namespace hocbs {

namespace {

std::vector<std::vector<int>> components(int n, const std::vector<std::pair<int, int>>& edges) {
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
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
int mvc_component(const std::vector<std::vector<int>>& adj) {
    const int m = static_cast<int>(adj.size());
    int best = m;  // all vertices cover everything
    std::vector<char> in_cover(m, 0), removed(m, 0);
    std::function<void(int)> search = [&](int size) {
        if (size >= best) return;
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

int minimum_vertex_cover(int n, const std::vector<std::pair<int, int>>& edges) {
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
        total += mvc_component(adj);
    }
    return total;
}

int minimum_weighted_vertex_cover(int n, const std::vector<WeightedEdge>& edges,
                                  int exact_component_limit) {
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
        if (m > exact_component_limit) {
            // Admissible fallback: greedy matching by weight.
            std::sort(local.begin(), local.end(),
                      [](const WeightedEdge& a, const WeightedEdge& b) { return a.weight > b.weight; });
            std::vector<char> used(m, 0);
            for (const WeightedEdge& e : local) {
                if (used[e.u] || used[e.v]) continue;
                used[e.u] = used[e.v] = 1;
                total += e.weight;
            }
            continue;
        }
        // Exact: assign values vertex by vertex. x_v is at least what the edges to
        // already-assigned vertices still miss, and never needs to exceed the larger
        // of that and its heaviest edge to a later vertex.
        std::vector<std::vector<std::pair<int, int>>> inc(m);  // (other, weight)
        int greedy = 0;
        for (const WeightedEdge& e : local) {
            inc[e.u].emplace_back(e.v, e.weight);
            inc[e.v].emplace_back(e.u, e.weight);
        }
        for (int v = 0; v < m; ++v) {
            int mx = 0;
            for (auto [w, wt] : inc[v]) mx = std::max(mx, wt);
            greedy += mx;
        }
        int best = greedy;
        std::vector<int> x(m, 0);
        std::function<void(int, int)> assign = [&](int v, int sum) {
            if (sum >= best) return;
            if (v == m) {
                best = sum;
                return;
            }
            // Lower bound on x_v: edges to already-assigned vertices must be covered.
            int need = 0;
            for (auto [w, wt] : inc[v])
                if (w < v) need = std::max(need, wt - x[w]);
            int top = need;
            for (auto [w, wt] : inc[v])
                if (w > v) top = std::max(top, wt);
            for (int value = need; value <= top; ++value) {
                x[v] = value;
                assign(v + 1, sum + value);
            }
            x[v] = 0;
        };
        assign(0, 0);
        total += best;
    }
    return total;
}

}  // namespace hocbs
