// A table of malformed .map and .scen inputs, each with its exact error message
// (in the manner of nlohmann/json's parse-error tests).
#include <catch2/catch.hpp>

#include "io/input_error.hpp"
#include "io/movingai.hpp"

using namespace hocbs;

namespace {

struct BadInput {
    const char* text;
    const char* message;  // the exact what()
};

std::string error_of_map(const std::string& text) {
    try {
        parse_map(text, "bad.map");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

const Grid& small_grid() {
    static const Grid g = parse_map("type octile\nheight 2\nwidth 3\nmap\n...\n.@.", "g.map");
    return g;
}

std::string error_of_scen(const std::string& text, int k) {
    try {
        parse_scen(text, "bad.scen", small_grid(), k);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace

TEST_CASE("malformed maps are rejected with file:line and an exact message") {
    const BadInput cases[] = {
        {"", "bad.map:1: empty file: expected a MovingAI map header ('type octile')"},
        {"\n\n  \n", "bad.map:1: empty file: expected a MovingAI map header ('type octile')"},
        {"type octile\nheigth 2\nwidth 2\nmap\n..\n..",
         "bad.map:2: unknown header line 'heigth 2' (expected 'type', 'height', 'width' or "
         "'map')"},
        {"type octile\nheight\nwidth 2\nmap\n..\n..",
         "bad.map:2: header line 'height' should be 'height <value>'"},
        {"type octile\nheight two\nwidth 2\nmap\n..\n..",
         "bad.map:2: height must be a positive integer, got 'two'"},
        {"type octile\nheight 0\nwidth 2\nmap\n",
         "bad.map:2: height must be a positive integer, got '0'"},
        {"type octile\nheight 2\nwidth -3\nmap\n",
         "bad.map:3: width must be a positive integer, got '-3'"},
        {"type octile\nheight 99999999\nwidth 2\nmap\n",
         "bad.map:2: height 99999999 is larger than the limit 65536"},
        {"type octile\nheight 30000\nwidth 30000\nmap\n",
         "bad.map:4: a 30000x30000 map is larger than the limit of 67108864 cells"},
        {"type octile\nheight 2\nheight 2\nwidth 2\nmap\n..\n..",
         "bad.map:3: duplicate 'height' header line"},
        {"type octile\ntype octile\nheight 1\nwidth 1\nmap\n.",
         "bad.map:2: duplicate 'type' header line"},
        {"type octile\nwidth 2\nmap\n..\n..", "bad.map:3: the header has no 'height' line"},
        {"type octile\nheight 2\nmap\n..\n..", "bad.map:3: the header has no 'width' line"},
        {"type octile\nheight 2\nwidth 2\n..\n..",
         "bad.map:4: unknown header line '..' (expected 'type', 'height', 'width' or 'map')"},
        {"type octile\nheight 2\nwidth 2\n",
         "bad.map:3: the file ends before the 'map' line that starts the grid"},
        {"type octile\nheight 2\nwidth 3\nmap\n...\n..",
         "bad.map:6: grid row 1 has 2 characters, expected 3 (the width)"},
        {"type octile\nheight 2\nwidth 3\nmap\n....\n...",
         "bad.map:5: grid row 0 has 4 characters, expected 3 (the width)"},
        {"type octile\nheight 3\nwidth 2\nmap\n..\n..",
         "bad.map:6: the grid has 2 rows, expected 3 (the height)"},
        {"type octile\nheight 2\nwidth 2\nmap\n.x\n..",
         "bad.map:5: unknown map character 'x' at x=1"},
        {"type octile\nheight 1\nwidth 2\nmap\n\t.",
         "bad.map:5: unknown map character byte 0x09 at x=0"},
        // Trailing blanks are not content (docs/input.md): the row is one character short.
        {"type octile\nheight 1\nwidth 2\nmap\n.\t",
         "bad.map:5: grid row 0 has 1 characters, expected 2 (the width)"},
        {"type octile\nheight 1\nwidth 2\nmap\n..\n..\n",
         "bad.map:6: unexpected content after the 1 grid rows (is the height right?)"},
    };
    for (const BadInput& c : cases) {
        INFO("input: " << c.text);
        CHECK(error_of_map(c.text) == c.message);
    }
}

TEST_CASE("malformed scenarios are rejected with file:line and an exact message") {
    struct ScenCase {
        const char* text;
        int k;
        const char* message;
    };
    const ScenCase cases[] = {
        {"", 1, "bad.scen:1: empty file: expected 'version 1'"},
        {"0\tg.map\t3\t2\t0\t0\t2\t1\t0\n", 1,
         "bad.scen:1: expected 'version 1' as the first line, got "
         "'0\\tg.map\\t3\\t2\\t0\\t0\\t2\\t1\\t0'"},
        {"version 2\n", 1,
         "bad.scen:1: unsupported scenario version 'version 2' (expected 'version 1')"},
        {"version 1\n0\tg.map\t3\t2\t0\t0\t2\n", 1,
         "bad.scen:2: expected 9 tab-separated fields, found 7"},
        {"version 1\n0\tg.map\t3\t2\tx\t0\t2\t0\t0\n", 1,
         "bad.scen:2: field 5 (start x) is not an integer: 'x'"},
        {"version 1\n0\tg.map\t3\t2\t0\t0\t2\t0.5\t0\n", 1,
         "bad.scen:2: field 8 (goal y) is not an integer: '0.5'"},
        {"version 1\n0\tg.map\t3\t2\t0\t0\t2\t0\tfast\n", 1,
         "bad.scen:2: field 9 (optimal length) is not a number: 'fast'"},
        {"version 1\n0\tg.map\t4\t2\t0\t0\t2\t0\t0\n", 1,
         "bad.scen:2: the scenario is for a 4x2 map but the map is 3x2"},
        {"version 1\n0\tg.map\t3\t2\t3\t0\t2\t0\t0\n", 1,
         "bad.scen:2: start (3,0) is outside the 3x2 map"},
        {"version 1\n0\tg.map\t3\t2\t0\t0\t0\t-1\t0\n", 1,
         "bad.scen:2: goal (0,-1) is outside the 3x2 map"},
        {"version 1\n0\tg.map\t3\t2\t0\t0\t1\t1\t0\n", 1,
         "bad.scen:2: goal (1,1) is on an obstacle"},
        {"version 1\n0\tg.map\t3\t2\t0\t0\t2\t0\t0\n0\tg.map\t3\t2\t0\t0\t2\t1\t0\n", 2,
         "bad.scen:3: start (0,0) is also the start of agent 0 (line 2)"},
        {"version 1\n0\tg.map\t3\t2\t0\t0\t2\t0\t0\n\n0\tg.map\t3\t2\t1\t0\t2\t0\t0\n", 2,
         "bad.scen:4: goal (2,0) is also the goal of agent 0 (line 2)"},
        {"version 1\n0\tg.map\t3\t2\t0\t0\t2\t0\t0\n", 3,
         "bad.scen: 3 agents requested but the file has only 1"},
        {"version 1\n", 0, "bad.scen: the number of agents must be at least 1"},
        {"version 1\n0\tg.map\t3\t2\t0\t0\t99999999999\t0\t0\n", 1,
         "bad.scen:2: field 7 (goal x) is not an integer: '99999999999'"},
    };
    for (const ScenCase& c : cases) {
        INFO("input: " << c.text);
        CHECK(error_of_scen(c.text, c.k) == c.message);
    }
}

TEST_CASE("a missing file is an InputError naming the file") {
    try {
        read_map("/nonexistent/missing.map");
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()) ==
              "/nonexistent/missing.map: cannot open file: No such file or directory");
        CHECK(e.line() == 0);
    }
}

TEST_CASE("an unknown character in the blocked set is rejected") {
    try {
        parse_map("type octile\nheight 1\nwidth 1\nmap\n.", "x.map", MapReadOptions{"@#"});
        FAIL("no error");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()) ==
              "x.map: the blocked set may only contain map characters .GS@OTW, got '#'");
    }
}
