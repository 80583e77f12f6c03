// What one solve shares between the high level, the classification, the heuristics
// and the reasoning modules: the instance, distances, configuration, limits and
// statistics, and the operations on CT nodes (constraint tables, replanning, MDDs,
// conflict detection and classification). Internal to src/.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/distance_table.hpp"
#include "core/instance.hpp"
#include "core/stats.hpp"
#include "ct/ct_node.hpp"
#include "ct/limits.hpp"
#include "ct/solver_config.hpp"
#include "ct/split.hpp"
#include "low_level/conflict_avoidance.hpp"
#include "low_level/space_time_astar.hpp"

namespace hocbs {

// What a search caches by cells and constraints rather than by agent numbers, so that
// its sub-searches (WDG's pair searches, agents renumbered) can use it: MDDs by start,
// goal, cost and constraint signature (a sub-search looks them up, and keeps those it
// builds to itself), and the low level's deadlines by goal and blocked cells (shared).
// Each is bounded (it starts over when full).
struct SearchCaches {
    std::unordered_map<std::string, std::vector<int>> deadlines;  // see SearchContext::plan()
    std::unordered_map<std::string, MddPtr> mdds;
    long long mdd_nodes = 0;  // MDD nodes held by `mdds`
};

class SearchContext {
  public:
    SearchContext(const Instance& instance, const DistanceTable& distances,
                  const SolverConfig& config, const Limits& limits, Stats& stats);

    const Instance& instance() const { return instance_; }
    const Grid& grid() const { return instance_.grid; }
    const DistanceTable& distances() const { return distances_; }
    const SolverConfig& config() const { return config_; }
    const Limits& limits() const { return limits_; }
    Stats& stats() { return stats_; }
    int num_agents() const { return instance_.num_agents(); }

    // The constraints on `agent` at `node` (its own, plus the goal cells of other
    // agents that length constraints reserve), plus `extra`.
    ConstraintTable table_for(const CTNode& node, int agent,
                              const std::vector<Constraint>& extra = {}) const;
    // The constraints on `agent` at `node` as a list (those on the agent itself, and
    // the goal cells of other agents that length constraints reserve, as ranges).
    std::vector<Constraint> constraints_of(const CTNode& node, int agent) const;
    // constraints_of(node, agent) in a canonical form (sorted, as bytes): equal
    // signatures mean equal constraints, hence the same optimal cost and MDD.
    std::string constraint_signature(const CTNode& node, int agent) const;
    // Keys for the constraints on each agent a with wanted[a] set, from one walk up the
    // tree (not one per agent): for one agent a, equal keys mean equal
    // constraints_of(node, a), as with constraint_signature, but not the other way
    // round (nor for two agents). The key of a is own(a), a's own constraints but the
    // length constraints (sorted, as bytes), and shared(), every length constraint at
    // the node with its agent (sorted, as bytes): they reserve their goals against
    // every agent, so they are written once for all rather than once per agent.
    struct Signatures {
        std::string shared_bytes;
        std::string own_bytes;                                   // one agent after another
        std::vector<std::pair<std::size_t, std::size_t>> spans;  // offset, size per agent
        std::string_view own(int agent) const {
            return std::string_view(own_bytes).substr(spans[agent].first, spans[agent].second);
        }
        std::string_view shared() const { return shared_bytes; }
    };
    Signatures constraint_signatures(const CTNode& node, const std::vector<char>& wanted) const;
    // Does `node` (or an ancestor) constrain `agent` at all?
    bool has_constraints(const CTNode& node, int agent) const;
    // An optimal path for `agent` under `node`'s constraints plus `extra`, ties broken
    // toward fewer conflicts with the other paths of `node`.
    std::optional<Path> plan(const CTNode& node, int agent,
                             const std::vector<Constraint>& extra = {}, int min_cost = 0);
    // Whether `agent` has a path under `node`'s constraints plus `extra` of cost at most
    // max_cost (min_cost: a known lower bound). A bounded search without the
    // avoidance table: only the cost is asked for.
    bool has_path_within(const CTNode& node, int agent, const std::vector<Constraint>& extra,
                         int min_cost, int max_cost);
    // The MDD of `agent` at its current cost in `node` (built on first use, or taken
    // from the solve's cache of MDDs by agent, constraints and cost: the same
    // constraints recur across the tree).
    const Mdd& mdd(CTNode& node, int agent);
    // Recomputes node.conflicts for the given agents against all others, keeping the
    // parent's conflicts between untouched agents (incremental detection). A kept
    // conflict also keeps its classification when `same_inputs` is non-empty and true
    // for both agents: classification is a function of the conflict and the two agents'
    // paths and constraints, so it is the parent's (classify() skips such conflicts).
    void update_conflicts(CTNode& node, const std::vector<Conflict>& parent_conflicts,
                          const std::vector<int>& replanned,
                          const std::vector<char>& same_inputs = {});
    // A root node: every agent planned (in index order, each avoiding the ones before
    // it) under `constraints`, conflicts detected; null if some agent has no path.
    std::unique_ptr<CTNode> make_root(const std::vector<Constraint>& constraints);
    // bfs_distance_without_move, memoised for the solve (the reasoning modules ask the
    // same questions at many CT nodes).
    int distance_without_move(Cell from, Cell to, Cell skip_from = kNoCell);
    // BFS distances from `agent`'s start to every cell (computed on first use): the
    // earliest time the agent can be anywhere, whatever its constraints.
    const std::vector<int>& distances_from_start(int agent);
    // BFS distances from every cell to `target` (memoised for the solve).
    const std::vector<int>& distances_to(Cell target);
    // The earliest time `agent` can be at `target` under `node`'s constraints, never
    // using the move skip_from -> target: a lower bound on the first arrival of every
    // path that obeys them (the plain distance when the search is cut short).
    int earliest_arrival(const CTNode& node, int agent, Cell target, Cell skip_from = kNoCell);
    double elapsed_s() const;
    // The solve's budget (Limits::budget, or one of the context's own made from the
    // limits when that is null): every long loop polls it.
    Budget& budget() const { return *budget_; }

