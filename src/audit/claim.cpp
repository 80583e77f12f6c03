// The optimality-claim audit (see claim.hpp).
#include "audit/claim.hpp"

#include <stdexcept>

#include "audit/validation.hpp"

namespace hocbs::audit {

const char* to_string(ClaimVerdict v) {
    switch (v) {
        case ClaimVerdict::kConfirmed:
            return "confirmed";
        case ClaimVerdict::kRefuted:
            return "refuted";
        case ClaimVerdict::kUndecided:
            return "undecided";
        case ClaimVerdict::kInvalid:
            return "invalid";
        case ClaimVerdict::kInconsistent:
            return "inconsistent";
    }
    return "?";
}

ClaimResult audit_claim(const Instance& inst, const mapfv::Plan& plan,
                        const ClaimOptions& options) {
    const std::string variant = options.variant.empty() ? default_variant() : options.variant;
    std::string why;
    const std::optional<SolverConfig> config = config_from_name(variant, &why);
    if (!config) throw std::invalid_argument("unknown solver variant '" + variant + "': " + why);
    ClaimResult r;
    const mapfv::Instance minst = to_mapfv(inst);
    mapfv::CheckOptions check;
    check.max_violations = 0;
    check.claimed_soc = options.claimed_soc;
    r.report = mapfv::check_plan(minst, plan, check);
    r.plan_soc = r.report.soc;
    r.claimed_soc = options.claimed_soc ? options.claimed_soc : r.report.soc;
    if (!r.report.valid()) {
        r.verdict = ClaimVerdict::kInvalid;
        r.message = "the plan is invalid: " + first_violation(r.report);
        return r;
    }
    const std::int64_t soc = *r.plan_soc;

    // The exact oracle first (tiny instances), then the strongest variant.
    if (options.use_oracle) {
        r.oracle = mapfv::solve_optimal(minst, options.oracle);
        r.oracle_run = r.oracle.status != mapfv::OracleStatus::too_large;
    }
    r.search = solve(inst, *config, options.limits);
    r.searched = true;
    const std::string name = r.search.solver;
    std::optional<std::int64_t> by_search, by_oracle;
    if (r.search.status == SolveStatus::kOptimal) by_search = r.search.soc;
    if (r.oracle.status == mapfv::OracleStatus::optimal) by_oracle = r.oracle.soc;
    r.lower_bound = r.search.lower_bound;
    if (by_oracle) r.lower_bound = std::max<long long>(r.lower_bound, *by_oracle);

    auto inconsistent = [&](std::string why) {
        r.verdict = ClaimVerdict::kInconsistent;
        r.message =
            std::move(why) + " (a bug in hocbs or its oracle: please report it with this instance)";
        return r;
    };
    if (r.search.status == SolveStatus::kInfeasible ||
        r.oracle.status == mapfv::OracleStatus::infeasible)
        return inconsistent(
            "the plan is valid, but " +
            std::string(r.search.status == SolveStatus::kInfeasible ? name : "the oracle") +
            " reports the instance infeasible");
    if (by_search && by_oracle && *by_search != *by_oracle)
        return inconsistent(name + " finds SOC " + std::to_string(*by_search) + " but the oracle " +
                            std::to_string(*by_oracle));
    if (r.search.status != SolveStatus::kOptimal && r.search.lower_bound > soc)
        return inconsistent(name + "'s lower bound " + std::to_string(r.search.lower_bound) +
                            " is above the SOC of a valid plan, " + std::to_string(soc));
    r.optimum = by_oracle ? by_oracle : by_search;
    r.decided_by = by_search && by_oracle ? name + " and the oracle"
                   : by_oracle            ? "the oracle"
                                          : name;
    if (r.optimum) {
        if (*r.optimum > soc)
            return inconsistent(r.decided_by + " finds the optimum " + std::to_string(*r.optimum) +
                                " above the SOC of a valid plan, " + std::to_string(soc));
        if (*r.optimum == soc) {
            r.verdict = ClaimVerdict::kConfirmed;
            r.message = "SOC " + std::to_string(soc) + " is optimal (" + r.decided_by + ")";
            return r;
        }
        r.verdict = ClaimVerdict::kRefuted;
        r.message = "SOC " + std::to_string(soc) + " is not optimal: " + r.decided_by +
                    (by_search && by_oracle ? " find" : " finds") + " a plan with SOC " +
                    std::to_string(*r.optimum);
        mapfv::Plan witness = by_search ? to_mapfv(r.search.plan, inst.grid) : r.oracle.plan;
        witness.status = "optimal";
        witness.soc.reset();  // the writers compute SOC and makespan from the paths
        witness.makespan.reset();
        r.witness = std::move(witness);
        return r;
    }
    // No optimum: the bound may still settle it.
    r.decided_by = name + " (lower bound)";
    if (r.lower_bound >= soc) {
        r.verdict = ClaimVerdict::kConfirmed;
        r.message = "SOC " + std::to_string(soc) +
                    " is optimal: it equals the proven lower bound (" +
                    std::string(to_string(r.search.status)) + " with lower bound " +
                    std::to_string(r.lower_bound) + ")";
        return r;
    }
    r.verdict = ClaimVerdict::kUndecided;
    r.message =
        name + " stopped (" + to_string(r.search.status) + ") with lower bound " +
        std::to_string(r.lower_bound) + " < SOC " + std::to_string(soc) +
        (r.oracle_run ? "; the oracle: " + mapfv::to_string(r.oracle.status) : std::string());
    return r;
}

}  // namespace hocbs::audit
