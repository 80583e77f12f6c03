// The low-level search against breadth-first search of the space-time graph, with
// random constraints: same optimal cost, and the returned path obeys every constraint.
#include <catch2/catch.hpp>

#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <filesystem>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>

#include "core/distance_table.hpp"
#include "ct/search_context.hpp"
#include "io/movingai.hpp"
#include "low_level/mdd.hpp"
#include "low_level/space_time_astar.hpp"
#include "properties/tiny.hpp"
#include "support/instances.hpp"

using namespace hocbs;

namespace {

struct RandomCase {
    Grid grid;
    Cell start, goal;
    std::vector<Constraint> constraints;
};

void showValue(const RandomCase& c, std::ostream& os) {
    os << c.grid.width() << "x" << c.grid.height() << " start " << c.start << " goal " << c.goal
       << " blocked:";
    for (int i = 0; i < c.grid.num_cells(); ++i)
        if (!c.grid.is_free(i)) os << ' ' << i;
    os << " constraints:";
    for (const Constraint& k : c.constraints)
        os << " [kind " << int(k.kind) << " cell " << k.cell << " cell2 " << k.cell2 << " t " << k.t
           << " t2 " << k.t2 << "]";
}

// Constraint semantics written out directly (not through ConstraintTable).
bool obeys(const Path& path, int cost, const std::vector<Constraint>& cs, Cell goal) {
    auto at = [&](int t) { return cell_at(path, t); };
    for (const Constraint& c : cs) {
        switch (c.kind) {
            case ConstraintKind::kVertex:
                if (at(c.t) == c.cell) return false;
                break;
            case ConstraintKind::kEdge:
                if (c.t >= 1 && at(c.t - 1) == c.cell && at(c.t) == c.cell2) return false;
                break;
            case ConstraintKind::kRange:
                // From the cost on the path stays at its goal: later times repeat it.
                for (int t = c.t; t <= std::min(c.t2, std::max(cost, c.t)); ++t)
                    if (at(t) == c.cell) return false;
                break;
            case ConstraintKind::kLengthMin:
                if (cost <= c.t) return false;
                break;
            case ConstraintKind::kLengthMax:
                if (cost > c.t) return false;
                break;
            default:
                break;
        }
    }
    return at(cost) == goal;
}

// Fewest steps T such that some wait/move sequence of length T ends at the goal and,
// staying there, obeys all constraints: BFS over all paths (tiny grids only).
int brute_force_cost(const RandomCase& rc, int horizon) {
    std::vector<Path> frontier = {{rc.start}};
    for (int t = 0; t <= horizon; ++t) {
        for (const Path& p : frontier) {
            // Only an arrival fixes the cost: a path that waited at the goal into t
            // has a smaller cost, tried at an earlier t.
            const bool arrived = t == 0 || p[t - 1] != rc.goal;
            if (p.back() == rc.goal && arrived && obeys(p, t, rc.constraints, rc.goal)) return t;
        }
        std::vector<Path> next;
        std::set<std::pair<Cell, bool>> seen;
        for (const Path& p : frontier) {
            std::vector<Cell> moves = {p.back()};
            for (Cell n : rc.grid.neighbours(p.back())) moves.push_back(n);
            for (Cell m : moves) {
                Path q = p;
                q.push_back(m);
                // Prune prefixes that already break a constraint before time t+1.
                bool ok = true;
                for (const Constraint& c : rc.constraints) {
                    const int tt = t + 1;
                    if (c.kind == ConstraintKind::kVertex && c.t == tt && m == c.cell) ok = false;
                    if (c.kind == ConstraintKind::kEdge && c.t == tt && p.back() == c.cell &&
                        m == c.cell2)
                        ok = false;
                    if (c.kind == ConstraintKind::kRange && c.t <= tt && tt <= c.t2 && m == c.cell)
                        ok = false;
                }
                if (!ok) continue;
                // Prefixes are interchangeable for the future when they end at the same
                // cell (constraints look back one step at most) and agree on whether
                // they waited at the goal into this step.
                if (!seen.insert({m, m == rc.goal && p.back() == rc.goal}).second) continue;
                next.push_back(std::move(q));
            }
        }
        frontier = std::move(next);
        if (frontier.empty()) return -1;
    }
    return -1;
}

rc::Gen<RandomCase> random_case() {
    return rc::gen::exec([] {
        const int w = *rc::gen::inRange(1, 5);
        const int h = *rc::gen::inRange(1, 5);
        std::vector<bool> blocked(w * h);
        for (auto&& b : blocked) b = *rc::gen::inRange(0, 100) < 20;
        const int s = *rc::gen::inRange(0, w * h);
        const int g = *rc::gen::inRange(0, w * h);
        blocked[s] = false;
        blocked[g] = false;
        RandomCase rc_case{Grid(w, h, blocked), s, g, {}};
        const int n = *rc::gen::inRange(0, 9);
        for (int i = 0; i < n; ++i) {
            const Cell c = *rc::gen::inRange(0, w * h);
            const int t = *rc::gen::inRange(0, 9);
            const int kind = *rc::gen::inRange(0, 10);
            if (kind < 5) {
                rc_case.constraints.push_back(Constraint::vertex(0, c, t));
            } else if (kind < 8) {
                const auto nb = rc_case.grid.neighbours(c);
                if (!rc_case.grid.is_free(c) || nb.empty()) continue;
                const Cell to = kind == 7 ? c : nb[*rc::gen::inRange<std::size_t>(0, nb.size())];
                rc_case.constraints.push_back(Constraint::edge(0, c, to, std::max(1, t)));
            } else if (kind == 8) {
                // Half of the ranges last for good (what length constraints on other
                // agents become): the low level prunes by the deadlines they set.
                const int end =
                    *rc::gen::arbitrary<bool>() ? kForever : t + *rc::gen::inRange(0, 4);
                rc_case.constraints.push_back(Constraint::range(0, c, t, end));
            } else {
                rc_case.constraints.push_back(Constraint::length_min(0, g, t));
            }
        }
        return rc_case;
    });
}

}  // namespace

