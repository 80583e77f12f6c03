// hocbs convert (library): every pair of plan formats round-trips the motion, claims
// travel where both formats carry them, and plans that a format cannot hold are refused
// with a message naming the file.
#include <catch2/catch.hpp>

#include <filesystem>

#include "audit/validation.hpp"
#include "cbs/search.hpp"
#include "convert/plan_convert.hpp"
#include "io/input_error.hpp"
#include "support/instances.hpp"

using namespace hocbs;
using mapfv::PlanFormat;

namespace {

const std::vector<PlanFormat> kFormats = {PlanFormat::json, PlanFormat::lacam, PlanFormat::cbsh,
                                          PlanFormat::tracker};

std::string name(PlanFormat f) { return std::string(mapfv::to_string(f)); }

// The message of the InputError that f throws ("" if none).
template <class F>
std::string input_error(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// Every ordered pair (a, b): the plan written as a, converted to b (from auto and from
// a), read back: the same motion; b converted back to a: the same motion again, and
// a's very text where a carries nothing b lacks.
void check_all_pairs(const mapfv::Plan& plan, const Instance& inst) {
    const PlanIoOptions io{&inst, false};
    for (PlanFormat a : kFormats) {
        const std::string text_a = write_plan_text(plan, a, "<plan>", io);
        const mapfv::Plan read_a = read_plan_text(text_a, "a", PlanFormat::automatic, io);
        INFO("format " << name(a));
        REQUIRE(read_a.format == a);
        REQUIRE(mapfv::same_motion(read_a.paths, plan.paths));
        for (PlanFormat b : kFormats) {
            INFO(name(a) << " -> " << name(b));
            const std::string text_b = convert_plan(text_a, "a", PlanFormat::automatic, b, io);
            CHECK(text_b == convert_plan(text_a, "a", a, b, io));
            const mapfv::Plan read_b = read_plan_text(text_b, "b", PlanFormat::automatic, io);
            CHECK(read_b.format == b);
            CHECK(mapfv::same_motion(read_b.paths, plan.paths));
            const std::string back = convert_plan(text_b, "b", b, a, io);
            CHECK(mapfv::same_motion(read_plan_text(back, "c", a, io).paths, plan.paths));
            // Text fixed points: cbsh and tracker hold only the trimmed motion; lacam's
            // padding to the longest path survives formats that keep the paths as they are.
            if (a == PlanFormat::cbsh || a == PlanFormat::tracker ||
                (a == PlanFormat::lacam && (b == PlanFormat::json || b == PlanFormat::lacam)))
                CHECK(back == text_a);
        }
    }
}

mapfv::Plan solved_plan(const Instance& inst) {
    const Result r = solve(inst, *config_from_name(default_variant()), Limits{});
    REQUIRE(r.status == SolveStatus::kOptimal);
    mapfv::Plan p = to_mapfv(r.plan, inst.grid);
    p.status = "optimal";
    p.soc = r.soc;
    p.makespan = r.makespan;
    return p;
}

}  // namespace

TEST_CASE("solved bundled instances round-trip across every pair of formats") {
    for (const char* n : {"corridor-pocket", "swap-2x3", "goal-pass", "warehouse-aisle"}) {
        INFO(n);
        const int k = count_scen_rows(hocbs::test::instance_path(std::string(n) + ".scen"));
        const Instance inst = hocbs::test::bundled(n, k);
        check_all_pairs(solved_plan(inst), inst);
    }
}

TEST_CASE("waits in the middle, trailing waits and an agent that never moves survive conversion") {
    const Instance inst = hocbs::test::make_instance(
        {"....", ".@..", "...."}, {{{0, 0}, {3, 0}}, {{0, 2}, {0, 2 - 2}}, {{3, 2}, {3, 2}}});
    mapfv::Plan plan;
    plan.paths = {{{0, 0}, {1, 0}, {1, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 0}, {3, 0}},
                  {{0, 2}, {0, 2}, {0, 1}, {0, 0}},
                  {{3, 2}}};
    check_all_pairs(plan, inst);
}

TEST_CASE("claims travel between the formats that carry them") {
    const Instance inst = hocbs::test::bundled("corridor-pocket", 2);
    mapfv::Plan plan = solved_plan(inst);
    plan.soc = 99;  // a wrong claim is kept, not silently fixed
    const PlanIoOptions io{&inst, false};
    const std::string lacam = write_plan_text(plan, PlanFormat::lacam, "p", io);
    CHECK(lacam.find("soc=99\n") != std::string::npos);
    CHECK(lacam.find("map_file=corridor-pocket.map\n") != std::string::npos);
    CHECK(lacam.find("starts=(0,1),(6,1),\ngoals=(6,1),(0,1),\n") != std::string::npos);
    const mapfv::Plan json =
        read_plan_text(convert_plan(lacam, "l", PlanFormat::lacam, PlanFormat::json, io), "j",
                       PlanFormat::json, io);
    CHECK(json.soc == 99);
    CHECK(json.makespan == plan.makespan);
    CHECK(json.status == "solved");
}

TEST_CASE("CBSH2-RTC paths are written in (row, column) order") {
    const Instance inst = hocbs::test::bundled("corridor-pocket", 2);
    mapfv::Plan plan;
    plan.paths = {{{0, 1}, {1, 1}}, {{6, 1}, {5, 1}}};
    const std::string cbsh = write_plan_text(plan, PlanFormat::cbsh, "p");
    CHECK(cbsh == "Agent 0: (1,0)->(1,1)->\nAgent 1: (1,6)->(1,5)->\n");
    CHECK(write_plan_text(plan, PlanFormat::tracker, "p") == "r\nl\n");
}

TEST_CASE("conversions refuse what they cannot do, naming the file") {
    const Instance inst = hocbs::test::bundled("corridor-pocket", 2);
    const PlanIoOptions io{&inst, false};
    SECTION("tracker input needs the instance") {
        CHECK(input_error([] { read_plan_text("r\nl\n", "p.txt", PlanFormat::tracker); }) ==
              "p.txt: MAPF Tracker action strings are relative to the agents' starts: give the "
              "instance (-m MAP -a SCEN -k K)");
    }
    SECTION("a plan for another number of agents") {
        CHECK(input_error([&] {
                  read_plan_text("Agent 0: (1,0)->(1,1)->\n", "p.txt", PlanFormat::automatic, io);
              }) == "p.txt: the plan has 1 path but the instance has 2 agents (-k)");
        const Instance one = hocbs::test::bundled("corridor-pocket", 1);
        CHECK(input_error([&] {
                  read_plan_text("r\nl\nr\n", "p.txt", PlanFormat::tracker, {&one, false});
              }) == "p.txt: the plan has 3 paths but the instance has 1 agent (-k)");
    }
    SECTION("malformed content names the line") {
        CHECK(input_error([&] {
                  read_plan_text("agents=2\nsolution=\n0:(0,1),(6,1),\n1:(1,1),(5,1\n", "r.txt",
                                 PlanFormat::automatic, io);
              }).rfind("r.txt:4: ", 0) == 0);
        CHECK(input_error([&] {
                  read_plan_text("hello\n", "x.txt", PlanFormat::automatic, io);
              }).rfind("x.txt:1: cannot tell the plan format", 0) == 0);
        CHECK(input_error([&] { read_plan_text("", "e.txt", PlanFormat::automatic, io); }) ==
              "e.txt: the plan file is empty");
    }
    SECTION("a jump cannot be written as action strings") {
        mapfv::Plan plan;
        plan.paths = {{{0, 1}, {2, 1}}, {{6, 1}}};
        CHECK(input_error([&] {
                  write_plan_text(plan, PlanFormat::tracker, "p.json", io);
              }).rfind("p.json: cannot write the plan as tracker: ", 0) == 0);
        CHECK(input_error([&] { write_plan_text(plan, PlanFormat::cbsh, "p.json", io); }).empty());
    }
    SECTION("a path that does not begin at its start cannot be written as action strings") {
        mapfv::Plan plan;
        plan.paths = {{{1, 1}, {2, 1}}, {{6, 1}}};
        CHECK(input_error([&] { write_plan_text(plan, PlanFormat::tracker, "p.json", io); }) ==
              "p.json: agent 0's path begins at (1,1), not at its start (0,1): MAPF Tracker "
              "action strings cannot express that");
    }
    SECTION("an empty path") {
        mapfv::Plan plan;
        plan.paths = {{}, {{6, 1}}};
        for (PlanFormat f : {PlanFormat::cbsh, PlanFormat::tracker, PlanFormat::lacam})
            CHECK(input_error([&] {
                      write_plan_text(plan, f, "p.json", io);
                  }).rfind("p.json: cannot write the plan as " + name(f), 0) == 0);
    }
}

TEST_CASE("lak503d plans round-trip across every pair of formats") {
    const std::string root = HOCBS_BENCHMARKS;
    const std::string map = root + "/movingai/maps/lak503d.map";
    const std::string scen = root + "/movingai/scen-cbs2018/lak503dmap-30agents-0.scen";
    if (!std::filesystem::exists(map) || !std::filesystem::exists(scen)) {
        WARN("SKIPPED: " << map << " or " << scen << " not found (see docs/benchmarks.md)");
        return;
    }
    const Instance inst = read_instance(map, scen, 30);
    check_all_pairs(solved_plan(inst), inst);
}
