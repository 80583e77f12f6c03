// What `audit solver` and `audit crosscheck` share (cli/audit_campaign.hpp).
#include "cli/audit_campaign.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "audit/command_template.hpp"
#include "cli/commands.hpp"
#include "cli/numbers.hpp"
#include "io/movingai.hpp"

namespace hocbs::cli {

namespace fs = std::filesystem;

namespace {

// A progress line on stderr, at most once a second (rewritten in place on a terminal,
// one line every ten seconds otherwise).
class ProgressLine {
  public:
    explicit ProgressLine(bool quiet) : quiet_(quiet), tty_(::isatty(2) != 0) {}
    void update(const audit::AuditProgress& p) {
        if (quiet_) return;
        const double every = tty_ ? 1.0 : 10.0;
        if (p.elapsed_s - last_ < every) return;
        last_ = p.elapsed_s;
        std::ostringstream line;
        if (p.shrinking)
            line << "shrinking the failure: " << p.done << " attempts, "
                 << static_cast<int>(p.elapsed_s) << " s";
        else
            line << p.done << "/" << p.total << " instances, " << p.passed << " passed, "
                 << p.timeouts << " timeouts, " << static_cast<int>(p.elapsed_s) << " s";
        if (tty_)
            std::cerr << "\r" << line.str() << "\033[K" << std::flush;
        else
            std::cerr << line.str() << '\n';
        shown_ = true;
    }
    void finish() {
        if (shown_ && tty_) std::cerr << "\r\033[K" << std::flush;
    }