TEST_CASE("low level: space-time A* matches BFS of the space-time graph") {
    rc::prop("same optimal cost, constraints obeyed, no path exactly when BFS has none", [] {
        const RandomCase c = *random_case();
        const std::vector<int> dist = bfs_distances(c.grid, c.goal);
        ConstraintTable table(c.grid, c.goal);
        for (const Constraint& k : c.constraints) table.add(k);
        PathRequest req{&c.grid, c.start, c.goal, &dist, &table, nullptr, 0};
        LowLevelStats stats;
        const std::optional<Path> path = find_path(req, stats);
        // With constraints up to t=12 on at most 16 cells, any path needs < 12+16+2 steps.
        const int expected = brute_force_cost(c, 40);
        if (expected < 0) {
            RC_ASSERT(!path.has_value());
        } else {
            RC_ASSERT(path.has_value());
            const int cost = static_cast<int>(path->size()) - 1;
            RC_ASSERT(cost == expected);
            RC_ASSERT(path_cost(*path, c.goal) == cost);
            RC_ASSERT(path->front() == c.start);
            RC_ASSERT(obeys(*path, cost, c.constraints, c.goal));
            for (std::size_t t = 1; t < path->size(); ++t)
                RC_ASSERT((*path)[t] == (*path)[t - 1] ||
                          c.grid.adjacent((*path)[t - 1], (*path)[t]));
            RC_ASSERT(path_satisfies(*path, table));
            // The MDD at that cost exists, holds the path, and has no node off an optimal path.
            const Mdd mdd = Mdd::build(c.grid, c.start, c.goal, cost, dist, table);
            RC_ASSERT(!mdd.empty());
            for (int t = 0; t <= cost; ++t) RC_ASSERT(mdd.contains((*path)[t], t));
            RC_ASSERT(Mdd::build(c.grid, c.start, c.goal, cost - 1, dist, table).empty() ||
                      cost == 0);
        }
        // A known lower bound (min_cost, e.g. the parent's cost) changes nothing: every
        // value from 0 to the optimum gives the optimum.
        if (expected >= 0) {
            for (int lower : {1, expected / 2, expected - 1, expected}) {
                if (lower <= 0) continue;
                PathRequest hinted = req;
                hinted.min_cost = lower;
                const std::optional<Path> p = find_path(hinted, stats);
                RC_ASSERT(p.has_value());
                RC_ASSERT(static_cast<int>(p->size()) - 1 == expected);
            }
        }
        // Bounded: a path of cost <= max_cost is found exactly when the optimum is that low.
        const int bound = *rc::gen::inRange(0, 20);
        PathRequest bounded = req;
        bounded.max_cost = bound;
        const std::optional<Path> within = find_path(bounded, stats);
        RC_ASSERT(within.has_value() == (expected >= 0 && expected <= bound));
        if (within) RC_ASSERT(static_cast<int>(within->size()) - 1 == expected);
    });
}

