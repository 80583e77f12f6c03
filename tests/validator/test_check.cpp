// The checker: hand-made valid and invalid plans for every violation kind, written by
// hand in each of the four formats, with the exact message; options and the report.
#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace mapfv;
using vtest::first;

namespace {

// 3x3 with a blocked centre; agent 0 goes (0,0) -> (2,0), agent 1 (2,2) -> (0,2).
Instance ring() {
    return vtest::instance({"...", ".@.", "..."}, {{0, 0}, {2, 2}}, {{2, 0}, {0, 2}});
}

struct Case {
    std::string name;
    Instance instance;
    CheckOptions options;
    // The same plan by hand in each format; "" where the format cannot express it
    // (MAPF Tracker strings always start at the start and only make unit moves).
    std::string json, lacam, cbsh, tracker;
    std::string expected;   // the first violation, or "valid"
    std::int64_t soc = -1;  // for valid plans
};

CheckOptions claimed_soc(std::int64_t soc) {
    CheckOptions o;
    o.claimed_soc = soc;
    return o;
}
CheckOptions forbid(bool following, bool rotations) {
    CheckOptions o;
    o.allow_following = !following;
    o.allow_rotations = !rotations;
    return o;
}

const std::vector<Case>& cases() {
    static const std::vector<Case> table = {
        {"valid",
         ring(),
         {},
         R"({"status":"optimal","soc":4,"makespan":2,"paths":[[[0,0],[1,0],[2,0]],[[2,2],[1,2],[0,2]]]})",
         "agents=2\nmap_file=ring.map\nsolver=hand\nsolved=1\nsoc=4\nmakespan=2\ncomp_time=1\n"
         "starts=(0,0),(2,2),\ngoals=(2,0),(0,2),\nsolution=\n0:(0,0),(2,2),\n1:(1,0),(1,2),\n"
         "2:(2,0),(0,2),\n",
         "Agent 0: (0,0)->(0,1)->(0,2)->\nAgent 1: (2,2)->(2,1)->(2,0)->\n",
         "2r\nll\n",
         "valid",
         4},
        {"count",
         ring(),
         {},
         R"({"status":"optimal","soc":2,"makespan":2,"paths":[[[0,0],[1,0],[2,0]]]})",
         "agents=1\nsolved=1\nsolution=\n0:(0,0),\n1:(1,0),\n2:(2,0),\n",
         "Agent 0: (0,0)->(0,1)->(0,2)->\n",
         "rr\n",
         "count: the plan has 1 path but the scenario has 2 agents"},
        {"start",
         ring(),
         {},
         R"({"status":"optimal","paths":[[[1,0],[2,0]],[[2,2],[1,2],[0,2]]]})",
         "solution=\n0:(1,0),(2,2),\n1:(2,0),(1,2),\n2:(2,0),(0,2),\n",
         "Agent 0: (0,1)->(0,2)->\nAgent 1: (2,2)->(2,1)->(2,0)->\n",
         "",
         "start: agent 0 starts at (1,0) but its start is (0,0)"},
        {"goal",
         ring(),
         {},
         R"({"paths":[[[0,0],[1,0]],[[2,2],[1,2],[0,2]]]})",
         "0:(0,0),(2,2),\n1:(1,0),(1,2),\n2:(1,0),(0,2),\n",
         "Agent 0: (0,0)->(0,1)->\nAgent 1: (2,2)->(2,1)->(2,0)->\n",
         "r\nll\n",
         "goal: agent 0 ends at (1,0) but its goal is (2,0)"},
        {"bounds",
         ring(),
         {},
         R"({"paths":[[[0,0],[0,-1],[0,0],[1,0],[2,0]],[[2,2],[1,2],[0,2]]]})",
         "0:(0,0),(2,2),\n1:(0,-1),(1,2),\n2:(0,0),(0,2),\n3:(1,0),(0,2),\n4:(2,0),(0,2),\n",
         "Agent 0: (0,0)->(-1,0)->(0,0)->(0,1)->(0,2)->\nAgent 1: (2,2)->(2,1)->(2,0)->\n",
         "udrr\n2l\n",
         "bounds: agent 0 at (0,-1) at t=1 is outside the 3x3 map"},
        {"obstacle",
         ring(),
         {},
         R"({"paths":[[[0,0],[0,1],[1,1],[1,0],[2,0]],[[2,2],[1,2],[0,2]]]})",
         "0:(0,0),(2,2),\n1:(0,1),(1,2),\n2:(1,1),(0,2),\n3:(1,0),(0,2),\n4:(2,0),(0,2),\n",
         "Agent 0: (0,0)->(1,0)->(1,1)->(0,1)->(0,2)->\nAgent 1: (2,2)->(2,1)->(2,0)->\n",
         "drur\nll\n",
         "obstacle: agent 0 at (1,1) at t=2 is on a blocked cell '@'"},
        {"jump",
         ring(),
         {},
         R"({"paths":[[[0,0],[2,0]],[[2,2],[1,2],[0,2]]]})",
         "0:(0,0),(2,2),\n1:(2,0),(1,2),\n2:(2,0),(0,2),\n",
         "Agent 0: (0,0)->(0,2)->\nAgent 1: (2,2)->(2,1)->(2,0)->\n",
         "",
         "jump: agent 0 moves from (0,0) to (2,0) from t=0 to t=1 (not a wait or a move to a "
         "4-neighbour)"},
        {"vertex",
         ring(),
         {},
         R"({"paths":[[[0,0],[1,0],[2,0]],[[2,2],[2,1],[2,0],[2,1],[2,2],[1,2],[0,2]]]})",
         "0:(0,0),(2,2),\n1:(1,0),(2,1),\n2:(2,0),(2,0),\n3:(2,0),(2,1),\n4:(2,0),(2,2),\n"
         "5:(2,0),(1,2),\n6:(2,0),(0,2),\n",
         "Agent 0: (0,0)->(0,1)->(0,2)->\n"
         "Agent 1: (2,2)->(1,2)->(0,2)->(1,2)->(2,2)->(2,1)->(2,0)->\n",
         "2r\nuuddll\n",
         "vertex conflict: agents 0 and 1 both at (2,0) at t=2 (agent 0 has finished and waits "
         "at its goal since t=2)"},
        // A passer-by hits agent 0, which has finished and waits at its goal.
        {"vertex-passer-by",
         ring(),
         {},
         R"({"paths":[[[0,0],[1,0],[2,0]],[[2,2],[2,2],[2,1],[2,0],[2,1],[2,2],[1,2],[0,2]]]})",
         "0:(0,0),(2,2),\n1:(1,0),(2,2),\n2:(2,0),(2,1),\n3:(2,0),(2,0),\n4:(2,0),(2,1),\n"
         "5:(2,0),(2,2),\n6:(2,0),(1,2),\n7:(2,0),(0,2),\n",
         "Agent 0: (0,0)->(0,1)->(0,2)->\n"
         "Agent 1: (2,2)->(2,2)->(1,2)->(0,2)->(1,2)->(2,2)->(2,1)->(2,0)->\n",
         "rr\nw2u2d2l\n",
         "vertex conflict: agents 0 and 1 both at (2,0) at t=3 (agent 0 has finished and waits "
         "at its goal since t=2)"},
        {"edge",
         ring(),
         {},
         R"({"paths":[[[0,0],[0,0],[1,0],[2,0]],[[2,2],[2,1],[2,0],[1,0],[0,0],[0,1],[0,2]]]})",
         "0:(0,0),(2,2),\n1:(0,0),(2,1),\n2:(1,0),(2,0),\n3:(2,0),(1,0),\n4:(2,0),(0,0),\n"
         "5:(2,0),(0,1),\n6:(2,0),(0,2),\n",
         "Agent 0: (0,0)->(0,0)->(0,1)->(0,2)->\n"
         "Agent 1: (2,2)->(1,2)->(0,2)->(0,1)->(0,0)->(1,0)->(2,0)->\n",
         "w2r\n2u2l2d\n",
         "edge conflict: agents 0 and 1 swap cells (1,0) and (2,0) from t=2 to t=3"},
        {"cost-file",
         ring(),
         {},
         R"({"status":"optimal","soc":5,"makespan":2,"paths":[[[0,0],[1,0],[2,0]],[[2,2],[1,2],[0,2]]]})",
         "agents=2\nsoc=5\nmakespan=2\nsolution=\n0:(0,0),(2,2),\n1:(1,0),(1,2),\n2:(2,0),(0,2),\n",
         "",
         "",
         "cost: the plan file says soc 5 but the plan's soc is 4"},
        {"cost-claimed", ring(), claimed_soc(5),
         R"({"status":"optimal","soc":4,"makespan":2,"paths":[[[0,0],[1,0],[2,0]],[[2,2],[1,2],[0,2]]]})",
         "agents=2\nsoc=4\nmakespan=2\nsolution=\n0:(0,0),(2,2),\n1:(1,0),(1,2),\n2:(2,0),(0,2),\n",
         "Agent 0: (0,0)->(0,1)->(0,2)->\nAgent 1: (2,2)->(2,1)->(2,0)->\n", "2r\n2l\n",
         "cost: claimed soc 5 but the plan's soc is 4"},
        // Trailing waits are free, start == goal costs 0, paths of different lengths.
        {"valid-waits",
         vtest::instance({"...", ".@.", "..."}, {{0, 0}, {2, 2}, {0, 1}}, {{2, 0}, {0, 2}, {0, 1}}),
         {},
         R"({"paths":[[[0,0],[1,0],[2,0],[2,0],[2,0]],[[2,2],[1,2],[0,2]],[[0,1]]]})",
         "0:(0,0),(2,2),(0,1),\n1:(1,0),(1,2),(0,1),\n2:(2,0),(0,2),(0,1),\n3:(2,0),(0,2),(0,1),\n"
         "4:(2,0),(0,2),(0,1),\n",
         "Agent 0: (0,0)->(0,1)->(0,2)->(0,2)->(0,2)->\nAgent 1: (2,2)->(2,1)->(2,0)->\n"
         "Agent 2: (1,0)->\n",
         "rr2w\nll\n\n",
         "valid",
         4},
        // Agent 0 sits on its goal, steps aside into the pocket and comes back: its cost is
        // its last arrival (2). Both steps are following (allowed by default).
        {"valid-leave-goal",
         vtest::instance({"....", "@.@@"}, {{1, 0}, {0, 0}}, {{1, 0}, {3, 0}}),
         {},
         R"({"paths":[[[1,0],[1,1],[1,0]],[[0,0],[1,0],[2,0],[3,0]]]})",
         "0:(1,0),(0,0),\n1:(1,1),(1,0),\n2:(1,0),(2,0),\n3:(1,0),(3,0),\n",
         "Agent 0: (0,1)->(1,1)->(0,1)->\nAgent 1: (0,0)->(0,1)->(0,2)->(0,3)->\n",
         "du\n3r\n",
         "valid",
         5},
        {"following-allowed",
         vtest::instance({"...."}, {{1, 0}, {0, 0}}, {{3, 0}, {2, 0}}),
         {},
         R"({"paths":[[[1,0],[2,0],[3,0]],[[0,0],[1,0],[2,0]]]})",
         "0:(1,0),(0,0),\n1:(2,0),(1,0),\n2:(3,0),(2,0),\n",
         "Agent 0: (0,1)->(0,2)->(0,3)->\nAgent 1: (0,0)->(0,1)->(0,2)->\n",
         "rr\n2r\n",
         "valid",
         4},
        {"following", vtest::instance({"...."}, {{1, 0}, {0, 0}}, {{3, 0}, {2, 0}}),
         forbid(true, false), R"({"paths":[[[1,0],[2,0],[3,0]],[[0,0],[1,0],[2,0]]]})",
         "0:(1,0),(0,0),\n1:(2,0),(1,0),\n2:(3,0),(2,0),\n",
         "Agent 0: (0,1)->(0,2)->(0,3)->\nAgent 1: (0,0)->(0,1)->(0,2)->\n", "rr\n2r\n",
         "following: agent 1 moves into (1,0) as agent 0 leaves it, from t=0 to t=1"},
        // Four agents rotate around a 2x2 block in one step.
        {"rotation-allowed",
         vtest::instance({"..", ".."}, {{0, 0}, {1, 0}, {1, 1}, {0, 1}},
                         {{1, 0}, {1, 1}, {0, 1}, {0, 0}}),
         {},
         R"({"paths":[[[0,0],[1,0]],[[1,0],[1,1]],[[1,1],[0,1]],[[0,1],[0,0]]]})",
         "0:(0,0),(1,0),(1,1),(0,1),\n1:(1,0),(1,1),(0,1),(0,0),\n",
         "Agent 0: (0,0)->(0,1)->\nAgent 1: (0,1)->(1,1)->\nAgent 2: (1,1)->(1,0)->\n"
         "Agent 3: (1,0)->(0,0)->\n",
         "r\nd\nl\nu\n",
         "valid",
         4},
        {"rotation",
         vtest::instance({"..", ".."}, {{0, 0}, {1, 0}, {1, 1}, {0, 1}},
                         {{1, 0}, {1, 1}, {0, 1}, {0, 0}}),
         forbid(false, true),
         R"({"paths":[[[0,0],[1,0]],[[1,0],[1,1]],[[1,1],[0,1]],[[0,1],[0,0]]]})",
         "0:(0,0),(1,0),(1,1),(0,1),\n1:(1,0),(1,1),(0,1),(0,0),\n",
         "Agent 0: (0,0)->(0,1)->\nAgent 1: (0,1)->(1,1)->\nAgent 2: (1,1)->(1,0)->\n"
         "Agent 3: (1,0)->(0,0)->\n",
         "r\nd\nl\nu\n",
         "rotation: agents 0, 1, 2 and 3 move along the cycle (0,0) -> (1,0) -> (1,1) -> (0,1) -> "
         "(0,0) from t=0 to t=1"},
    };
    return table;
}

void check_case(const Case& c, PlanFormat format, const std::string& text) {
    if (text.empty()) return;
    INFO("case " << c.name << ", format " << to_string(format) << ":\n" << text);
    ReadOptions ro;
    ro.starts = c.instance.starts;
    // Detection from the content must find the format the text was written in.
    CHECK(detect_plan_format(text, "plan") == format);
    const Plan plan = parse_plan(text, "plan", ro);
    CHECK(plan.format == format);
    CHECK(first(c.instance, plan, c.options) == c.expected);
    if (c.soc >= 0) CHECK(check_plan(c.instance, plan, c.options).soc == c.soc);
}

}  // namespace

