// Minimum weighted vertex cover by branch and bound, one connected component at a
// time. Vertices are assigned in order of decreasing degree; a vertex takes values
// from what its assigned neighbours force up to its largest edge weight; the bound
// adds to the assigned sum the forced values of the rest plus a greedy matching of
// the residual weights between unassigned vertices (disjoint edges need their
// residual each), so it never exceeds the best completion. Past the work limit a
// component counts with its LP bound: the least fractional cover equals (LP duality)
// the largest fractional matching, which is half the largest matching of the
// bipartite double cover (Hungarian algorithm); rounded up it is still at most the
// integer optimum, and it is at least every matching (greedy or not).
#include "mapfv/certify/vertex_cover.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>

namespace mapfv::cert {

namespace {

struct Component {
    int n = 0;
    std::vector<std::vector<std::pair<int, std::int64_t>>> adj;  // local vertex, weight
    std::vector<std::int64_t> max_w;
};

std::int64_t lp_bound(const Component& c);

class Solver {
  public:
    Solver(const Component& c, std::uint64_t max_work) : c_(c), max_(max_work) {
        for (const auto& a : c.adj) edges_ += a.size();
    }

    // Returns the minimum, or a lower bound if the work limit is hit (exact false).
    std::int64_t solve(bool& exact, std::uint64_t& work) {
        x_.assign(static_cast<std::size_t>(c_.n), -1);
        // Initial upper bound: assign in order, each vertex what it is forced to take
        // for its edges to earlier vertices... plus later ones: take max_w (a cover).
        best_ = std::accumulate(c_.max_w.begin(), c_.max_w.end(), std::int64_t{0});
        const std::int64_t root_bound = bound(0, 0);
        search(0, 0);
        work = work_;
        exact = !stopped_;
        return stopped_ ? std::max(root_bound, lp_bound(c_)) : best_;
    }

  private:
    // Lower bound on the total with vertices 0 .. k-1 assigned (sum so far `sum`).
    std::int64_t bound(int k, std::int64_t sum) const {
        std::vector<std::int64_t> forced(static_cast<std::size_t>(c_.n), 0);
        for (int v = k; v < c_.n; ++v)
            for (auto [u, w] : c_.adj[static_cast<std::size_t>(v)])
                if (u < k)
                    forced[static_cast<std::size_t>(v)] = std::max(
                        forced[static_cast<std::size_t>(v)], w - x_[static_cast<std::size_t>(u)]);
        std::int64_t lb = sum;
        for (int v = k; v < c_.n; ++v) lb += forced[static_cast<std::size_t>(v)];
        // Greedy matching over residual weights between unassigned vertices.
        std::vector<char> used(static_cast<std::size_t>(c_.n), 0);
        for (int v = k; v < c_.n; ++v) {
            if (used[static_cast<std::size_t>(v)]) continue;
            int best_u = -1;
            std::int64_t best_r = 0;
            for (auto [u, w] : c_.adj[static_cast<std::size_t>(v)]) {
                if (u < k || u <= v || used[static_cast<std::size_t>(u)]) continue;
                const std::int64_t r =
                    w - forced[static_cast<std::size_t>(v)] - forced[static_cast<std::size_t>(u)];
                if (r > best_r) {
                    best_r = r;
                    best_u = u;
                }
            }
            if (best_u >= 0) {
                used[static_cast<std::size_t>(v)] = used[static_cast<std::size_t>(best_u)] = 1;
                lb += best_r;
            }
        }
        return lb;
    }

    void search(int k, std::int64_t sum) {
        if (stopped_) return;
        work_ += static_cast<std::uint64_t>(c_.n) + edges_;
        if (work_ > max_) {
            stopped_ = true;
            return;
        }
        if (k == c_.n) {
            best_ = std::min(best_, sum);
            return;
        }
        if (bound(k, sum) >= best_) return;
        std::int64_t lo = 0;
        bool later_neighbour = false;
        for (auto [u, w] : c_.adj[static_cast<std::size_t>(k)]) {
            if (u < k)
                lo = std::max(lo, w - x_[static_cast<std::size_t>(u)]);
            else
                later_neighbour = true;
        }
        const std::int64_t hi =
            later_neighbour ? std::max(lo, c_.max_w[static_cast<std::size_t>(k)]) : lo;
        for (std::int64_t v = lo; v <= hi && !stopped_; ++v) {
            if (sum + v >= best_) break;
            x_[static_cast<std::size_t>(k)] = v;
            search(k + 1, sum + v);
        }
        x_[static_cast<std::size_t>(k)] = -1;
    }

