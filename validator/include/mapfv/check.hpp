// The plan checker: every rule of docs/formats.md, with violations in words, in time
// linear in the total length of the paths.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mapfv/cell.hpp"
#include "mapfv/plan.hpp"
#include "mapfv/scenario.hpp"

namespace mapfv {

/// The kinds of violation, in the order a report lists them (see check_plan).
enum class ViolationKind {
    count,      ///< number of paths != number of agents
    start,      ///< a path is empty or does not start at its agent's start
    goal,       ///< a path does not end at its agent's goal
    bounds,     ///< a cell outside the map
    obstacle,   ///< a blocked cell
    jump,       ///< a step that is neither a wait nor a 4-neighbour move
    vertex,     ///< two agents in one cell at one time (also with a finished agent)
    edge,       ///< two agents swap cells in one step
    following,  ///< (only when forbidden) an agent enters a cell another one leaves
    rotation,   ///< (only when forbidden) 3+ agents move along a cycle in one step
    cost,       ///< a claimed SOC/makespan differs from the plan's, or from the optimum
};

/// The kind's word: "count", "start", ..., "following", "rotation", "cost".
std::string_view to_string(ViolationKind kind);

struct Violation {
    ViolationKind kind;
    std::vector<std::size_t> agents;  ///< 0-based agent numbers (scenario row order), ascending
    std::optional<std::size_t> time;  ///< t of the cell; for steps (jump, edge, following,
                                      ///< rotation) the arrival time t of step t-1 -> t
    std::vector<Cell> cells;          ///< the cell(s) involved
    std::string message;              ///< one line, e.g. "vertex conflict: agents 3 and 7
                                      ///< both at (12,5) at t=14"
};

struct CheckOptions {
    bool allow_following = true;              ///< false: report `following` (implies no rotations)
    bool allow_rotations = true;              ///< false: report `rotation`
    std::optional<std::int64_t> claimed_soc;  ///< from the user (--claimed-soc)
    std::optional<std::int64_t> claimed_makespan;  ///< from the user
    bool check_plan_claims = true;  ///< also compare plan.soc / plan.makespan (from the file)
    /// Stop after this many violations (1: the first one only); 0 = report all.
    std::size_t max_violations = 1;
};

struct Report {
    std::vector<Violation> violations;  ///< empty iff the plan is valid
    bool truncated = false;             ///< stopped at max_violations; there may be more
    std::size_t num_agents = 0;
    /// Agent-steps of the motion: the sum over agents of the time at which the agent
    /// reaches its last cell for good (its path without trailing waits, in time steps,
    /// moves and waits before that arrival alike). Independent of the plan format (a
    /// lacam file pads paths to the longest, cbsh and tracker trim them, JSON may do
    /// either: the same motion gives the same count); equal to the SOC when every path
    /// ends at its agent's goal.
    std::uint64_t steps = 0;
    /// SOC and makespan (docs/formats.md), known when every path ends at its goal.
    std::optional<std::int64_t> soc;
    std::optional<std::int64_t> makespan;
    std::vector<std::int64_t> costs;          ///< per agent; -1 if it does not end at its goal
    std::optional<std::int64_t> optimal_soc;  ///< set by check_optimality
    /// Set by check_optimality: the plan passed every other check, and its only
    /// violation is the `cost` one saying that its SOC is above the optimum.
    bool not_optimal = false;
    std::vector<std::string> notes;  ///< hints, e.g. about the Tracker up/down convention

    /// No violation at all (false also for a plan that is only not optimal).
    bool valid() const noexcept { return violations.empty(); }
    /// The plan itself is valid: no violation, or only the one of check_optimality.
    bool plan_valid() const noexcept { return valid() || (not_optimal && violations.size() == 1); }
};

/// Checks `plan` against `instance`. Requires the instance's starts and goals to have
/// one entry per agent. Reports, in this order: count (and then nothing else); per
/// agent start, then goal; then, time step by time step (t = 0, 1, ...), bounds,
/// obstacle, jump, vertex, edge, following, rotation (sorted by kind, then agents
/// within one step); then cost (claimed SOC, claimed makespan, the plan file's own
/// SOC and makespan). So the first violation is the first in this order. For a
/// MAPF Tracker plan that misses goals it adds a note saying whether the other up/
/// down convention reaches them; for a cbsh plan on a map with cells that are free
/// under the grid's blocked set but blocked by CBSH2-RTC/EECBS (every character but
/// '.', kCbshBlocked), a note counting them per character (cells_blocked_differently).
/// Linear in the length of the paths plus the map size.
Report check_plan(const Instance& instance, const Plan& plan, const CheckOptions& options = {});

/// The largest grid check_plan_motion builds, in cells (2048 x 2048, about 60 MB).
inline constexpr std::size_t kMotionCheckMaxCells = std::size_t{1} << 22;

/// What can be checked of a plan without its instance (map and scenario): check_plan
/// on an all-free grid spanning (0,0) to the largest coordinates of the plan, with each
/// path's first and last cells as its agent's start and goal. So it finds empty paths,
/// jumps, vertex and edge conflicts (following and rotations when options forbid them)
/// and plan-file claims that differ from the plan's SOC/makespan to its last cells; a
/// cell with a negative coordinate is a `bounds` violation ("... has a negative
/// coordinate"). It cannot find obstacles, cells beyond the map, or wrong starts and
/// goals. std::nullopt when that grid would have more than max_cells cells.
std::optional<Report> check_plan_motion(const Plan& plan, const CheckOptions& options = {},
                                        std::size_t max_cells = kMotionCheckMaxCells);

/// "3 and 7", "1, 2 and 5".
std::string agent_list(const std::vector<std::size_t>& agents);

/// "valid", "invalid" or "not_optimal" (valid, but its SOC is above the optimum).
std::string_view verdict(const Report& report);

/// The report as one JSON object: {"valid", "verdict", "agents", "steps", "soc",
/// "makespan", "optimal_soc", "costs", "truncated", "violations": [{"kind", "agents",
/// "t", "cells", "message"}], "notes"} (unknown numbers are null). "valid" is false
/// whenever there is a violation, also the `cost` one of a plan that is not optimal;
/// "verdict" tells the two apart (see verdict()).
std::string report_to_json(const Report& report);

}  // namespace mapfv
