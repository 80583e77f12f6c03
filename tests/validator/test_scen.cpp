// The MovingAI .scen reader: versions, k, separators, and a table of malformed inputs
// with their exact messages.
#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace mapfv;

namespace {
const Grid& grid() {
    static const Grid g = Grid::from_rows({"....", ".@..", "...."});
    return g;
}
std::string row(const std::string& fields) { return fields + "\n"; }
}  // namespace

TEST_CASE("a scenario: the first k rows are the agents", "[scen]") {
    const std::string text =
        "version 1\n"
        "0\tm.map\t4\t3\t0\t0\t3\t2\t5.00000000\n"
        "1\tm.map\t4\t3\t3\t0\t0\t2\t3.41421356\n"
        "2\tm.map\t4\t3\t9\t9\t0\t0\tbroken row after k\n";
    const Instance in = parse_scen(text, "s.scen", grid(), 2);
    CHECK(in.starts == std::vector<Cell>{{0, 0}, {3, 0}});
    CHECK(in.goals == std::vector<Cell>{{3, 2}, {0, 2}});
    CHECK(in.num_agents() == 2);
    CHECK(parse_scen(text, "s.scen", grid(), 1).num_agents() == 1);
}

TEST_CASE("scenario variants: version 1.0, spaces, CRLF, all rows", "[scen]") {
    const std::string a = "version 1.0\r\n0 m.map 4 3 0 0 3 2 0\r\n1 m.map 4 3 3 0 0 2 0\r\n";
    const Instance in = parse_scen(a, "s.scen", grid());
    CHECK(in.num_agents() == 2);
    CHECK(in.goals[1] == Cell{0, 2});
    // Column 1 may be an agent index (scen-cbs2018), column 9 may be 0.
    const std::string b = "version 1\n7\tlak503d.map\t4\t3\t2\t2\t0\t0\t0";
    CHECK(parse_scen(b, "s.scen", grid()).starts == std::vector<Cell>{{2, 2}});
}

TEST_CASE("malformed scenarios are rejected with file:line and a clear message", "[scen][errors]") {
    const std::string v = "version 1\n";
    const std::string ok0 = row("0\tm.map\t4\t3\t0\t0\t3\t2\t5");
    struct Row {
        std::string text;
        std::optional<std::size_t> k;
        std::string message;
    };
    const std::vector<Row> table = {
        {"", std::nullopt, "s.scen: the scenario file is empty"},
        {"version 2\n", std::nullopt,
         "s.scen:1: expected 'version 1' or 'version 1.0', found 'version 2'"},
        {"0\tm.map\t4\t3\t0\t0\t3\t2\t5\n", std::nullopt,
         "s.scen:1: expected 'version 1' or 'version 1.0', found '0\tm.map\t4\t3\t0\t0\t3\t2\t5'"},
        {v + row("0\tm.map\t4\t3\t0\t0\t3\t2"), std::nullopt,
         "s.scen:2: expected 9 fields (bucket, map, width, height, start x, start y, goal x, goal "
         "y, optimal length), found 8"},
        {v + row("0\tm.map\t4\t3\ta\t0\t3\t2\t5"), std::nullopt,
         "s.scen:2: start x 'a' is not an integer"},
        {v + row("0\tm.map\t4\t3\t0\t0\t3\t2.5\t5"), std::nullopt,
         "s.scen:2: goal y '2.5' is not an integer"},
        {v + row("x\tm.map\t4\t3\t0\t0\t3\t2\t5"), std::nullopt,
         "s.scen:2: bucket 'x' is not an integer"},
        {v + row("0\tm.map\t4\t3\t0\t0\t3\t2\tabc"), std::nullopt,
         "s.scen:2: optimal length 'abc' is not a number"},
        {v + row("0\tm.map\t5\t3\t0\t0\t3\t2\t5"), std::nullopt,
         "s.scen:2: the row gives the map size 5x3 but the map is 4x3"},
        {v + row("0\tm.map\t4\t3\t4\t0\t3\t2\t5"), std::nullopt,
         "s.scen:2: start (4,0) of agent 0 is outside the 4x3 map"},
        {v + row("0\tm.map\t4\t3\t0\t-1\t3\t2\t5"), std::nullopt,
         "s.scen:2: start (0,-1) of agent 0 is outside the 4x3 map"},
        {v + ok0 + row("1\tm.map\t4\t3\t2\t2\t1\t1\t5"), std::nullopt,
         "s.scen:3: goal (1,1) of agent 1 is on a blocked cell '@'"},
        {v + ok0 + row("1\tm.map\t4\t3\t0\t0\t1\t0\t5"), std::nullopt,
         "s.scen:3: agent 1 has the same start (0,0) as agent 0 (line 2)"},
        {v + ok0 + row("1\tm.map\t4\t3\t1\t0\t3\t2\t5"), std::nullopt,
         "s.scen:3: agent 1 has the same goal (3,2) as agent 0 (line 2)"},
        {v + ok0 + row("1\tm.map\t4\t3\t1\t0\t0\t2\t5"), 3,
         "s.scen: has 2 agents (rows), fewer than k=3"},
        {v + ok0, 0, "s.scen: the number of agents k must be at least 1"},
        {v, std::nullopt, "s.scen: the scenario has no agents"},
    };
    for (const Row& r : table) {
        INFO(r.text);
        CHECK(vtest::input_error([&] { parse_scen(r.text, "s.scen", grid(), r.k); }) == r.message);
    }
    // Rows after the first k are not read, so a duplicate there does not matter.
    CHECK(parse_scen(v + ok0 + row("1\tm.map\t4\t3\t0\t0\t3\t2\t5"), "s.scen", grid(), 1)
              .num_agents() == 1);
}

TEST_CASE("write_scen round-trips and gives 4-connected distances", "[scen]") {
    Instance in;
    in.grid = grid();
    in.starts = {{0, 0}, {3, 0}};
    in.goals = {{3, 2}, {0, 1}};
    const std::string text = write_scen(in, "m.map");
    CHECK(text == "version 1\n0\tm.map\t4\t3\t0\t0\t3\t2\t5\n0\tm.map\t4\t3\t3\t0\t0\t1\t4\n");
    const Instance back = parse_scen(text, "s.scen", grid());
    CHECK(back.starts == in.starts);
    CHECK(back.goals == in.goals);
}

TEST_CASE("instances built in code are checked by require_well_formed", "[scen]") {
    Instance in;
    in.grid = grid();
    in.starts = {{0, 0}, {0, 0}};
    in.goals = {{3, 2}, {0, 2}};
    CHECK(vtest::input_error([&] { require_well_formed(in); }) ==
          "<instance>: agents 0 and 1 have the same start (0,0)");
    in.starts[1] = {1, 1};
    CHECK(vtest::input_error([&] { require_well_formed(in); }) ==
          "<instance>: start (1,1) of agent 1 is on a blocked cell '@'");
    in.starts[1] = {2, 1};
    CHECK(vtest::input_error([&] { require_well_formed(in); }) == "no error");
}
