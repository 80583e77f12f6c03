// Multi-valued decision diagrams (Sharon et al. 2013): all paths of one agent that
// reach its goal at exactly a given cost under its constraints, as layered cells
// with the moves between consecutive layers. Used to classify conflicts (ICBS) and
// by the heuristics and the reasoning modules.
#pragma once

#include <memory>
#include <vector>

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
    static Mdd build(const Grid& grid, Cell start, Cell goal, int cost,
                     const std::vector<int>& distance_to_goal, const ConstraintTable& constraints);

    bool empty() const { return levels_.empty(); }
    int cost() const { return cost_; }
    Cell goal() const { return goal_; }
    // Cells at depth t, sorted; for t > cost, just the goal.
    const std::vector<Cell>& level(int t) const;
    bool contains(Cell v, int t) const;
    // True when every path of the MDD is at v at time t (for t >= cost: v is the goal).
    bool singleton_at(Cell v, int t) const;
    // Does some path of the MDD move from u (at t-1) to v (at t)?
    bool has_move(Cell u, Cell v, int t) const;
    // Successors of node (v, t) at depth t+1.
    std::vector<Cell> successors(Cell v, int t) const;
    // Number of MDD nodes.
    long long size() const;

private:
    int index_of(Cell v, int t) const;
    int cost_ = 0;
    Cell goal_ = kNoCell;
    std::vector<std::vector<Cell>> levels_;
    // children_[t][i]: indices in levels_[t+1] of the successors of levels_[t][i]
    std::vector<std::vector<std::vector<int>>> children_;
    std::vector<Cell> goal_level_;
};

using MddPtr = std::shared_ptr<const Mdd>;

}  // namespace hocbs
