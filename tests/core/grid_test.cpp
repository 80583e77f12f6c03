// Grid, instance and distance-table basics.
#include <catch2/catch.hpp>

#include "core/distance_table.hpp"
#include "core/grid.hpp"
#include "core/instance.hpp"
#include "io/movingai.hpp"

using namespace hocbs;

namespace {
Grid grid_from(const char* rows) {
    std::string text = rows;
    int h = 0, w = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t end = text.find('\n', pos);
        w = static_cast<int>((end == std::string::npos ? text.size() : end) - pos);
        ++h;
        if (end == std::string::npos) break;
        pos = end + 1;
    }
    return parse_map("type octile\nheight " + std::to_string(h) + "\nwidth " + std::to_string(w) +
                         "\nmap\n" + text,
                     "test.map");
}
}  // namespace

TEST_CASE("grid: cells are dense ids with (x,y) conversions") {
    const Grid g = grid_from("...\n.@.");
    CHECK(g.width() == 3);
    CHECK(g.height() == 2);
    CHECK(g.num_cells() == 6);
    CHECK(g.num_free() == 5);
    CHECK(g.cell(2, 1) == 5);
    CHECK(g.point(5) == Point{2, 1});
    CHECK_FALSE(g.is_free(Point{1, 1}));
    CHECK_FALSE(g.is_free(Point{3, 0}));
    CHECK_FALSE(g.is_free(Point{-1, 0}));
}

TEST_CASE("grid: neighbours are the free 4-neighbours in the order left, right, up, down") {
    const Grid g = grid_from("...\n.@.\n...");
    const auto n = g.neighbours(g.cell(1, 0));
    REQUIRE(n.size() == 2);
    CHECK(n[0] == g.cell(0, 0));
    CHECK(n[1] == g.cell(2, 0));
    CHECK(g.neighbours(g.cell(1, 1)).empty());
    CHECK(g.neighbours(g.cell(0, 1)).size() == 2);
    CHECK(g.adjacent(g.cell(0, 0), g.cell(0, 1)));
    CHECK_FALSE(g.adjacent(g.cell(0, 0), g.cell(1, 1)));
    CHECK_FALSE(g.adjacent(g.cell(0, 0), g.cell(0, 0)));
    CHECK(g.manhattan(g.cell(0, 0), g.cell(2, 2)) == 4);
}

TEST_CASE("distance table: BFS distances around obstacles, unreachable goals") {
    Instance inst;
    inst.grid = grid_from("...@.\n.@.@.\n...@.");
    inst.starts = {inst.grid.cell(0, 0), inst.grid.cell(4, 0)};
    inst.goals = {inst.grid.cell(2, 0), inst.grid.cell(0, 2)};
    const DistanceTable d(inst);
    CHECK(d(0, inst.grid.cell(0, 0)) == 2);
    CHECK(d(0, inst.grid.cell(2, 2)) == 2);
    CHECK(d(0, inst.grid.cell(1, 2)) == 3);
    CHECK(d(0, inst.grid.cell(4, 1)) == DistanceTable::kUnreachable);
    CHECK(d.start_distance(0) == 2);
    CHECK(d.first_unreachable_agent() == 1);
}

TEST_CASE("instance: structural problems are named") {
    Instance inst;
    inst.grid = grid_from("....");
    inst.starts = {0, 1};
    inst.goals = {2, 3};
    CHECK(inst.structural_problem().empty());
    inst.goals = {2, 2};
    CHECK(inst.structural_problem() == "agents 0 and 1 share the goal (2,0)");
    inst.goals = {2, 3};
    inst.starts = {1, 1};
    CHECK(inst.structural_problem() == "agents 0 and 1 share the start (1,0)");
}
