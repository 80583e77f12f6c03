// Shrinking a failing instance: greedily replaces it by a smaller variant that still
// fails (fewer agents, fewer cells, fewer free cells, shorter start-goal distances),
// until no candidate fails or the budget is spent, as property-testing tools do
// (QuickCheck, Claessen & Hughes 2000; RapidCheck). Used by `hocbs audit solver` and
// `hocbs audit crosscheck` to keep small counterexamples.
#pragma once

#include <functional>
#include <vector>

#include "core/instance.hpp"

namespace hocbs::audit {

// The size that shrinking decreases, compared lexicographically: agents, grid cells,
// free cells, then the sum of start-goal distances (unreachable goals count as the
// number of cells).
struct InstanceSize {
    int agents = 0;
    int cells = 0;
    int free_cells = 0;
    long long distance = 0;
    auto operator<=>(const InstanceSize&) const = default;
};
InstanceSize size_of(const Instance& instance);

// The well-formed instances one step smaller than `instance` (size_of strictly less),
// in the order shrinking tries them: without one agent; without one row or column
// holding no start and no goal (the grid keeps at least two cells); with one more
// blocked cell (not a start or goal); with one start or goal moved one step closer to
// the other end of its agent's path.
std::vector<Instance> shrink_candidates(const Instance& instance);

struct ShrinkOptions {
    int max_attempts = 300;     // calls of still_fails
    double time_budget_s = 60;  // wall clock
};

struct ShrinkResult {
    Instance instance;  // the smallest instance found that still fails (or the input)
    int attempts = 0;   // calls of still_fails
    int steps = 0;      // candidates accepted
    bool budget_exhausted = false;
};

// Requires still_fails(instance) to hold (it is not called on the input).
ShrinkResult shrink(const Instance& instance,
                    const std::function<bool(const Instance&)>& still_fails,
                    const ShrinkOptions& options = {});

}  // namespace hocbs::audit
