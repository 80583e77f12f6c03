// Audit campaigns (`hocbs audit solver`, `hocbs audit crosscheck`): generated tiny
// instances (tiny_generators.hpp) judged one by one (check_answer, solver_audit.hpp)
// for one or more solvers, in parallel if asked, with one result per (instance,
// solver), the first failure of each class shrunk (shrink.hpp) to a small
// counterexample, and the counterexamples saved as files a user can replay.
//
//   hocbs::audit::AuditOptions o;
//   o.count = 300;
//   o.keep_going = true;
//   const auto report = hocbs::audit::audit_solver(solver, o);
//   for (const auto& c : report.counterexamples) ... c.check.verdict, c.instance ...
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "audit/answer_check.hpp"
#include "audit/shrink.hpp"
#include "audit/solver_audit.hpp"
#include "audit/tiny_generators.hpp"

namespace hocbs::audit {

struct AuditProgress {
    std::size_t done = 0, total = 0, passed = 0, timeouts = 0, skipped = 0, failures = 0;
    double elapsed_s = 0;
    bool shrinking = false;  // the run is shrinking a failure (done = shrink attempts)
};

struct AuditOptions {
    std::size_t count = 100;  // instances
    std::uint64_t seed = 1;
    TinyLimits limits;
    Expectation expectation;
    double time_budget_s = 0;  // 0: none; when spent, no new instance is started
    bool shrink = true;
    ShrinkOptions shrink_options;
    // Go on after a failure: every failure class (solver and verdict) is collected, and
    // the first counterexample of each is shrunk. Default: stop at the first failure.
    bool keep_going = false;
    // Instances without solution (the oracle proves it) are skipped, not run: for
    // solvers that are not meant to handle them.
    bool feasible_only = false;
    // Instances checked at the same time (threads; the solvers must allow it). The
    // report is the same for any value: cases are judged in their order, and a run
    // that stops at a failure stops at the first one in that order.
    int jobs = 1;
    std::function<void(const AuditProgress&)> on_progress;  // after each instance / shrink attempt
};

// One solver's outcome on one generated instance, as a CI job keeps it.
struct CaseResult {
    std::uint64_t seed = 0;
    std::size_t index = 0;  // the case number (case i of seed S is always the same instance)
    TinyKind kind = TinyKind::kGrid;
    std::string digest;  // SHA-256 of the instance's .map and .scen text (hex, 16 digits)
    int agents = 0, width = 0, height = 0;
    std::string solver;
    Verdict verdict = Verdict::kSkipped;  // passed, timeout, skipped or the failure class
    std::string message;
    std::optional<long long> soc;      // of the solver's valid plan
    std::optional<long long> optimum;  // the oracle's
    double runtime_s = 0;              // the solver's
};

struct Counterexample {
    std::string solver;  // which solver failed (the name given to audit_solvers)
    TinyCase original;   // the generated instance that failed first
    Check original_check;
    Instance instance;  // the shrunk instance (== original.instance without shrinking)
    Check check;        // the failure on `instance`
    int shrink_attempts = 0;
    int shrink_steps = 0;
    std::size_t occurrences = 1;  // cases with this failure class (with keep_going)
};

struct AuditReport {
    std::size_t asked = 0;  // AuditOptions::count
    // Instances judged (`tried`), and outcomes per (instance, solver).
    std::size_t tried = 0, passed = 0, timeouts = 0, skipped = 0, failures = 0;
    std::size_t skipped_infeasible = 0;  // instances skipped by feasible_only
    bool budget_exhausted = false;       // stopped by the time budget before `count`
    bool stopped_at_failure = false;     // stopped at the first failure (no keep_going)
    double elapsed_s = 0;                // the whole run, shrinking included
    double checking_s = 0;               // the instances, shrinking excluded
    std::vector<CaseResult> cases;       // every (instance, solver) judged, in order
    // One per failure class (solver, verdict), in the order they first occurred; the
    // first failure of the run is the front. Each is shrunk when AuditOptions::shrink.
    std::vector<Counterexample> counterexamples;
    std::map<std::string, std::size_t> failures_by_class;  // verdict name -> outcomes

    // No failure, and at least one instance was checked: a run that checked nothing
    // proves nothing.
    bool ok() const { return failures == 0 && tried > 0; }
    // Why ok() is false although nothing failed ("" otherwise).
    std::string nothing_checked() const;
    // Instances judged per second of checking (0 when none).
    double throughput() const {
        return checking_s > 0 ? static_cast<double>(tried) / checking_s : 0;
    }
    // A few lines: the summary, and each counterexample as .map + .scen text.
    std::string describe() const;
};

// Runs options.count instances (stopping at the first failure unless keep_going)
// through the solver.
AuditReport audit_solver(const Solver& solver, const AuditOptions& options);

// Several solvers on the same instances (one oracle run each); a timeout or skip
// counts per (instance, solver). Stops at the first failure of any of them, unless
// keep_going.
AuditReport audit_solvers(const std::vector<std::pair<std::string, Solver>>& solvers,
                          const AuditOptions& options);

// Saves a counterexample in `dir` (created if missing) as PREFIX.map, PREFIX.scen,
// the solver's output PREFIX.<output_name>, the validator's report PREFIX.report.json,
// the oracle's optimal plan PREFIX.optimal.json and PREFIX.txt (what failed, how to
// replay it; "{prefix}" in replay_hint becomes DIR/PREFIX). Never overwrites: PREFIX is `stem`, or
// `stem-2`, `stem-3`, ... when a file of that name exists. Returns the written paths (the .map
// first). Throws std::runtime_error when a file cannot be written.
std::vector<std::filesystem::path> write_counterexample(const Counterexample& c,
                                                        const std::filesystem::path& dir,
                                                        const std::string& stem,
                                                        const std::string& replay_hint = "");

}  // namespace hocbs::audit
