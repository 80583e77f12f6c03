// mapf-certify's single-agent searches against brute force: the optimal constrained
// cost and the earliest arrival (with and without a skipped move) computed by a
// separately written layered enumeration over (cell, time, last arrival) that applies
// each constraint's meaning from docs/certificates.md directly, with a horizon past
// which nothing changes; on thousands of random small grids and constraint sets. Also
// the finding of proofs/README.md (5x3 grid, true earliest arrival 7, not 9), the
// witness paths, the constraint text and `violates`.
#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <random>
#include <set>

#include "helpers.hpp"
#include "mapfv/certify/constraint.hpp"
#include "mapfv/certify/search.hpp"

using namespace mapfv;
using namespace mapfv::cert;
using vtest::idx;

namespace {

// ---- brute force, from the spec's table of constraints ----------------------------

bool forbids_state(const Constraint& c, Cell x, std::int64_t t) {
    switch (c.kind) {
        case ConstraintKind::vertex:
            return c.first == x && c.t == t;
        case ConstraintKind::range:
            return c.first == x && t >= c.t && (c.t_end == kForever || t <= c.t_end);
        case ConstraintKind::barrier: {
            // The cell d steps from `second` toward `first` at time t - d.
            const int n = std::abs(c.first.x - c.second.x) + std::abs(c.first.y - c.second.y);
            for (int d = 0; d <= n; ++d) {
                const Cell z{
                    c.second.x + d * ((c.first.x > c.second.x) - (c.first.x < c.second.x)),
                    c.second.y + d * ((c.first.y > c.second.y) - (c.first.y < c.second.y))};
                if (z == x && c.t - d == t) return true;
            }
            return false;
        }
        default:
            return false;
    }
}
bool forbids_move(const Constraint& c, Cell from, Cell to, std::int64_t t) {
    return c.kind == ConstraintKind::edge && t >= 1 && c.t == t && c.first == from &&
           c.second == to;
}
std::int64_t last_time(const std::vector<Constraint>& cs) {
    std::int64_t T = 0;
    for (const Constraint& c : cs)
        T = std::max(T, c.t_end == kForever || c.kind != ConstraintKind::range ? c.t : c.t_end);
    return T;
}
std::vector<Cell> moves(const Grid& g, Cell x) {
    std::vector<Cell> out;
    for (Cell y :
         {x, Cell{x.x + 1, x.y}, Cell{x.x - 1, x.y}, Cell{x.x, x.y + 1}, Cell{x.x, x.y - 1}})
        if (g.passable(y)) out.push_back(y);
    return out;
}

// The optimal cost by enumeration of (cell, time, time of the last arrival at the goal).
std::int64_t brute_cost(const Grid& g, Cell start, Cell goal, const std::vector<Constraint>& cs) {
    const std::int64_t H = last_time(cs) + static_cast<std::int64_t>(g.size()) + 3;
    auto state_ok = [&](Cell x, std::int64_t t) {
        for (const Constraint& c : cs)
            if (forbids_state(c, x, t)) return false;
        return true;
    };
    auto move_ok = [&](Cell a, Cell b, std::int64_t t) {
        for (const Constraint& c : cs)
            if (forbids_move(c, a, b, t)) return false;
        return true;
    };
    // Staying at the goal after H: only ranges to forever matter there.
    for (const Constraint& c : cs)
        if (c.kind == ConstraintKind::range && c.t_end == kForever && c.first == goal)
            return kInfinite;
    std::set<std::pair<Cell, std::int64_t>> cur;  // (cell, last arrival or -1)
    if (!state_ok(start, 0)) return kInfinite;
    cur.insert({start, start == goal ? 0 : -1});
    for (std::int64_t t = 1; t <= H; ++t) {
        std::set<std::pair<Cell, std::int64_t>> next;
        for (auto [x, arr] : cur)
            for (Cell y : moves(g, x)) {
                if (!state_ok(y, t) || !move_ok(x, y, t)) continue;
                const std::int64_t a = y == goal ? (x == goal ? arr : t) : -1;
                next.insert({y, a});
            }
        cur.swap(next);
    }
    std::int64_t best = kInfinite;
    for (auto [x, arr] : cur) {
        if (x != goal) continue;
        bool ok = true;
        for (const Constraint& c : cs) {
            if (c.kind == ConstraintKind::length_max && arr > c.t) ok = false;
            if (c.kind == ConstraintKind::length_min && arr <= c.t) ok = false;
        }
        if (ok) best = std::min(best, arr);
    }
    return best;
}

std::int64_t brute_arrival(const Grid& g, Cell start, Cell goal, Cell target,
                           std::optional<Cell> skip, const std::vector<Constraint>& cs) {
    const std::int64_t H = last_time(cs) + static_cast<std::int64_t>(g.size()) + 3;
    std::int64_t lmax = kForever;
    for (const Constraint& c : cs)
        if (c.kind == ConstraintKind::length_max) lmax = std::min(lmax, c.t);
    auto state_ok = [&](Cell x, std::int64_t t) {
        if (t >= lmax && x != goal) return false;
        for (const Constraint& c : cs)
            if (forbids_state(c, x, t)) return false;
        return true;
    };
    if (!state_ok(start, 0)) return kInfinite;
    std::set<Cell> cur{start};
    for (std::int64_t t = 0; t <= H; ++t) {
        if (cur.count(target)) return t;
        std::set<Cell> next;
        for (Cell x : cur)
            for (Cell y : moves(g, x)) {
                if (skip && x == *skip && y == target) continue;
                bool ok = state_ok(y, t + 1);
                for (const Constraint& c : cs) ok = ok && !forbids_move(c, x, y, t + 1);
                if (ok) next.insert(y);
            }
        cur.swap(next);
    }
    return kInfinite;
}

// ---- random cases ----------------------------------------------------------------

struct RandomCase {
    Grid grid;
    Cell start, goal;
    std::vector<Constraint> cs;
};

RandomCase random_case(std::mt19937& rng) {
    const int w = 2 + static_cast<int>(rng() % 4), h = 1 + static_cast<int>(rng() % 4);
    std::vector<std::string> rows(static_cast<std::size_t>(h),
                                  std::string(static_cast<std::size_t>(w), '.'));
    for (auto& r : rows)
        for (char& ch : r)
            if (rng() % 6 == 0) ch = '@';
    std::vector<Cell> free;
    RandomCase c;
    c.grid = Grid::from_rows(rows);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (c.grid.passable({x, y})) free.push_back({x, y});
    if (free.size() < 2) return random_case(rng);
    auto any = [&] { return free[rng() % free.size()]; };
    c.start = any();
    do c.goal = any();
    while (c.goal == c.start && rng() % 8 != 0);
    const int n = static_cast<int>(rng() % 7);
    auto time = [&] { return static_cast<std::int64_t>(rng() % 8); };
    for (int i = 0; i < n; ++i) {
        switch (rng() % 10) {
            case 0:
            case 1:
            case 2:
                c.cs.push_back(vertex(0, rng() % 3 == 0 ? c.goal : any(), time()));
                break;
            case 3: {
                const Cell u = any();
                const auto nb = moves(c.grid, u);
                c.cs.push_back(edge(0, u, nb[rng() % nb.size()], time()));
                break;
            }
            case 4:
            case 5: {
                const std::int64_t t1 = time();
                const std::int64_t t2 =
                    rng() % 4 == 0 ? kForever : t1 + static_cast<std::int64_t>(rng() % 4) - 1;
                c.cs.push_back(range(0, any(), t1, t2));
                break;
            }
            case 6: {
                const Cell u = any();
                Cell v = u;
                if (rng() % 2)
                    v.x = static_cast<int>(rng() % static_cast<unsigned>(w));
                else
                    v.y = static_cast<int>(rng() % static_cast<unsigned>(h));
                c.cs.push_back(barrier(0, u, v, time()));
                break;
            }
            case 7:
                c.cs.push_back(length_max(0, time() + 1));
                break;
            case 8:
                c.cs.push_back(length_min(0, time()));
                break;
            default:
                c.cs.push_back(vertex(0, c.start, time()));
                break;
        }
    }
    return c;
}

}  // namespace

