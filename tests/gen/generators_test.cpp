// The instance generators: well-formedness as properties (RapidCheck), determinism,
// round trips through the MovingAI writers and readers, and the layouts they promise.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/distance_table.hpp"
#include "gen/generators.hpp"
#include "gen/rng.hpp"
#include "io/movingai.hpp"

using namespace hocbs;
using namespace hocbs::gen;

namespace {

// Every promise of generators.hpp, as checks; returns "" or what is wrong.
std::string problems(const Instance& inst, int agents) {
    if (inst.num_agents() != agents) return "wrong number of agents";
    if (static_cast<int>(inst.goals.size()) != agents) return "goals and starts differ in number";
    if (const std::string p = inst.structural_problem(); !p.empty()) return p;
    std::set<Cell> starts(inst.starts.begin(), inst.starts.end());
    std::set<Cell> goals(inst.goals.begin(), inst.goals.end());
    if (static_cast<int>(starts.size()) != agents) return "duplicate starts";
    if (static_cast<int>(goals.size()) != agents) return "duplicate goals";
    for (int i = 0; i < agents; ++i) {
        if (!inst.grid.is_free(inst.starts[i]) || !inst.grid.is_free(inst.goals[i]))
            return "blocked start or goal";
        if (inst.starts[i] == inst.goals[i]) return "an agent starts at its goal";
    }
    const std::vector<int> d = bfs_distances(inst.grid, inst.starts[0]);
    for (int i = 0; i < agents; ++i) {
        if (d[inst.starts[i]] >= DistanceTable::kUnreachable ||
            d[inst.goals[i]] >= DistanceTable::kUnreachable || d[inst.starts[i]] < 0 ||
            d[inst.goals[i]] < 0)
            return "start or goal outside the component of agent 0's start";
    }
    return "";
}

// Writes the instance as MovingAI text and reads it back.
Instance round_trip(const Instance& inst) {
    std::ostringstream map, scen;
    write_map(map, inst.grid);
    write_scen(scen, inst, "gen.map");
    Instance back;
    back.grid = parse_map(map.str(), "gen.map");
    for (const ScenRow& row : parse_scen(scen.str(), "gen.scen", back.grid, inst.num_agents())) {
        back.starts.push_back(back.grid.cell(row.start));
        back.goals.push_back(back.grid.cell(row.goal));
    }
    return back;
}

bool same(const Instance& a, const Instance& b) {
    return a.grid == b.grid && a.starts == b.starts && a.goals == b.goals;
}

}  // namespace

TEST_CASE("the generators' RNG is the same on every platform", "[gen]") {
    // mt19937_64's sequence is fixed by the standard (its 10000th output for the default
    // seed is 9981545732273789042); below() and shuffle() are our own code.
    std::mt19937_64 reference;
    reference.discard(9999);
    REQUIRE(reference() == 9981545732273789042ULL);
    Rng rng(1);
    std::vector<int> v = {0, 1, 2, 3, 4, 5, 6, 7};
    rng.shuffle(v);
    Rng again(1);
    std::vector<int> w = {0, 1, 2, 3, 4, 5, 6, 7};
    again.shuffle(w);
    CHECK(v == w);
    Rng r(7);
    for (int i = 0; i < 1000; ++i) {
        const int x = r.below(3);
        REQUIRE((x >= 0 && x < 3));
    }
}

TEST_CASE("random grids: the obstacle count is round(ratio x cells) with halves up, exactly",
          "[gen]") {
    // The case CI once failed on: 0.3 x 45 = 13.5 (the double 0.3 is a little below 0.3,
    // so a floating-point product may give 13.499... or 13.5 depending on the order).
    CHECK(obstacle_count(0.3, 9 * 5) == 14);
    CHECK(obstacle_count(0.3, 5 * 9) == 14);
    CHECK(obstacle_count(0.25, 10) == 3);        // 2.5
    CHECK(obstacle_count(0.2, 32 * 32) == 205);  // 204.8
    CHECK(obstacle_count(0.15, 10) == 2);        // 1.5
    CHECK(obstacle_count(0.05, 30) == 2);        // 1.5
    CHECK(obstacle_count(0.0, 400) == 0);
    CHECK(obstacle_count(0.999999999, 4096 * 4096) == 16777216);  // 16777215.98...
    CHECK(obstacle_count(0.1, 4096 * 4096) == 1677722);           // 1677721.6
    // The generator places exactly that many.
    const Instance inst = generate_random({9, 5, 0.3, 3}, 7);
    CHECK(inst.grid.num_cells() - inst.grid.num_free() == 14);
}

