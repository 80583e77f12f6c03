// mapf-certify's MDDs and pair test against brute force: all walks of exactly the
// optimal cost of each agent enumerated (obeying every constraint, the spec's meaning
// applied directly), and every pair tested for vertex and swap conflicts. The MDD
// test agrees, length_min included (the MDDs are of exact cost).
#include <algorithm>
#include <catch2/catch.hpp>
#include <functional>
#include <random>

#include "helpers.hpp"
#include "mapfv/certify/mdd.hpp"

using namespace mapfv;
using namespace mapfv::cert;
using vtest::idx;

namespace {

// Every walk of length `cost` from start that obeys all constraints and has cost
// exactly `cost` (checked with `violates`, which has its own tests).
std::vector<std::vector<int>> exact_walks(const Grid& g, int start, int goal, std::int64_t cost,
                                          const std::vector<Constraint>& cs) {
    std::vector<std::vector<int>> out;
    std::vector<int> walk{start};
    std::function<void()> rec = [&] {
        if (static_cast<std::int64_t>(walk.size()) == cost + 1) {
            if (walk.back() != goal || (cost > 0 && walk[walk.size() - 2] == goal)) return;
            for (const Constraint& c : cs)
                if (violates(g, walk, goal, c)) return;
            out.push_back(walk);
            return;
        }
        const Cell x = g.cell(static_cast<std::size_t>(walk.back()));
        for (Cell y :
             {x, Cell{x.x + 1, x.y}, Cell{x.x - 1, x.y}, Cell{x.x, x.y + 1}, Cell{x.x, x.y - 1}}) {
            if (!g.passable(y)) continue;
            walk.push_back(idx(g, y));
            rec();
            walk.pop_back();
        }
    };
    rec();
    return out;
}

bool conflict_free(const std::vector<int>& a, const std::vector<int>& b) {
    const std::size_t end = std::max(a.size(), b.size());
    auto at = [](const std::vector<int>& p, std::size_t t) {
        return t < p.size() ? p[t] : p.back();
    };
    for (std::size_t t = 0; t < end; ++t) {
        if (at(a, t) == at(b, t)) return false;
        if (t > 0 && at(a, t) == at(b, t - 1) && at(b, t) == at(a, t - 1) &&
            at(a, t) != at(a, t - 1))
            return false;
    }
    return true;
}

}  // namespace

TEST_CASE("certify mdd: the pair test against enumerated exact-cost paths", "[certify][mdd]") {
    std::mt19937 rng(4242);
    SearchWorkspace ws;
    WorkBudget budget(1'000'000'000, 10'000'000);
    int dependent = 0, independent = 0;
    for (int iter = 0; iter < 1500; ++iter) {
        const int w = 2 + static_cast<int>(rng() % 2), h = 2 + static_cast<int>(rng() % 2);
        std::vector<std::string> rows(static_cast<std::size_t>(h),
                                      std::string(static_cast<std::size_t>(w), '.'));
        if (rng() % 2) rows[rng() % rows.size()][rng() % static_cast<unsigned>(w)] = '@';
        const Grid g = Grid::from_rows(rows);
        std::vector<Cell> free;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (g.passable({x, y})) free.push_back({x, y});
        std::shuffle(free.begin(), free.end(), rng);
        if (free.size() < 4) continue;
        const Cell s[2] = {free[0], free[1]}, gl[2] = {free[2], rng() % 3 == 0 ? free[0] : free[3]};
        const bool with_min = rng() % 4 == 0;
        std::vector<Constraint> cs[2];
        for (int a = 0; a < 2; ++a) {
            const int n = static_cast<int>(rng() % 3);
            for (int i = 0; i < n; ++i) {
                const Cell c = free[rng() % free.size()];
                const std::int64_t t = static_cast<std::int64_t>(rng() % 5);
                switch (rng() % 3) {
                    case 0:
                        cs[a].push_back(vertex(a, c, t));
                        break;
                    case 1:
                        cs[a].push_back(range(a, c, t, t + 1));
                        break;
                    default:
                        cs[a].push_back(edge(a, c, c, t + 1));
                        break;
                }
            }
            if (with_min) cs[a].push_back(length_min(a, static_cast<std::int64_t>(rng() % 4)));
        }
        std::int64_t cost[2];
        Mdd mdd[2];
        bool ok = true;
        for (int a = 0; a < 2; ++a) {
            const ConstraintTable table(g, idx(g, gl[a]), cs[a]);
            const auto dist = bfs_distances(g, idx(g, gl[a]));
            budget.begin("test");
            cost[a] = optimal_cost(g, table, idx(g, s[a]), idx(g, gl[a]), dist, budget, ws).cost;
            if (cost[a] == kInfinite || cost[a] > 6)
                ok = false;
            else
                mdd[a] = build_mdd(g, table, idx(g, s[a]), idx(g, gl[a]), cost[a], dist, budget);
        }
        if (!ok) continue;
        const auto pa = exact_walks(g, idx(g, s[0]), idx(g, gl[0]), cost[0], cs[0]);
        const auto pb = exact_walks(g, idx(g, s[1]), idx(g, gl[1]), cost[1], cs[1]);
        REQUIRE_FALSE(pa.empty());
        REQUIRE_FALSE(pb.empty());
        bool exists = false;
        for (const auto& p : pa)
            for (const auto& q : pb) exists = exists || conflict_free(p, q);
        budget.begin("test");
        const bool mdd_says = conflict_free_pair_exists(mdd[0], mdd[1], budget);
        INFO(write_map(g) << "costs " << cost[0] << ", " << cost[1]
                          << (with_min ? " (length_min)" : ""));
        REQUIRE(mdd_says == exists);
        (mdd_says ? independent : dependent)++;
    }
    CHECK(dependent > 50);
    CHECK(independent > 50);
}

TEST_CASE("certify mdd: a 2x3 swap is dependent at the optimal costs", "[certify][mdd]") {
    // Two agents swap ends of the top row of a 3x2 grid: each has cost 2 alone, and
    // the only cost-2 paths collide; with a detour through the bottom row they do not.
    const Grid g = Grid::from_rows({"...", "..."});
    SearchWorkspace ws;
    WorkBudget budget(1'000'000, 1'000'000);
    auto mdd_for = [&](Cell s, Cell goal, std::int64_t c) {
        const ConstraintTable table(g, idx(g, goal), std::vector<Constraint>{});
        budget.begin("test");
        return build_mdd(g, table, idx(g, s), idx(g, goal), c, bfs_distances(g, idx(g, goal)),
                         budget);
    };
    const Mdd a = mdd_for({0, 0}, {2, 0}, 2), b = mdd_for({2, 0}, {0, 0}, 2);
    CHECK(a.size() == 3);
    budget.begin("test");
    CHECK_FALSE(conflict_free_pair_exists(a, b, budget));
    const Mdd b4 = mdd_for({2, 0}, {0, 0}, 4);
    budget.begin("test");
    CHECK(conflict_free_pair_exists(a, b4, budget));
}
