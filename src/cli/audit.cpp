// `hocbs audit ...`: the project's checks as a tool. `audit lemmas` checks split rules
// given as data (the paper's transcription, or the solver's own rules); `audit solver`
// property-tests an external solver by its command line; `audit crosscheck` runs the
// hocbs variants against the oracle; `audit claim` audits one optimality claim.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <mapfv/certify.hpp>
#include <mapfv/grid.hpp>
#include <mapfv/input_error.hpp>
#include <nlohmann/json.hpp>

#include "audit/claim.hpp"
#include "audit/lemma_check.hpp"
#include "audit/process.hpp"
#include "audit/rule_spec.hpp"
#include "audit/campaign.hpp"
#include "audit/solver_audit.hpp"
#include "audit/validation.hpp"
#include "ct/proof_log.hpp"
#include "cli/commands.hpp"
#include "io/output_files.hpp"
#include "cli/numbers.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"

namespace hocbs::cli {

namespace {

struct LemmaOptions {
    std::string spec;
    int horizon = 3;
    bool json = false;
};

nlohmann::json counterexample_json(const LemmaCounterexample& c, const Grid& grid) {
    auto cells = [&](const Path& p) {
        nlohmann::json out = nlohmann::json::array();
        for (Cell x : p) out.push_back({grid.point(x).x, grid.point(x).y});
        return out;
    };
    auto cell = [&](Cell x) {
        return x == kNoCell ? nlohmann::json(nullptr) : nlohmann::json({grid.point(x).x, grid.point(x).y});
    };
    return {{"graph", c.graph},
            {"problem", c.problem},
            {"t", c.binding.t},
            {"u", cell(c.binding.u)},
            {"v", cell(c.binding.v)},
            {"v_pre", cell(c.binding.v_pre)},
            {"v_post", cell(c.binding.v_post)},
            {"path_a_i", cells(c.path_i)},
            {"path_a_j", cells(c.path_j)}};
}

int run_lemmas(const LemmaOptions& opt) {
    std::vector<RuleSpec> specs;
    if (opt.spec.empty()) {
        for (const SplitRule* r : solver_split_rules()) specs.push_back({*r, r->safe ? "holds" : "fails"});
    } else {
        specs = read_rule_specs(opt.spec);
    }
    if (specs.empty()) {
        std::cout << "FAILED: no rule was checked: " << opt.spec << " lists none\n";
        return kExitFailure;
    }
    const std::vector<LemmaGraph> graphs = default_lemma_graphs();
    bool all_hold = true;
    nlohmann::json report = nlohmann::json::array();
    for (const RuleSpec& spec : specs) {
        const LemmaVerdict v = check_split_rule(spec.rule, graphs, opt.horizon);
        all_hold = all_hold && v.holds;
        const Grid* grid = nullptr;
        if (v.counterexample)
            for (const LemmaGraph& g : graphs)
                if (g.name == v.counterexample->graph) grid = &g.grid;
        if (opt.json) {
            nlohmann::json j = {{"rule", spec.rule.name},
                                {"verdict", v.holds ? "HOLDS" : "FAILS"},
                                {"expected", spec.expect},
                                {"pairs_checked", v.pairs_checked},
                                {"horizon", opt.horizon}};
            if (v.counterexample) j["counterexample"] = counterexample_json(*v.counterexample, *grid);
            report.push_back(j);
            continue;
        }
        std::cout << spec.rule.name << " (" << (spec.rule.conflict == RuleConflict::kVertex ? "vertex" : "edge")
                  << " conflict, " << spec.rule.children.size() << " children): "
                  << (v.holds ? "HOLDS" : "FAILS");
        if (!spec.expect.empty())
            std::cout << (((spec.expect == "holds") == v.holds) ? "  (as expected)" : "  (UNEXPECTED: expected " + spec.expect + ")");
        std::cout << "  [" << v.pairs_checked << " path pairs, " << graphs.size() << " graphs, horizon "
                  << opt.horizon << "]\n";
        if (v.counterexample) std::cout << v.counterexample->describe(*grid);
    }
    if (opt.json) std::cout << report.dump(2) << '\n';
    return all_hold ? kExitOk : kExitFailure;
}

// ------------------------------------------------------------ audit solver / crosscheck

namespace fs = std::filesystem;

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

struct SolverAuditOptions : CampaignOptions {
    std::string cmd;
    std::string preset;
    std::string bin;
    std::string format;  // "": the preset's, or auto
    std::string expect;  // "": the preset's, or optimal
    double timeout_s = 10;
};

// Sized for CI (docs/auditing.md): 300 instances x 20 variants in well under three
// minutes on two cores; a stop at a limit is a timeout, never a failure.
struct CrosscheckOptions : CampaignOptions {
    std::string solvers;
    long long node_limit = 5000;
    double time_limit_s = 10;
    double time_per_agent_s = 0.5;
    bool complete = false;
};

int bad_input(const std::string& message) {
    std::cerr << "hocbs: " << message << '\n';
    return kExitBadInput;
}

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
            line << "shrinking the failure: " << p.done << " attempts, " << static_cast<int>(p.elapsed_s) << " s";
        else
            line << p.done << "/" << p.total << " instances, " << p.passed << " passed, " << p.timeouts
                 << " timeouts, " << static_cast<int>(p.elapsed_s) << " s";
        if (tty_) std::cerr << "\r" << line.str() << "\033[K" << std::flush;
        else std::cerr << line.str() << '\n';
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

nlohmann::json counterexample_json(const audit::Counterexample& c, const std::vector<fs::path>& kept) {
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
nlohmann::json report_json(const audit::AuditReport& r, const std::vector<std::vector<fs::path>>& kept) {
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
    j["result"] = r.failures > 0 ? "failed" : r.tried == 0 ? "nothing_checked" : r.timeouts > 0 ? "timeouts" : "passed";
    if (const std::string why = r.nothing_checked(); !why.empty()) j["reason"] = why;
    nlohmann::json cases = nlohmann::json::array();
    auto opt = [](const std::optional<long long>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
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
        all.push_back(counterexample_json(r.counterexamples[i], i < kept.size() ? kept[i] : std::vector<fs::path>{}));
    if (!all.empty()) j["counterexample"] = all.front();  // the first failure (as before --keep-going)
    j["counterexamples"] = std::move(all);
    return j;
}

// Runs a campaign, prints the summary and saves the counterexamples; the exit code.
int run_campaign(const std::vector<std::pair<std::string, audit::Solver>>& solvers, audit::AuditOptions options,
                 const CampaignOptions& opt, const std::string& stem,
                 const std::function<std::string(const audit::Counterexample&)>& replay, bool timeouts_fail) {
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
                for (char ch : c.solver) s += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '-';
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
                      : report.timeouts > 0 && timeouts_fail          ? "TIMEOUTS"
                                                                      : "PASSED")
                  << ": " << report.describe();
        for (std::size_t i = 0; i < report.counterexamples.size(); ++i) {
            const audit::Counterexample& c = report.counterexamples[i];
            if (i < kept.size()) {
                std::cout << "kept:";
                for (const fs::path& p : kept[i]) std::cout << ' ' << p.string();
                std::cout << '\n';
            } else if (i == 0) {
                std::cout << "(use --keep DIR to save it with the solver's plan, the validator's report and the "
                             "optimal plan)\n";
            }
            const std::string where = i < kept.size() ? fs::path(kept[i].front()).replace_extension().string()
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
        rc = bad_input("--max-size: expected WxH with 1 <= W, H <= 6 and at least 2 cells, got '" + opt.max_size + "'");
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
    add_whole(sub, "--seed", opt.seed, "Campaign seed (case i of seed S is always the same instance)", seed_range())
        ->capture_default_str();
    add_whole(sub, "--max-agents", opt.max_agents, "At most this many agents", {1, 5, "agents"})
        ->capture_default_str();
    sub->add_option("--max-size", opt.max_size, "Largest grid, WxH (at most 6x6)")->capture_default_str();
    add_real(sub, "--time-budget", opt.time_budget_s, "Stop starting new instances after this many seconds (0: none)",
             {0, kMaxSeconds, false, "seconds"});
    sub->add_option("--keep", opt.keep, keep_help);
    add_whole(sub, "--shrink-attempts", opt.shrink_attempts, "Solver runs spent on shrinking a failure",
              {0, 1'000'000, "runs"})
        ->capture_default_str();
    sub->add_flag("--no-shrink", opt.no_shrink, "Keep the first failing instance as generated");
    sub->add_flag("--keep-going", opt.keep_going,
                  "Do not stop at the first failure: collect every failure class and shrink one counterexample of each");
    sub->add_flag("--feasible-only", opt.feasible_only,
                  "Skip instances without solution (for solvers not meant to handle them)");
    add_whole(sub, "-j,--jobs", opt.jobs, "Instances checked in parallel (the report does not depend on it, but for runs stopped by the clock)",
              {1, 256, "jobs"})
        ->capture_default_str();
    sub->add_flag("--json", opt.json, "Machine-readable summary on stdout");
    sub->add_flag("-q,--quiet", opt.quiet, "No progress line on stderr");
}

std::string preset_names() {
    std::string names;
    for (const audit::SolverPreset& p : audit::solver_presets()) names += (names.empty() ? "" : ", ") + p.name;
    return names;
}

int run_solver_audit(const SolverAuditOptions& given) {
    SolverAuditOptions opt = given;
    audit::AuditOptions options;
    int rc = 0;
    if (!campaign_limits(opt, options, rc)) return rc;
    const audit::SolverPreset* preset = nullptr;
    if (!opt.preset.empty()) {
        preset = audit::find_preset(opt.preset);
        if (!preset) return bad_input("--preset: unknown solver '" + opt.preset + "' (known: " + preset_names() + ")");
        if (opt.cmd.empty()) opt.cmd = preset->command_template;
        if (opt.format.empty()) opt.format = mapfv::to_string(preset->format);
        if (opt.expect.empty()) opt.expect = preset->expect;
    }
    if (opt.cmd.empty()) return bad_input("audit solver: give the solver's command (--cmd) or a --preset with --bin");
    if (opt.format.empty()) opt.format = "auto";
    if (opt.expect.empty()) opt.expect = "optimal";
    if (opt.cmd.find("{bin}") != std::string::npos) {
        if (opt.bin.empty())
            return bad_input("--bin: the command template has {bin}: give the solver's program with --bin PATH");
        opt.cmd = audit::replace_all(opt.cmd, "{bin}", audit::shell_quote(opt.bin));
    } else if (!opt.bin.empty()) {
        return bad_input("--bin: the command template has no {bin} placeholder to put it in");
    }
    const std::optional<audit::Expectation> expect = audit::parse_expectation(opt.expect);
    if (!expect) return bad_input("--expect: expected optimal, feasible or bounded:W with W >= 1, got '" + opt.expect + "'");
    options.expectation = *expect;
    const std::optional<mapfv::PlanFormat> format = mapfv::plan_format_from_string(opt.format);
    if (!format) return bad_input("--format: expected auto, json, lacam, cbsh or tracker, got '" + opt.format + "'");
    // A fresh work directory for the runs' files, removed at the end.
    std::string pattern = (fs::temp_directory_path() / "hocbs-audit-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) return bad_input(pattern + ": cannot create a work directory");
    const fs::path work = pattern;
    struct Cleanup {
        fs::path dir;
        ~Cleanup() {
            std::error_code ec;
            fs::remove_all(dir, ec);
        }
    } cleanup{work};
    audit::CommandOptions co;
    co.command_template = opt.cmd;
    co.format = *format;
    co.timeout_s = opt.timeout_s;
    co.work_dir = work;
    if (preset) co.timeout_markers = preset->timeout_markers;
    audit::Solver solver;
    try {
        solver = audit::command_solver(co);
    } catch (const std::invalid_argument& e) {
        return bad_input(std::string("--cmd: ") + e.what());
    }
    if (!opt.json)
        std::cout << "auditing `" << opt.cmd << "`: " << opt.count << " tiny instances (seed " << opt.seed
                  << ", up to " << opt.max_agents << " agents, grids up to " << opt.max_size << "), expect "
                  << audit::to_string(*expect) << ", timeout " << opt.timeout_s << " s per run\n";
    auto replay = [&](const audit::Counterexample& c) {
        return audit::expand_command(opt.cmd, "{prefix}.map", "{prefix}.scen", c.instance.num_agents(),
                                     "{prefix}.out.txt", opt.timeout_s);
    };
    return run_campaign({{"`" + opt.cmd + "`", solver}}, options, opt, "counterexample", replay, true);
}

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
        std::cout << "crosscheck of " << solvers.size() << " variant" << (solvers.size() == 1 ? "" : "s") << " (";
        for (std::size_t i = 0; i < solvers.size(); ++i) std::cout << (i ? ", " : "") << solvers[i].first;
        std::cout << ") against the exact oracle: " << opt.count << " tiny instances (seed " << opt.seed
                  << "), node limit " << opt.node_limit << ", time limit "
                  << (opt.time_per_agent_s > 0 ? audit::format_seconds(opt.time_per_agent_s) + " s per agent, at most " : "")
                  << audit::format_seconds(opt.time_limit_s) << " s, " << opt.jobs << (opt.jobs == 1 ? " job\n" : " jobs\n");
    }
    auto replay = [&](const audit::Counterexample& c) {
        return "hocbs solve -m {prefix}.map -a {prefix}.scen -k " + std::to_string(c.instance.num_agents()) +
               " --solver '" + c.solver + "' --node-limit " + std::to_string(opt.node_limit);
    };
    return run_campaign(solvers, options, opt, "crosscheck-{solver}", replay, false);
}

// ------------------------------------------------------------ audit claim

struct ClaimCliOptions {
    std::string map, scen, plan, format, blocked, witness, certificate, preset;
    std::string solver = default_variant();
    int k = 0;
    std::optional<std::int64_t> claimed_soc;
    double time_s = 60;
    long long node_limit = -1;
    bool no_oracle = false;
    bool json = false;
};

// The certificate of an audited claim (docs/certificates.md): for `confirmed`, the
// claimed plan proved optimal; for `refuted`, hocbs's cheaper plan proved optimal; for
// `undecided` (or a claim the oracle alone decided), the search's lower bound. Returns
// what was written, for the report.
std::string write_claim_certificate(ProofLog& proof, const audit::ClaimResult& r, const mapfv::Plan& plan,
                                    const Instance& instance, const ClaimCliOptions& opt) {
    if (!r.searched || r.search.proof_tree != ProofLog::kMainTree) return "no certificate: the search made no tree";
    std::string what;
    if (r.search.status == SolveStatus::kOptimal && r.verdict == audit::ClaimVerdict::kConfirmed) {
        Plan paths;
        for (const mapfv::Path& p : plan.paths) {
            Path cells;
            for (const mapfv::Cell& c : p) cells.push_back(instance.grid.cell(c.x, c.y));
            paths.push_back(std::move(cells));
        }
        proof.claim_optimal(r.search.soc, paths);
        what = "the claimed plan is optimal, SOC " + std::to_string(r.search.soc);
    } else if (r.search.status == SolveStatus::kOptimal) {
        proof.claim_optimal(r.search.soc, r.search.plan);
        what = "the optimum is " + std::to_string(r.search.soc);
    } else if (r.search.status == SolveStatus::kTimeout || r.search.status == SolveStatus::kNodeLimit) {
        proof.claim_lower_bound(r.search.lower_bound);
        what = "SOC >= " + std::to_string(r.search.lower_bound);
    } else {
        return "no certificate: a " + std::string(to_string(r.search.status)) + " search has none";
    }
    std::ostringstream text;
    proof.write(text, "hocbs 0.1.0 " + r.search.solver);
    write_file_atomically(opt.certificate, text.str());
    // Checked at once by the independent checker (the one a third party runs).
    mapfv::cert::CertifyOptions co;
    const mapfv::cert::CertifyResult checked =
        mapfv::cert::certify_files(opt.certificate, opt.map, opt.scen, static_cast<std::size_t>(opt.k), co);
    return "certificate: " + opt.certificate + " (" + what + "); mapf-certify: " + checked.summary();
}

// PLAN's directory / STEM.cheaper[-N]EXT, a name no file has.
fs::path fresh_witness_path(const fs::path& plan) {
    const fs::path dir = plan.parent_path();
    for (int n = 1;; ++n) {
        const fs::path p = dir / (plan.stem().string() + ".cheaper" + (n == 1 ? "" : "-" + std::to_string(n)) +
                                  (plan.has_extension() ? plan.extension().string() : ".txt"));
        if (!fs::exists(p)) return p;
    }
}

int run_claim(const ClaimCliOptions& given) {
    ClaimCliOptions opt = given;
    if (!opt.preset.empty()) {
        const audit::SolverPreset* preset = audit::find_preset(opt.preset);
        if (!preset) return bad_input("--preset: unknown solver '" + opt.preset + "' (known: " + preset_names() + ")");
        if (opt.blocked.empty()) opt.blocked = preset->blocked;
        if (opt.format.empty()) opt.format = mapfv::to_string(preset->format);
    }
    if (opt.blocked.empty()) opt.blocked = MapReadOptions{}.blocked;
    if (opt.format.empty()) opt.format = "auto";
    const std::optional<mapfv::PlanFormat> format = mapfv::plan_format_from_string(opt.format);
    if (!format) return bad_input("--format: expected auto, json, lacam, cbsh or tracker, got '" + opt.format + "'");
    std::string why;
    const std::optional<SolverConfig> config = config_from_name(opt.solver, &why);
    if (!config) return bad_input("--solver: unknown variant '" + opt.solver + "': " + why);
    Instance instance = read_instance(opt.map, opt.scen, opt.k, MapReadOptions{opt.blocked});
    mapfv::Plan plan;
    try {
        mapfv::ReadOptions ro;
        ro.format = *format;
        for (Cell c : instance.starts) ro.starts.push_back({instance.grid.point(c).x, instance.grid.point(c).y});
        plan = mapfv::read_plan(opt.plan, ro);
    } catch (const mapfv::InputError& e) {
        return bad_input(e.what());
    }
    refuse_to_overwrite_inputs({opt.witness, opt.certificate}, {opt.map, opt.scen, opt.plan});
    if (!opt.witness.empty() && fs::exists(fs::symlink_status(opt.witness)))
        return bad_input(opt.witness + ": the witness file exists; it is not overwritten");
    audit::ClaimOptions co;
    co.claimed_soc = opt.claimed_soc;
    co.variant = opt.solver;
    co.limits.time_s = opt.time_s;
    if (opt.node_limit >= 0) co.limits.node_limit = opt.node_limit;
    co.use_oracle = !opt.no_oracle;
    std::optional<ProofLog> proof;
    if (!opt.certificate.empty()) {
        proof.emplace(instance, opt.blocked);
        co.limits.proof = &*proof;
    }
    // A CBSH2-RTC/EECBS plan judged with cells free that those solvers block: a correct
    // optimum of theirs looks suboptimal here (docs/auditing.md, "Blocked cells").
    std::string blocked_warning;
    if (plan.format == mapfv::PlanFormat::cbsh) {
        mapfv::MapOptions mo;
        mo.blocked = opt.blocked;
        const std::vector<mapfv::SymbolCount> differ =
            mapfv::cells_blocked_differently(mapfv::read_map(opt.map, mo), mapfv::kCbshBlocked);
        const std::size_t total = mapfv::total_cells(differ);
        if (total > 0)
            blocked_warning = "a cbsh-format plan (CBSH2-RTC, EECBS: every character but '.' blocked) judged with " +
                              std::to_string(total) + (total == 1 ? " cell" : " cells") + " free that they block (" +
                              mapfv::describe(differ) + "); use --preset cbsh2rtc or --blocked '" + std::string(mapfv::kCbshBlocked) +
                              "' to judge it as its solver read the map";
    }
    if (!blocked_warning.empty() && !opt.json) std::cerr << "hocbs: warning: " << blocked_warning << '\n';
    const audit::ClaimResult r = audit::audit_claim(instance, plan, co);
    std::string certificate_note;
    if (proof) certificate_note = write_claim_certificate(*proof, r, plan, instance, opt);
    std::string witness_file;
    if (r.witness) {
        const fs::path out = opt.witness.empty() ? fresh_witness_path(opt.plan) : fs::path(opt.witness);
        mapfv::WriteOptions wo;
        wo.starts = to_mapfv(instance).starts;
        wo.goals = to_mapfv(instance).goals;
        wo.map_file = fs::path(opt.map).filename().string();
        wo.solver = "hocbs-" + r.search.solver;
        std::ofstream f(out, std::ios::binary);
        f << mapfv::write_plan(*r.witness, plan.format == mapfv::PlanFormat::automatic ? mapfv::PlanFormat::json : plan.format, wo);
        if (!f) return bad_input(out.string() + ": cannot write file");
        witness_file = out.string();
    }
    auto opt_num = [](const std::optional<std::int64_t>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
    if (opt.json) {
        nlohmann::json j = {{"verdict", audit::to_string(r.verdict)},
                            {"message", r.message},
                            {"plan_valid", r.report.valid()},
                            {"plan_soc", opt_num(r.plan_soc)},
                            {"claimed_soc", opt_num(r.claimed_soc)},
                            {"optimum", opt_num(r.optimum)},
                            {"lower_bound", r.lower_bound},
                            {"decided_by", r.decided_by},
                            {"solver", r.searched ? nlohmann::json(r.search.solver) : nlohmann::json(nullptr)},
                            {"solver_status", r.searched ? nlohmann::json(to_string(r.search.status)) : nlohmann::json(nullptr)},
                            {"oracle_status", r.oracle_run ? nlohmann::json(mapfv::to_string(r.oracle.status)) : nlohmann::json(nullptr)},
                            {"witness", witness_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(witness_file)},
                            {"certificate", certificate_note.empty() ? nlohmann::json(nullptr) : nlohmann::json(certificate_note)},
                            {"warnings", blocked_warning.empty() ? nlohmann::json::array() : nlohmann::json::array({blocked_warning})}};
        if (!r.report.valid()) j["report"] = nlohmann::json::parse(mapfv::report_to_json(r.report));
        std::cout << j.dump(2) << '\n';
    } else {
        std::cout << "plan: " << opt.plan << " (" << mapfv::to_string(plan.format) << "), ";
        if (r.report.valid())
            std::cout << "valid, SOC " << *r.report.soc << ", makespan " << r.report.makespan.value_or(-1);
        else
            std::cout << "INVALID: " << first_violation(r.report);
        std::cout << '\n';
        if (r.searched)
            std::cout << "search: " << r.search.solver << " " << to_string(r.search.status)
                      << (r.search.status == SolveStatus::kOptimal ? " soc=" + std::to_string(r.search.soc)
                                                                   : " lower_bound=" + std::to_string(r.search.lower_bound))
                      << " in " << r.search.runtime_s << " s\n";
        if (r.oracle_run)
            std::cout << "oracle: " << mapfv::to_string(r.oracle.status)
                      << (r.oracle.status == mapfv::OracleStatus::optimal ? " soc=" + std::to_string(r.oracle.soc) : "")
                      << '\n';
        std::cout << audit::to_string(r.verdict) << ": " << r.message << '\n';
        if (!witness_file.empty()) std::cout << "witness (a cheaper plan): " << witness_file << '\n';
        if (!certificate_note.empty()) std::cout << certificate_note << '\n';
    }
    switch (r.verdict) {
        case audit::ClaimVerdict::kConfirmed: return kExitOk;
        case audit::ClaimVerdict::kUndecided: return kExitLimit;
        default: return kExitFailure;
    }
}

}  // namespace

Action add_audit(CLI::App& app) {
    CLI::App* audit = app.add_subcommand("audit", "Audit split rules, solvers and optimality claims");
    audit->require_subcommand(1);
    auto lemmas = std::make_shared<LemmaOptions>();
    CLI::App* l = audit->add_subcommand("lemmas", "Check split rules (no solution lost, conflict excluded) exhaustively on small grids");
    l->add_option("--spec", lemmas->spec, "Rule file (JSON, e.g. instances/lemmas/paper.json); default: the solver's own rules");
    add_whole(l, "--horizon", lemmas->horizon, "Path length in steps", {2, 4, "steps"})->capture_default_str();
    l->add_flag("--json", lemmas->json, "Machine-readable report");

    auto so = std::make_shared<SolverAuditOptions>();
    CLI::App* sv = audit->add_subcommand(
        "solver", "Property-test an external MAPF solver on tiny instances against the exact oracle");
    sv->add_option("--cmd", so->cmd,
                   "Shell command template with {map} {scen} {k} {out} {time} (also {time_ceil} {time_ms} {bin}), "
                   "e.g. './lacam -m {map} -i {scen} -N {k} -o {out} -t {time_ceil}'");
    sv->add_option("--preset", so->preset,
                   "A known solver's command, plan format, promise and timeout messages: cbsh2rtc, eecbs, lacam3 "
                   "(with --bin)");
    sv->add_option("--bin", so->bin, "The solver's program, for {bin} in the command (with --preset)");
    sv->add_option("--format", so->format,
                   "Plan format the solver writes: auto, json, lacam, cbsh, tracker (default: the preset's, or auto)");
    sv->add_option("--expect", so->expect,
                   "optimal, bounded:W (SOC <= W x optimum) or feasible (default: the preset's, or optimal)");
    add_real(sv, "--timeout-per-run", so->timeout_s, "Seconds per run ({time}); killed a little later",
             seconds_range())
        ->capture_default_str();
    add_campaign_options(sv, *so, "Save the shrunk counterexample here (.map, .scen, plan, report, optimal plan)");

    auto cc = std::make_shared<CrosscheckOptions>();
    cc->count = 50;
    cc->jobs = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 256u));
    cc->keep = "instances/regression";
    CLI::App* cr = audit->add_subcommand(
        "crosscheck", "Check hocbs variants against the exact oracle on tiny instances (optimal, complete, valid)");
    cr->add_option("--solvers", cc->solvers, "Comma-separated variants (default: every variant in the table)");
    add_whole(cr, "--node-limit", cc->node_limit, "CT nodes per solve (a stop there is a timeout, not a failure)",
              node_limit_range())
        ->capture_default_str();
    add_real(cr, "--time-limit", cc->time_limit_s, "Seconds per solve, at most", seconds_range())->capture_default_str();
    add_real(cr, "--time-per-agent", cc->time_per_agent_s,
             "Seconds per solve and agent (a run's limit scales with its instance; 0: --time-limit alone)",
             {0, kMaxSeconds, false, "seconds"})
        ->capture_default_str();
    cr->add_flag("--complete", cc->complete, "Completeness: a stop at the node limit on a solvable instance fails");
    add_campaign_options(cr, *cc, "Save the shrunk counterexample here (never overwrites)");