    // The caches keyed by cells and constraints: the caller's (Limits::caches, for
    // sub-searches on the same grid) or this search's own.
    SearchCaches& caches() { return limits_.caches ? *limits_.caches : own_caches_; }

  private:
    // Entries a cache of one int per grid cell may hold (about 4 million cells in all).
    std::size_t per_cell_cache_entries() const;
    // plan() and has_path_within(): the low-level search, with or without the
    // avoidance table of the node's other paths.
    std::optional<Path> low_level(const CTNode& node, int agent,
                                  const std::vector<Constraint>& extra, int min_cost, int max_cost,
                                  bool avoid);

    const Instance& instance_;
    const DistanceTable& distances_;
    const SolverConfig& config_;
    const Limits& limits_;
    Stats& stats_;
    std::optional<Budget> own_budget_;
    Budget* budget_;
    std::chrono::steady_clock::time_point start_;
    std::unordered_map<std::uint64_t, int> distance_memo_;
    std::vector<std::vector<int>> from_start_;              // per agent, empty until asked for
    std::unordered_map<Cell, std::vector<int>> to_target_;  // see distances_to()
    std::unordered_map<std::string, int> arrival_cache_;    // see earliest_arrival()
    std::unordered_map<std::string, bool> bounded_cache_;   // see has_path_within()
    std::size_t bounded_cache_bytes_ = 0;                   // of its keys
    SearchCaches own_caches_;
    ConflictAvoidanceTable avoid_;                          // of the paths in avoid_paths_
    std::vector<std::shared_ptr<const Path>> avoid_paths_;  // per agent, null if absent
    static inline const std::shared_ptr<const Path> kNoPath{};
};

// Scoped accumulation of wall time into a Stats field.
class PhaseTimer {
  public:
    explicit PhaseTimer(double& sink) : sink_(sink), start_(std::chrono::steady_clock::now()) {}
    ~PhaseTimer() {
        sink_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    PhaseTimer(const PhaseTimer&) = delete;
    PhaseTimer& operator=(const PhaseTimer&) = delete;

  private:
    double& sink_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace hocbs
