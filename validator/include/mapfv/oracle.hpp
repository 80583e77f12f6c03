// The exact reference solver ("oracle"): optimal sum of costs by A* in the joint
// state space of all agents, for tiny instances; also decides infeasibility.
#pragma once

#include <cstdint>
#include <string>

#include "mapfv/check.hpp"
#include "mapfv/plan.hpp"
#include "mapfv/scenario.hpp"

namespace mapfv {

struct OracleOptions {
    /// The same movement rules as the checker (CheckOptions).
    bool allow_following = true;
    bool allow_rotations = true;
    /// Refuse (status too_large) when the joint state space, (passable cells + 1)
    /// ^ agents, exceeds this: the search could not be exhaustive in time/memory.
    std::uint64_t max_joint_states = 10'000'000;
    /// Give up (status limit_reached) after this many expanded states.
    std::uint64_t max_expansions = 1'000'000;
};

enum class OracleStatus {
    optimal,        ///< plan and soc are optimal
    infeasible,     ///< proven: the goal configuration is unreachable
    too_large,      ///< refused before searching (see message)
    limit_reached,  ///< max_expansions hit: unknown
};

/// "optimal", "infeasible", "too_large", "limit_reached".
std::string to_string(OracleStatus status);

struct OracleResult {
    OracleStatus status = OracleStatus::limit_reached;
    std::int64_t soc = -1;  ///< the optimal SOC when status == optimal
    Plan plan;              ///< an optimal plan (trailing waits trimmed, status "optimal")
    std::uint64_t expanded = 0;
    std::uint64_t generated = 0;
    std::string message;  ///< why, for too_large / limit_reached / infeasible
};

/// Optimal sum of costs of `instance` (docs/formats.md: an agent's cost is its last
/// arrival at its goal, so waiting at the goal and leaving again is paid for).
///
/// Search: A* over joint states (every agent's cell, and a per-agent "done" flag that
/// means "stays at its goal from now on"). A joint move (each agent not done waits
/// or moves to a 4-neighbour; vertex and swap conflicts excluded, following and
/// rotation as in the options) costs the number of agents not done; declaring an
/// agent at its goal done costs 0. The goal is "all done", so the cost of a path is
/// exactly the SOC. The heuristic (sum of single-agent distances of the agents not
/// done) is consistent, so the first goal expanded is optimal; with a closed set over
/// the finite state space an empty open list proves infeasibility.
/// Requires a well-formed instance (require_well_formed), else std::invalid_argument.
OracleResult solve_optimal(const Instance& instance, const OracleOptions& options = {});

/// After a valid check: records the optimum in report.optimal_soc and adds a `cost`
/// violation if the plan's SOC differs from it (status optimal; above it, it also sets
/// report.not_optimal: the plan is valid, only not optimal) or if the oracle proved the
/// instance infeasible. Does nothing for too_large / limit_reached.
void check_optimality(Report& report, const OracleResult& oracle);

}  // namespace mapfv