TEST_CASE("every violation kind, in every plan format, with its exact message", "[check]") {
    for (const Case& c : cases()) {
        SECTION(c.name) {
            check_case(c, PlanFormat::json, c.json);
            check_case(c, PlanFormat::lacam, c.lacam);
            check_case(c, PlanFormat::cbsh, c.cbsh);
            check_case(c, PlanFormat::tracker, c.tracker);
        }
    }
}

TEST_CASE("forbidding following reports a rotation as a rotation", "[check]") {
    const Case& rot = cases().back();
    const Plan plan = parse_plan(rot.json, "plan");
    CHECK(first(rot.instance, plan, forbid(true, false)) == rot.expected);
    CHECK(vtest::all(rot.instance, plan, forbid(true, true)) ==
          std::vector<std::string>{rot.expected});
}

TEST_CASE("a following chain is not a rotation", "[check]") {
    // Three agents in a row all move right: two followings, no cycle.
    const Instance in =
        vtest::instance({"....."}, {{2, 0}, {1, 0}, {0, 0}}, {{3, 0}, {2, 0}, {1, 0}});
    const Plan plan = vtest::plan_of({{{2, 0}, {3, 0}}, {{1, 0}, {2, 0}}, {{0, 0}, {1, 0}}});
    CHECK(first(in, plan, forbid(false, true)) == "valid");
    CHECK(vtest::all(in, plan, forbid(true, false)) ==
          std::vector<std::string>{
              "following: agent 1 moves into (2,0) as agent 0 leaves it, from t=0 to t=1",
              "following: agent 2 moves into (1,0) as agent 1 leaves it, from t=0 to t=1"});
}

