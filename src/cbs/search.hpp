// The high level of CBS: best-first search of the constraint tree (Sharon et al.
// 2015), with ICBS conflict prioritisation (Boyarski et al. 2015) and the reasoning
// and heuristics the configuration switches on. One call, no globals:
// solve(instance, config, limits) -> Result.
#pragma once

#include <vector>

#include "core/distance_table.hpp"
#include "core/instance.hpp"
#include "core/plan.hpp"
#include "core/result.hpp"
#include "ct/limits.hpp"
#include "ct/solver_config.hpp"
#include "low_level/constraint.hpp"

namespace hocbs {

Result solve(const Instance& instance, const SolverConfig& config, const Limits& limits = {});

// solve() with constraints imposed on the root (used by WDG's two-agent
// sub-problems and by tests). Infeasible means: no plan satisfies them. `distances`,
// when given, must be the instance's distance table (saves recomputing it).
Result solve_constrained(const Instance& instance, const SolverConfig& config, const Limits& limits,
                         const std::vector<Constraint>& root_constraints,
                         const DistanceTable* distances = nullptr);

}  // namespace hocbs
