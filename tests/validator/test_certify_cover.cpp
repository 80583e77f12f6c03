// mapf-certify's minimum weighted vertex cover against brute force (every assignment
// of values 0 .. max weight) on random small graphs, and its bounded form: with a
// tiny work limit it may only under-estimate, and never below the LP bound, which
// is at least every greedy matching (the solver's own fallback) and at most the
// optimum.
#include <algorithm>
#include <catch2/catch.hpp>
#include <functional>
#include <random>

#include "mapfv/certify/vertex_cover.hpp"

using namespace mapfv::cert;

namespace {

std::int64_t brute(int n, const std::vector<WeightedEdge>& edges) {
    std::int64_t maxw = 0;
    for (const auto& e : edges) maxw = std::max(maxw, e.w);
    std::vector<std::int64_t> x(static_cast<std::size_t>(n), 0);
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    std::function<void(int, std::int64_t)> rec = [&](int v, std::int64_t sum) {
        if (sum >= best) return;
        if (v == n) {
            for (const auto& e : edges)
                if (x[static_cast<std::size_t>(e.a)] + x[static_cast<std::size_t>(e.b)] < e.w)
                    return;
            best = sum;
            return;
        }
        for (std::int64_t val = 0; val <= maxw; ++val) {
            x[static_cast<std::size_t>(v)] = val;
            rec(v + 1, sum + val);
        }
    };
    rec(0, 0);
    return best;
}

// A greedy matching, heaviest edges first (ties in the given order or reversed).
std::int64_t greedy_matching(int n, std::vector<WeightedEdge> edges, bool reversed) {
    if (reversed) std::reverse(edges.begin(), edges.end());
    std::stable_sort(edges.begin(), edges.end(),
                     [](const WeightedEdge& a, const WeightedEdge& b) { return a.w > b.w; });
    std::vector<char> used(static_cast<std::size_t>(n), 0);
    std::int64_t total = 0;
    for (const auto& e : edges)
        if (!used[static_cast<std::size_t>(e.a)] && !used[static_cast<std::size_t>(e.b)]) {
            used[static_cast<std::size_t>(e.a)] = used[static_cast<std::size_t>(e.b)] = 1;
            total += e.w;
        }
    return total;
}

}  // namespace

TEST_CASE("certify cover: exact minimum equals brute force", "[certify][cover]") {
    std::mt19937 rng(99);
    for (int iter = 0; iter < 1500; ++iter) {
        const int n = 1 + static_cast<int>(rng() % 7);
        std::vector<WeightedEdge> edges;
        const int m = static_cast<int>(rng() % 12);
        for (int i = 0; i < m && n > 1; ++i) {
            const int a = static_cast<int>(rng() % static_cast<unsigned>(n));
            int b = static_cast<int>(rng() % static_cast<unsigned>(n));
            if (a == b) b = (b + 1) % n;
            edges.push_back({a, b, 1 + static_cast<std::int64_t>(rng() % 4)});
        }
        const CoverResult r = min_weighted_vertex_cover(n, edges, 1'000'000);
        INFO("n=" << n << " m=" << edges.size());
        REQUIRE(r.exact);
        REQUIRE(r.value == brute(n, edges));
        const CoverResult small = min_weighted_vertex_cover(n, edges, 3);
        REQUIRE(small.value <= r.value);
        if (small.exact) REQUIRE(small.value == r.value);
        // The LP bound lies between every matching (here: heaviest first, in two tie
        // orders) and the optimum; so does the bounded cover.
        const std::int64_t lp = lp_cover_bound(n, edges);
        REQUIRE(lp <= r.value);
        for (bool reversed : {false, true}) {
            const std::int64_t m = greedy_matching(n, edges, reversed);
            REQUIRE(m <= lp);
            REQUIRE(m <= small.value);
        }
    }
}

TEST_CASE("certify cover: the LP bound on larger graphs", "[certify][cover][slow]") {
    std::mt19937 rng(7);
    for (int iter = 0; iter < 60; ++iter) {
        const int n = 20 + static_cast<int>(rng() % 60);
        std::vector<WeightedEdge> edges;
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b)
                if (rng() % 5 == 0)
                    edges.push_back({a, b, 1 + static_cast<std::int64_t>(rng() % 3)});
        const std::int64_t lp = lp_cover_bound(n, edges);
        const CoverResult bounded = min_weighted_vertex_cover(n, edges, 2000);
        CHECK(bounded.value >= lp);
        CHECK(lp >= greedy_matching(n, edges, false));
        const CoverResult exact = min_weighted_vertex_cover(n, edges, 50'000'000);
        if (exact.exact) CHECK(lp <= exact.value);
        CHECK(bounded.value <= exact.value + (exact.exact ? 0 : 1'000'000));
    }
    // A triangle of weight 1: the LP is 1.5, so the bound 2 is the optimum.
    CHECK(lp_cover_bound(3, {{0, 1, 1}, {1, 2, 1}, {0, 2, 1}}) == 2);
    // A path a-b-c-d of weight 1: greedy matchings give 1 or 2, the LP 2.
    CHECK(lp_cover_bound(4, {{1, 2, 1}, {0, 1, 1}, {2, 3, 1}}) == 2);
}

TEST_CASE("certify cover: components, parallel edges, large weights", "[certify][cover]") {
    CHECK(min_weighted_vertex_cover(4, {}, 10).value == 0);
    CHECK(min_weighted_vertex_cover(4, {{0, 1, 2}, {1, 0, 3}}, 100).value ==
          3);  // largest parallel weight
    CHECK(min_weighted_vertex_cover(6, {{0, 1, 1}, {2, 3, 1}, {4, 5, 1}}, 100).value ==
          3);  // three components
    CHECK(min_weighted_vertex_cover(3, {{0, 1, 1}, {1, 2, 1}, {0, 2, 1}}, 100).value ==
          2);  // triangle
    CHECK(min_weighted_vertex_cover(4, {{0, 1, 1}, {0, 2, 1}, {0, 3, 1}}, 100).value == 1);  // star
    // A weight far above the node limit: the bound is still exact on one edge.
    const CoverResult big = min_weighted_vertex_cover(2, {{0, 1, 1'000'000}}, 1000);
    CHECK(big.value == 1'000'000);
}