    auto cl = std::make_shared<ClaimCliOptions>();
    CLI::App* ca = audit->add_subcommand("claim", "Audit an optimality claim: is this plan optimal for this instance?");
    ca->add_option("-m,--map", cl->map, "MovingAI .map file")->required();
    ca->add_option("-a,--agents", cl->scen, "MovingAI .scen file")->required();
    add_whole(ca, "-k,--num-agents", cl->k, "Number of agents (the first k rows)", agents_range())->required();
    ca->add_option("--plan", cl->plan, "The solver's plan (json, lacam, cbsh or tracker)")->required();
    add_whole(ca, "--claimed-soc", cl->claimed_soc, "The SOC claimed optimal (default: the plan's own)",
              {0, std::uint64_t{1} << 62, "time steps"});
    ca->add_option("--format", cl->format, "Plan format: auto, json, lacam, cbsh, tracker (default: the preset's, or auto)");
    ca->add_option("--blocked", cl->blocked,
                   "Map characters that are obstacles (default: the preset's, or '" + MapReadOptions{}.blocked + "')");
    ca->add_option("--preset", cl->preset,
                   "The solver that wrote the plan (cbsh2rtc, eecbs, lacam3): its blocked cells and plan format");
    ca->add_option("--solver", cl->solver, "Variant computing the optimum")->capture_default_str();
    add_real(ca, "-t,--time-limit", cl->time_s, "Time limit of the search in seconds", seconds_range())
        ->capture_default_str();
    add_whole(ca, "--node-limit", cl->node_limit, "Limit on CT nodes expanded", node_limit_range());
    ca->add_option("--witness", cl->witness, "Where to write a cheaper plan (default: PLAN.cheaper.EXT beside it)");
    ca->add_option("--certificate", cl->certificate,
                   "Write a certificate of the verdict for mapf-certify (optimal, or the lower bound)");
    ca->add_flag("--no-oracle", cl->no_oracle, "Do not run the exact oracle");
    ca->add_flag("--json", cl->json, "Machine-readable report");

    const auto [generator, run_generator] = add_audit_generator(audit);
    return [audit, l, lemmas, sv, so, cr, cc, ca, cl, generator = generator, run_generator = run_generator]() -> int {
        if (generator->parsed()) return run_generator();
        if (l->parsed()) return run_lemmas(*lemmas);
        if (sv->parsed()) return run_solver_audit(*so);
        if (cr->parsed()) return run_crosscheck(*cc);
        if (ca->parsed()) return run_claim(*cl);
        (void)audit;
        return kExitBadInput;
    };
}

}  // namespace hocbs::cli