TEST_CASE("a 3-cycle next to a chain: one rotation, one following", "[check]") {
    // Six agents rotate around a 3x2 block (cycles on a grid have even length); a
    // seventh moves into a free cell.
    const Instance in = vtest::instance({"...", "...", "..."},
                                        {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}, {0, 2}},
                                        {{1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}, {0, 0}, {1, 2}});
    const Plan plan = vtest::plan_of({{{0, 0}, {1, 0}},
                                      {{1, 0}, {2, 0}},
                                      {{2, 0}, {2, 1}},
                                      {{2, 1}, {1, 1}},
                                      {{1, 1}, {0, 1}},
                                      {{0, 1}, {0, 0}},
                                      {{0, 2}, {1, 2}}});
    CHECK(first(in, plan) == "valid");
    CHECK(vtest::all(in, plan, forbid(false, true)) ==
          std::vector<std::string>{
              "rotation: agents 0, 1, 2, 3, 4 and 5 move along the cycle (0,0) -> (1,0) -> (2,0) "
              "-> (2,1) -> (1,1) -> (0,1) -> (0,0) from t=0 to t=1"});
    // Agent 6 moves into a free cell: not following.
    CHECK(vtest::all(in, plan, forbid(true, true)).size() == 1);
}

TEST_CASE("all violations, in the documented order", "[check]") {
    const Instance in = ring();
    // Agent 0 jumps into the obstacle at t=1 and ends off its goal; agent 1 starts wrong.
    const Plan plan = vtest::plan_of({{{0, 0}, {1, 1}, {1, 0}}, {{2, 1}, {2, 2}, {1, 2}, {0, 2}}});
    CHECK(vtest::all(in, plan) ==
          std::vector<std::string>{
              "start: agent 1 starts at (2,1) but its start is (2,2)",
              "goal: agent 0 ends at (1,0) but its goal is (2,0)",
              "obstacle: agent 0 at (1,1) at t=1 is on a blocked cell '@'",
              "jump: agent 0 moves from (0,0) to (1,1) from t=0 to t=1 (not a wait or a move to "
              "a 4-neighbour)"});
    const Report first_only = check_plan(in, plan);
    CHECK(first_only.violations.size() == 1);
    CHECK(first_only.truncated);
    CHECK_FALSE(first_only.soc.has_value());
}