TEST_CASE("low level: earliest arrival under constraints matches a layered BFS") {
    rc::prop("earliest time at a cell, with and without one move into it", [] {
        const RandomCase c = *random_case();
        const Cell target = *rc::gen::inRange(0, c.grid.num_cells());
        RC_PRE(c.grid.is_free(target));
        const auto nb = c.grid.neighbours(target);
        const Cell skip = nb.empty() || *rc::gen::arbitrary<bool>() ? kNoCell : nb[0];
        ConstraintTable table(c.grid, c.goal);
        for (const Constraint& k : c.constraints) table.add(k);
        // Layered BFS: the cells the agent can be at at time t, obeying the table.
        int expected = DistanceTable::kUnreachable;
        std::vector<char> at(c.grid.num_cells(), 0);
        if (table.vertex_allowed(c.start, 0)) at[c.start] = 1;
        for (int t = 0; t <= 40 && expected == DistanceTable::kUnreachable; ++t) {
            if (at[target]) {
                expected = t;
                break;
            }
            std::vector<char> next(c.grid.num_cells(), 0);
            for (Cell u = 0; u < c.grid.num_cells(); ++u) {
                if (!at[u]) continue;
                std::vector<Cell> moves{u};
                for (Cell n : c.grid.neighbours(u)) moves.push_back(n);
                for (Cell v : moves)
                    if (!(u == skip && v == target) && table.move_allowed(u, v, t + 1)) next[v] = 1;
            }
            at = std::move(next);
        }
        const std::vector<int> dist = bfs_distances(c.grid, target);
        const int got = earliest_arrival(c.grid, c.start, target, skip, table, dist, 1'000'000, -1);
        RC_ASSERT(got == expected);
    });
}

TEST_CASE(
    "low level: earliest arrival keeps the earliest time of a merged state (a skipped move)") {
    // Found while proving the corridor split in Coq (proofs/README.md): the search merged
    // states after the last constrained time at their first generation, which can be
    // later than their earliest when a move is skipped, and answered 9 for 7 here. An
    // arrival too late makes a corridor range too long, which can lose a solution
    // (Coq: corridor_split_with_overestimated_b1_incomplete).
    const Instance inst = test::make_instance({".....", ".@.@.", "....."}, {{{0, 1}, {4, 0}}});
    const Grid& g = inst.grid;
    ConstraintTable table(g, inst.goals[0]);
    table.add(Constraint::vertex(0, g.cell(0, 2), 0));
    const std::vector<int> dist = bfs_distances(g, g.cell(4, 0));
    // Into (4,0) but never from (3,0): the way round below, 7 moves.
    CHECK(earliest_arrival(g, g.cell(0, 1), g.cell(4, 0), g.cell(3, 0), table, dist, 1'000'000,
                           -1) == 7);
    CHECK(earliest_arrival(g, g.cell(0, 1), g.cell(4, 0), kNoCell, table, dist, 1'000'000, -1) ==
          5);
}

