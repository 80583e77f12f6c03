// Property-testing a MAPF solver against the exact oracle: on generated tiny
// instances (tiny_generators.hpp) each answer is validated by the independent
// validator and its cost compared with the oracle's optimum (check_answer); the
// campaigns that run many instances and shrink failures are in campaign.hpp.
// The solver is any callable Instance -> Answer: a C++ function (plan_solver), a
// hocbs variant (variant_solver) or a command line (command_solver, used by
// `hocbs audit solver --cmd`). The library neither prints nor exits: progress goes
// to a callback, the counterexample is returned (write_counterexample saves it).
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

#include <mapfv/check.hpp>
#include <mapfv/oracle.hpp>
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

// An external program, by a shell command template with the placeholders {map},
// {scen}, {k}, {out}, {time} (the per-run time in seconds, exactly: "0.2", "1.5",
// "10"), {time_ceil} (rounded up to whole seconds, for programs that read an integer)
// and {time_ms} (milliseconds); "{{" and "}}" are literal braces and any other
// placeholder is refused. Each run gets fresh files in a new directory under work_dir;
// the command runs under /bin/sh in a process group of its own, killed (with anything
// it started) at the time plus a grace of max(1 s, 10 %).
// Answers: a plan in `out` (format auto-detected unless given). No plan is a limit
// (a timeout, never a failure) when the run was killed, when it ran for at least 95 %
// of its time, or when its output (stdout, stderr or `out`) has one of the
// `timeout_markers`; otherwise "no plan" (a JSON or lacam plan saying it is unsolved,
// or an empty or missing file). Killed by a signal or by the shell's 128+N codes, or
// the command could not run: crash (with the last lines of the solver's stderr).
struct CommandOptions {
    std::string command_template;
    mapfv::PlanFormat format = mapfv::PlanFormat::automatic;
    double timeout_s = 10;
    std::filesystem::path work_dir;  // required; must exist
    bool keep_runs = false;          // keep each run's directory (default: removed)
    // What the solver prints when it stops at its own limit without a plan
    // (CBSH2-RTC and EECBS: "Timeout,"; lacam: "solved=0").
    std::vector<std::string> timeout_markers = {"Timeout,", "solved=0"};
};
// The grace after {time} before a run is killed: max(1 s, 10 % of the time).
double kill_grace_s(double time_s);
// Throws std::invalid_argument for a template without {map}, {scen} or {out}, or with
// an unknown placeholder.
Solver command_solver(const CommandOptions& options);
// The template with its placeholders replaced (paths shell-quoted when needed); throws
// std::invalid_argument for an unknown placeholder.
std::string expand_command(const std::string& command_template, const std::string& map,
                           const std::string& scen, int k, const std::string& out, double time_s);
// "0.2", "1.5", "10": seconds as the {time} placeholder gives them (milliseconds at most).
std::string format_seconds(double time_s);

// Ready-made settings for solvers people audit (`--preset`): the command template
// (with {bin}, the program's path), the plan format, the blocked map characters the
// solver uses, its timeout markers and what it promises.
struct SolverPreset {
    std::string name;              // "cbsh2rtc", "eecbs", "lacam3"
    std::string command_template;  // with {bin}
    mapfv::PlanFormat format;
    std::string blocked;  // map characters it treats as obstacles
    std::vector<std::string> timeout_markers;
    std::string expect;  // "optimal", "bounded:1.2", "feasible"
};
const std::vector<SolverPreset>& solver_presets();
const SolverPreset* find_preset(std::string_view name);
// "cbsh2rtc, eecbs, lacam3": the presets' names, for messages.
std::string preset_names();

// One checked answer.
enum class Verdict : std::uint8_t {
    kPassed,
    kTimeout,  // the solver hit its limit on a solvable instance (not a failure)
    kSkipped,  // the oracle could not decide the instance (not run)
    kCrash,
    kUnreadable,         // garbage instead of a plan
    kNoPlan,             // no plan for a solvable instance
    kPlanForInfeasible,  // a plan for an instance without solution
    kInvalid,            // the validator rejects the plan (or its claimed costs)
    kSuboptimal,         // valid, but costlier than promised
    kUnsoundBound,       // a claimed lower bound above the optimum
    kIncomplete,         // a limit on a solvable instance, with Expectation::complete
};
// "passed", "timeout", "skipped", "crash", "garbage", "no_plan",
// "plan_for_infeasible", "invalid", "suboptimal", "unsound_bound", "incomplete".
const char* to_string(Verdict verdict);
bool is_failure(Verdict verdict);

struct Check {
    Verdict verdict = Verdict::kSkipped;
    std::string message;  // one line: what is wrong (or what passed)
    Answer answer;
    mapfv::Report report;  // the validator's report (kPlan answers)
    mapfv::OracleResult oracle;
};

// The oracle with the limits used on tiny instances.
mapfv::OracleResult run_oracle(const Instance& instance);

// Judges an answer against the oracle's result for the same instance.
Check check_answer(const Instance& instance, Answer answer, const mapfv::OracleResult& oracle,
                   const Expectation& expectation);

// The named hocbs variants (config_from_name) as solvers for audit_solvers (`hocbs
// audit crosscheck`); throws std::invalid_argument for an unknown or unimplemented name.
std::vector<std::pair<std::string, Solver>> variant_solvers(const std::vector<std::string>& names,
                                                            const Limits& limits,
                                                            double time_per_agent_s = 0);

}  // namespace hocbs::audit