TEST_CASE("three agents in one cell and an empty path", "[check]") {
    const Instance in = vtest::instance({"...", "...", "..."}, {{0, 1}, {1, 0}, {2, 1}, {2, 2}},
                                        {{0, 0}, {1, 2}, {2, 0}, {0, 2}});
    const Plan plan = vtest::plan_of({{{0, 1}, {1, 1}, {0, 1}, {0, 0}},
                                      {{1, 0}, {1, 1}, {1, 2}},
                                      {{2, 1}, {1, 1}, {2, 1}, {2, 0}},
                                      {}});
    CHECK(vtest::all(in, plan) ==
          std::vector<std::string>{"start: agent 3 has an empty path",
                                   "vertex conflict: agents 0 and 1 both at (1,1) at t=1",
                                   "vertex conflict: agents 0 and 2 both at (1,1) at t=1"});
}

TEST_CASE("an agent that finished early still blocks its cell", "[check]") {
    // Agent 0 (start == goal, path of length 1) is hit at t=5 by agent 1.
    const Instance in = vtest::instance({"......"}, {{3, 0}, {0, 0}}, {{3, 0}, {5, 0}});
    const Plan plan = vtest::plan_of(
        {{{3, 0}}, {{0, 0}, {0, 0}, {0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}}});
    CHECK(first(in, plan) ==
          "vertex conflict: agents 0 and 1 both at (3,0) at t=5 (agent 0 has finished and waits "
          "at its goal since t=0)");
    // A swap is impossible with a parked agent; moving into it is a vertex conflict.
    const Instance in2 = vtest::instance({"..."}, {{1, 0}, {0, 0}}, {{2, 0}, {1, 0}});
    const Plan ok = vtest::plan_of({{{1, 0}, {2, 0}}, {{0, 0}, {0, 0}, {1, 0}}});
    CHECK(first(in2, ok) == "valid");
    CHECK(check_plan(in2, ok).soc == 3);
    CHECK(check_plan(in2, ok).makespan == 2);
}

