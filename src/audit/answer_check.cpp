// Judging one answer of a solver under audit (answer_check.hpp).
#include "audit/answer_check.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "audit/validation.hpp"

namespace hocbs::audit {

const char* to_string(Verdict v) {
    switch (v) {
        case Verdict::kPassed:
            return "passed";
        case Verdict::kTimeout:
            return "timeout";
        case Verdict::kSkipped:
            return "skipped";
        case Verdict::kCrash:
            return "crash";
        case Verdict::kUnreadable:
            return "garbage";
        case Verdict::kNoPlan:
            return "no_plan";
        case Verdict::kPlanForInfeasible:
            return "plan_for_infeasible";
        case Verdict::kInvalid:
            return "invalid";
        case Verdict::kSuboptimal:
            return "suboptimal";
        case Verdict::kUnsoundBound:
            return "unsound_bound";
        case Verdict::kIncomplete:
            return "incomplete";
    }
    return "?";
}

bool is_failure(Verdict v) {
    return v != Verdict::kPassed && v != Verdict::kTimeout && v != Verdict::kSkipped;
}

mapfv::OracleResult run_oracle(const Instance& instance) {
    mapfv::OracleOptions options;
    options.max_joint_states = 10'000'000;
    options.max_expansions = 2'000'000;
    return mapfv::solve_optimal(to_mapfv(instance), options);
}

Check check_answer(const Instance& inst, Answer answer, const mapfv::OracleResult& oracle,
                   const Expectation& expectation) {
    Check c;
    c.answer = std::move(answer);
    c.oracle = oracle;
    const Answer& a = c.answer;
    const bool solvable = oracle.status == mapfv::OracleStatus::optimal;
    const bool infeasible = oracle.status == mapfv::OracleStatus::infeasible;
    const std::string opt = solvable ? std::to_string(oracle.soc) : "?";
    auto set = [&](Verdict v, std::string message) {
        c.verdict = v;
        c.message = std::move(message);
        return c;
    };
    switch (a.kind) {
        case Answer::Kind::kCrash:
            return set(Verdict::kCrash, "crashed: " + a.detail);
        case Answer::Kind::kUnreadable:
            return set(Verdict::kUnreadable, "wrote garbage instead of a plan: " + a.detail);
        case Answer::Kind::kLimit:
        case Answer::Kind::kNoPlan:
            if (solvable && a.lower_bound && *a.lower_bound > oracle.soc)
                return set(Verdict::kUnsoundBound,
                           "claimed lower bound " + std::to_string(*a.lower_bound) +
                               " is above the optimum " + opt + " (" + a.detail + ")");
            // Without a plan for an instance that has none: saying so passes; stopping at
            // a limit there is a timeout (CBS-style solvers cannot prove infeasibility
            // in general, but a limit decided nothing).
            if (infeasible && a.kind == Answer::Kind::kLimit)
                return set(Verdict::kTimeout,
                           "limit reached on an instance without solution: " + a.detail);
            if (infeasible)
                return set(Verdict::kPassed,
                           "no plan (" + a.detail + "), and the oracle proves there is none");
            if (a.kind == Answer::Kind::kLimit) {
                if (solvable && expectation.complete)
                    return set(Verdict::kIncomplete,
                               "stopped (" + a.detail + ") on a solvable instance, optimum " + opt);
                return set(Verdict::kTimeout, "limit reached: " + a.detail);
            }
            if (solvable)
                return set(Verdict::kNoPlan,
                           "no plan (" + a.detail + "), but the oracle finds one with SOC " + opt);
            return set(Verdict::kSkipped, "no plan; the oracle cannot decide: " + oracle.message);
        case Answer::Kind::kPlan:
            break;
    }
    mapfv::CheckOptions options;
    options.max_violations = 0;
    options.check_plan_claims = true;
    c.report = mapfv::check_plan(to_mapfv(inst), a.plan, options);
    if (solvable) c.report.optimal_soc = oracle.soc;
    const std::string violation = first_violation(c.report);
    if (infeasible)
        return set(Verdict::kPlanForInfeasible,
                   "returned a plan for an instance without solution (" + oracle.message + ")" +
                       (violation.empty() ? "" : "; the validator: " + violation));
    if (!c.report.valid()) return set(Verdict::kInvalid, "invalid plan: " + violation);
    const long long soc = c.report.soc.value_or(-1);
    const std::string got = "SOC " + std::to_string(soc);
    if (!solvable)
        return set(Verdict::kSkipped,
                   "valid plan (" + got + "); the oracle cannot decide: " + oracle.message);
    if (soc < oracle.soc)
        return set(Verdict::kInvalid, "valid plan with " + got + " below the oracle's optimum " +
                                          opt + " (a validator or oracle bug: please report)");
    switch (expectation.kind) {
        case Expectation::Kind::kOptimal:
            if (soc != oracle.soc)
                return set(Verdict::kSuboptimal, got + " but the optimum is " + opt);
            return set(Verdict::kPassed, "optimal, " + got);
        case Expectation::Kind::kBounded:
            if (static_cast<double>(soc) >
                expectation.bound * static_cast<double>(oracle.soc) + 1e-9)
                return set(Verdict::kSuboptimal, got + " is above " +
                                                     to_string(expectation).substr(8) +
                                                     " x the optimum " + opt);
            return set(Verdict::kPassed, got + " within the bound (optimum " + opt + ")");
        case Expectation::Kind::kFeasible:
            return set(Verdict::kPassed, "valid, " + got + " (optimum " + opt + ")");
    }
    return c;
}

}  // namespace hocbs::audit
