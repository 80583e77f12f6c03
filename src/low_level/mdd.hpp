// Multi-valued decision diagrams (Sharon et al. 2013): all paths of one agent that
// reach its goal at exactly a given cost under its constraints, as layered cells
// with the moves between consecutive layers. Used to classify conflicts (ICBS) and
// by the heuristics and the reasoning modules.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/budget.hpp"
#include "core/grid.hpp"
#include "low_level/constraint.hpp"

namespace hocbs {

class Mdd {
  public:
    // Builds the MDD of paths start -> goal of cost exactly `cost` (the agent is at the
    // goal at `cost` and may stay there forever). Empty() when no such path exists.
    // Under a length constraint "cost >= m" (target reasoning) the nodes and moves are
    // those of valid paths, but a walk along the moves need not be one (a path that
    // sits at the goal throughout [m-1, cost] is excluded even though its moves are
    // there): singleton queries are exact; compatibility checks over-approximate,
    // which keeps the DG/WDG heuristics admissible.
    // `budget`, when given, is checked once per level (Budget::check throws).
    static Mdd build(const Grid& grid, Cell start, Cell goal, int cost,
                     const std::vector<int>& distance_to_goal, const ConstraintTable& constraints,
                     Budget* budget = nullptr);

    bool empty() const { return cells_.empty(); }
    int cost() const { return cost_; }
    Cell goal() const { return goal_; }
    // Cells at depth t, sorted; for t > cost, just the goal.
    std::span<const Cell> level(int t) const {
        if (t > cost_ || empty()) return {goal_level_.data(), 1};
        const auto first = static_cast<std::size_t>(level_start_[static_cast<std::size_t>(t)]);
        const auto last = static_cast<std::size_t>(level_start_[static_cast<std::size_t>(t) + 1]);
        return {cells_.data() + first, last - first};
    }
    bool contains(Cell v, int t) const;
    // True when every path of the MDD is at v at time t (for t >= cost: v is the goal).
    bool singleton_at(Cell v, int t) const;
    // Does some path of the MDD move from u (at t-1) to v (at t)?
    bool has_move(Cell u, Cell v, int t) const;
    // Index-level access for product searches over several MDDs (no allocation): the
    // indices in level(t + 1) of the successors of level(t)[i]; for t >= cost, the
    // goal's self-loop {0}.
    std::span<const int> child_indices(int t, int i) const {
        if (t >= cost_) return {goal_loop_.data(), 1};
        const auto g = static_cast<std::size_t>(level_start_[static_cast<std::size_t>(t)] + i);
        return {child_.data() + child_begin_[g],
                static_cast<std::size_t>(child_begin_[g + 1] - child_begin_[g])};
    }
    // True when every walk of the MDD from the start (time 0) to the goal at `cost`
    // visits a node (v, t), t <= cost, with blocked(v, t) (walks over-approximate paths,
    // so this never claims more than holds): constraints forbidding those nodes raise
    // the cost. Times after `cost` (the agent waiting at its goal) are not considered.
    template <class Blocked>
    bool every_path_hits(Blocked blocked) const;
    // True when adding constraint c (on this agent) provably leaves the MDD as it is:
    // a vertex, edge or range exclusion that no node or move of the MDD violates.
    // False (conservatively) for every other kind.
    bool unchanged_by(const Constraint& c) const;
    // Number of MDD nodes.
    long long size() const;

  private:
    int index_of(Cell v, int t) const;
    int cost_ = 0;
    Cell goal_ = kNoCell;
    // Flat: the cells of level t are cells_[level_start_[t] .. level_start_[t + 1]),
    // sorted; node g (an index into cells_, below level `cost`) has the successors
    // child_[child_begin_[g] .. child_begin_[g + 1]), indices in the next level, sorted.
    // (Three vectors per level cost about 170 bytes of headers and allocator blocks per
    // level, half of an MDD on a long path.)
    std::vector<Cell> cells_;
    std::vector<int> level_start_;
    std::vector<int> child_begin_;
    std::vector<int> child_;
    std::vector<Cell> goal_level_;
    std::vector<int> goal_loop_{0};
};

using MddPtr = std::shared_ptr<const Mdd>;

template <class Blocked>
bool Mdd::every_path_hits(Blocked blocked) const {
    if (empty()) return true;
    // Forward over the layers: which nodes are reachable without a blocked node.
    std::vector<char> reach(level(0).size(), 0);
    reach[0] = !blocked(level(0)[0], 0);
    for (int t = 0; t < cost_; ++t) {
        const std::span<const Cell> here = level(t), there = level(t + 1);
        std::vector<char> next(there.size(), 0);
        bool any = false;
        for (std::size_t i = 0; i < here.size(); ++i) {
            if (!reach[i]) continue;
            for (int j : child_indices(t, static_cast<int>(i))) {
                if (!next[j] && !blocked(there[j], t + 1)) next[j] = 1, any = true;
            }
        }
        if (!any) return true;
        reach.swap(next);
    }
    return !reach[0];
}

}  // namespace hocbs