TEST_CASE("random grids: generated instances are well formed", "[gen][property]") {
    rc::prop("random grid", [] {
        RandomGridParams p;
        p.width = *rc::gen::inRange(1, 25);
        p.height = *rc::gen::inRange(1, 25);
        const int percent = *rc::gen::inRange(0, 60);
        p.obstacles = percent / 100.0;
        p.agents = *rc::gen::inRange(1, 30);
        const auto seed = *rc::gen::arbitrary<std::uint64_t>();
        Instance inst;
        try {
            inst = generate_random(p, seed);
        } catch (const std::invalid_argument& e) {
            // Only when the largest component is too small: the message says so.
            RC_ASSERT(std::string(e.what()).find("largest connected component") !=
                      std::string::npos);
            return;
        }
        RC_ASSERT(problems(inst, p.agents) == "");
        RC_ASSERT(inst.grid.width() == p.width);
        // round(ratio x cells), halves up, in integers (generators.hpp): no floating point.
        const int cells = p.width * p.height;
        RC_ASSERT(inst.grid.num_cells() - inst.grid.num_free() == (percent * cells + 50) / 100);
        RC_ASSERT(same(generate_random(p, seed), inst));
        RC_ASSERT(same(round_trip(inst), inst));
    });
}

TEST_CASE("random grids: starts and goals are in the largest component", "[gen][property]") {
    rc::prop("largest component", [] {
        RandomGridParams p;
        p.width = *rc::gen::inRange(4, 20);
        p.height = *rc::gen::inRange(4, 20);
        p.obstacles = *rc::gen::inRange(30, 55) / 100.0;
        p.agents = 1;
        const auto seed = *rc::gen::arbitrary<std::uint64_t>();
        Instance inst;
        try {
            inst = generate_random(p, seed);
        } catch (const std::invalid_argument&) {
            return;
        }
        // Size of the component of the start vs every other component.
        const Grid& g = inst.grid;
        std::vector<int> d = bfs_distances(g, inst.starts[0]);
        int mine = 0;
        for (Cell c = 0; c < g.num_cells(); ++c)
            mine += (g.is_free(c) && d[c] < DistanceTable::kUnreachable && d[c] >= 0) ? 1 : 0;
        std::vector<bool> seen(static_cast<std::size_t>(g.num_cells()), false);
        for (Cell c = 0; c < g.num_cells(); ++c) {
            if (!g.is_free(c) || seen[c]) continue;
            const std::vector<int> dc = bfs_distances(g, c);
            int size = 0;
            for (Cell x = 0; x < g.num_cells(); ++x) {
                if (g.is_free(x) && dc[x] >= 0 && dc[x] < DistanceTable::kUnreachable) {
                    seen[x] = true;
                    ++size;
                }
            }
            RC_ASSERT(size <= mine);
        }
    });
}

