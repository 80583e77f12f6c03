// Plan format conversion on top of the validator's readers and writers.
#include "convert/plan_convert.hpp"

#include <stdexcept>

#include <mapfv/input_error.hpp>

#include "audit/validation.hpp"
#include "io/input_error.hpp"
#include "io/movingai.hpp"

namespace hocbs {

namespace {

mapfv::Cell to_cell(const Grid& grid, Cell c) {
    const Point p = grid.point(c);
    return {p.x, p.y};
}

// "1 path", "3 paths".
std::string count(std::size_t n, const std::string& noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string base_name(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

mapfv::Plan read_plan_text(std::string_view text, const std::string& file, mapfv::PlanFormat from,
                           const PlanIoOptions& options) {
    mapfv::ReadOptions read;
    read.format = from;
    read.flip_up_down = options.flip_up_down;
    if (options.instance)
        for (Cell c : options.instance->starts)
            read.starts.push_back(to_cell(options.instance->grid, c));
    mapfv::Plan plan;
    try {
        plan = mapfv::parse_plan(text, file, read);
    } catch (const mapfv::InputError& e) {
        std::string message = e.message();
        if (!options.instance &&
            message.find("relative to the agents' starts") != std::string::npos)
            message =
                "MAPF Tracker action strings are relative to the agents' starts: give the "
                "instance (-m MAP -a SCEN -k K)";
        throw InputError(e.file(), static_cast<int>(e.line()), message);
    }
    if (options.instance &&
        plan.paths.size() != static_cast<std::size_t>(options.instance->num_agents())) {
        const bool unsolved = plan.paths.empty() && plan.status && *plan.status != "solved" &&
                              *plan.status != "optimal";
        throw InputError(file, 0,
                         unsolved ? "the plan has no paths (status " + *plan.status + ")"
                                  : "the plan has " + count(plan.paths.size(), "path") +
                                        " but the instance has " +
                                        count(options.instance->num_agents(), "agent") + " (-k)");
    }
    return plan;
}

mapfv::Plan read_plan_file(const std::string& file, mapfv::PlanFormat from,
                           const PlanIoOptions& options) {
    return read_plan_text(read_file(file, mapfv::kMaxPlanFileBytes), file, from, options);
}

std::string write_plan_text(const mapfv::Plan& plan, mapfv::PlanFormat to,
                            const std::string& source, const PlanIoOptions& options) {
    if (to == mapfv::PlanFormat::automatic)
        throw InputError(source, 0, "choose an output format (json, lacam, cbsh, tracker)");
    mapfv::WriteOptions write;
    write.solver = "hocbs-convert";
    write.flip_up_down = options.flip_up_down;
    if (const Instance* inst = options.instance) {
        for (Cell c : inst->starts) write.starts.push_back(to_cell(inst->grid, c));
        for (Cell c : inst->goals) write.goals.push_back(to_cell(inst->grid, c));
        write.map_file = base_name(inst->map_file);
        if (to == mapfv::PlanFormat::tracker)
            for (std::size_t i = 0; i < plan.paths.size() && i < write.starts.size(); ++i)
                if (!plan.paths[i].empty() && plan.paths[i].front() != write.starts[i])
                    throw InputError(source, 0,
                                     "agent " + std::to_string(i) + "'s path begins at " +
                                         mapfv::to_string(plan.paths[i].front()) +
                                         ", not at its start " + mapfv::to_string(write.starts[i]) +
                                         ": MAPF Tracker action strings cannot express that");
    }
    try {
        return mapfv::write_plan(plan, to, write);
    } catch (const std::invalid_argument& e) {
        throw InputError(source, 0,
                         std::string("cannot write the plan as ") +
                             std::string(mapfv::to_string(to)) + ": " + e.what());
    }
}

PlanCheck check_plan_to_write(const mapfv::Plan& plan, const PlanIoOptions& options) {
    mapfv::CheckOptions check;
    check.max_violations = 1;
    PlanCheck out;
    out.with_instance = options.instance != nullptr;
    if (options.instance)
        out.report = mapfv::check_plan(to_mapfv(*options.instance), plan, check);
    else
        out.report = mapfv::check_plan_motion(plan, check);
    return out;
}

std::string convert_plan(std::string_view text, const std::string& file, mapfv::PlanFormat from,
                         mapfv::PlanFormat to, const PlanIoOptions& options) {
    return write_plan_text(read_plan_text(text, file, from, options), to, file, options);
}

}  // namespace hocbs