TEST_CASE("SOC and makespan follow docs/formats.md", "[check]") {
    const Instance in = vtest::instance({"....", "@.@@"}, {{1, 0}, {0, 0}}, {{1, 0}, {3, 0}});
    // Agent 0 leaves its goal for the pocket twice (the second time pointlessly): its
    // cost is its last arrival, t=5.
    const Plan plan = vtest::plan_of({{{1, 0}, {1, 1}, {1, 0}, {1, 0}, {1, 1}, {1, 0}, {1, 0}},
                                      {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 0}}});
    const Report r = check_plan(in, plan);
    REQUIRE(r.valid());
    CHECK(r.costs == std::vector<std::int64_t>{5, 3});
    CHECK(r.soc == 8);
    CHECK(r.makespan == 5);
    CHECK(r.steps == 8);  // up to the final arrivals (t=5 and t=3), not the padded lengths
    CheckOptions o;
    o.claimed_makespan = 6;
    CHECK(first(in, plan, o) == "cost: claimed makespan 6 but the plan's makespan is 5");
}

TEST_CASE("the plan file's claims can be ignored", "[check]") {
    Plan plan = vtest::plan_of({{{0, 0}, {1, 0}, {2, 0}}, {{2, 2}, {1, 2}, {0, 2}}});
    plan.soc = 9;
    plan.makespan = 9;
    CHECK(vtest::all(ring(), plan) ==
          std::vector<std::string>{
              "cost: the plan file says soc 9 but the plan's soc is 4",
              "cost: the plan file says makespan 9 but the plan's makespan is 2"});
    CheckOptions o;
    o.check_plan_claims = false;
    CHECK(first(ring(), plan, o) == "valid");
}