namespace {
// Grids up to 12x12 with cells blocked for good from some time on (as other agents'
// goals are under length constraints) and vertex constraints up to t = 30: states
// merge after the last constrained time while many tie at f = min_cost. Returns ""
// when find_path with min_cost in (0, optimum] gives the optimum, else what differs.
std::string min_cost_disagreement(std::uint64_t seed) {
    std::mt19937_64 rng(seed ^ 0x9E3779B97F4A7C15ULL);
    auto below = [&](int n) { return static_cast<int>(rng() % static_cast<std::uint64_t>(n)); };
    const int w = 4 + below(9), h = 2 + below(11);
    std::vector<bool> blocked(static_cast<std::size_t>(w * h));
    for (std::size_t i = 0; i < blocked.size(); ++i) blocked[i] = below(100) < 25;
    const Grid grid(w, h, blocked);
    const std::vector<Cell> free = grid.free_cells();
    if (free.size() < 2) return "";
    const Cell start = free[static_cast<std::size_t>(below(static_cast<int>(free.size())))];
    const Cell goal = free[static_cast<std::size_t>(below(static_cast<int>(free.size())))];
    ConstraintTable table(grid, goal);
    const int n = below(12);
    for (int i = 0; i < n; ++i) {
        const Cell c = free[static_cast<std::size_t>(below(static_cast<int>(free.size())))];
        const int t = below(31);
        if (below(2)) {
            if (c != goal) table.add(Constraint::range(0, c, t, kForever));
        } else {
            table.add(Constraint::vertex(0, c, t));
        }
    }
    const std::vector<int> dist = bfs_distances(grid, goal);
    PathRequest req{&grid, start, goal, &dist, &table, nullptr, 0};
    LowLevelStats stats;
    const std::optional<Path> best = find_path(req, stats);
    if (!best) return "";
    const int optimum = path_cost(*best, goal);
    for (int lower : {optimum / 3, optimum / 2, optimum - 1, optimum}) {
        if (lower <= 0) continue;
        PathRequest hinted = req;
        hinted.min_cost = lower;
        const std::optional<Path> p = find_path(hinted, stats);
        const int got = p ? path_cost(*p, goal) : -1;
        if (got != optimum)
            return "seed " + std::to_string(seed) + ": min_cost " + std::to_string(lower) +
                   " gives " + std::to_string(got) + ", the optimum is " + std::to_string(optimum);
    }
    return "";
}
}  // namespace

TEST_CASE("low level: a lower bound on the cost never makes the path longer (larger grids)") {
    // A fixed sweep (the bug it guards against shows on about 1 case in 5,000: seeds
    // 5111, ...) and random cases.
    int failures = 0;
    std::string first;
    for (std::uint64_t seed = 1; seed <= 20000; ++seed) {
        const std::string why = min_cost_disagreement(seed);
        if (!why.empty() && failures++ == 0) first = why;
    }
    INFO(first);
    CHECK(failures == 0);
    rc::prop("find_path with min_cost in (0, optimum] returns the optimum",
             [] { RC_ASSERT(min_cost_disagreement(*rc::gen::arbitrary<std::uint64_t>()) == ""); });
}

TEST_CASE("low level: a lower bound on the cost does not make the path longer (maze-32-32-2)") {
    // Found by mapf-certify on a hocbs certificate: with min_cost 96 the search answered
    // 98 for an optimum of 97 (a later time of a merged state was expanded first).
    const std::filesystem::path root = HOCBS_BENCHMARKS;
    const std::filesystem::path map = root / "movingai/maps/maze-32-32-2.map";
    const std::filesystem::path scen = root / "movingai/scen-random/maze-32-32-2-random-1.scen";
    if (!std::filesystem::exists(map) || !std::filesystem::exists(scen)) {
        WARN("SKIPPED: no MovingAI data at " << root);
        return;
    }
    const Instance inst = read_instance(map.string(), scen.string(), 30);
    const Grid& g = inst.grid;
    ConstraintTable t(g, inst.goals[12]);
    t.add(Constraint::range(12, g.cell(2, 22), 39, kForever));
    t.add(Constraint::range(12, g.cell(14, 20), 26, kForever));
    t.add(Constraint::range(12, g.cell(7, 7), 0, 13));
    const std::vector<int> dist = bfs_distances(g, inst.goals[12]);
    for (int lower : {0, 96, 97}) {
        INFO(lower);
        PathRequest r{&g, inst.starts[12], inst.goals[12], &dist, &t, nullptr, lower};
        LowLevelStats stats;
        const std::optional<Path> p = find_path(r, stats);
        REQUIRE(p.has_value());
        CHECK(path_cost(*p, inst.goals[12]) == 97);
    }
}

