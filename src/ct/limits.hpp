// The limits and options of one solve (time, nodes, memory, a shared budget, proof
// logging, caches shared with sub-searches, audit hooks): what the search and every
// module below it read from the caller.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "core/budget.hpp"
#include "core/plan.hpp"

namespace hocbs {

struct CTNode;
struct Conflict;
struct Split;
class ProofLog;
struct SearchCaches;  // ct/search_context.hpp
// Called for every split the high level makes (node, the conflict chosen, the children's
// constraints) before the children are generated: lets audits check each split.
using SplitObserver = std::function<void(const CTNode&, const Conflict&, const Split&)>;

struct Limits {
    // Wall-clock seconds and resident memory (MB) for the whole solve, every phase
    // included (docs/input.md: a limit stops within 10 % + 0.2 s, memory within the
    // limit plus the slack documented there). Used only when `budget` is null.
    double time_s = 60;
    long long node_limit = std::numeric_limits<long long>::max();  // CT nodes expanded
    long long memory_mb = 8192;
    // The caller's budget (its clock may have started before the solve, e.g. when the
    // input was read): when given, time_s and memory_mb are ignored. It is shared with
    // every sub-search, and the solve raises its lower bound as it proves more (for a
    // watchdog). The budget must outlive the solve.
    Budget* budget = nullptr;
    // Set by a search for its sub-searches (WDG's pair searches): a limit reached
    // inside throws LimitReached on to the caller, whose search it ends too, instead of
    // returning a result; the sub-search does not touch the budget's lower bound.
    bool within_search = false;
    // Proof logging (docs/certificates.md): when given, the search records its tree in
    // the log (tree 0 for a solve not within a search, a new tree for a sub-search),
    // with `proof_agents` mapping its agents to the logged instance's (empty: the same).
    ProofLog* proof = nullptr;
    std::vector<int> proof_agents;
    // Set by a search for its sub-searches (on the same grid): its caches of MDDs and
    // of the low level's deadlines, keyed by cells and constraints (not by agent
    // numbers), shared instead of each pair search building them again.
    SearchCaches* caches = nullptr;
    // Set by a search for its sub-searches: the agents' paths at the root, each of
    // least cost under its root constraints (the caller's node's paths), taken instead
    // of planning them again. Empty: the root plans every agent.
    std::vector<std::shared_ptr<const Path>> root_paths;
    // For a process that exits right after the solve (hocbs solve, a bench run): the
    // search's memory is not freed but left to the exit, which saves its teardown
    // (0.2 s after a 1 s search; freeing a big tree can take seconds) so that the
    // result is written within the time limit. Never set it in a long-lived process.
    bool leave_memory_to_exit = false;
    // Fault injection (tests): Budget::inject_allocation_failure on the solve's own
    // budget (0: none).
    std::uint64_t inject_allocation_failure = 0;
    // Mixed into the order among equal conflicts (every seed deterministic).
    std::uint64_t seed = 0;
    SplitObserver on_split;  // optional; not passed on to WDG's sub-searches
    // Self-check (tests): every conflict classification kept from a parent is
    // classified afresh and compared; mismatches are counted in
    // Stats::kept_class_mismatches. Costs a classification per kept conflict.
    bool check_kept_classes = false;
    // Self-check (tests): generalised-rectangle reasoning on every conflict it applies
    // to when the node is classified, not deferred until the conflict could be chosen
    // (cbs/classify.hpp). The choices, hence the search, must be the same.
    bool eager_generalised_rectangle = false;
};

}  // namespace hocbs