  private:
    bool quiet_, tty_;
    bool shown_ = false;
    double last_ = 0;
};

nlohmann::json counterexample_json(const audit::Counterexample& c,
                                   const std::vector<fs::path>& kept) {
    nlohmann::json files = nlohmann::json::array();
    for (const fs::path& p : kept) files.push_back(p.string());
    return {{"solver", c.solver},
            {"verdict", audit::to_string(c.check.verdict)},
            {"message", c.check.message},
            {"case", c.original.index},
            {"seed", c.original.seed},
            {"kind", audit::to_string(c.original.kind)},
            {"first_verdict", audit::to_string(c.original_check.verdict)},
            {"occurrences", c.occurrences},
            {"agents", c.instance.num_agents()},
            {"free_cells", c.instance.grid.num_free()},
            {"width", c.instance.grid.width()},
            {"height", c.instance.grid.height()},
            {"shrink_attempts", c.shrink_attempts},
            {"map", audit::map_text(c.instance)},
            {"scen", audit::scen_text(c.instance, "counterexample.map")},
            {"kept", files}};
}

// The summary a CI job keeps: counts, per-class counts, every case's outcome, and the
// counterexamples (docs/auditing.md, "The JSON report").
nlohmann::json report_json(const audit::AuditReport& r,
                           const std::vector<std::vector<fs::path>>& kept) {
    nlohmann::json j = {{"asked", r.asked},
                        {"tried", r.tried},
                        {"passed", r.passed},
                        {"timeouts", r.timeouts},
                        {"skipped", r.skipped},
                        {"skipped_infeasible", r.skipped_infeasible},
                        {"failures", r.failures},
                        {"failures_by_class", r.failures_by_class},
                        {"budget_exhausted", r.budget_exhausted},
                        {"stopped_at_failure", r.stopped_at_failure},
                        {"elapsed_s", r.elapsed_s},
                        {"checking_s", r.checking_s},
                        {"instances_per_s", r.throughput()}};
    j["result"] = r.failures > 0   ? "failed"
                  : r.tried == 0   ? "nothing_checked"
                  : r.timeouts > 0 ? "timeouts"
                                   : "passed";
    if (const std::string why = r.nothing_checked(); !why.empty()) j["reason"] = why;
    nlohmann::json cases = nlohmann::json::array();
    auto opt = [](const std::optional<long long>& v) {
        return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    };
    for (const audit::CaseResult& c : r.cases)
        cases.push_back({{"seed", c.seed},
                         {"case", c.index},
                         {"kind", audit::to_string(c.kind)},
                         {"digest", c.digest},
                         {"agents", c.agents},
                         {"width", c.width},
                         {"height", c.height},
                         {"solver", c.solver},
                         {"outcome", audit::to_string(c.verdict)},
                         {"soc", opt(c.soc)},
                         {"optimum", opt(c.optimum)},
                         {"runtime_s", c.runtime_s},
                         {"message", c.message}});
    j["cases"] = std::move(cases);
    nlohmann::json all = nlohmann::json::array();
    for (std::size_t i = 0; i < r.counterexamples.size(); ++i)
        all.push_back(counterexample_json(r.counterexamples[i],
                                          i < kept.size() ? kept[i] : std::vector<fs::path>{}));
    if (!all.empty())
        j["counterexample"] = all.front();  // the first failure (as before --keep-going)
    j["counterexamples"] = std::move(all);
    return j;
}

}  // namespace

// Runs a campaign, prints the summary and saves the counterexamples; the exit code.
int run_campaign(const std::vector<std::pair<std::string, audit::Solver>>& solvers,
                 audit::AuditOptions options, const CampaignOptions& opt, const std::string& stem,
                 const std::function<std::string(const audit::Counterexample&)>& replay,
                 bool timeouts_fail) {
    ProgressLine progress(opt.quiet);
    options.on_progress = [&](const audit::AuditProgress& p) { progress.update(p); };
    const audit::AuditReport report = audit::audit_solvers(solvers, options);
    progress.finish();
    std::vector<std::vector<fs::path>> kept;
    if (!opt.keep.empty()) {
        for (const audit::Counterexample& c : report.counterexamples) {
            std::string name = stem;
            if (name.find("{solver}") != std::string::npos) {
                std::string s;
                for (char ch : c.solver)
                    s += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '-';
                name.replace(name.find("{solver}"), 8, s);
            }
            if (opt.keep_going) name += std::string("-") + audit::to_string(c.check.verdict);
            try {
                kept.push_back(audit::write_counterexample(c, opt.keep, name, replay(c)));
            } catch (const std::exception& e) {
                std::cerr << "hocbs: " << e.what() << '\n';
                return kExitBadInput;
            }
        }
    }
    if (opt.json) {
        std::cout << report_json(report, kept).dump(2) << '\n';
    } else {
        std::cout << (report.failures > 0 || report.tried == 0 ? "FAILED"
                      : report.timeouts > 0 && timeouts_fail   ? "TIMEOUTS"
                                                               : "PASSED")
                  << ": " << report.describe();
        for (std::size_t i = 0; i < report.counterexamples.size(); ++i) {
            const audit::Counterexample& c = report.counterexamples[i];
            if (i < kept.size()) {
                std::cout << "kept:";
                for (const fs::path& p : kept[i]) std::cout << ' ' << p.string();
                std::cout << '\n';
            } else if (i == 0) {
                std::cout << "(use --keep DIR to save it with the solver's plan, the validator's "
                             "report and the "
                             "optimal plan)\n";
            }
            const std::string where = i < kept.size()
                                          ? fs::path(kept[i].front()).replace_extension().string()
                                          : "counterexample";
            std::cout << "replay: " << audit::replace_all(replay(c), "{prefix}", where) << '\n';
        }
    }
    if (report.failures > 0 || report.tried == 0) return kExitFailure;
    if (timeouts_fail && report.timeouts > 0) return kExitLimit;
    return kExitOk;
}

bool campaign_limits(const CampaignOptions& opt, audit::AuditOptions& out, int& rc) {
    const std::optional<audit::TinyLimits> limits = audit::tiny_limits_for_size(opt.max_size);
    if (!limits) {
        rc = bad_input("--max-size: expected WxH with 1 <= W, H <= 6 and at least 2 cells, got '" +
                       opt.max_size + "'");
        return false;
    }
    out.limits = *limits;
    out.limits.max_agents = opt.max_agents;
    out.keep_going = opt.keep_going;
    out.feasible_only = opt.feasible_only;
    out.jobs = opt.jobs;
    out.count = opt.count;
    out.seed = opt.seed;
    out.time_budget_s = opt.time_budget_s;
    out.shrink = !opt.no_shrink;
    out.shrink_options.max_attempts = opt.shrink_attempts;
    return true;
}

void add_campaign_options(CLI::App* sub, CampaignOptions& opt, const std::string& keep_help) {
    add_whole(sub, "--count", opt.count, "Instances to generate (0 checks nothing, which fails)",
              {0, 10'000'000, "instances"})
        ->capture_default_str();
    add_whole(sub, "--seed", opt.seed,
              "Campaign seed (case i of seed S is always the same instance)", seed_range())
        ->capture_default_str();
    add_whole(sub, "--max-agents", opt.max_agents, "At most this many agents", {1, 5, "agents"})
        ->capture_default_str();
    sub->add_option("--max-size", opt.max_size, "Largest grid, WxH (at most 6x6)")
        ->capture_default_str();
    add_real(sub, "--time-budget", opt.time_budget_s,
             "Stop starting new instances after this many seconds (0: none)",
             {0, kMaxSeconds, false, "seconds"});
    sub->add_option("--keep", opt.keep, keep_help);
    add_whole(sub, "--shrink-attempts", opt.shrink_attempts,
              "Solver runs spent on shrinking a failure", {0, 1'000'000, "runs"})
        ->capture_default_str();
    sub->add_flag("--no-shrink", opt.no_shrink, "Keep the first failing instance as generated");
    sub->add_flag("--keep-going", opt.keep_going,
                  "Do not stop at the first failure: collect every failure class and shrink one "
                  "counterexample of each");
    sub->add_flag("--feasible-only", opt.feasible_only,
                  "Skip instances without solution (for solvers not meant to handle them)");
    add_whole(sub, "-j,--jobs", opt.jobs,
              "Instances checked in parallel (the report does not depend on it, but for runs "
              "stopped by the clock)",
              {1, 256, "jobs"})
        ->capture_default_str();
    sub->add_flag("--json", opt.json, "Machine-readable summary on stdout");
    sub->add_flag("-q,--quiet", opt.quiet, "No progress line on stderr");
}

}  // namespace hocbs::cli
