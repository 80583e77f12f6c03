// `hocbs audit claim -m MAP -a SCEN -k K --plan PLAN`: audits one optimality claim
// (audit/claim.hpp): confirmed, refuted with a cheaper plan, or undecided, optionally
// with a certificate of the verdict.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <mapfv/certify.hpp>
#include <mapfv/grid.hpp>
#include <mapfv/input_error.hpp>
#include <nlohmann/json.hpp>

#include "audit/claim.hpp"
#include "audit/command_solver.hpp"
#include "audit/solver_audit.hpp"
#include "audit/validation.hpp"
#include "cli/commands.hpp"
#include "cli/numbers.hpp"
#include "ct/proof_log.hpp"
#include "ct/solver_config.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"
#include "io/output_files.hpp"

namespace hocbs::cli {

namespace {

namespace fs = std::filesystem;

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
std::string write_claim_certificate(ProofLog& proof, const audit::ClaimResult& r,
                                    const mapfv::Plan& plan, const Instance& instance,
                                    const ClaimCliOptions& opt) {
    if (!r.searched || r.search.proof_tree != ProofLog::kMainTree)
        return "no certificate: the search made no tree";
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
    } else if (r.search.status == SolveStatus::kTimeout ||
               r.search.status == SolveStatus::kNodeLimit) {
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
    const mapfv::cert::CertifyResult checked = mapfv::cert::certify_files(
        opt.certificate, opt.map, opt.scen, static_cast<std::size_t>(opt.k), co);
    return "certificate: " + opt.certificate + " (" + what +
           "); mapf-certify: " + checked.summary();
}

// PLAN's directory / STEM.cheaper[-N]EXT, a name no file has.
fs::path fresh_witness_path(const fs::path& plan) {
    const fs::path dir = plan.parent_path();
    for (int n = 1;; ++n) {
        const fs::path p =
            dir / (plan.stem().string() + ".cheaper" + (n == 1 ? "" : "-" + std::to_string(n)) +
                   (plan.has_extension() ? plan.extension().string() : ".txt"));
        if (!fs::exists(p)) return p;
    }
}

int run_claim(const ClaimCliOptions& given) {
    ClaimCliOptions opt = given;
    if (!opt.preset.empty()) {
        const audit::SolverPreset* preset = audit::find_preset(opt.preset);
        if (!preset)
            return bad_input("--preset: unknown solver '" + opt.preset +
                             "' (known: " + audit::preset_names() + ")");
        if (opt.blocked.empty()) opt.blocked = preset->blocked;
        if (opt.format.empty()) opt.format = mapfv::to_string(preset->format);
    }
    if (opt.blocked.empty()) opt.blocked = MapReadOptions{}.blocked;
    if (opt.format.empty()) opt.format = "auto";
    const std::optional<mapfv::PlanFormat> format = mapfv::plan_format_from_string(opt.format);
    if (!format)
        return bad_input("--format: expected auto, json, lacam, cbsh or tracker, got '" +
                         opt.format + "'");
    std::string why;
    const std::optional<SolverConfig> config = config_from_name(opt.solver, &why);
    if (!config) return bad_input("--solver: unknown variant '" + opt.solver + "': " + why);
    Instance instance = read_instance(opt.map, opt.scen, opt.k, MapReadOptions{opt.blocked});
    mapfv::Plan plan;
    try {
        mapfv::ReadOptions ro;
        ro.format = *format;
        for (Cell c : instance.starts)
            ro.starts.push_back({instance.grid.point(c).x, instance.grid.point(c).y});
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
            blocked_warning =
                "a cbsh-format plan (CBSH2-RTC, EECBS: every character but '.' blocked) judged "
                "with " +
                std::to_string(total) + (total == 1 ? " cell" : " cells") +
                " free that they block (" + mapfv::describe(differ) +
                "); use --preset cbsh2rtc or --blocked '" + std::string(mapfv::kCbshBlocked) +
                "' to judge it as its solver read the map";
    }
    if (!blocked_warning.empty() && !opt.json)
        std::cerr << "hocbs: warning: " << blocked_warning << '\n';
    const audit::ClaimResult r = audit::audit_claim(instance, plan, co);
    std::string certificate_note;
    if (proof) certificate_note = write_claim_certificate(*proof, r, plan, instance, opt);
    std::string witness_file;
    if (r.witness) {
        const fs::path out =
            opt.witness.empty() ? fresh_witness_path(opt.plan) : fs::path(opt.witness);
        mapfv::WriteOptions wo;
        wo.starts = to_mapfv(instance).starts;
        wo.goals = to_mapfv(instance).goals;
        wo.map_file = fs::path(opt.map).filename().string();
        wo.solver = "hocbs-" + r.search.solver;
        std::ofstream f(out, std::ios::binary);
        f << mapfv::write_plan(
            *r.witness,
            plan.format == mapfv::PlanFormat::automatic ? mapfv::PlanFormat::json : plan.format,
            wo);
        if (!f) return bad_input(out.string() + ": cannot write file");
        witness_file = out.string();
    }
    auto opt_num = [](const std::optional<std::int64_t>& v) {
        return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    };
    if (opt.json) {
        nlohmann::json j = {
            {"verdict", audit::to_string(r.verdict)},
            {"message", r.message},
            {"plan_valid", r.report.valid()},
            {"plan_soc", opt_num(r.plan_soc)},
            {"claimed_soc", opt_num(r.claimed_soc)},
            {"optimum", opt_num(r.optimum)},
            {"lower_bound", r.lower_bound},
            {"decided_by", r.decided_by},
            {"solver", r.searched ? nlohmann::json(r.search.solver) : nlohmann::json(nullptr)},
            {"solver_status",
             r.searched ? nlohmann::json(to_string(r.search.status)) : nlohmann::json(nullptr)},
            {"oracle_status", r.oracle_run ? nlohmann::json(mapfv::to_string(r.oracle.status))
                                           : nlohmann::json(nullptr)},
            {"witness",
             witness_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(witness_file)},
            {"certificate",
             certificate_note.empty() ? nlohmann::json(nullptr) : nlohmann::json(certificate_note)},
            {"warnings", blocked_warning.empty() ? nlohmann::json::array()
                                                 : nlohmann::json::array({blocked_warning})}};
        if (!r.report.valid()) j["report"] = nlohmann::json::parse(mapfv::report_to_json(r.report));
        std::cout << j.dump(2) << '\n';
    } else {
        std::cout << "plan: " << opt.plan << " (" << mapfv::to_string(plan.format) << "), ";
        if (r.report.valid())
            std::cout << "valid, SOC " << *r.report.soc << ", makespan "
                      << r.report.makespan.value_or(-1);
        else
            std::cout << "INVALID: " << first_violation(r.report);
        std::cout << '\n';
        if (r.searched)
            std::cout << "search: " << r.search.solver << " " << to_string(r.search.status)
                      << (r.search.status == SolveStatus::kOptimal
                              ? " soc=" + std::to_string(r.search.soc)
                              : " lower_bound=" + std::to_string(r.search.lower_bound))
                      << " in " << r.search.runtime_s << " s\n";
        if (r.oracle_run)
            std::cout << "oracle: " << mapfv::to_string(r.oracle.status)
                      << (r.oracle.status == mapfv::OracleStatus::optimal
                              ? " soc=" + std::to_string(r.oracle.soc)
                              : "")
                      << '\n';
        std::cout << audit::to_string(r.verdict) << ": " << r.message << '\n';
        if (!witness_file.empty())
            std::cout << "witness (a cheaper plan): " << witness_file << '\n';
        if (!certificate_note.empty()) std::cout << certificate_note << '\n';
    }
    switch (r.verdict) {
        case audit::ClaimVerdict::kConfirmed:
            return kExitOk;
        case audit::ClaimVerdict::kUndecided:
            return kExitLimit;
        default:
            return kExitFailure;
    }
}

}  // namespace

std::pair<CLI::App*, Action> add_audit_claim(CLI::App* audit) {
    auto cl = std::make_shared<ClaimCliOptions>();
    CLI::App* ca = audit->add_subcommand(
        "claim", "Audit an optimality claim: is this plan optimal for this instance?");
    ca->add_option("-m,--map", cl->map, "MovingAI .map file")->required();
    ca->add_option("-a,--agents", cl->scen, "MovingAI .scen file")->required();
    add_whole(ca, "-k,--num-agents", cl->k, "Number of agents (the first k rows)", agents_range())
        ->required();
    ca->add_option("--plan", cl->plan, "The solver's plan (json, lacam, cbsh or tracker)")
        ->required();
    add_whole(ca, "--claimed-soc", cl->claimed_soc,
              "The SOC claimed optimal (default: the plan's own)",
              {0, std::uint64_t{1} << 62, "time steps"});
    ca->add_option(
        "--format", cl->format,
        "Plan format: auto, json, lacam, cbsh, tracker (default: the preset's, or auto)");
    ca->add_option("--blocked", cl->blocked,
                   "Map characters that are obstacles (default: the preset's, or '" +
                       MapReadOptions{}.blocked + "')");
    ca->add_option("--preset", cl->preset,
                   "The solver that wrote the plan (cbsh2rtc, eecbs, lacam3): its blocked cells "
                   "and plan format");
    ca->add_option("--solver", cl->solver, "Variant computing the optimum")->capture_default_str();
    add_real(ca, "-t,--time-limit", cl->time_s, "Time limit of the search in seconds",
             seconds_range())
        ->capture_default_str();
    add_whole(ca, "--node-limit", cl->node_limit, "Limit on CT nodes expanded", node_limit_range());
    ca->add_option("--witness", cl->witness,
                   "Where to write a cheaper plan (default: PLAN.cheaper.EXT beside it)");
    ca->add_option(
        "--certificate", cl->certificate,
        "Write a certificate of the verdict for mapf-certify (optimal, or the lower bound)");
    ca->add_flag("--no-oracle", cl->no_oracle, "Do not run the exact oracle");
    ca->add_flag("--json", cl->json, "Machine-readable report");
    return {ca, [cl] { return run_claim(*cl); }};
}

}  // namespace hocbs::cli
