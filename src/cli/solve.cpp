// `hocbs solve`: solves an instance with one variant and writes the result.
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"
#include "io/plan_writers.hpp"

namespace hocbs::cli {

namespace {
struct SolveOptions {
    std::string map;
    std::string scen;
    int k = 0;
    double time_s = 60;
    std::string solver = default_variant();
    std::uint64_t seed = 0;
    long long node_limit = -1;
    long long memory_mb = 8192;
    std::string output;
    std::string paths;
    std::string format = "json";
    std::string blocked = MapReadOptions{}.blocked;
    bool quiet = false;
};

void write_file(const std::string& path, const std::function<void(std::ostream&)>& write) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw InputError(path, 0, "cannot write file");
    write(out);
    if (!out) throw InputError(path, 0, "cannot write file");
}

std::string variant_list() {
    std::string out;
    for (const std::string& n : variant_names()) out += (out.empty() ? "" : ", ") + n;
    return out;
}
}  // namespace

Action add_solve(CLI::App& app) {
    auto opt = std::make_shared<SolveOptions>();
    CLI::App* sub = app.add_subcommand("solve", "Solve an instance optimally");
    sub->add_option("-m,--map", opt->map, "MovingAI .map file")->required();
    sub->add_option("-a,--agents", opt->scen, "MovingAI .scen file")->required();
    sub->add_option("-k,--num-agents", opt->k, "Number of agents (the first k rows)")
        ->required()
        ->check(CLI::PositiveNumber);
    sub->add_option("-t,--time-limit", opt->time_s, "Time limit in seconds")->capture_default_str();
    sub->add_option("--solver", opt->solver, "Variant: " + variant_list())->capture_default_str();
    sub->add_option("--seed", opt->seed, "Seed for tie-breaking among equal conflicts (0: none)");
    sub->add_option("--node-limit", opt->node_limit, "Limit on CT nodes expanded");
    sub->add_option("--memory-limit", opt->memory_mb, "Memory limit in MB")->capture_default_str();
    sub->add_option("-o,--output", opt->output, "Write the result as JSON to this file");
    sub->add_option("--paths", opt->paths, "Write the plan to this file (see --format)");
    sub->add_option("--format", opt->format, "Plan format of --paths: json, lacam, cbsh, tracker")
        ->check(CLI::IsMember({"json", "lacam", "cbsh", "tracker"}))
        ->capture_default_str();
    sub->add_option("--blocked", opt->blocked, "Map characters that are obstacles")
        ->capture_default_str();
    sub->add_flag("-q,--quiet", opt->quiet, "Print nothing on stdout");
    return [opt] {
        const std::optional<SolverConfig> config = config_from_name(opt->solver);
        if (!config) {
            std::cerr << "hocbs: unknown solver '" << opt->solver << "' (known: " << variant_list()
                      << ")\n";
            return kExitBadInput;
        }
        const Instance instance =
            read_instance(opt->map, opt->scen, opt->k, MapReadOptions{opt->blocked});
        Limits limits;
        limits.time_s = opt->time_s;
        if (opt->node_limit >= 0) limits.node_limit = opt->node_limit;
        limits.memory_mb = opt->memory_mb;
        limits.seed = opt->seed;
        const Result result = solve(instance, *config, limits);
        if (!opt->output.empty())
            write_file(opt->output, [&](std::ostream& out) { write_plan(out, PlanFormat::kJson, result, instance); });
        if (!opt->paths.empty())
            write_file(opt->paths, [&](std::ostream& out) {
                write_plan(out, *plan_format_from_name(opt->format), result, instance);
            });
        if (!opt->quiet) {
            std::cout << result.solver << ": " << to_string(result.status);
            if (result.status == SolveStatus::kOptimal)
                std::cout << " soc=" << result.soc << " makespan=" << result.makespan;
            else
                std::cout << " lower_bound=" << result.lower_bound;
            if (!result.reason.empty()) std::cout << " (" << result.reason << ")";
            std::cout << " runtime=" << result.runtime_s << "s ct_expanded="
                      << result.stats.ct_expanded << " ct_generated=" << result.stats.ct_generated
                      << " ll_expanded=" << result.stats.ll_expanded;
            if (config->is_unsafe()) std::cout << " [UNSAFE reproduction: may lose solutions]";
            std::cout << '\n';
        }
        switch (result.status) {
            case SolveStatus::kOptimal: return kExitOk;
            case SolveStatus::kInfeasible: return kExitInfeasible;
            default: return kExitLimit;
        }
    };
}

}  // namespace hocbs::cli