TEST_CASE("low level: a goal constraint after arrival delays the finish") {
    const Instance inst = test::make_instance({"...."}, {{{0, 0}, {2, 0}}});
    const std::vector<int> dist = bfs_distances(inst.grid, inst.goals[0]);
    ConstraintTable table(inst.grid, inst.goals[0]);
    table.add(Constraint::vertex(0, inst.goals[0], 5));
    PathRequest req{&inst.grid, inst.starts[0], inst.goals[0], &dist, &table, nullptr, 0};
    LowLevelStats stats;
    const auto path = find_path(req, stats);
    REQUIRE(path);
    CHECK(path->size() == 7);  // at the goal for good from t=6
    CHECK((*path)[5] != inst.goals[0]);
    CHECK(table.earliest_finish() == 6);
}

TEST_CASE("low level: a cell blocked for good that the agent can no longer pass in time") {
    // A corridor: the agent must pass (3,0) before t = 4 (blocked from then on for
    // good, as another agent's goal) to reach (6,0), but is held back at (0,0) at t = 1
    // by a vertex constraint on (1,0): no path. With the block one step later it passes.
    const Instance inst = test::make_instance({"......."}, {{{0, 0}, {6, 0}}});
    const std::vector<int> dist = bfs_distances(inst.grid, inst.goals[0]);
    for (const int block_from : {4, 5}) {
        INFO("blocked from " << block_from);
        ConstraintTable table(inst.grid, inst.goals[0]);
        table.add(Constraint::vertex(0, inst.grid.cell(1, 0), 1));
        table.add(Constraint::range(0, inst.grid.cell(3, 0), block_from, kForever));
        CHECK(table.forever_blocked().size() == 1);
        PathRequest req{&inst.grid, inst.starts[0], inst.goals[0], &dist, &table, nullptr, 0};
        LowLevelStats stats;
        const auto path = find_path(req, stats);
        if (block_from == 4) {
            CHECK_FALSE(path);
            // The deadlines stop the search before it walks every state up to t = 4.
            CHECK(stats.expanded <= 3);
        } else {
            REQUIRE(path);
            CHECK(path_cost(*path, inst.goals[0]) == 7);
            CHECK(cell_at(*path, 4) == inst.grid.cell(3, 0));
        }
    }
}

TEST_CASE("low level: deadlines equal the max-min fixpoint (property)") {
    // deadline[n] = min(until[n] - 1, max over neighbours c of deadline[c] - 1), the goal
    // unbounded unless blocked itself: solved here by iterating to the fixpoint from
    // "never", the largest solution as the goal's value seeds it.
    rc::prop("deadlines() is the fixpoint", [] {
        const int w = *rc::gen::inRange(1, 9);
        const int h = *rc::gen::inRange(1, 9);
        std::vector<bool> blocked(static_cast<std::size_t>(w * h));
        for (auto&& b : blocked) b = *rc::gen::inRange(0, 100) < 20;
        const Grid grid(w, h, blocked);
        const Cell goal = *rc::gen::inRange(0, w * h);
        std::vector<std::pair<Cell, int>> blocks;
        const int n = *rc::gen::inRange(0, 12);
        for (int i = 0; i < n; ++i)
            blocks.emplace_back(*rc::gen::inRange(0, w * h), *rc::gen::inRange(0, 20));
        const std::vector<int> got = deadlines(grid, goal, blocks);

        std::vector<int> until(static_cast<std::size_t>(w * h), kNoDeadline);
        for (const auto& [c, from] : blocks) until[c] = std::min(until[c], from);
        auto cap = [&](Cell c, int v) {
            return until[c] == kNoDeadline ? v : std::min(v, until[c] - 1);
        };
        std::vector<int> want(static_cast<std::size_t>(w * h), -1);
        if (grid.is_free(goal)) {
            want[goal] = cap(goal, kNoDeadline);
            for (bool changed = true; changed;) {
                changed = false;
                for (Cell c = 0; c < w * h; ++c) {
                    if (!grid.is_free(c)) continue;
                    for (Cell nb : grid.neighbours(c)) {
                        if (want[nb] < 0) continue;
                        const int via = want[nb] == kNoDeadline ? kNoDeadline : want[nb] - 1;
                        const int cand = std::max(cap(c, via), -1);
                        if (cand > want[c]) {
                            want[c] = cand;
                            changed = true;
                        }
                    }
                }
            }
        }
        RC_ASSERT(got == want);
    });
}

