// What `audit solver` and `audit crosscheck` share: a campaign of tiny instances
// (audit/campaign.hpp) with its options, progress line, summary, JSON report and the
// counterexamples it keeps.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "audit/campaign.hpp"

namespace hocbs::cli {

struct CampaignOptions {
    std::size_t count = 100;
    std::uint64_t seed = 1;
    int max_agents = 5;
    std::string max_size = "6x6";
    double time_budget_s = 0;
    std::string keep;
    bool json = false;
    bool quiet = false;
    bool no_shrink = false;
    int shrink_attempts = 300;
    bool keep_going = false;
    bool feasible_only = false;
    int jobs = 1;
};

// The campaign options as the library's (limits, counts, shrinking); false (rc set,
// the message printed) when --max-size is not a size.
bool campaign_limits(const CampaignOptions& opt, audit::AuditOptions& out, int& rc);

// Registers the options every campaign has; `keep_help` describes --keep.
void add_campaign_options(CLI::App* sub, CampaignOptions& opt, const std::string& keep_help);

// Runs a campaign, prints the summary and saves the counterexamples (named after
// `stem`); the exit code.
int run_campaign(const std::vector<std::pair<std::string, audit::Solver>>& solvers,
                 audit::AuditOptions options, const CampaignOptions& opt, const std::string& stem,
                 const std::function<std::string(const audit::Counterexample&)>& replay,
                 bool timeouts_fail);

}  // namespace hocbs::cli
