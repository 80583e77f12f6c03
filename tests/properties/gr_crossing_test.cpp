// The crossing condition of generalised rectangles (reasoning/generalised_rectangle.hpp)
// decided by search (gr_ends_apart, gr_paths_must_meet) against enumerating every
// in-step path: on random areas of small grids, with tau the BFS distance from a random
// cell and random entries and barriers for both agents.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "cbs/search.hpp"
#include "core/distance_table.hpp"
#include "core/grid.hpp"
#include "ct/solver_config.hpp"
#include "reasoning/generalised_rectangle.hpp"

using namespace hocbs;

namespace {

struct Area {
    Grid grid;
    std::vector<Cell> cells;
    std::vector<int> tau;
    std::vector<int> index;  // per map cell
    std::vector<char> e1, b1, e2, b2;
};

rc::Gen<Area> random_area() {
    return rc::gen::exec([] {
        const int w = *rc::gen::inRange(2, 6), h = *rc::gen::inRange(1, 6);
        std::vector<bool> blocked(static_cast<std::size_t>(w * h), false);
        for (std::size_t i = 0; i < blocked.size(); ++i) blocked[i] = *rc::gen::inRange(0, 6) == 0;
        const int source = *rc::gen::inRange(0, w * h);
        blocked[static_cast<std::size_t>(source)] = false;
        Area a;
        a.grid = Grid(w, h, blocked);
        const std::vector<int> d = bfs_distances(a.grid, source);
        a.index.assign(static_cast<std::size_t>(w * h), -1);
        const int keep = *rc::gen::inRange(1, 5);  // of 4: how dense the area is
        for (Cell c = 0; c < w * h; ++c) {
            if (!a.grid.is_free(c) || d[static_cast<std::size_t>(c)] >= DistanceTable::kUnreachable)
                continue;
            if (*rc::gen::inRange(0, 4) >= keep) continue;
            a.index[static_cast<std::size_t>(c)] = static_cast<int>(a.cells.size());
            a.cells.push_back(c);
            a.tau.push_back(d[static_cast<std::size_t>(c)]);
        }
        RC_PRE(!a.cells.empty());
        auto flags = [&](int per4) {
            std::vector<char> f(a.cells.size());
            for (char& x : f) x = *rc::gen::inRange(0, 4) < per4;
            return f;
        };
        a.e1 = flags(*rc::gen::inRange(1, 3));
        a.b1 = flags(*rc::gen::inRange(1, 4));
        a.e2 = flags(*rc::gen::inRange(1, 3));
        a.b2 = flags(*rc::gen::inRange(1, 4));
        return a;
    });
}

// Every in-step path from an entry: its cells (a bit set over area indices) and its
// last cell.
struct InStepPath {
    std::uint64_t cells;
    std::size_t end;
};

std::vector<InStepPath> all_paths(const Area& a, const std::vector<char>& entry) {
    std::vector<InStepPath> out;
    auto dfs = [&](auto&& self, std::size_t k, std::uint64_t seen) -> void {
        seen |= std::uint64_t{1} << k;
        out.push_back({seen, k});
        for (Cell n : a.grid.neighbours(a.cells[k])) {
            const int j = a.index[static_cast<std::size_t>(n)];
            if (j >= 0 && a.tau[static_cast<std::size_t>(j)] == a.tau[k] + 1)
                self(self, static_cast<std::size_t>(j), seen);
        }
    };
    for (std::size_t k = 0; k < a.cells.size(); ++k)
        if (entry[k]) dfs(dfs, k, 0);
    return out;
}

}  // namespace

TEST_CASE("properties: the GR crossing search agrees with enumerating in-step paths") {
    int apart_seen = 0, meet_seen = 0;
    rc::prop("gr_ends_apart and gr_paths_must_meet by enumeration", [&] {
        const Area a = *random_area();
        const std::vector<InStepPath> p1 = all_paths(a, a.e1), p2 = all_paths(a, a.e2);
        // Brute force: 0 unreachable, 1 reachable and always meeting, 2 apart.
        std::vector<char> want(a.cells.size(), 0);
        for (const InStepPath& p : p1) {
            if (want[p.end] == 0) want[p.end] = 1;
            for (const InStepPath& q : p2)
                if (a.b2[q.end] && (p.cells & q.cells) == 0) want[p.end] = 2;
        }
        const std::vector<char> got =
            gr_ends_apart(a.grid, a.cells, a.tau, a.index, a.e1, a.e2, a.b2);
        RC_ASSERT(got == want);
        bool meet = true;
        for (std::size_t k = 0; k < a.cells.size(); ++k)
            if (a.b1[k] && want[k] == 2) meet = false;
        RC_ASSERT(gr_paths_must_meet(a.grid, a.cells, a.tau, a.index, a.e1, a.b1, a.e2, a.b2) ==
                  meet);
        RC_CLASSIFY(meet, "paths must meet");
        (meet ? meet_seen : apart_seen)++;
    });
    // Both answers occur (so the comparison is not vacuous).
    CHECK(apart_seen > 0);
    CHECK(meet_seen > 0);
}

TEST_CASE("generalised rectangles: the box of two crossing agents is found without +r") {
    // 4x4 open; agent 0 (0,1) -> (3,2), agent 1 (1,0) -> (2,3): they cross in step in
    // [1,2] x [1,2] (the box of tests/validator/data/cert/rectangle.jsonl); the optimum 9.
    Instance inst;
    inst.grid = Grid(4, 4, std::vector<bool>(16, false));
    inst.starts = {inst.grid.cell(0, 1), inst.grid.cell(1, 0)};
    inst.goals = {inst.grid.cell(3, 2), inst.grid.cell(2, 3)};
    SolverConfig config = *config_from_name("ICBS");
    config.generalised_rectangle = true;
    const Result r = solve(inst, config, Limits{});
    REQUIRE(r.status == SolveStatus::kOptimal);
    CHECK(r.soc == 9);
    CHECK(r.stats.splits.count("generalised_rectangle") == 1);
    INFO("CT nodes expanded: " << r.stats.ct_expanded);
}
