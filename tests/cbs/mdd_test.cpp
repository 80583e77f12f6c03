// MDDs against enumeration of all paths of the given cost on tiny grids.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "core/distance_table.hpp"
#include "low_level/mdd.hpp"
#include "support/instances.hpp"

using namespace hocbs;

namespace {

// Every path of exactly `cost` steps from s ending at g (then staying) that obeys table.
void enumerate(const Grid& grid, const ConstraintTable& table, Cell g, int cost, Path& prefix,
               std::vector<Path>& out) {
    const int t = static_cast<int>(prefix.size()) - 1;
    if (t == cost) {
        if (prefix.back() == g && table.can_finish_at(cost)) out.push_back(prefix);
        return;
    }
    std::vector<Cell> moves = {prefix.back()};
    for (Cell n : grid.neighbours(prefix.back())) moves.push_back(n);
    for (Cell m : moves) {
        if (!table.move_allowed(prefix.back(), m, t + 1)) continue;
        prefix.push_back(m);
        enumerate(grid, table, g, cost, prefix, out);
        prefix.pop_back();
    }
}

// Inside a property: a random grid of up to max_w x max_h cells with about 15 %
// obstacles and a free start s and goal g.
struct GridCase {
    Grid grid;
    Cell s;
    Cell g;
};
GridCase random_grid_case(int max_w, int max_h) {
    const int w = *rc::gen::inRange(1, max_w + 1);
    const int h = *rc::gen::inRange(1, max_h + 1);
    std::vector<bool> blocked(w * h);
    for (auto&& b : blocked) b = *rc::gen::inRange(0, 100) < 15;
    const Cell s = *rc::gen::inRange(0, w * h);
    const Cell g = *rc::gen::inRange(0, w * h);
    blocked[s] = blocked[g] = false;
    return {Grid(w, h, blocked), s, g};
}

}  // namespace

TEST_CASE("mdd: the nodes and moves are exactly those of the paths of that cost") {
    rc::prop("MDD == union of enumerated paths", [] {
        const auto [grid, s, g] = random_grid_case(3, 3);
        const int w = grid.width(), h = grid.height();
        ConstraintTable table(grid, g);
        const int n = *rc::gen::inRange(0, 5);
        for (int i = 0; i < n; ++i)
            table.add(Constraint::vertex(0, *rc::gen::inRange(0, w * h), *rc::gen::inRange(1, 6)));
        const int cost = *rc::gen::inRange(0, 7);
        const std::vector<int> dist = bfs_distances(grid, g);
        const Mdd mdd = Mdd::build(grid, s, g, cost, dist, table);
        std::vector<Path> paths;
        Path prefix = {s};
        if (table.vertex_allowed(s, 0)) enumerate(grid, table, g, cost, prefix, paths);
        RC_ASSERT(mdd.empty() == paths.empty());
        if (paths.empty()) return;
        for (int t = 0; t <= cost; ++t) {
            std::set<Cell> expected;
            for (const Path& p : paths) expected.insert(p[t]);
            const std::span<const Cell> level = mdd.level(t);
            RC_ASSERT(std::set<Cell>(level.begin(), level.end()) == expected);
            RC_ASSERT(mdd.singleton_at(*expected.begin(), t) == (expected.size() == 1));
            if (t == 0) continue;
            std::set<std::pair<Cell, Cell>> moves;
            for (const Path& p : paths) moves.insert({p[t - 1], p[t]});
            for (Cell a : mdd.level(t - 1))
                for (Cell b : mdd.level(t))
                    RC_ASSERT(mdd.has_move(a, b, t) == (moves.count({a, b}) > 0));
        }
        RC_ASSERT(mdd.singleton_at(g, cost + 3));
    });
}

TEST_CASE("mdd: singletons in a corridor, none in an open room") {
    const Instance corridor = test::make_instance({"....."}, {{{0, 0}, {4, 0}}});
    const std::vector<int> d = bfs_distances(corridor.grid, corridor.goals[0]);
    const ConstraintTable none(corridor.grid, corridor.goals[0]);
    const Mdd m = Mdd::build(corridor.grid, corridor.starts[0], corridor.goals[0], 4, d, none);
    for (int t = 0; t <= 4; ++t) CHECK(m.singleton_at(corridor.grid.cell(t, 0), t));
    const Instance room = test::make_instance({"...", "..."}, {{{0, 0}, {2, 1}}});
    const std::vector<int> d2 = bfs_distances(room.grid, room.goals[0]);
    const ConstraintTable none2(room.grid, room.goals[0]);
    const Mdd r = Mdd::build(room.grid, room.starts[0], room.goals[0], 3, d2, none2);
    CHECK(r.level(1).size() == 2);
    CHECK(r.level(2).size() == 2);
    CHECK(r.size() == 6);
}

TEST_CASE(
    "mdd: unchanged_by is only claimed when rebuilding with the constraint gives the same MDD") {
    rc::prop("unchanged_by(c) implies build(table + c) == build(table)", [] {
        const auto [grid, s, g] = random_grid_case(4, 3);
        const int w = grid.width(), h = grid.height();
        const std::vector<int> dist = bfs_distances(grid, g);
        RC_PRE(dist[s] < DistanceTable::kUnreachable);
        const int cost = dist[s] + *rc::gen::inRange(0, 3);
        ConstraintTable table(grid, g);
        const Mdd before = Mdd::build(grid, s, g, cost, dist, table);
        RC_PRE(!before.empty());
        const Cell v = *rc::gen::inRange(0, w * h);
        const int t = *rc::gen::inRange(0, cost + 3);
        const int kind = *rc::gen::inRange(0, 3);
        Constraint c = Constraint::vertex(0, v, t);
        if (kind == 1 && !grid.neighbours(v).empty())
            c = Constraint::edge(0, v,
                                 *rc::gen::elementOf(std::vector<Cell>(grid.neighbours(v).begin(),
                                                                       grid.neighbours(v).end())),
                                 std::max(1, t));
        if (kind == 2) c = Constraint::range(0, v, t, *rc::gen::element(t, t + 2, kForever));
        table.add(c);
        const Mdd after = Mdd::build(grid, s, g, cost, dist, table);
        if (!before.unchanged_by(c)) return;  // no claim made
        RC_ASSERT(!after.empty());
        for (int l = 0; l <= cost + 1; ++l) {
            RC_ASSERT(std::ranges::equal(before.level(l), after.level(l)));
            if (l == 0) continue;
            for (Cell a : before.level(l - 1))
                for (Cell b : before.level(l))
                    RC_ASSERT(before.has_move(a, b, l) == after.has_move(a, b, l));
        }
    });
}
