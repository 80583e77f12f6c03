// The admissible CBSH heuristics of a CT node: CG (Felner et al. 2018, minimum vertex
// cover of the cardinal conflict graph), DG and WDG (Li et al. 2019, "Improved
// heuristics for multi-agent path finding with conflict-based search": the pairwise
// dependency graph from merged MDDs, and its weighted version whose edge weights
// come from solving the two-agent sub-problem optimally under the node's
// constraints, memoised).
#pragma once

#include <memory>
#include <string>
#include <unordered_map>

#include "core/result.hpp"
#include "ct/ct_node.hpp"
#include "ct/proof_log.hpp"
#include "ct/search_context.hpp"

namespace hocbs {

// Do the two MDDs admit a pair of conflict-free paths (the merged MDD of Li et al.
// 2019 reaches its last level)? If not, the agents are dependent: resolving their
// conflicts raises the sum of their costs by at least one.
bool mdds_compatible(const Mdd& mdd1, const Mdd& mdd2);

// How WDG solves a two-agent sub-problem: the search itself (solve_constrained of
// cbs/search.hpp), handed down by the search so that this layer does not call up.
using PairSolver = Result (*)(const Instance& instance, const SolverConfig& config,
                              const Limits& limits, const std::vector<Constraint>& root_constraints,
                              const DistanceTable* distances);

class HeuristicCalculator {
  public:
    explicit HeuristicCalculator(PairSolver solve_pair) : solve_pair_(solve_pair) {}

    // The node's h-value under ctx.config().heuristic (0 for kNone). The node's
    // conflicts must be classified (cbs/classify.hpp) first: throws std::logic_error
    // otherwise. With `why`, also the edges of the graph whose minimum
    // (weighted) vertex cover it is, each with its justification (proof logging):
    // CG's cardinal and DG's dependent pairs (weight 1, MDDs incompatible), WDG's
    // dependent pairs with the two-agent tree behind each weight.
    int compute(SearchContext& ctx, CTNode& node, std::vector<HeuristicEdge>* why = nullptr);

    long long pair_solves() const { return pair_solves_; }
    long long pair_memo_hits() const { return memo_hits_; }
    // Pairs whose optimum was taken from an ancestor's, its plan meeting the node's
    // constraints too (no sub-search).
    long long pair_witness_reuses() const { return witness_reuses_; }

  private:
    // What is known of a pair of agents under given constraints.
    struct PairEntry {
        signed char dependent = -1;  // -1: not checked yet
        int pair_cost = -1;          // optimal (or bounded) two-agent cost; -1: not solved
        bool limited = false;        // pair_cost is a bound from a sub-search cut short
        int proof_tree = -1;         // with proof logging: the tree proving pair_cost's bound
        // An optimal two-agent plan of cost pair_cost (exact entries only): a node below,
        // whose constraints on the two agents include these, has the same optimum if
        // this plan meets its constraints too.
        std::shared_ptr<const Plan> witness;
    };
    int pair_weight(SearchContext& ctx, CTNode& node, int a1, int a2, PairEntry& entry);
    PairSolver solve_pair_;
    std::unordered_map<std::string, PairEntry> memo_;
    // The length constraints of memo_'s keys, numbered (emptied with memo_).
    std::unordered_map<std::string, int> shared_ids_;
    std::size_t memo_bytes_ = 0;  // of memo_'s and shared_ids_'s keys
    long long pair_solves_ = 0;
    long long memo_hits_ = 0;
    long long witness_reuses_ = 0;
};

}  // namespace hocbs