TEST_CASE("a count mismatch mentions the status of an empty plan", "[check]") {
    const Plan plan =
        parse_plan(R"({"status":"timeout","soc":null,"makespan":null,"paths":[]})", "p");
    CHECK(first(ring(), plan) ==
          "count: the plan has 0 paths but the scenario has 2 agents (the plan's status is "
          "\"timeout\")");
    const Plan unsolved = parse_plan("agents=2\nsolved=0\nsoc=0\n", "p");
    CHECK(first(ring(), unsolved) ==
          "count: the plan has 0 paths but the scenario has 2 agents (the plan's status is "
          "\"unsolved\")");
}

TEST_CASE("MAPF Tracker: the other up/down convention is pointed out", "[check][tracker]") {
    // Agent 0 must go down (y+1) twice: written with the opposite convention as "uu".
    const Instance in = vtest::instance({"..", "..", ".."}, {{0, 0}, {1, 2}}, {{0, 2}, {1, 0}});
    ReadOptions ro;
    ro.starts = in.starts;
    const Plan plan = parse_plan("uu\ndd\n", "plan.txt", ro);
    const Report r = check_plan(in, plan);
    CHECK(r.violations.front().message == "goal: agent 0 ends at (0,-2) but its goal is (0,2)");
    REQUIRE(r.notes.size() == 1);
    CHECK(r.notes[0] ==
          "goals are missed, but under the other up/down convention ('u' is y+1, as in some "
          "Tracker code and exports) the plan is valid (soc 4): rerun with --flip-up-down");
    ro.flip_up_down = true;
    const Plan flipped = parse_plan("uu\ndd\n", "plan.txt", ro);
    CHECK(check_plan(in, flipped).valid());
    // And the reverse hint when --flip-up-down was wrong.
    const Plan wrong = parse_plan("dd\nuu\n", "plan.txt", ro);
    const Report rw = check_plan(in, wrong);
    REQUIRE(rw.notes.size() == 1);
    CHECK(rw.notes[0] ==
          "goals are missed, but under the documented up/down convention ('d' is y+1) the plan "
          "is valid (soc 4): rerun without --flip-up-down");
}

TEST_CASE("MAPF Tracker: the other convention reaches goals but collides", "[check][tracker]") {
    // Under the flip, agent 0 goes (0,0)->(0,1)->(0,2), agent 1 ... also passes (0,1) at t=1.
    const Instance in = vtest::instance({"..", "..", ".."}, {{0, 0}, {1, 1}}, {{0, 2}, {0, 1}});
    ReadOptions ro;
    ro.starts = in.starts;
    const Plan plan = parse_plan("uu\nl\n", "plan.txt", ro);
    const Report r = check_plan(in, plan);
    REQUIRE(r.notes.size() == 1);
    CHECK(r.notes[0] ==
          "every goal is reached under the other up/down convention ('u' is y+1, as in some "
          "Tracker code and exports) (rerun with --flip-up-down), but then the first violation "
          "is: vertex conflict: agents 0 and 1 both at (0,1) at t=1 (agent 1 has finished and "
          "waits at its goal since t=1)");
}

TEST_CASE("the JSON report", "[check][json]") {
    const Plan plan = parse_plan(cases()[7].json, "p");  // the vertex case
    const std::string json = report_to_json(check_plan(ring(), plan));
    CHECK(
        json ==
        R"J({"agents":2,"costs":[2,6],"makespan":6,"notes":[],"optimal_soc":null,"soc":8,)J"
        R"J("steps":8,"truncated":true,"valid":false,"verdict":"invalid","violations":[{"agents":[0,1],"cells":)J"
        R"J([[2,0]],"kind":"vertex","message":"vertex conflict: agents 0 and 1 both at (2,0) at )J"
        R"J(t=2 (agent 0 has finished and waits at its goal since t=2)","t":2}]})J");
}