    const Component& c_;
    std::uint64_t max_;
    std::uint64_t edges_ = 0;
    std::vector<std::int64_t> x_;
    std::int64_t best_ = 0;
    std::uint64_t work_ = 0;
    bool stopped_ = false;
};

// The LP bound of a component: ceil(M / 2), M the largest weight of a matching in the
// bipartite double cover (vertex i on the left joined to j on the right with w_ij).
// Hungarian algorithm (shortest augmenting paths with potentials), O(n^3).
std::int64_t lp_bound(const Component& c) {
    const int n = c.n;
    // Minimise the cost -w over perfect matchings (non-edges cost 0: unmatched).
    std::vector<std::vector<std::int64_t>> cost(
        static_cast<std::size_t>(n) + 1,
        std::vector<std::int64_t>(static_cast<std::size_t>(n) + 1, 0));
    for (int v = 0; v < n; ++v)
        for (auto [u, w] : c.adj[static_cast<std::size_t>(v)])
            cost[static_cast<std::size_t>(v) + 1][static_cast<std::size_t>(u) + 1] = std::min(
                cost[static_cast<std::size_t>(v) + 1][static_cast<std::size_t>(u) + 1], -w);
    constexpr std::int64_t inf = std::numeric_limits<std::int64_t>::max() / 4;
    const auto N = static_cast<std::size_t>(n);
    std::vector<std::int64_t> pu(N + 1, 0), pv(N + 1, 0), way_cost(N + 1);
    std::vector<std::size_t> match(N + 1, 0), way(N + 1, 0);
    for (std::size_t i = 1; i <= N; ++i) {
        match[0] = i;
        std::size_t j0 = 0;
        std::fill(way_cost.begin(), way_cost.end(), inf);
        std::vector<char> used(N + 1, 0);
        do {
            used[j0] = 1;
            const std::size_t i0 = match[j0];
            std::int64_t delta = inf;
            std::size_t j1 = 0;
            for (std::size_t j = 1; j <= N; ++j) {
                if (used[j]) continue;
                const std::int64_t cur = cost[i0][j] - pu[i0] - pv[j];
                if (cur < way_cost[j]) {
                    way_cost[j] = cur;
                    way[j] = j0;
                }
                if (way_cost[j] < delta) {
                    delta = way_cost[j];
                    j1 = j;
                }
            }
            for (std::size_t j = 0; j <= N; ++j) {
                if (used[j]) {
                    pu[match[j]] += delta;
                    pv[j] -= delta;
                } else {
                    way_cost[j] -= delta;
                }
            }
            j0 = j1;
        } while (match[j0] != 0);
        do {
            const std::size_t j1 = way[j0];
            match[j0] = match[j1];
            j0 = j1;
        } while (j0 != 0);
    }
    std::int64_t best = 0;  // the largest matching weight M
    for (std::size_t j = 1; j <= N; ++j) best -= cost[match[j]][j];
    return (best + 1) / 2;
}

}  // namespace

std::int64_t lp_cover_bound(int num_vertices, const std::vector<WeightedEdge>& edges) {
    Component c;
    c.n = num_vertices;
    c.adj.resize(static_cast<std::size_t>(num_vertices));
    c.max_w.assign(static_cast<std::size_t>(num_vertices), 0);
    for (const WeightedEdge& e : edges) {
        const std::int64_t w = std::min(e.w, kMaxCoverWeight);
        c.adj[static_cast<std::size_t>(e.a)].push_back({e.b, w});
        c.adj[static_cast<std::size_t>(e.b)].push_back({e.a, w});
    }
    return lp_bound(c);
}

CoverResult min_weighted_vertex_cover(int num_vertices, const std::vector<WeightedEdge>& edges,
                                      std::uint64_t max_work) {
    CoverResult result;
    // Largest weight per unordered pair.
    std::map<std::pair<int, int>, std::int64_t> weight;
    for (const WeightedEdge& e : edges) {
        const auto key = std::minmax(e.a, e.b);
        const std::int64_t w = std::min(e.w, kMaxCoverWeight);
        auto [it, fresh] = weight.emplace(key, w);
        if (!fresh) it->second = std::max(it->second, w);
    }
    // Components by union-find.
    std::vector<int> parent(static_cast<std::size_t>(num_vertices));
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](int v) {
        while (parent[static_cast<std::size_t>(v)] != v) {
            parent[static_cast<std::size_t>(v)] =
                parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
            v = parent[static_cast<std::size_t>(v)];
        }
        return v;
    };
    for (const auto& [p, w] : weight)
        parent[static_cast<std::size_t>(root(p.first))] = root(p.second);
    std::vector<int> degree(static_cast<std::size_t>(num_vertices), 0);
    for (const auto& [p, w] : weight) {
        ++degree[static_cast<std::size_t>(p.first)];
        ++degree[static_cast<std::size_t>(p.second)];
    }
    std::map<int, std::vector<int>> members;  // root -> vertices (deterministic order)
    for (int v = 0; v < num_vertices; ++v)
        if (degree[static_cast<std::size_t>(v)] > 0) members[root(v)].push_back(v);
    for (auto& [r, vs] : members) {
        std::stable_sort(vs.begin(), vs.end(), [&](int a, int b) {
            return degree[static_cast<std::size_t>(a)] > degree[static_cast<std::size_t>(b)];
        });
        Component c;
        c.n = static_cast<int>(vs.size());
        c.adj.resize(vs.size());
        c.max_w.assign(vs.size(), 0);
        std::map<int, int> local;
        for (std::size_t i = 0; i < vs.size(); ++i) local[vs[i]] = static_cast<int>(i);
        for (const auto& [p, w] : weight) {
            const auto a = local.find(p.first);
            if (a == local.end()) continue;
            const int la = a->second, lb = local.at(p.second);
            c.adj[static_cast<std::size_t>(la)].push_back({lb, w});
            c.adj[static_cast<std::size_t>(lb)].push_back({la, w});
            c.max_w[static_cast<std::size_t>(la)] =
                std::max(c.max_w[static_cast<std::size_t>(la)], w);
            c.max_w[static_cast<std::size_t>(lb)] =
                std::max(c.max_w[static_cast<std::size_t>(lb)], w);
        }
        bool exact = true;
        std::uint64_t work = 0;
        Solver s(c, max_work);
        result.value += s.solve(exact, work);
        result.exact = result.exact && exact;
        result.work += work;
    }
    return result;
}

}  // namespace mapfv::cert
