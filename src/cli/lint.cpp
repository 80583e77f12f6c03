// `hocbs lint MAP SCEN [-k K] [--json]`: every problem of an instance, with its file,
// line and severity, and its statistics (audit/lint.hpp). Exit 0 when clean (warnings
// allowed), 1 when it finds an error, 2 when a file cannot be read at all.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "audit/lint.hpp"
#include "cli/commands.hpp"
#include "cli/numbers.hpp"

namespace hocbs::cli {

namespace {
struct LintCliOptions {
    std::string map, scen;
    int k = 0;
    std::string blocked = MapReadOptions{}.blocked;
    bool json = false;
    bool no_feasibility = false;
    bool forbid_rotations = false;
};

std::string percent(double x) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(1) << 100 * x << " %";
    return out.str();
}
}  // namespace

Action add_lint(CLI::App& app) {
    auto opt = std::make_shared<LintCliOptions>();
    CLI::App* sub =
        app.add_subcommand("lint", "Report everything an instance (map + scenario) gets wrong");
    sub->add_option("map", opt->map, "MovingAI .map file")->required();
    sub->add_option("scen", opt->scen, "MovingAI .scen file")->required();
    CLI::Option* k = add_whole(sub, "-k,--num-agents", opt->k,
                               "The first k rows are the agents (default: all)", agents_range());
    sub->add_option("--blocked", opt->blocked, "Map characters that are obstacles")
        ->capture_default_str();
    sub->add_flag("--json", opt->json, "Machine-readable report");
    sub->add_flag("--no-feasibility", opt->no_feasibility, "Skip the exact feasibility test");
    sub->add_flag(
        "--forbid-rotations,--forbid-following", opt->forbid_rotations,
        "Decide feasibility for mapf-validate's --forbid-rotations (or --forbid-following) model: "
        "one agent moves into an empty cell at a time");
    return [opt, k] {
        audit::LintOptions lo;
        if (k->count() > 0) lo.k = opt->k;
        lo.map.blocked = opt->blocked;
        lo.feasibility = !opt->no_feasibility;
        if (opt->forbid_rotations) lo.motion = MotionModel::kNoRotations;
        const audit::LintReport r = audit::lint_instance(opt->map, opt->scen, lo);
        const audit::LintStats& s = r.stats;
        if (opt->json) {
            nlohmann::ordered_json j;
            j["verdict"] = r.unreadable ? "unreadable"
                           : r.clean()  ? (r.warnings() ? "warnings" : "clean")
                                        : "errors";
            j["errors"] = r.errors();
            j["warnings"] = r.warnings();
            nlohmann::ordered_json findings = nlohmann::ordered_json::array();
            for (const audit::LintFinding& f : r.findings)
                findings.push_back({{"severity", audit::to_string(f.severity)},
                                    {"file", f.file},
                                    {"line", f.line},
                                    {"code", f.code},
                                    {"message", f.message},
                                    {"agents", f.agents}});
            j["findings"] = std::move(findings);
            j["stats"] = {{"width", s.width},
                          {"height", s.height},
                          {"cells", s.cells},
                          {"free_cells", s.free_cells},
                          {"obstacle_ratio", s.obstacle_ratio},
                          {"components", s.components},
                          {"rows", s.rows},
                          {"agents", s.agents},
                          {"agent_density", s.agent_density},
                          {"sum_of_distances", s.sum_of_distances < 0
                                                   ? nlohmann::ordered_json(nullptr)
                                                   : nlohmann::ordered_json(s.sum_of_distances)}};
            std::cout << j.dump(2) << '\n';
        } else {
            for (const audit::LintFinding& f : r.findings) {
                std::cout << f.file;
                if (f.line > 0) std::cout << ':' << f.line;
                std::cout << ": " << audit::to_string(f.severity) << ": " << f.message << " ["
                          << f.code << "]\n";
            }
            if (s.width > 0) {
                std::cout << "map: " << s.width << "x" << s.height << ", " << s.free_cells
                          << " free cells, obstacles " << percent(s.obstacle_ratio) << ", "
                          << s.components << " connected component"
                          << (s.components == 1 ? "" : "s") << "\n";
                std::cout << "scenario: " << s.rows << (s.rows == 1 ? " row, " : " rows, ")
                          << s.agents << (s.agents == 1 ? " agent" : " agents") << ", density "
                          << percent(s.agent_density);
                if (s.sum_of_distances >= 0)
                    std::cout << ", sum of distances " << s.sum_of_distances;
                std::cout << '\n';
            }
            std::cout << (r.unreadable ? "unreadable"
                          : r.clean()  ? "clean"
                                       : "errors")
                      << ": " << r.errors() << " error" << (r.errors() == 1 ? "" : "s") << ", "
                      << r.warnings() << " warning" << (r.warnings() == 1 ? "" : "s") << '\n';
        }
        return r.unreadable ? kExitBadInput : r.clean() ? kExitOk : kExitFailure;
    };
}

}  // namespace hocbs::cli
