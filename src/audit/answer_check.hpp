// Judging one answer of a solver under audit: the independent validator checks the
// plan and its claimed costs, the exact oracle gives the optimum, and the verdict says
// what is wrong (crash, garbage, invalid, suboptimal, an unsound bound, ...) or that it
// passed.
#pragma once

#include <cstdint>
#include <string>

#include <mapfv/check.hpp>
#include <mapfv/oracle.hpp>

#include "audit/solver_audit.hpp"
#include "core/instance.hpp"

namespace hocbs::audit {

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

}  // namespace hocbs::audit
