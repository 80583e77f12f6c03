// `hocbs audit solver --cmd TEMPLATE | --preset NAME --bin PATH`: property-tests an
// external solver by its command line on tiny instances against the exact oracle
// (audit/solver_audit.hpp), as one campaign (cli/audit_campaign.hpp).
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "audit/campaign.hpp"
#include "audit/command_solver.hpp"
#include "audit/command_template.hpp"
#include "audit/solver_audit.hpp"
#include "cli/audit_campaign.hpp"
#include "cli/commands.hpp"
#include "cli/numbers.hpp"
#include "process/subprocess.hpp"

namespace hocbs::cli {

namespace {

namespace fs = std::filesystem;

struct SolverAuditOptions : CampaignOptions {
    std::string cmd;
    std::string preset;
    std::string bin;
    std::string format;  // "": the preset's, or auto
    std::string expect;  // "": the preset's, or optimal
    double timeout_s = 10;
};

int run_solver_audit(const SolverAuditOptions& given) {
    SolverAuditOptions opt = given;
    audit::AuditOptions options;
    int rc = 0;
    if (!campaign_limits(opt, options, rc)) return rc;
    const audit::SolverPreset* preset = nullptr;
    if (!opt.preset.empty()) {
        preset = audit::find_preset(opt.preset);
        if (!preset)
            return bad_input("--preset: unknown solver '" + opt.preset +
                             "' (known: " + audit::preset_names() + ")");
        if (opt.cmd.empty()) opt.cmd = preset->command_template;
        if (opt.format.empty()) opt.format = mapfv::to_string(preset->format);
        if (opt.expect.empty()) opt.expect = preset->expect;
    }
    if (opt.cmd.empty())
        return bad_input(
            "audit solver: give the solver's command (--cmd) or a --preset with --bin");
    if (opt.format.empty()) opt.format = "auto";
    if (opt.expect.empty()) opt.expect = "optimal";
    if (opt.cmd.find("{bin}") != std::string::npos) {
        if (opt.bin.empty())
            return bad_input(
                "--bin: the command template has {bin}: give the solver's program with --bin PATH");
        opt.cmd = audit::replace_all(opt.cmd, "{bin}", process::shell_quote(opt.bin));
    } else if (!opt.bin.empty()) {
        return bad_input("--bin: the command template has no {bin} placeholder to put it in");
    }
    const std::optional<audit::Expectation> expect = audit::parse_expectation(opt.expect);
    if (!expect)
        return bad_input("--expect: expected optimal, feasible or bounded:W with W >= 1, got '" +
                         opt.expect + "'");
    options.expectation = *expect;
    const std::optional<mapfv::PlanFormat> format = mapfv::plan_format_from_string(opt.format);
    if (!format)
        return bad_input("--format: expected auto, json, lacam, cbsh or tracker, got '" +
                         opt.format + "'");
    // A fresh work directory for the runs' files, removed at the end.
    std::string pattern = (fs::temp_directory_path() / "hocbs-audit-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
        return bad_input(pattern + ": cannot create a work directory");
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
        std::cout << "auditing `" << opt.cmd << "`: " << opt.count << " tiny instances (seed "
                  << opt.seed << ", up to " << opt.max_agents << " agents, grids up to "
                  << opt.max_size << "), expect " << audit::to_string(*expect) << ", timeout "
                  << opt.timeout_s << " s per run\n";
    auto replay = [&](const audit::Counterexample& c) {
        return audit::expand_command(opt.cmd, "{prefix}.map", "{prefix}.scen",
                                     c.instance.num_agents(), "{prefix}.out.txt", opt.timeout_s);
    };
    return run_campaign({{"`" + opt.cmd + "`", solver}}, options, opt, "counterexample", replay,
                        true);
}

}  // namespace

std::pair<CLI::App*, Action> add_audit_solver(CLI::App* audit) {
    auto so = std::make_shared<SolverAuditOptions>();
    CLI::App* sv = audit->add_subcommand(
        "solver",
        "Property-test an external MAPF solver on tiny instances against the exact oracle");
    sv->add_option("--cmd", so->cmd,
                   "Shell command template with {map} {scen} {k} {out} {time} (also {time_ceil} "
                   "{time_ms} {bin}), "
                   "e.g. './lacam -m {map} -i {scen} -N {k} -o {out} -t {time_ceil}'");
    sv->add_option("--preset", so->preset,
                   "A known solver's command, plan format, promise and timeout messages: cbsh2rtc, "
                   "eecbs, lacam3 "
                   "(with --bin)");
    sv->add_option("--bin", so->bin,
                   "The solver's program, for {bin} in the command (with --preset)");
    sv->add_option("--format", so->format,
                   "Plan format the solver writes: auto, json, lacam, cbsh, tracker (default: the "
                   "preset's, or auto)");
    sv->add_option(
        "--expect", so->expect,
        "optimal, bounded:W (SOC <= W x optimum) or feasible (default: the preset's, or optimal)");
    add_real(sv, "--timeout-per-run", so->timeout_s,
             "Seconds per run ({time}); killed a little later", seconds_range())
        ->capture_default_str();
    add_campaign_options(
        sv, *so, "Save the shrunk counterexample here (.map, .scen, plan, report, optimal plan)");
    return {sv, [so] { return run_solver_audit(*so); }};
}

}  // namespace hocbs::cli
