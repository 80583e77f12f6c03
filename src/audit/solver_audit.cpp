// The solver under audit: what it promises, and the adapters that make a solver of a
// C++ callable or a hocbs variant (solver_audit.hpp).
#include "audit/solver_audit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "audit/validation.hpp"
#include "ct/solver_config.hpp"

namespace hocbs::audit {

namespace fs = std::filesystem;

// ---------------------------------------------------------------- expectations

std::optional<Expectation> parse_expectation(std::string_view text) {
    if (text == "optimal") return Expectation{Expectation::Kind::kOptimal, 1.0};
    if (text == "feasible") return Expectation{Expectation::Kind::kFeasible, 1.0};
    constexpr std::string_view prefix = "bounded:";
    if (text.substr(0, prefix.size()) != prefix) return std::nullopt;
    const std::string number(text.substr(prefix.size()));
    if (number.empty()) return std::nullopt;
    std::size_t used = 0;
    double w = 0;
    try {
        w = std::stod(number, &used);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    if (used != number.size() || !std::isfinite(w) || w < 1.0) return std::nullopt;
    return Expectation{Expectation::Kind::kBounded, w};
}

std::string to_string(const Expectation& e) {
    switch (e.kind) {
        case Expectation::Kind::kOptimal:
            return "optimal";
        case Expectation::Kind::kFeasible:
            return "feasible";
        case Expectation::Kind::kBounded: {
            std::ostringstream out;
            out << "bounded:" << e.bound;
            return out.str();
        }
    }
    return "?";
}

// ---------------------------------------------------------------- adapters

Answer plan_answer(const Plan& plan, const Grid& grid) {
    Answer a;
    a.kind = Answer::Kind::kPlan;
    a.plan = to_mapfv(plan, grid);
    a.plan.status = "solved";
    return a;
}

Solver plan_solver(std::function<std::optional<Plan>(const Instance&)> solve) {
    return [solve = std::move(solve)](const Instance& inst) {
        const auto started = std::chrono::steady_clock::now();
        std::optional<Plan> plan = solve(inst);
        Answer a;
        if (plan)
            a = plan_answer(*plan, inst.grid);
        else
            a.detail = "the solver returned no plan";
        a.runtime_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return a;
    };
}

Solver variant_solver(const SolverConfig& config, const Limits& limits, double time_per_agent_s) {
    return [config, limits, time_per_agent_s](const Instance& inst) {
        Limits run = limits;
        if (time_per_agent_s > 0) {
            const double scaled = time_per_agent_s * std::max(1, inst.num_agents());
            run.time_s = run.time_s > 0 ? std::min(run.time_s, scaled) : scaled;
        }
        const Result r = solve(inst, config, run);
        Answer a;
        switch (r.status) {
            case SolveStatus::kOptimal:
                a = plan_answer(r.plan, inst.grid);
                a.plan.status = "optimal";
                a.plan.soc = r.soc;
                a.plan.makespan = r.makespan;
                break;
            case SolveStatus::kInfeasible:
                a.kind = Answer::Kind::kNoPlan;
                a.detail = "reported infeasible" +
                           (r.reason.empty() ? std::string() : " (" + r.reason + ")");
                break;
            default:
                a.kind = Answer::Kind::kLimit;
                a.lower_bound = r.lower_bound;
                a.detail = std::string(to_string(r.status)) + ", lower bound " +
                           std::to_string(r.lower_bound);
                break;
        }
        a.runtime_s = r.runtime_s;
        return a;
    };
}

std::vector<std::pair<std::string, Solver>> variant_solvers(const std::vector<std::string>& names,
                                                            const Limits& limits,
                                                            double time_per_agent_s) {
    std::vector<std::pair<std::string, Solver>> out;
    for (const std::string& name : names) {
        std::string why;
        const std::optional<SolverConfig> config = config_from_name(name, &why);
        if (!config) throw std::invalid_argument("unknown solver variant '" + name + "': " + why);
        out.emplace_back(config->name(), variant_solver(*config, limits, time_per_agent_s));
    }
    return out;
}

}  // namespace hocbs::audit
