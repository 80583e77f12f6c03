// Plans between formats (docs/formats.md): reads any of this project's JSON,
// lacam/pibt2 results, CBSH2-RTC/EECBS paths and MAPF Tracker action strings through
// the validator's readers (format detected from the content) and writes any of them.
// Lossless in the motion: every agent is at the same cell at every time (formats that
// trim trailing waits or pad paths describe the same motion, see mapfv::same_motion);
// the SOC/makespan/status claims are kept where both formats carry them.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <mapfv/check.hpp>
#include <mapfv/plan.hpp>

#include "core/instance.hpp"

namespace hocbs {

struct PlanIoOptions {
    // The instance the plan is for, or nullptr. Needed to read Tracker action strings
    // (they are relative to the starts); when given, the plan must have exactly
    // instance->num_agents() paths, and the lacam writer takes its starts, goals and
    // map name from it.
    const Instance* instance = nullptr;
    // MAPF Tracker: swap 'u' and 'd' (the convention some Tracker exports use).
    bool flip_up_down = false;
};

// Parses plan text in `from` (automatic: detected). Throws hocbs::InputError naming
// `file` and the line: malformed content, Tracker input without an instance, a path
// count different from the instance's agents.
mapfv::Plan read_plan_text(std::string_view text, const std::string& file, mapfv::PlanFormat from,
                           const PlanIoOptions& options = {});
// read_file + read_plan_text.
mapfv::Plan read_plan_file(const std::string& file, mapfv::PlanFormat from,
                           const PlanIoOptions& options = {});

// Writes `plan` in `to` (not automatic). Throws hocbs::InputError (file `source`,
// line 0) when the plan cannot be written losslessly in `to`: an empty path
// (cbsh, tracker), a step that is not a wait or 4-neighbour move (tracker), a path
// that does not begin at its agent's start (tracker, when the instance is known).
std::string write_plan_text(const mapfv::Plan& plan, mapfv::PlanFormat to,
                            const std::string& source, const PlanIoOptions& options = {});

// What `convert` checks before it writes, with the independent validator (mapfv).
// With the instance: everything mapf-validate checks (with_instance). Without it:
// what the plan alone shows (mapfv::check_plan_motion: empty paths, jumps, conflicts
// between agents, the file's own SOC/makespan claims), not obstacles, bounds, starts or
// goals. `report` is empty when not even that could be checked (the plan's cells span
// a grid over mapfv::kMotionCheckMaxCells). The report holds the first violation only.
struct PlanCheck {
    bool with_instance = false;
    std::optional<mapfv::Report> report;
    bool invalid() const { return report && !report->valid(); }
};
PlanCheck check_plan_to_write(const mapfv::Plan& plan, const PlanIoOptions& options = {});

// read_plan_text + write_plan_text.
std::string convert_plan(std::string_view text, const std::string& file, mapfv::PlanFormat from,
                         mapfv::PlanFormat to, const PlanIoOptions& options = {});

}  // namespace hocbs
