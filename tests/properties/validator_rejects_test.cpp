// Property 3: every single-step mutation of a valid plan that breaks it (a teleport,
// an injected collision, a wrong start or goal) is rejected by the independent
// validator with the right kind of violation.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "audit/validation.hpp"
#include "cbs/search.hpp"
#include "properties/tiny.hpp"

using namespace hocbs;

namespace {

bool has_kind(const mapfv::Report& report, mapfv::ViolationKind kind) {
    for (const mapfv::Violation& v : report.violations)
        if (v.kind == kind) return true;
    return false;
}

mapfv::Report check(const Instance& inst, const Plan& plan) {
    mapfv::CheckOptions options;
    options.max_violations = 0;
    return mapfv::check_plan(to_mapfv(inst), to_mapfv(plan, inst.grid), options);
}

}  // namespace

TEST_CASE("properties: the validator rejects every breaking single-step mutation") {
    rc::prop("teleport, collision, wrong start, wrong goal", [] {
        const test::TinyInstance t = *test::any_tiny_instance();
        const Instance& inst = t.instance;
        // A valid plan: the oracle's optimal one.
        const mapfv::OracleResult oracle = mapfv::solve_optimal(to_mapfv(inst));
        RC_PRE(oracle.status == mapfv::OracleStatus::optimal);
        Plan plan = from_mapfv(oracle.plan, inst.grid);
        RC_ASSERT(check(inst, plan).valid());
        // Pad every path to a common length (at least 2 steps) with waits at the goal.
        std::size_t horizon = 2;
        for (const Path& p : plan) horizon = std::max(horizon, p.size());
        for (Path& p : plan) p.resize(horizon, p.back());
        RC_ASSERT(check(inst, plan).valid());
        const int a = *rc::gen::inRange(0, inst.num_agents());
        const std::vector<Cell> free = inst.grid.free_cells();
        const int time = *rc::gen::inRange<int>(1, static_cast<int>(horizon));
        std::vector<Cell> far, other_starts;
        for (Cell c : free) {
            if (c != plan[a][time - 1] && !inst.grid.adjacent(c, plan[a][time - 1]))
                far.push_back(c);
            if (c != inst.starts[a]) other_starts.push_back(c);
        }
        // The mutations that apply here.
        std::vector<int> kinds = {3};
        if (!far.empty()) kinds.push_back(0);
        if (inst.num_agents() >= 2) kinds.push_back(1);
        if (!other_starts.empty()) kinds.push_back(2);
        const int kind = *rc::gen::elementOf(kinds);
        Plan broken = plan;
        mapfv::ViolationKind expected;
        if (kind == 0) {  // teleport: a cell at time t that is not a step from t-1
            broken[a][time] = *rc::gen::elementOf(far);
            expected = mapfv::ViolationKind::jump;
        } else if (kind == 1) {  // collision: agent a stops; agent b is put on its cell
            int b = *rc::gen::inRange(0, inst.num_agents() - 1);
            if (b >= a) ++b;
            const Cell target = plan[a][time - 1];
            for (std::size_t s = time; s < horizon; ++s) broken[a][s] = target;
            broken[b][time] = target;
            expected = mapfv::ViolationKind::vertex;
        } else if (kind == 2) {  // wrong start
            broken[a][0] = *rc::gen::elementOf(other_starts);
            expected = mapfv::ViolationKind::start;
        } else {  // wrong goal: one more step (or a jump) away from the goal
            std::vector<Cell> away;
            for (Cell c : free)
                if (c != inst.goals[a]) away.push_back(c);
            RC_PRE(!away.empty());
            broken[a].push_back(*rc::gen::elementOf(away));
            expected = mapfv::ViolationKind::goal;
        }
        const mapfv::Report report = check(inst, broken);
        RC_ASSERT(!report.valid());
        RC_ASSERT(has_kind(report, expected));
        RC_TAG(std::string(mapfv::to_string(expected)));
    });
}