TEST_CASE("low level: no path is reported, not looped on") {
    const Instance inst = test::make_instance({"..@.."}, {{{0, 0}, {4, 0}}});
    const std::vector<int> dist = bfs_distances(inst.grid, inst.goals[0]);
    ConstraintTable table(inst.grid, inst.goals[0]);
    PathRequest req{&inst.grid, inst.starts[0], inst.goals[0], &dist, &table, nullptr, 0};
    LowLevelStats stats;
    CHECK_FALSE(find_path(req, stats));
    // Reachable goal forbidden forever by a range constraint: also no path.
    const Instance open = test::make_instance({"...."}, {{{0, 0}, {3, 0}}});
    const std::vector<int> d2 = bfs_distances(open.grid, open.goals[0]);
    ConstraintTable t2(open.grid, open.goals[0]);
    t2.add(Constraint::range(0, open.goals[0], 4, kForever));
    PathRequest r2{&open.grid, open.starts[0], open.goals[0], &d2, &t2, nullptr, 0};
    CHECK_FALSE(find_path(r2, stats));
}

TEST_CASE("low level: bounded searches answer as BFS does (fixed sweep of bounds)") {
    // A state above max_cost once took a slot of the reused state table and left it
    // without a node index; reached again from another parent, it was taken for the
    // node a former search had left in that slot, which could be marked stale (a
    // state lost: has_path_within could answer no wrongly). It showed as node counts
    // that changed with the table's size (Berlin_1_256 random-2 k=175, head-on
    // questions with bounds 73..74). A new slot now holds -1, and the old code fails
    // the assertion in find_path on the first of these cases (Debug builds).
    std::mt19937 rng(11);
    int checked = 0;
    for (int i = 0; i < 3000; ++i) {
        const int w = 2 + static_cast<int>(rng() % 5), h = 2 + static_cast<int>(rng() % 5);
        std::vector<bool> blocked(static_cast<std::size_t>(w * h));
        for (std::size_t b = 0; b < blocked.size(); ++b) blocked[b] = rng() % 5 == 0;
        const Cell s = static_cast<Cell>(rng() % static_cast<unsigned>(w * h));
        const Cell g = static_cast<Cell>(rng() % static_cast<unsigned>(w * h));
        blocked[static_cast<std::size_t>(s)] = blocked[static_cast<std::size_t>(g)] = false;
        RandomCase c{Grid(w, h, blocked), s, g, {}};
        const int n = static_cast<int>(rng() % 6);
        for (int k = 0; k < n; ++k) {
            const Cell v = static_cast<Cell>(rng() % static_cast<unsigned>(w * h));
            const int t = static_cast<int>(rng() % 6);
            c.constraints.push_back(Constraint::vertex(0, v, t));
        }
        const int expected = brute_force_cost(c, 30);
        const std::vector<int> dist = bfs_distances(c.grid, c.goal);
        ConstraintTable table(c.grid, c.goal);
        for (const Constraint& k : c.constraints) table.add(k);
        // Lower bounds at or below the optimum (has_path_within passes one), upper
        // bounds around it.
        const int known = expected < 0 ? 8 : expected;
        for (int lower : {0, known / 2, known - 1, known})
            for (int extra : {-1, 0, 1, 2, 3, 5}) {
                const int bound = std::max(0, known + extra);
                PathRequest req{&c.grid, c.start,           c.goal, &dist, &table,
                                nullptr, std::max(0, lower)};
                req.max_cost = bound;
                LowLevelStats stats;
                const std::optional<Path> p = find_path(req, stats);
                INFO("case " << i << " bounds " << lower << ".." << bound << " optimum "
                             << expected);
                REQUIRE(p.has_value() == (expected >= 0 && expected <= bound));
                if (p) REQUIRE(path_cost(*p, c.goal) == expected);
                ++checked;
            }
    }
    CHECK(checked == 72000);
}