TEST_CASE("agent-steps count the motion, not how a format writes it", "[check][steps]") {
    // Agent 0 waits once on the way, agent 1 reaches its goal, leaves it and comes back,
    // agent 2 never moves; the JSON text pads every path with waits at the end.
    const Instance in = vtest::instance({"....", ".@..", "...."}, {{0, 0}, {3, 2}, {0, 2}},
                                        {{3, 0}, {3, 1}, {0, 2}});
    Plan plan = vtest::plan_of(
        {{{0, 0}, {1, 0}, {1, 0}, {2, 0}, {3, 0}}, {{3, 2}, {3, 1}, {2, 1}, {3, 1}}, {{0, 2}}});
    for (Path& p : plan.paths) p.insert(p.end(), 4, p.back());
    WriteOptions w;
    w.starts = in.starts;
    w.goals = in.goals;
    ReadOptions r;
    r.starts = in.starts;
    for (PlanFormat f :
         {PlanFormat::json, PlanFormat::lacam, PlanFormat::cbsh, PlanFormat::tracker}) {
        INFO("format " << to_string(f));
        const std::string text = write_plan(plan, f, w);
        r.format = f;
        const Report report = check_plan(in, parse_plan(text, "p", r));
        REQUIRE(report.valid());
        CHECK(report.soc == 7);
        CHECK(report.steps == 7);  // 4 + 3 + 0: the SOC, as every agent ends at its goal
    }
    // A path that misses its goal counts up to its arrival at its own last cell.
    const Plan short_plan = vtest::plan_of({{{0, 0}, {1, 0}, {1, 0}, {1, 0}}, {{3, 2}}, {{0, 2}}});
    CHECK(check_plan(in, short_plan, CheckOptions{}).steps == 1);
}

TEST_CASE("a cbsh plan on a map with cells CBSH2-RTC blocks gets a note", "[check][cbsh]") {
    const std::vector<std::string> rows = {".S..", ".SG.", "...."};
    const std::vector<Cell> starts = {{0, 0}, {0, 2}}, goals = {{3, 0}, {3, 2}};
    const std::string cbsh =
        "Agent 0: (0,0)->(0,1)->(0,2)->(0,3)->\n"
        "Agent 1: (2,0)->(2,1)->(2,2)->(2,3)->\n";
    const Instance free_s = vtest::instance(rows, starts, goals);
    const Report r = check_plan(free_s, parse_plan(cbsh, "p"));
    CHECK(r.valid());
    REQUIRE(r.notes.size() == 1);
    CHECK(r.notes[0] ==
          "CBSH2-RTC and EECBS (the cbsh format) block every map character but '.', but 3 "
          "cells of this map are free under the blocked set @OTW (1 'G', 2 'S'): to judge the "
          "plan as they do, rerun with --blocked '@OTWGS'");
    // The same motion in another format: no note (its solver's convention is not CBSH2-RTC's).
    const Plan json = parse_plan(write_plan(parse_plan(cbsh, "p"), PlanFormat::json), "p");
    CHECK(check_plan(free_s, json).notes.empty());
    // Judged as CBSH2-RTC does: no note, and the S cell is an obstacle.
    MapOptions as_cbsh;
    as_cbsh.blocked = "@OTWGS";
    const Report strict =
        check_plan(vtest::instance(rows, starts, goals, as_cbsh), parse_plan(cbsh, "p"));
    CHECK(strict.notes.empty());
    REQUIRE_FALSE(strict.valid());
    CHECK(strict.violations[0].message ==
          "obstacle: agent 0 at (1,0) at t=1 is on a blocked cell 'S'");
    // A map with only '.' and blocked cells: nothing to say.
    CHECK(check_plan(ring(), parse_plan(cases()[0].cbsh, "p")).notes.empty());
}

