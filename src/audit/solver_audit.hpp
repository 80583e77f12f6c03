// Property-testing a MAPF solver against the exact oracle: the solver under audit and
// what it promises. On generated tiny instances (tiny_generators.hpp) each answer is
// validated by the independent validator and its cost compared with the oracle's
// optimum (answer_check.hpp); the campaigns that run many instances and shrink
// failures are in campaign.hpp. The solver is any callable Instance -> Answer: a C++
// function (plan_solver), a hocbs variant (variant_solver) or a command line
// (command_solver.hpp, used by `hocbs audit solver --cmd`). The library neither prints nor exits:
// progress goes to a callback, the counterexample is returned (write_counterexample saves it).
//
//   auto report = hocbs::audit::audit_solver(hocbs::audit::plan_solver(
//       [](const hocbs::Instance& inst) -> std::optional<hocbs::Plan> { ... }), {});
//   INFO(report.describe());
//   REQUIRE(report.ok());
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <mapfv/plan.hpp>

#include "audit/shrink.hpp"
#include "audit/tiny_generators.hpp"
#include "cbs/search.hpp"
#include "core/instance.hpp"
#include "core/plan.hpp"

namespace hocbs::audit {

// What a solver promises: the optimal SOC, at most bound x optimum (bounded-
// suboptimal solvers such as EECBS), or any valid plan (lacam, PIBT).
struct Expectation {
    enum class Kind : std::uint8_t { kOptimal, kBounded, kFeasible };
    Kind kind = Kind::kOptimal;
    double bound = 1.0;  // kBounded only: >= 1
    // Completeness: stopping at a limit on a solvable instance is a failure too
    // (`hocbs audit crosscheck --complete`, for a node limit large enough to matter).
    bool complete = false;
};
// "optimal", "feasible", "bounded:W" (W >= 1); nullopt otherwise.
std::optional<Expectation> parse_expectation(std::string_view text);
std::string to_string(const Expectation& expectation);

// What a solver answered on one instance.
struct Answer {
    enum class Kind : std::uint8_t {
        kPlan,        // a plan (in `plan`)
        kNoPlan,      // "no solution": infeasible, or gave up (detail says which)
        kLimit,       // stopped at its time or node limit (counted as a timeout)
        kCrash,       // died: signal, exception, unexpected exit code (detail says how)
        kUnreadable,  // wrote something that is not a plan (detail: the parser's message)
    };
    Kind kind = Kind::kNoPlan;
    // kPlan: cells as (x, y); plan.soc / plan.makespan, when set, are claims that the
    // validator checks too.
    mapfv::Plan plan;
    std::optional<long long> lower_bound;  // kLimit / kNoPlan: a claimed lower bound on the optimum
    std::string detail;
    std::string raw_output;  // the solver's output as written (for the kept counterexample)
    std::string output_name = "plan.txt";  // a file name for raw_output
    double runtime_s = 0;
};

// A hocbs plan (cells of `grid`) as an answer.
Answer plan_answer(const Plan& plan, const Grid& grid);

using Solver = std::function<Answer(const Instance&)>;

// A C++ solver: nullopt means "no solution"; an exception thrown is a crash.
Solver plan_solver(std::function<std::optional<Plan>(const Instance&)> solve);

// A hocbs variant run in this process with these limits: its plan carries its SOC
// and makespan as claims; a limit keeps its lower bound as a claim. With
// time_per_agent_s > 0 the time limit of a run is that many seconds per agent (at most
// limits.time_s when set): limits that scale with the instance.
Solver variant_solver(const SolverConfig& config, const Limits& limits,
                      double time_per_agent_s = 0);

// The named hocbs variants (config_from_name) as solvers for audit_solvers (`hocbs
// audit crosscheck`); throws std::invalid_argument for an unknown or unimplemented name.
std::vector<std::pair<std::string, Solver>> variant_solvers(const std::vector<std::string>& names,
                                                            const Limits& limits,
                                                            double time_per_agent_s = 0);

}  // namespace hocbs::audit