TEST_CASE("certify search: optimal cost equals brute force on random cases", "[certify][search]") {
    std::mt19937 rng(20240601);
    SearchWorkspace ws;
    WorkBudget budget(1'000'000'000, 10'000'000);
    int finite = 0, infinite = 0;
    for (int iter = 0; iter < 4000; ++iter) {
        const RandomCase c = random_case(rng);
        const ConstraintTable table(c.grid, idx(c.grid, c.goal), c.cs);
        const auto dist = bfs_distances(c.grid, idx(c.grid, c.goal));
        budget.begin("test");
        const CostResult r = optimal_cost(c.grid, table, idx(c.grid, c.start), idx(c.grid, c.goal),
                                          dist, budget, ws);
        const std::int64_t want = brute_cost(c.grid, c.start, c.goal, c.cs);
        std::string ctx =
            "start " + to_string(c.start) + " goal " + to_string(c.goal) + "\n" + write_map(c.grid);
        for (const auto& k : c.cs) ctx += to_string(k) + "\n";
        INFO(ctx);
        REQUIRE(r.cost == want);
        if (r.cost == kInfinite) {
            ++infinite;
            continue;
        }
        ++finite;
        // The witness: from the start, valid steps, exact cost, obeys every constraint.
        REQUIRE(static_cast<std::int64_t>(r.path.size()) == r.cost + 1);
        REQUIRE(r.path.front() == idx(c.grid, c.start));
        REQUIRE(r.path.back() == idx(c.grid, c.goal));
        if (r.cost > 0) REQUIRE(r.path[r.path.size() - 2] != idx(c.grid, c.goal));
        for (std::size_t t = 1; t < r.path.size(); ++t) {
            const Cell a = c.grid.cell(static_cast<std::size_t>(r.path[t - 1]));
            const Cell b = c.grid.cell(static_cast<std::size_t>(r.path[t]));
            REQUIRE(std::abs(a.x - b.x) + std::abs(a.y - b.y) <= 1);
            REQUIRE(c.grid.passable(b));
        }
        for (const Constraint& k : c.cs)
            REQUIRE_FALSE(violates(c.grid, r.path, idx(c.grid, c.goal), k));
    }
    CHECK(finite > 1000);
    CHECK(infinite > 100);
}

TEST_CASE("certify search: earliest arrival equals brute force on random cases",
          "[certify][search]") {
    std::mt19937 rng(77);
    SearchWorkspace ws;
    WorkBudget budget(1'000'000'000, 10'000'000);
    int finite = 0, infinite = 0;
    for (int iter = 0; iter < 4000; ++iter) {
        const RandomCase c = random_case(rng);
        std::vector<Cell> free;
        for (int y = 0; y < c.grid.height(); ++y)
            for (int x = 0; x < c.grid.width(); ++x)
                if (c.grid.passable({x, y})) free.push_back({x, y});
        const Cell target = free[rng() % free.size()];
        std::optional<Cell> skip;
        if (rng() % 2) {
            const auto nb = moves(c.grid, target);
            skip = nb[rng() % nb.size()];
        }
        const ConstraintTable table(c.grid, idx(c.grid, c.goal), c.cs);
        const auto dist = bfs_distances(c.grid, idx(c.grid, target));
        budget.begin("test");
        const std::int64_t got =
            earliest_arrival(c.grid, table, idx(c.grid, c.start), idx(c.grid, c.goal),
                             idx(c.grid, target), skip ? idx(c.grid, *skip) : -1, dist, budget, ws);
        const std::int64_t want = brute_arrival(c.grid, c.start, c.goal, target, skip, c.cs);
        std::string ctx = "start " + to_string(c.start) + " goal " + to_string(c.goal) +
                          " target " + to_string(target) +
                          (skip ? " skip " + to_string(*skip) : std::string()) + "\n" +
                          write_map(c.grid);
        for (const auto& k : c.cs) ctx += to_string(k) + "\n";
        INFO(ctx);
        REQUIRE(got == want);
        (got == kInfinite ? infinite : finite)++;
    }
    CHECK(finite > 1000);
    CHECK(infinite > 100);
}

TEST_CASE("certify search: earliest arrival with skipped moves on larger grids",
          "[certify][search]") {
    // Where merged states matter: grids up to 6x5, a skipped move into the target,
    // vertex constraints early and ranges to forever (the heuristic is inexact, so a
    // cell can be reached late first; proofs/README.md's finding).
    std::mt19937 rng(2024);
    SearchWorkspace ws;
    WorkBudget budget(1'000'000'000, 10'000'000);
    int finite = 0;
    for (int iter = 0; iter < 6000; ++iter) {
        const int w = 4 + static_cast<int>(rng() % 3), h = 3 + static_cast<int>(rng() % 3);
        std::vector<std::string> rows(static_cast<std::size_t>(h),
                                      std::string(static_cast<std::size_t>(w), '.'));
        for (auto& r : rows)
            for (char& ch : r)
                if (rng() % 4 == 0) ch = '@';
        const Grid g = Grid::from_rows(rows);
        std::vector<Cell> free;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (g.passable({x, y})) free.push_back({x, y});
        if (free.size() < 3) continue;
        auto any = [&] { return free[rng() % free.size()]; };
        const Cell start = any(), goal = any(), target = any();
        const auto nb = moves(g, target);
        const std::optional<Cell> skip =
            nb.size() > 1 ? std::optional<Cell>(nb[1 + rng() % (nb.size() - 1)]) : std::nullopt;
        std::vector<Constraint> cs;
        for (int i = static_cast<int>(rng() % 4); i > 0; --i)
            cs.push_back(vertex(0, any(), static_cast<std::int64_t>(rng() % 4)));
        for (int i = static_cast<int>(rng() % 3); i > 0; --i)
            cs.push_back(range(0, any(), static_cast<std::int64_t>(rng() % 6), kForever));
        const ConstraintTable table(g, idx(g, goal), cs);
        budget.begin("test");
        const std::int64_t got = earliest_arrival(g, table, idx(g, start), idx(g, goal),
                                                  idx(g, target), skip ? idx(g, *skip) : -1,
                                                  bfs_distances(g, idx(g, target)), budget, ws);
        std::string ctx = "start " + to_string(start) + " target " + to_string(target) +
                          (skip ? " skip " + to_string(*skip) : std::string()) + "\n" +
                          write_map(g);
        for (const auto& k : cs) ctx += to_string(k) + "\n";
        INFO(ctx);
        REQUIRE(got == brute_arrival(g, start, goal, target, skip, cs));
        finite += got != kInfinite;
    }
    CHECK(finite > 2000);
}

TEST_CASE("certify search: the earliest_arrival finding of proofs/README.md (7, not 9)",
          "[certify][search]") {
    // 5 x 3, start S = (0,1), target T = (4,0), never (3,0) -> T, vertex((0,2), 0).
    const Grid g = Grid::from_rows({".....", ".@.@.", "....."});
    const std::vector<Constraint> cs{vertex(0, {0, 2}, 0)};
    const Cell start{0, 1}, target{4, 0};
    const ConstraintTable table(g, idx(g, {0, 0}), cs);
    SearchWorkspace ws;
    WorkBudget budget(1'000'000, 1'000'000);
    budget.begin("test");
    CHECK(earliest_arrival(g, table, idx(g, start), idx(g, {0, 0}), idx(g, target), idx(g, {3, 0}),
                           bfs_distances(g, idx(g, target)), budget, ws) == 7);
    CHECK(brute_arrival(g, start, {0, 0}, target, Cell{3, 0}, cs) == 7);
}

TEST_CASE("certify search: length constraints, ranges to forever and the static phase",
          "[certify][search]") {
    const Grid g = Grid::from_rows({"....."});
    SearchWorkspace ws;
    WorkBudget budget(1'000'000, 1'000'000);
    auto cost = [&](Cell s, Cell goal, const std::vector<Constraint>& cs) {
        const ConstraintTable table(g, idx(g, goal), cs);
        budget.begin("test");
        return optimal_cost(g, table, idx(g, s), idx(g, goal), bfs_distances(g, idx(g, goal)),
                            budget, ws)
            .cost;
    };
    CHECK(cost({0, 0}, {4, 0}, {}) == 4);
    CHECK(cost({0, 0}, {4, 0}, {length_min(0, 6)}) == 7);  // cost > 6
    CHECK(cost({0, 0}, {4, 0}, {length_max(0, 3)}) == kInfinite);
    CHECK(cost({0, 0}, {4, 0}, {length_max(0, 4)}) == 4);
    CHECK(cost({2, 0}, {2, 0}, {}) == 0);
    CHECK(cost({2, 0}, {2, 0}, {length_min(0, 0)}) == 2);      // leave and come back
    CHECK(cost({2, 0}, {2, 0}, {vertex(0, {2, 0}, 5)}) == 6);  // at the goal after 5
    CHECK(cost({0, 0}, {4, 0}, {range(0, {4, 0}, 0, 9)}) == 10);
    CHECK(cost({0, 0}, {4, 0}, {range(0, {4, 0}, 7, kForever)}) == kInfinite);
    CHECK(cost({0, 0}, {4, 0}, {range(0, {2, 0}, 3, kForever)}) ==
          4);  // passes (2,0) at 2, before it closes
    CHECK(cost({0, 0}, {4, 0}, {range(0, {2, 0}, 2, kForever)}) ==
          kInfinite);  // the only way, closed for good
    CHECK(cost({0, 0}, {4, 0}, {range(0, {2, 0}, 1, 5)}) == 8);
    CHECK(cost({0, 0}, {4, 0}, {edge(0, {4, 0}, {4, 0}, 9)}) == 9);  // no wait at the goal into 9
    CHECK(cost({0, 0}, {4, 0}, {barrier(0, {0, 0}, {4, 0}, 4)}) ==
          kInfinite);  // the agent's own schedule, all of it
    CHECK(cost({0, 0}, {4, 0}, {vertex(0, {0, 0}, 0)}) == kInfinite);  // not even at the start
    // A large constrained time far away does not make the search long.
    CHECK(cost({0, 0}, {4, 0}, {vertex(0, {0, 0}, 900'000)}) == 4);
}

TEST_CASE("certify search: the work budget stops an absurd search", "[certify][search]") {
    const Grid g = Grid::from_rows({"....", "....", "...."});
    SearchWorkspace ws;
    WorkBudget budget(1'000'000'000, 10'000);
    const ConstraintTable table(g, idx(g, {3, 2}), std::vector<Constraint>{length_min(0, 900'000)});
    budget.begin("the cost search of agent 0");
    CHECK_THROWS_WITH(
        optimal_cost(g, table, 0, idx(g, {3, 2}), bfs_distances(g, idx(g, {3, 2})), budget, ws),
        Catch::Contains("the cost search of agent 0 needs more than 10000 work units"));
}

TEST_CASE("certify constraints: text form, barrier cells, violates", "[certify][constraint]") {
    CHECK(to_string(range(1, {3, 0}, 0, kForever)) == "[\"range\", 1, [3, 0], 0, null]");
    CHECK(to_string(edge(0, {1, 2}, {2, 2}, 4)) == "[\"edge\", 0, [1, 2], [2, 2], 4]");
    CHECK(to_string(length_min(2, 7)) == "[\"length_min\", 2, 7]");
    const auto cells = barrier_cells(barrier(0, {3, 1}, {3, 4}, 2));  // from (3,4) toward (3,1)
    REQUIRE(cells.size() == 3);                                       // times 2, 1, 0; -1 omitted
    CHECK(cells[0].cell == Cell{3, 4});
    CHECK(cells[0].t == 2);
    CHECK(cells[2].cell == Cell{3, 2});
    CHECK(cells[2].t == 0);
    const Grid g = Grid::from_rows({"...."});
    const std::vector<int> path{0, 1, 2, 2, 3};  // cost 4
    CHECK(violates(g, path, 3, vertex(0, {2, 0}, 3)));
    CHECK_FALSE(violates(g, path, 3, vertex(0, {2, 0}, 4)));
    CHECK(violates(g, path, 3, edge(0, {2, 0}, {2, 0}, 3)));
    CHECK(violates(g, path, 3, range(0, {3, 0}, 100, kForever)));
    CHECK(violates(g, path, 3, range(0, {3, 0}, 100, 100)));
    CHECK_FALSE(violates(g, path, 3, range(0, {3, 0}, 0, 3)));
    CHECK_FALSE(violates(g, path, 3, range(0, {0, 0}, 1, -1)));  // empty
    CHECK(violates(g, path, 3, length_max(0, 3)));
    CHECK_FALSE(violates(g, path, 3, length_max(0, 4)));
    CHECK(violates(g, path, 3, length_min(0, 4)));
    CHECK_FALSE(violates(g, path, 3, length_min(0, 3)));
}