TEST_CASE("check_plan_motion: what a plan shows without its instance", "[check][motion]") {
    auto motion_first = [](const std::string& json, CheckOptions o = {}) {
        const std::optional<Report> r = check_plan_motion(parse_plan(json, "p"), o);
        REQUIRE(r.has_value());
        return r->valid() ? std::string("valid") : r->violations.front().message;
    };
    CHECK(motion_first(cases()[0].json) == "valid");
    CHECK(motion_first(R"({"paths":[[[0,0],[2,0]],[[2,2],[1,2],[0,2]]]})") ==
          "jump: agent 0 moves from (0,0) to (2,0) from t=0 to t=1 (not a wait or a move to a "
          "4-neighbour)");
    CHECK(motion_first(cases()[7].json) ==
          "vertex conflict: agents 0 and 1 both at (2,0) at t=2 (agent 0 has finished and waits "
          "at its goal since t=2)");
    CHECK(motion_first(R"({"paths":[[[0,0],[1,0]],[[1,0],[0,0]]]})") ==
          "edge conflict: agents 0 and 1 swap cells (0,0) and (1,0) from t=0 to t=1");
    CHECK(motion_first(R"({"paths":[[[0,0],[0,-1],[0,0]]]})") ==
          "bounds: agent 0 at (0,-1) at t=1 has a negative coordinate");
    CHECK(motion_first(R"({"soc":5,"paths":[[[0,0],[1,0]]]})") ==
          "cost: the plan file says soc 5 but the plan's soc is 1");
    CHECK(motion_first(R"({"paths":[[[0,0],[1,0]],[]]})") == "start: agent 1 has an empty path");
    // Obstacles, bounds and the scenario are out of its reach: this plan crosses the
    // ring's blocked centre.
    CHECK(motion_first(cases()[5].json) == "valid");
    // A grid too large to build: not checked.
    CHECK_FALSE(check_plan_motion(parse_plan(R"({"paths":[[[4000,4000]]]})", "p")).has_value());
    CHECK(
        check_plan_motion(parse_plan(R"({"paths":[[[4000,4000]]]})", "p"), {}, std::size_t{1} << 24)
            .has_value());
}

TEST_CASE("check_plan requires one goal per start", "[check]") {
    Instance in = ring();
    in.goals.pop_back();
    CHECK_THROWS_AS(check_plan(in, Plan{}), std::invalid_argument);
}

TEST_CASE("kind words", "[check]") {
    CHECK(to_string(ViolationKind::vertex) == "vertex");
    CHECK(to_string(ViolationKind::edge) == "edge");
    CHECK(to_string(ViolationKind::jump) == "jump");
    CHECK(to_string(ViolationKind::obstacle) == "obstacle");
    CHECK(to_string(ViolationKind::bounds) == "bounds");
    CHECK(to_string(ViolationKind::start) == "start");
    CHECK(to_string(ViolationKind::goal) == "goal");
    CHECK(to_string(ViolationKind::count) == "count");
    CHECK(to_string(ViolationKind::cost) == "cost");
    CHECK(to_string(ViolationKind::following) == "following");
    CHECK(to_string(ViolationKind::rotation) == "rotation");
    CHECK(agent_list({3}) == "3");
    CHECK(agent_list({3, 7}) == "3 and 7");
    CHECK(agent_list({1, 2, 5}) == "1, 2 and 5");
}

TEST_CASE("many agents: linear scan finds a late conflict", "[check][speed]") {
    // 300 agents in 300 rows of a 400-wide open map move right 300 steps; one extra
    // agent crosses row 150 at the end. Quick even under ASan.
    const int n = 300, steps = 300;
    std::vector<std::string> rows(n + 1, std::string(steps + 1, '.'));
    Instance in;
    in.grid = Grid::from_rows(rows);
    Plan plan;
    for (int i = 0; i < n; ++i) {
        in.starts.push_back({0, i});
        in.goals.push_back({steps, i});
        Path p;
        for (int t = 0; t <= steps; ++t) p.push_back({t, i});
        plan.paths.push_back(p);
    }
    CHECK(check_plan(in, plan).valid());
    // One more agent goes up column 200 from row n to row 150 and waits there from
    // t=150; agent 150 passes (200,150) at t=200.
    in.starts.push_back({200, n});
    in.goals.push_back({200, 150});
    Path extra;
    for (int y = n; y >= 150; --y) extra.push_back({200, y});
    plan.paths.push_back(extra);
    CHECK(first(in, plan) ==
          "vertex conflict: agents 150 and 300 both at (200,150) at t=200 (agent 300 has "
          "finished and waits at its goal since t=150)");
}
