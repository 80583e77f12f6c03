// `hocbs convert`: a plan from one format to another (json, lacam, cbsh, tracker),
// losslessly in the motion; the instance supplies starts/goals where a format lacks them.
// The plan is checked first: an invalid one gets a warning, or with --check is refused.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/numbers.hpp"
#include "convert/plan_convert.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"
#include "io/output_files.hpp"

namespace hocbs::cli {

namespace {
struct ConvertOptions {
    std::string plan;
    std::string from = "auto";
    std::string to;
    std::string map;
    std::string scen;
    int k = 0;
    std::string blocked = MapReadOptions{}.blocked;
    bool flip_up_down = false;
    bool check = false;
    std::string output;
};

// The one-line verdict on an invalid plan: "r.json is not a valid plan for the instance:
// vertex conflict: ..." (without the instance, it says what was checked).
std::string invalid_plan_line(const std::string& file, const PlanCheck& check) {
    return file + " is not a valid plan" + (check.with_instance ? " for the instance" : "") + ": " +
           check.report->violations.front().message +
           (check.with_instance ? "" : " (found without the instance)");
}

}  // namespace

Action add_convert(CLI::App& app) {
    auto opt = std::make_shared<ConvertOptions>();
    CLI::App* sub = app.add_subcommand(
        "convert", "Convert a plan between formats (json, lacam, cbsh, tracker)");
    sub->add_option("plan", opt->plan, "Plan file")->required();
    sub->add_option("--from", opt->from, "Input format: auto, json, lacam, cbsh, tracker")
        ->check(CLI::IsMember({"auto", "json", "lacam", "cbsh", "tracker"}))
        ->capture_default_str();
    sub->add_option("--to", opt->to, "Output format: json, lacam, cbsh, tracker")
        ->required()
        ->check(CLI::IsMember({"json", "lacam", "cbsh", "tracker"}));
    CLI::Option* map = sub->add_option("-m,--map", opt->map, "MovingAI .map file (the instance)");
    CLI::Option* scen = sub->add_option("-a,--agents", opt->scen, "MovingAI .scen file");
    CLI::Option* k = add_whole(sub, "-k,--num-agents", opt->k, "Number of agents", agents_range());
    map->needs(scen)->needs(k);
    scen->needs(map);
    k->needs(map);
    sub->add_option("--blocked", opt->blocked, "Map characters that are obstacles")
        ->capture_default_str();
    sub->add_flag("--flip-up-down", opt->flip_up_down,
                  "MAPF Tracker side: 'u' is y+1 and 'd' is y-1");
    sub->add_flag("--check", opt->check,
                  "Refuse an invalid plan: write nothing and exit 1 (default: warn on stderr "
                  "and write it; without -m/-a/-k only moves, conflicts between agents and "
                  "the file's claims are checked)");
    sub->add_option("-o,--output", opt->output, "Output file (default: standard output)");
    return [opt] {
        refuse_to_overwrite_inputs({opt->output}, {opt->plan, opt->map, opt->scen});
        std::optional<Instance> instance;
        if (!opt->map.empty())
            instance = read_instance(opt->map, opt->scen, opt->k, MapReadOptions{opt->blocked});
        const PlanIoOptions io{instance ? &*instance : nullptr, opt->flip_up_down};
        const mapfv::Plan plan =
            read_plan_file(opt->plan, *mapfv::plan_format_from_string(opt->from), io);
        // Written first: a plan the format cannot hold is bad input (exit 2, one line),
        // whatever the check would say.
        const std::string text =
            write_plan_text(plan, *mapfv::plan_format_from_string(opt->to), opt->plan, io);
        const PlanCheck check = check_plan_to_write(plan, io);
        if (check.invalid()) {
            if (opt->check) {
                std::cerr << "hocbs: " << invalid_plan_line(opt->plan, check)
                          << "; nothing written (--check)\n";
                return kExitFailure;
            }
            std::cerr << "hocbs: warning: " << invalid_plan_line(opt->plan, check)
                      << "; converted anyway (--check refuses invalid plans)\n";
        } else if (opt->check && !check.report) {
            std::cerr << "hocbs: note: " << opt->plan
                      << " was not checked: without the instance (-m MAP -a SCEN -k K) its "
                         "cells span too large a grid\n";
        } else if (opt->check && !check.with_instance) {
            std::cerr << "hocbs: note: without the instance (-m MAP -a SCEN -k K), --check "
                         "checked only the moves, the conflicts between agents and the plan's "
                         "own claims\n";
        }
        if (opt->output.empty()) {
            std::cout << text;
            return kExitOk;
        }
        write_file_atomically(opt->output, text);
        std::cout << "wrote " << opt->output << " (" << opt->to << ", " << plan.paths.size()
                  << " paths, from " << mapfv::to_string(plan.format) << ")\n";
        return kExitOk;
    };
}

}  // namespace hocbs::cli