TEST_CASE("low level: small searches after a big one answer as before (the reused table)") {
    // find_path reuses its state table across searches on a thread, and cuts it back
    // after a big search when the next one is small. Small searches must not see it.
    std::mt19937 rng(7);
    struct Small {
        Grid grid;
        Cell start, goal;
        std::vector<Constraint> constraints;
    };
    std::vector<Small> cases;
    for (int i = 0; i < 40; ++i) {
        std::vector<bool> blocked(25);
        for (std::size_t b = 0; b < blocked.size(); ++b) blocked[b] = rng() % 5 == 0;
        const Cell s = static_cast<Cell>(rng() % 25), g = static_cast<Cell>(rng() % 25);
        blocked[static_cast<std::size_t>(s)] = blocked[static_cast<std::size_t>(g)] = false;
        Small c{Grid(5, 5, blocked), s, g, {}};
        for (int k = 0; k < 4; ++k)
            c.constraints.push_back(
                Constraint::vertex(0, static_cast<Cell>(rng() % 25), static_cast<int>(rng() % 8)));
        cases.push_back(std::move(c));
    }
    auto solve_small = [&] {
        std::vector<int> costs;
        for (const Small& c : cases) {
            const std::vector<int> dist = bfs_distances(c.grid, c.goal);
            ConstraintTable table(c.grid, c.goal);
            for (const Constraint& k : c.constraints) table.add(k);
            PathRequest req{&c.grid, c.start, c.goal, &dist, &table, nullptr, 0};
            LowLevelStats stats;
            const std::optional<Path> p = find_path(req, stats);
            costs.push_back(p ? path_cost(*p, c.goal) : -1);
        }
        return costs;
    };
    const std::vector<int> before = solve_small();
    // The big one: a 40x40 open grid whose goal is shut off until t=200, searched up to
    // cost 120 (no path): every state it can reach is expanded.
    const Grid big(40, 40, std::vector<bool>(1600, false));
    const Cell goal = big.cell(39, 39);
    const std::vector<int> dist = bfs_distances(big, goal);
    ConstraintTable table(big, goal);
    table.add(Constraint::range(0, big.cell(38, 39), 0, 200));
    table.add(Constraint::range(0, big.cell(39, 38), 0, 200));
    PathRequest req{&big, big.cell(0, 0), goal, &dist, &table, nullptr, 0};
    req.max_cost = 120;
    LowLevelStats stats;
    CHECK_FALSE(find_path(req, stats));
    CHECK(stats.expanded > 40000);  // big enough to be cut back afterwards
    CHECK(solve_small() == before);
    CHECK(solve_small() == before);
}

TEST_CASE("conflict-avoidance table: removing a path undoes adding it") {
    const Path a = {0, 1, 2, 3};
    const Path b = {5, 1, 1, 0};
    ConflictAvoidanceTable cat(8);
    cat.add_path(a);
    cat.add_path(b);
    CHECK(cat.vertex_conflicts(1, 1) == 2);   // both at cell 1 at t = 1
    CHECK(cat.vertex_conflicts(0, 7) == 1);   // b parked at 0 from t = 3
    CHECK(cat.edge_conflicts(2, 1, 2) == 1);  // a moves 1 -> 2 at t = 2: a swap for 2 -> 1
    CHECK(cat.horizon() == 3);
    cat.remove_path(b);
    CHECK(cat.vertex_conflicts(1, 1) == 1);
    CHECK(cat.vertex_conflicts(0, 7) == 0);
    CHECK(cat.edge_conflicts(2, 1, 2) == 1);
    cat.remove_path(a);
    CHECK(cat.empty());
    for (Cell v = 0; v < 8; ++v)
        for (int t = 0; t < 6; ++t) CHECK(cat.vertex_conflicts(v, t) == 0);
    CHECK(cat.edge_conflicts(2, 1, 2) == 0);
}

