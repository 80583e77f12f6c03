// `hocbs render`: an SVG picture (static, at one time, or animated) of an instance and
// a plan (read from a file in any plan format, or solved here), with the validator's
// violations highlighted at their cell and time.
#include <filesystem>
#include <iostream>
#include <memory>

#include "audit/validation.hpp"
#include "cli/commands.hpp"
#include "cli/numbers.hpp"
#include "convert/plan_convert.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"
#include "io/output_files.hpp"
#include "render/svg.hpp"

namespace hocbs::cli {

namespace {
struct RenderOptions {
    std::string map;
    std::string scen;
    int k = 0;
    std::string plan;
    std::string from = "auto";
    bool flip_up_down = false;
    std::string output;
    int time = 0;
    bool animate = false;
    double step_s = 0.4;
    double cell_px = 0;
    std::string blocked = MapReadOptions{}.blocked;
    std::string solver = default_variant();
    double time_limit_s = 60;
};

std::string base_name(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}
}  // namespace

Action add_render(CLI::App& app) {
    auto opt = std::make_shared<RenderOptions>();
    CLI::App* sub = app.add_subcommand(
        "render", "Draw an instance and a plan as SVG (static, at one time, or animated)");
    sub->add_option("-m,--map", opt->map, "MovingAI .map file")->required();
    sub->add_option("-a,--agents", opt->scen, "MovingAI .scen file")->required();
    add_whole(sub, "-k,--num-agents", opt->k, "Number of agents (the first k rows)", agents_range())
        ->required();
    sub->add_option("--plan", opt->plan,
                    "Plan file (json, lacam, cbsh or tracker); without it the instance is solved");
    sub->add_option("--from", opt->from, "Format of --plan: auto, json, lacam, cbsh, tracker")
        ->check(CLI::IsMember({"auto", "json", "lacam", "cbsh", "tracker"}))
        ->capture_default_str();
    sub->add_flag("--flip-up-down", opt->flip_up_down,
                  "MAPF Tracker plan: read 'u' as y+1 and 'd' as y-1");
    sub->add_option("-o,--output", opt->output, "SVG file to write")->required();
    CLI::Option* time =
        add_whole(sub, "--time", opt->time, "Also draw the agents where they are at this time",
                  {0, 1'000'000'000, "time steps"});
    sub->add_flag("--animate", opt->animate,
                  "Animated SVG (SMIL) that plays the plan, with a time counter")
        ->excludes(time);
    add_real(sub, "--step", opt->step_s, "Animation: seconds per time step",
             {0.01, 60, false, "seconds"})
        ->capture_default_str();
    add_real(sub, "--cell-size", opt->cell_px, "Pixels per cell (default: about 800 px wide)",
             {0.5, 200, false, "pixels"});
    sub->add_option("--blocked", opt->blocked, "Map characters that are obstacles")
        ->capture_default_str();
    sub->add_option("--solver", opt->solver, "Variant used when there is no --plan")
        ->capture_default_str();
    add_real(sub, "-t,--time-limit", opt->time_limit_s, "Time limit in seconds when solving",
             seconds_range())
        ->capture_default_str();
    return [opt, time] {
        refuse_to_overwrite_inputs({opt->output}, {opt->map, opt->scen, opt->plan});
        const Instance instance =
            read_instance(opt->map, opt->scen, opt->k, MapReadOptions{opt->blocked});
        mapfv::Plan plan;
        int exit_code = kExitOk;
        std::string note;
        if (!opt->plan.empty()) {
            plan = read_plan_file(opt->plan, *mapfv::plan_format_from_string(opt->from),
                                  PlanIoOptions{&instance, opt->flip_up_down});
        } else {
            std::string why;
            const std::optional<SolverConfig> config = config_from_name(opt->solver, &why);
            if (!config) {
                std::cerr << "hocbs: unknown solver '" << opt->solver << "': " << why << "\n";
                return kExitBadInput;
            }
            Limits limits;
            limits.time_s = opt->time_limit_s;
            const Result result = solve(instance, *config, limits);
            if (result.status == SolveStatus::kOptimal) {
                plan = to_mapfv(result.plan, instance.grid);
            } else {
                note = "no plan to draw (" + std::string(to_string(result.status)) +
                       "), drew the instance only";
                exit_code =
                    result.status == SolveStatus::kInfeasible ? kExitInfeasible : kExitLimit;
            }
        }

        std::vector<SvgMark> marks;
        std::string title = base_name(opt->map) + ", " + std::to_string(opt->k) + " agents";
        std::string summary;
        if (!plan.paths.empty()) {
            mapfv::CheckOptions check;
            check.max_violations = 0;
            const mapfv::Report report = mapfv::check_plan(to_mapfv(instance), plan, check);
            marks = marks_from_report(report);
            if (report.soc)
                title += ", SOC " + std::to_string(*report.soc) + ", makespan " +
                         std::to_string(*report.makespan);
            summary = report.valid()
                          ? "valid plan"
                          : std::to_string(report.violations.size()) +
                                " violation(s), highlighted; the first: " + first_violation(report);
        }
        SvgOptions svg;
        svg.animate = opt->animate;
        if (time->count() > 0) svg.time = opt->time;
        svg.seconds_per_step = opt->step_s;
        svg.cell_pixels = opt->cell_px;
        svg.title = title;
        const std::string text = render_svg(instance, paths_as_points(plan), marks, svg);
        write_file_atomically(opt->output, text);
        std::cout << "wrote " << opt->output << " (" << text.size() << " bytes"
                  << (svg.animate && !plan.paths.empty() ? ", animated" : "") << ")";
        if (!summary.empty()) std::cout << ": " << summary;
        std::cout << '\n';
        if (!note.empty()) std::cerr << "hocbs: " << note << '\n';
        return exit_code;
    };
}

}  // namespace hocbs::cli