TEST_CASE("empty grids, warehouses and corridors are well formed", "[gen][property]") {
    rc::prop("empty", [] {
        EmptyGridParams p;
        p.width = *rc::gen::inRange(1, 20);
        p.height = *rc::gen::inRange(1, 20);
        p.agents = *rc::gen::inRange(1, std::max(2, p.width * p.height));
        const auto seed = *rc::gen::arbitrary<std::uint64_t>();
        Instance inst;
        try {
            inst = generate_empty(p, seed);
        } catch (const std::invalid_argument&) {
            RC_ASSERT(p.agents >= p.width * p.height);
            return;
        }
        RC_ASSERT(problems(inst, p.agents) == "");
        RC_ASSERT(inst.grid.num_free() == p.width * p.height);
        RC_ASSERT(same(round_trip(inst), inst));
    });
    rc::prop("warehouse", [] {
        WarehouseParams p;
        p.side_columns = *rc::gen::inRange(1, 6);
        p.shelf_columns = *rc::gen::inRange(1, 5);
        p.shelf_rows = *rc::gen::inRange(1, 5);
        p.shelf_length = *rc::gen::inRange(1, 7);
        p.shelf_depth = *rc::gen::inRange(1, 3);
        p.aisle = *rc::gen::inRange(1, 3);
        p.agents = *rc::gen::inRange(1, 40);
        const auto seed = *rc::gen::arbitrary<std::uint64_t>();
        Instance inst;
        try {
            inst = generate_warehouse(p, seed);
        } catch (const std::invalid_argument& e) {
            RC_ASSERT(std::string(e.what()).find("do not fit") != std::string::npos);
            return;
        }
        RC_ASSERT(problems(inst, p.agents) == "");
        const int w = inst.grid.width();
        for (int i = 0; i < p.agents; ++i) {
            const Point s = inst.grid.point(inst.starts[i]);
            const Point g = inst.grid.point(inst.goals[i]);
            const bool rightwards = s.x < p.side_columns && g.x >= w - p.side_columns;
            const bool leftwards = s.x >= w - p.side_columns && g.x < p.side_columns;
            RC_ASSERT(rightwards || leftwards);
        }
        RC_ASSERT(same(round_trip(inst), inst));
    });
    rc::prop("corridor", [] {
        CorridorParams p;
        p.length = *rc::gen::inRange(2, 40);
        p.pocket_every = *rc::gen::inRange(1, 6);
        p.pocket_depth = *rc::gen::inRange(0, 3);
        p.end_zone = *rc::gen::inRange(0, 10);
        p.agents = *rc::gen::inRange(1, 12);
        const auto seed = *rc::gen::arbitrary<std::uint64_t>();
        Instance inst;
        try {
            inst = generate_corridor(p, seed);
        } catch (const std::invalid_argument& e) {
            RC_ASSERT(std::string(e.what()).find("do not fit") != std::string::npos);
            return;
        }
        RC_ASSERT(problems(inst, p.agents) == "");
        for (int i = 0; i < p.agents; ++i) {
            const Point s = inst.grid.point(inst.starts[i]);
            const Point g = inst.grid.point(inst.goals[i]);
            RC_ASSERT((i % 2 == 0 ? s.x < g.x : s.x > g.x));
        }
        RC_ASSERT(same(round_trip(inst), inst));
    });
}

TEST_CASE("generated instances are pinned: same seed, same instance, on every platform", "[gen]") {
    // These values were produced once; a change means "seed 1" now names another instance
    // and published benchmark results can no longer be regenerated.
    const Instance r = generate_random({20, 20, 0.3, 5}, 1);
    CHECK(r.grid.num_free() == 280);
    CHECK(r.starts == (std::vector<Cell>{199, 192, 94, 326, 292}));
    CHECK(r.goals == (std::vector<Cell>{272, 53, 273, 384, 183}));
    const Instance w = generate_warehouse({}, 3);
    CHECK(w.starts.front() == 1031);
}

TEST_CASE("the default warehouse is the 31x79-w5 map of the CBS papers", "[gen]") {
    const Instance w = generate_warehouse({}, 1);
    CHECK(w.grid.width() == 79);
    CHECK(w.grid.height() == 31);
    const std::string path = std::string(HOCBS_BENCHMARKS) + "/warehouse-cbs/31x79-w5/31x79-w5.map";
    if (!std::filesystem::exists(path)) {
        WARN("SKIPPED: " << path << " is absent (see docs/benchmarks.md)");
        return;
    }
    CHECK(read_map(path) == w.grid);
}

TEST_CASE("bad generator parameters are rejected with a message naming them", "[gen]") {
    CHECK_THROWS_WITH(generate_random({0, 20, 0.3, 5}, 1), Catch::Contains("width"));
    CHECK_THROWS_WITH(generate_random({20, 20, 1.0, 5}, 1), Catch::Contains("obstacles"));
    CHECK_THROWS_WITH(generate_random({3, 3, 0.0, 9}, 1),
                      Catch::Contains("need at least 10 free cells"));
    CHECK_THROWS_WITH(generate_empty({4, 4, 0}, 1), Catch::Contains("agents must be at least 1"));
    WarehouseParams w;
    w.agents = 1000;
    CHECK_THROWS_WITH(generate_warehouse(w, 1), Catch::Contains("do not fit"));
    CHECK_THROWS_WITH(generate_corridor({1, 3, 1, 0, 2}, 1), Catch::Contains("length"));
}
