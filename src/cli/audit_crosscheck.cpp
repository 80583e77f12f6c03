// `hocbs audit crosscheck [--solvers A,B]`: runs hocbs's variants against the exact
// oracle on tiny instances (optimal, complete, valid), as one campaign
// (cli/audit_campaign.hpp).
#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "audit/campaign.hpp"
#include "audit/command_solver.hpp"
#include "audit/solver_audit.hpp"
#include "cli/audit_campaign.hpp"
#include "cli/commands.hpp"
#include "cli/numbers.hpp"
#include "ct/solver_config.hpp"

namespace hocbs::cli {

namespace {

// Sized for CI (docs/auditing.md): 300 instances x 20 variants in well under three
// minutes on two cores; a stop at a limit is a timeout, never a failure.
struct CrosscheckOptions : CampaignOptions {
    std::string solvers;
    long long node_limit = 5000;
    double time_limit_s = 10;
    double time_per_agent_s = 0.5;
    bool complete = false;
};

int run_crosscheck(const CrosscheckOptions& opt) {
    audit::AuditOptions options;
    int rc = 0;
    if (!campaign_limits(opt, options, rc)) return rc;
    std::vector<std::string> names;
    if (opt.solvers.empty()) {
        names = variant_names();
    } else {
        std::stringstream in(opt.solvers);
        for (std::string n; std::getline(in, n, ',');)
            if (!n.empty()) names.push_back(n);
    }
    if (names.empty()) return bad_input("--solvers: no variant named");
    options.expectation.complete = opt.complete;
    Limits limits;
    limits.node_limit = opt.node_limit;
    limits.time_s = opt.time_limit_s;
    std::vector<std::pair<std::string, audit::Solver>> solvers;
    try {
        solvers = audit::variant_solvers(names, limits, opt.time_per_agent_s);
    } catch (const std::invalid_argument& e) {
        std::string known;
        for (const std::string& n : variant_names()) known += (known.empty() ? "" : ", ") + n;
        return bad_input(std::string("--solvers: ") + e.what() + " (known: " + known + ")");
    }
    if (!opt.json) {
        std::cout << "crosscheck of " << solvers.size() << " variant"
                  << (solvers.size() == 1 ? "" : "s") << " (";
        for (std::size_t i = 0; i < solvers.size(); ++i)
            std::cout << (i ? ", " : "") << solvers[i].first;
        std::cout << ") against the exact oracle: " << opt.count << " tiny instances (seed "
                  << opt.seed << "), node limit " << opt.node_limit << ", time limit "
                  << (opt.time_per_agent_s > 0
                          ? audit::format_seconds(opt.time_per_agent_s) + " s per agent, at most "
                          : "")
                  << audit::format_seconds(opt.time_limit_s) << " s, " << opt.jobs
                  << (opt.jobs == 1 ? " job\n" : " jobs\n");
    }
    auto replay = [&](const audit::Counterexample& c) {
        return "hocbs solve -m {prefix}.map -a {prefix}.scen -k " +
               std::to_string(c.instance.num_agents()) + " --solver '" + c.solver +
               "' --node-limit " + std::to_string(opt.node_limit);
    };
    return run_campaign(solvers, options, opt, "crosscheck-{solver}", replay, false);
}

}  // namespace

std::pair<CLI::App*, Action> add_audit_crosscheck(CLI::App* audit) {
    auto cc = std::make_shared<CrosscheckOptions>();
    cc->count = 50;
    cc->jobs = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 256u));
    cc->keep = "instances/regression";
    CLI::App* cr = audit->add_subcommand("crosscheck",
                                         "Check hocbs variants against the exact oracle on tiny "
                                         "instances (optimal, complete, valid)");
    cr->add_option("--solvers", cc->solvers,
                   "Comma-separated variants (default: every variant in the table)");
    add_whole(cr, "--node-limit", cc->node_limit,
              "CT nodes per solve (a stop there is a timeout, not a failure)", node_limit_range())
        ->capture_default_str();
    add_real(cr, "--time-limit", cc->time_limit_s, "Seconds per solve, at most", seconds_range())
        ->capture_default_str();
    add_real(cr, "--time-per-agent", cc->time_per_agent_s,
             "Seconds per solve and agent (a run's limit scales with its instance; 0: --time-limit "
             "alone)",
             {0, kMaxSeconds, false, "seconds"})
        ->capture_default_str();
    cr->add_flag("--complete", cc->complete,
                 "Completeness: a stop at the node limit on a solvable instance fails");
    add_campaign_options(cr, *cc, "Save the shrunk counterexample here (never overwrites)");
    return {cr, [cc] { return run_crosscheck(*cc); }};
}

}  // namespace hocbs::cli