// The table against a brute-force count over the paths it holds, after random adds and
// removals (paths on 6 cells of length 1..6; an agent stays at its last cell).
TEST_CASE("conflict-avoidance table: counts equal a brute-force count (property)") {
    rc::prop("vertex_conflicts and edge_conflicts == brute force", [] {
        const auto paths = *rc::gen::container<std::vector<Path>>(
            *rc::gen::inRange(1, 6),
            rc::gen::container<Path>(*rc::gen::inRange(1, 7), rc::gen::inRange(0, 6)));
        ConflictAvoidanceTable cat(6);
        std::vector<char> held(paths.size(), 0);
        const auto ops = *rc::gen::container<std::vector<int>>(
            *rc::gen::inRange(1, 12), rc::gen::inRange(0, static_cast<int>(paths.size())));
        for (const int i : ops) {
            held[i] ? cat.remove_path(paths[i]) : cat.add_path(paths[i]);
            held[i] = !held[i];
        }
        auto at = [](const Path& p, int t) { return p[std::min<std::size_t>(t, p.size() - 1)]; };
        for (Cell v = 0; v < 6; ++v) {
            for (int t = 0; t < 9; ++t) {
                int vertex = 0;
                for (std::size_t i = 0; i < paths.size(); ++i)
                    vertex += held[i] && at(paths[i], t) == v;
                RC_ASSERT(cat.vertex_conflicts(v, t) == vertex);
                for (Cell u = 0; u < 6; ++u) {
                    if (u == v || t == 0) continue;
                    // Agents moving v -> u arriving at t (and not waiting).
                    int edge = 0;
                    for (std::size_t i = 0; i < paths.size(); ++i)
                        edge += held[i] && at(paths[i], t - 1) == v && at(paths[i], t) == u;
                    RC_ASSERT(cat.edge_conflicts(u, v, t) == edge);
                }
            }
        }
    });
}

// SearchContext::has_path_within is memoised by agent, constraints, extra constraints
// and bounds (the head-on identification asks it for many conflicts): every answer,
// including repeated ones, must be that of a fresh bounded search.
TEST_CASE("low level: memoised bounded questions answer as a fresh search does") {
    rc::prop("has_path_within == find_path with max_cost", [] {
        const test::TinyInstance t = *test::tiny_instance(3);
        const Instance& inst = t.instance;
        RC_PRE(inst.structural_problem().empty());
        const DistanceTable distances(inst);
        RC_PRE(distances.first_unreachable_agent() < 0);
        const SolverConfig config = *config_from_name("WDG+h");
        Limits limits;
        Stats stats;
        SearchContext ctx(inst, distances, config, limits, stats);
        std::unique_ptr<CTNode> root = ctx.make_root({});
        RC_PRE(root != nullptr);
        const int cells = inst.grid.num_cells();
        std::vector<std::tuple<int, std::vector<Constraint>, int>> asked;
        for (int q = 0; q < 8; ++q) {
            if (!asked.empty() && *rc::gen::inRange(0, 3) == 0) {
                asked.push_back(
                    asked[*rc::gen::inRange<std::size_t>(0, asked.size())]);  // asked again
            } else {
                const int agent = *rc::gen::inRange(0, inst.num_agents());
                std::vector<Constraint> extra;
                for (int i = *rc::gen::inRange(0, 3); i > 0; --i)
                    extra.push_back(Constraint::vertex(agent, *rc::gen::inRange(0, cells),
                                                       *rc::gen::inRange(1, 6)));
                asked.emplace_back(agent, extra, *rc::gen::inRange(0, 12));
            }
            const auto& [agent, extra, max_cost] = asked.back();
            const ConstraintTable table = ctx.table_for(*root, agent, extra);
            PathRequest req{&inst.grid,
                            inst.starts[agent],
                            inst.goals[agent],
                            &distances.of(agent),
                            &table,
                            nullptr,
                            0};
            req.max_cost = max_cost;
            LowLevelStats ll;
            const bool fresh = find_path(req, ll).has_value();
            RC_ASSERT(ctx.has_path_within(*root, agent, extra, 0, max_cost) == fresh);
        }
    });
}
