// MovingAI readers: the real-file quirks of docs/formats.md are accepted, writers round-trip.
#include <catch2/catch.hpp>

#include <sstream>

#include "core/distance_table.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"

using namespace hocbs;

TEST_CASE("map: CRLF endings, no final newline, header lines in any order") {
    const Grid a = parse_map("type octile\nheight 2\nwidth 3\nmap\n.@.\n...\n", "a.map");
    const Grid b = parse_map("width 3\r\ntype octile\r\nheight 2\r\nmap\r\n.@.\r\n...", "b.map");
    const Grid c = parse_map("height 2\nwidth 3\nmap\n.@.\n...\n\n\n", "c.map");
    CHECK(a == b);
    CHECK(a == c);
    CHECK(a.num_free() == 5);
}

TEST_CASE("map: the default blocked set is @OTW, free are . G S; the set is an option") {
    const Grid g = parse_map("type octile\nheight 1\nwidth 7\nmap\n.GS@OTW", "g.map");
    CHECK(g.num_free() == 3);
    CHECK(g.is_free(Point{1, 0}));
    CHECK(g.is_free(Point{2, 0}));
    const Grid lacam =
        parse_map("type octile\nheight 1\nwidth 7\nmap\n.GS@OTW", "g.map", MapReadOptions{"@T"});
    CHECK(lacam.num_free() == 5);
    const Grid cbsh = parse_map("type octile\nheight 1\nwidth 7\nmap\n.GS@OTW", "g.map",
                                MapReadOptions{"GS@OTW"});
    CHECK(cbsh.num_free() == 1);
}

TEST_CASE("map: a T among @ cells is an obstacle (random-32-32-20 has one)") {
    const Grid g = parse_map("type octile\nheight 1\nwidth 4\nmap\n@T..", "r.map");
    CHECK_FALSE(g.is_free(Point{1, 0}));
    CHECK(g.num_free() == 2);
}

TEST_CASE("map: a header without a type line is accepted (mapf-IR's lak503d)") {
    CHECK(parse_map("height 1\nwidth 2\nmap\n..", "n.map").num_free() == 2);
}

TEST_CASE("scen: version 1 and 1.0, tabs, the first k rows, column 9 ignored") {
    const Grid g = parse_map("type octile\nheight 2\nwidth 3\nmap\n...\n...", "g.map");
    const std::string text =
        "version 1.0\n0\tg.map\t3\t2\t0\t0\t2\t1\t3.0\n1\tg.map\t3\t2\t2\t0\t0\t1\t0\n"
        "garbage that is never read because k = 2\n";
    const auto rows = parse_scen(text, "g.scen", g, 2);
    REQUIRE(rows.size() == 2);
    CHECK(rows[0].start == Point{0, 0});
    CHECK(rows[0].goal == Point{2, 1});
    CHECK(rows[1].start == Point{2, 0});
    CHECK(rows[1].line == 3);
    CHECK(parse_scen("version 1\r\n0\tg.map\t3\t2\t0\t0\t2\t1\t0\r\n", "g.scen", g, 1).size() == 1);
    // Space-separated rows are accepted too.
    CHECK(parse_scen("version 1\n0 g.map 3 2 0 0 2 1 2.5\n", "g.scen", g, 1).size() == 1);
}

TEST_CASE("scen: a start on an obstacle is rejected with its line number") {
    const Grid g = parse_map("type octile\nheight 2\nwidth 3\nmap\n...\n.@.", "g.map");
    try {
        parse_scen("version 1\n0\tg.map\t3\t2\t0\t0\t2\t1\t0\n0\tg.map\t3\t2\t1\t1\t2\t0\t0\n",
                   "g.scen", g, 2);
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(e.line() == 3);
        CHECK(std::string(e.what()) == "g.scen:3: start (1,1) is on an obstacle");
    }
}

TEST_CASE("writers: map and scen round-trip through the readers") {
    Instance inst;
    inst.grid = parse_map("type octile\nheight 3\nwidth 4\nmap\n..@.\n....\n@...", "w.map");
    inst.starts = {inst.grid.cell(0, 0), inst.grid.cell(3, 2)};
    inst.goals = {inst.grid.cell(3, 0), inst.grid.cell(1, 1)};
    std::ostringstream map_text, scen_text;
    write_map(map_text, inst.grid);
    write_scen(scen_text, inst, "w.map");
    const Grid g = parse_map(map_text.str(), "w.map");
    CHECK(g == inst.grid);
    const auto rows = parse_scen(scen_text.str(), "w.scen", g, 2);
    CHECK(g.cell(rows[0].start) == inst.starts[0]);
    CHECK(g.cell(rows[1].goal) == inst.goals[1]);
    CHECK(rows[0].optimal_length == DistanceTable(inst).start_distance(0));
}
