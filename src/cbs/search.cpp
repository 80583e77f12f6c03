// The CBS high level: best-first search over the constraint tree with a total,
// explicit order (f, then fewer pairs of agents in conflict, then h, then node id), lazy conflict
// classification, incremental conflict detection, and wall-clock, node and memory
// limits that end the search with the best lower bound instead of failing.
#include "cbs/search.hpp"

#include <algorithm>
#include <cassert>
#include <deque>
#include <optional>
#include <queue>
#include <tuple>

#include "cbs/classify.hpp"
#include "cbs/split_rules.hpp"
#include "core/feasibility.hpp"
#include "ct/proof_log.hpp"
#include "ct/search_context.hpp"
#include "heuristics/heuristic.hpp"

namespace hocbs {

namespace {

// The count that breaks ties between CT nodes of equal f (the open list) and decides a
// bypass: the number of pairs of agents in conflict (as CBSH2-RTC, which keeps one
// conflict per pair), or with "!count-conflicts" the number of conflicts.
std::size_t tie_count(const CTNode& node, bool count_pairs) {
    if (!count_pairs) return node.conflicts.size();
    thread_local std::vector<std::uint64_t> pairs;
    pairs.clear();
    for (const Conflict& c : node.conflicts)
        pairs.push_back((static_cast<std::uint64_t>(std::min(c.a1, c.a2)) << 32) |
                        static_cast<std::uint32_t>(std::max(c.a1, c.a2)));
    std::sort(pairs.begin(), pairs.end());
    return static_cast<std::size_t>(std::unique(pairs.begin(), pairs.end()) - pairs.begin());
}

// The open list: CT nodes by f, then the smaller tie count, then smaller h, then node id.
// With `interleave`, two heaps that differ only in the last tie (oldest node first,
// newest first) are popped in turn. The top of each has the least f of all open
// nodes, so every pop is a best-first choice and the lower bound and optimality
// arguments are unchanged; the second order hedges against long plateaus of equal
// keys where one order wanders (docs/RESULTS.md). Entries hold a copy of the keys
// and the node's version when pushed: a node pushed again (its h computed, or a
// bypass) or popped makes its older entries stale.
class OpenList {
  public:
    OpenList(bool interleave, bool count_pairs)
        : interleave_(interleave), count_pairs_(count_pairs) {}

    // A node is new to the newest-first order only if that order's own expansion made
    // it: that order then goes depth-first along its own line, undisturbed by the
    // children of the other order's expansions (which it takes as the oldest).
    void push(CTNode* node) {
        if (node->id >= static_cast<int>(stamp_.size())) stamp_.resize(node->id + 1, -1);
        long long& stamp = stamp_[node->id];
        if (stamp < 0) stamp = turn_ ? ++stamps_ : 0;
        const Entry e{node->f, tie_count(*node, count_pairs_), node->h, node->id,
                      stamp,   ++node->open_version,           node};
        oldest_first_.push(e);
        if (interleave_) newest_first_.push(e);
    }
    // The next node, or null when none is left.
    CTNode* pop() {
        turn_ = interleave_ && !turn_;
        for (int tries = 0; tries < 2; ++tries, turn_ = interleave_ && !turn_) {
            if (CTNode* n = turn_ ? pop_from(newest_first_) : pop_from(oldest_first_)) return n;
        }
        return nullptr;
    }

  private:
    struct Entry {
        long long f;
        std::size_t conflicts;
        int h;
        int id;
        long long stamp;  // newest-first order: higher first
        int version;
        CTNode* node;
    };
    // priority_queue comparators: true when a comes after b.
    static auto keys(const Entry& e) { return std::tuple(e.f, e.conflicts, e.h); }
    struct OldestFirst {
        bool operator()(const Entry& a, const Entry& b) const {
            return std::tuple(keys(a), a.id) > std::tuple(keys(b), b.id);
        }
    };
    struct NewestFirst {
        bool operator()(const Entry& a, const Entry& b) const {
            return std::tuple(keys(a), -a.stamp, a.id) > std::tuple(keys(b), -b.stamp, b.id);
        }
    };
    template <class Heap>
    static CTNode* pop_from(Heap& heap) {
        while (!heap.empty()) {
            const Entry e = heap.top();
            heap.pop();
            if (e.version != e.node->open_version) continue;  // stale
            ++e.node->open_version;  // its entry in the other heap is stale now
            return e.node;
        }
        return nullptr;
    }

    bool interleave_;
    bool count_pairs_;
    bool turn_ =
        true;  // the heap of the last pop (true: newest first); the first pop takes the other
    std::vector<long long> stamp_;  // per node id, -1 until pushed
    long long stamps_ = 0;
    std::priority_queue<Entry, std::vector<Entry>, OldestFirst> oldest_first_;
    std::priority_queue<Entry, std::vector<Entry>, NewestFirst> newest_first_;
};

std::uint64_t mix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

class HighLevel {
  public:
    // `publish`: raise the budget's lower bound as the search proves more (only the
    // solve that owns the budget does; a sub-search's bound is about two agents).
    HighLevel(const Instance& instance, const DistanceTable& distances, const SolverConfig& config,
              const Limits& limits, Result& result, bool publish)
        : ctx_(instance, distances, config, limits, result.stats),
          heuristic_(&solve_constrained),
          result_(result),
          publish_(publish) {}

    // Runs the search; a limit reached inside (the budget) ends it with timeout or
    // memory_limit, unless the search is a sub-search (Limits::within_search), which
    // lets LimitReached through to its caller.
    void run(const std::vector<Constraint>& root_constraints);
    long long pair_solves() const { return heuristic_.pair_solves(); }

  private:
    void search(const std::vector<Constraint>& root_constraints);
    CTNode* make_root(const std::vector<Constraint>& root_constraints);
    // A child of `parent` with `constraints` added, or null when some agent has no
    // path then (with proof logging, *pruned is set to the pruned child's index).
    CTNode* make_child(CTNode& parent, const std::vector<Constraint>& constraints,
                       const SplitRule* rule, int* pruned = nullptr);
    int compute_h(CTNode& node);
    // With proof logging: records the tree explored in the log (docs/certificates.md).
    void log_tree();
    const Conflict& choose_conflict(CTNode& node);
    // Whether generalised-rectangle reasoning waits until a conflict could be chosen
    // (classify_conflicts): with conflict priorities and a heuristic that does not
    // count cardinal conflicts, unless the limits ask for it eagerly (a self-check).
    bool defer_gr() const {
        const SolverConfig& config = ctx_.config();
        return config.generalised_rectangle && config.prioritize_conflicts &&
               config.heuristic != Heuristic::kCG && !ctx_.limits().eager_generalised_rectangle;
    }
    bool adopt_bypass(CTNode& node, const CTNode& child);
    void finish(SolveStatus status) { result_.status = status; }
    void raise_lower_bound(long long bound) {
        result_.lower_bound = std::max(result_.lower_bound, bound);
        if (publish_) ctx_.budget().raise_lower_bound(result_.lower_bound);
    }

    SearchContext ctx_;
    HeuristicCalculator heuristic_;
    Result& result_;
    bool publish_;
    std::vector<std::unique_ptr<CTNode>> nodes_;
    // Proof logging: children pruned because an agent had no path (their constraints).
    std::vector<std::vector<Constraint>> pruned_;
};

int HighLevel::compute_h(CTNode& node) {
    if (ctx_.config().heuristic != Heuristic::kNone) classify_conflicts(ctx_, node, defer_gr());
    if (!ctx_.limits().proof) return heuristic_.compute(ctx_, node);
    std::vector<HeuristicEdge> edges;
    const int h = heuristic_.compute(ctx_, node, &edges);
    if (!node.proof) node.proof = std::make_shared<NodeProof>();
    node.proof->h = std::move(edges);
    return h;
}

CTNode* HighLevel::make_root(const std::vector<Constraint>& root_constraints) {
    std::unique_ptr<CTNode> root = ctx_.make_root(root_constraints);
    if (!root) return nullptr;
    root->h = compute_h(*root);
    root->h_computed = true;
    root->f = root->g + root->h;
    nodes_.push_back(std::move(root));
    ++ctx_.stats().ct_generated;
    return nodes_.back().get();
}

CTNode* HighLevel::make_child(CTNode& parent, const std::vector<Constraint>& constraints,
                              const SplitRule* rule, int* pruned) {
    auto child = std::make_unique<CTNode>();
    child->id = static_cast<int>(nodes_.size());
    child->depth = parent.depth + 1;
    child->parent = &parent;
    child->constraints = constraints;
    child->paths = parent.paths;
    child->mdds = parent.mdds;
    child->g = parent.g;
    child->rule = rule;
    const int k = ctx_.num_agents();
    const Instance& inst = ctx_.instance();

    // Agents whose constraints changed: their MDDs are stale; those whose paths
    // break a new constraint are replanned.
    std::vector<char> affected(k, 0);
    for (const Constraint& c : constraints) {
        if (c.kind == ConstraintKind::kLengthMax) {
            for (int a = 0; a < k; ++a) affected[a] = 1;
        } else {
            affected[c.agent] = 1;
        }
    }
    std::vector<int> replanned;
    for (int a = 0; a < k; ++a) {
        if (!affected[a]) continue;
        ConstraintTable fresh(inst.grid, inst.goals[a]);
        bool mdd_kept = child->mdds[a] != nullptr;
        for (const Constraint& c : constraints) {
            if (const std::optional<Constraint> mine = constraint_for(c, a)) {
                fresh.add(*mine);
                mdd_kept = mdd_kept && child->mdds[a]->unchanged_by(*mine);
            }
        }
        // An MDD no new constraint touches is still the agent's MDD (length
        // constraints on another agent mostly leave every other agent's MDD alone).
        if (!mdd_kept) child->mdds[a] = nullptr;
        if (path_satisfies(parent.path(a), fresh)) continue;
        child->mdds[a] = nullptr;
        const int old_cost = path_cost(parent.path(a), inst.goals[a]);
        std::optional<Path> path = ctx_.plan(*child, a, {}, old_cost);
        if (!path) {
            if (pruned) {
                *pruned = static_cast<int>(pruned_.size());
                pruned_.push_back(constraints);
            }
            return nullptr;
        }
        child->g += path_cost(*path, inst.goals[a]) - old_cost;
        child->paths[a] = std::make_shared<const Path>(std::move(*path));
        replanned.push_back(a);
    }
    // Agents whose constraints and path are the parent's keep their conflicts' classes.
    std::vector<char> same_inputs;
    if (parent.classified) {
        same_inputs.resize(k);
        for (int a = 0; a < k; ++a) same_inputs[a] = !affected[a];
        for (int a : replanned) same_inputs[a] = 0;
    }
    ctx_.update_conflicts(*child, parent.conflicts, replanned, same_inputs);
    // Until its own h is computed, the child keeps the parent's f as a lower bound
    // (its solutions are a subset of the parent's).
    child->h = static_cast<int>(std::max<long long>(0, parent.f - child->g));
    child->f = std::max(child->g + child->h, parent.f);
    nodes_.push_back(std::move(child));
    ++ctx_.stats().ct_generated;
    return nodes_.back().get();
}

const Conflict& HighLevel::choose_conflict(CTNode& node) {
    classify_conflicts(ctx_, node, defer_gr());
    const bool prioritize = ctx_.config().prioritize_conflicts;
    // Ties within a class and kind (docs/solver.md): a fixed pseudo-random order, a hash
    // of the conflict mixed with the seed; with "!earliest" the earliest first, hashed
    // only when a seed is given (the order before the hash became the default).
    const std::uint64_t seed = ctx_.limits().seed;
    const bool earliest = ctx_.config().earliest_conflict_first;
    const bool hashed = !earliest || seed != 0;
    auto tie_key = [seed](const Conflict& c) {
        std::uint64_t h = mix(seed + 1);
        for (std::uint64_t x : {std::uint64_t(c.a1), std::uint64_t(c.a2), std::uint64_t(c.type),
                                std::uint64_t(c.u), std::uint64_t(c.v + 1)})
            h = mix(h ^ x);
        return h;
    };
    // The class decides, except that with `reasoning_first` a cardinal conflict that
    // symmetry reasoning recognised goes ahead of the head-on classes too.
    const bool reasoning_first = ctx_.config().reasoning_first;
    auto rank = [reasoning_first](const Conflict& c) {
        if (reasoning_first && c.kind != ConflictKind::kStandard &&
            c.cls == ConflictClass::kCardinal)
            return kNumConflictClasses;
        return static_cast<int>(c.cls);
    };
    // Among equals: target, corridor, rectangle, generalised rectangle, standard.
    auto kind_rank = [](ConflictKind k) {
        switch (k) {
            case ConflictKind::kTarget:
                return 4;
            case ConflictKind::kCorridor:
                return 3;
            case ConflictKind::kRectangle:
                return 2;
            case ConflictKind::kGeneralisedRectangle:
                return 1;
            case ConflictKind::kStandard:
                break;
        }
        return 0;
    };
    // `kx` and `ky` are the tie keys of x and y, each computed once per conflict.
    auto before = [&](const Conflict& x, std::uint64_t kx, const Conflict& y, std::uint64_t ky) {
        if (prioritize && rank(x) != rank(y)) return rank(x) > rank(y);
        if (x.kind != y.kind) return kind_rank(x.kind) > kind_rank(y.kind);
        if (earliest && x.t != y.t) return x.t < y.t;
        if (kx != ky) return kx < ky;
        if (x.a1 != y.a1) return x.a1 < y.a1;
        if (x.a2 != y.a2) return x.a2 < y.a2;
        if (x.type != y.type) return x.type < y.type;
        if (x.u != y.u) return x.u < y.u;
        if (x.v != y.v) return x.v < y.v;
        return x.t < y.t;
    };
    const Conflict* best = &node.conflicts.front();
    std::uint64_t best_key = hashed ? tie_key(*best) : 0;
    bool pending = false;
    for (const Conflict& c : node.conflicts) {
        pending = pending || c.gr_pending;
        const std::uint64_t key = hashed ? tie_key(c) : 0;
        if (before(c, key, *best, best_key)) best = &c, best_key = key;
    }
    if (!pending) return *best;
    // Deferred generalised-rectangle reasoning: run on each conflict that could beat the
    // choice so far if it became a cardinal generalised rectangle (the most it can
    // become; it never falls in the order). The choice only rises, so one pass finds
    // the conflict that resolving them all would choose.
    for (Conflict& c : node.conflicts) {
        if (!c.gr_pending) continue;
        const std::uint64_t key = hashed ? tie_key(c) : 0;
        if (&c != best) {
            Conflict most = c;
            most.cls = ConflictClass::kCardinal;
            most.kind = ConflictKind::kGeneralisedRectangle;
            if (!before(most, key, *best, best_key)) continue;
        }
        resolve_generalised_rectangle(ctx_, node, c);
        if (&c != best && before(c, key, *best, best_key)) best = &c, best_key = key;
    }
    return *best;
}

// Bypass: a child as cheap as `node` with a smaller tie count (fewer pairs of agents
// in conflict). Its paths satisfy the child's constraints, a superset of the node's, at the node's
// cost, so they are an optimal plan for the node too; the node takes them (its MDDs stay valid:
// every agent's constraints and cost are unchanged, and so is its h, a bound on the node's
// constraints) and is split again; the children are dropped.
bool HighLevel::adopt_bypass(CTNode& node, const CTNode& child) {
    const bool pairs = ctx_.config().count_conflict_pairs;
    if (child.g != node.g || tie_count(child, pairs) >= tie_count(node, pairs)) return false;
    node.paths = child.paths;
    node.conflicts = child.conflicts;
    // Classes kept in the child hold for the node too (agents whose constraints
    // the child did not change, with the node's paths); the rest are classified
    // again under the node's constraints.
    std::vector<char> touched(ctx_.num_agents(), 0);
    for (const Constraint& c : child.constraints) {
        if (c.kind == ConstraintKind::kLengthMax)
            std::fill(touched.begin(), touched.end(), 1);
        else
            touched[c.agent] = 1;
    }
    for (Conflict& c : node.conflicts)
        if (touched[c.a1] || touched[c.a2]) forget_class(c);
    node.classified = false;
    ++ctx_.stats().bypasses;
    return true;
}

void HighLevel::run(const std::vector<Constraint>& root_constraints) {
    try {
        search(root_constraints);
    } catch (const LimitReached& e) {
        if (ctx_.limits().within_search) throw;
        finish(e.kind() == LimitKind::kTime ? SolveStatus::kTimeout : SolveStatus::kMemoryLimit);
    }
    if (ctx_.limits().proof && !nodes_.empty() && result_.status != SolveStatus::kMemoryLimit)
        log_tree();
}

void HighLevel::search(const std::vector<Constraint>& root_constraints) {
    Stats& stats = ctx_.stats();
    CTNode* root = make_root(root_constraints);
    if (!root) {
        result_.reason = "an agent has no path under the root constraints";
        finish(SolveStatus::kInfeasible);
        return;
    }
    raise_lower_bound(root->f);
    OpenList open(ctx_.config().interleaved_open, ctx_.config().count_conflict_pairs);
    open.push(root);
    const Limits& limits = ctx_.limits();
    while (true) {
        ctx_.budget().check();
        if (stats.ct_expanded >= limits.node_limit) return finish(SolveStatus::kNodeLimit);
        CTNode* node = open.pop();
        if (node == nullptr) break;
        if (!node->h_computed && !node->conflicts.empty()) {
            // Lazy heuristic (as in CBSH): computed when the node is first chosen; a node
            // whose f grows goes back to the open list.
            node->h_computed = true;
            node->h = std::max(node->h, compute_h(*node));
            if (node->g + node->h > node->f) {
                node->f = node->g + node->h;
                open.push(node);
                continue;
            }
        }
        raise_lower_bound(node->f);
        if (node->conflicts.empty()) {
            for (const auto& p : node->paths) result_.plan.push_back(*p);
            result_.soc = node->g;
            result_.makespan = makespan(result_.plan, ctx_.instance().goals);
            result_.lower_bound = node->g;
            return finish(SolveStatus::kOptimal);
        }
        ++stats.ct_expanded;
        // Split the node; a bypass (a child as cheap with a smaller tie count) hands its paths
        // to the node, which is split again at once, as one expansion (as in CBSH2-RTC),
        // until no child bypasses or no conflict is left.
        bool solved = false;
        while (true) {
            const Conflict conflict = choose_conflict(*node);
            const Split split = make_split(ctx_, *node, conflict);
            if (limits.on_split) limits.on_split(*node, conflict, split);
            ++stats.split_on[static_cast<int>(conflict.cls)];
            ++stats.splits[split.rule->name];
            std::vector<CTNode*> children;
            std::vector<int> proof_children;  // with proof logging: CT ids, or -1 - pruned index
            const bool logging = ctx_.limits().proof != nullptr;
            bool bypassed = false;
            for (const std::vector<Constraint>& constraints : split.children) {
                int pruned = -1;
                if (CTNode* child =
                        make_child(*node, constraints, split.rule, logging ? &pruned : nullptr)) {
                    children.push_back(child);
                    if (logging) proof_children.push_back(child->id);
                    if (ctx_.config().bypass && adopt_bypass(*node, *child)) {
                        for (CTNode* c : children) c->release();
                        bypassed = true;
                        break;
                    }
                } else if (logging) {
                    proof_children.push_back(-1 - pruned);
                }
                ctx_.budget().check();
            }
            if (bypassed) {
                if (node->conflicts.empty()) {
                    solved = true;
                    break;
                }
                ctx_.budget().check();
                continue;
            }
            if (logging) {
                if (!node->proof) node->proof = std::make_shared<NodeProof>();
                node->proof->split = true;
                node->proof->rule = split.rule;
                node->proof->witness = split.witness;
                node->proof->children = std::move(proof_children);
            }
            for (CTNode* child : children) open.push(child);
            node->release();
            break;
        }
        if (solved) {
            for (const auto& p : node->paths) result_.plan.push_back(*p);
            result_.soc = node->g;
            result_.makespan = makespan(result_.plan, ctx_.instance().goals);
            result_.lower_bound = node->g;
            return finish(SolveStatus::kOptimal);
        }
    }
    result_.reason = "the constraint tree was exhausted";
    finish(SolveStatus::kInfeasible);
}

void HighLevel::log_tree() {
    ProofLog& log = *ctx_.limits().proof;
    const bool main_tree = !ctx_.limits().within_search;
    const int tree = main_tree ? ProofLog::kMainTree : log.new_tree();
    std::vector<int> agents = ctx_.limits().proof_agents;
    if (agents.empty())
        for (int a = 0; a < ctx_.num_agents(); ++a) agents.push_back(a);
    const long long claim =
        result_.status == SolveStatus::kOptimal ? result_.soc : result_.lower_bound;
    log.begin_tree(tree, agents, claim);
    // Parents first: the root, then each split's children in order (breadth first),
    // each node written as it comes (views of the nodes' own data, no copy).
    struct Item {
        const CTNode* node;                     // null: a pruned child
        const std::vector<Constraint>* pruned;  // its constraints
        int parent;                             // certificate ids
        int id;
    };
    std::deque<Item> queue{{nodes_.front().get(), nullptr, -1, log.new_node_id()}};
    std::vector<int> children;
    while (!queue.empty()) {
        const Item item = queue.front();
        queue.pop_front();
        ProofNode n;
        n.id = item.id;
        n.parent = item.parent;
        if (!item.node) {
            n.add = item.pruned;
            log.add_node(n, ctx_.grid());
            continue;
        }
        const CTNode& node = *item.node;
        n.add = &node.constraints;
        n.bound = node.f;
        children.clear();
        if (const NodeProof* proof = node.proof.get()) {
            n.h = &proof->h;
            if (proof->split) {
                n.rule = proof->rule;
                n.witness = &proof->witness;
                for (const int child : proof->children) {
                    const int id = log.new_node_id();
                    children.push_back(id);
                    if (child >= 0) {
                        queue.push_back(
                            {nodes_[static_cast<std::size_t>(child)].get(), nullptr, n.id, id});
                    } else {
                        queue.push_back(
                            {nullptr, &pruned_[static_cast<std::size_t>(-1 - child)], n.id, id});
                    }
                }
                n.children = &children;
            }
        }
        log.add_node(n, ctx_.grid());
    }
    result_.proof_tree = tree;
}

}  // namespace

Result solve_constrained(const Instance& instance, const SolverConfig& config, const Limits& limits,
                         const std::vector<Constraint>& root_constraints,
                         const DistanceTable* given_distances) {
    const auto started = Budget::Clock::now();
    Result result;
    result.solver = config.name();
    std::optional<Budget> own_budget;
    Budget& budget =
        limits.budget ? *limits.budget : own_budget.emplace(limits.time_s, limits.memory_mb);
    if (limits.inject_allocation_failure > 0)
        budget.inject_allocation_failure(limits.inject_allocation_failure);
    Limits shared = limits;
    shared.budget = &budget;
    const bool owner = !limits.within_search;
    if (const std::string problem = instance.structural_problem(); !problem.empty()) {
        result.status = SolveStatus::kInfeasible;
        result.reason = problem;
        return result;
    }
    // Every phase below polls the budget; the solve that owns it turns a limit (or an
    // allocation that failed) into a result with the best lower bound proved so far,
    // after the search's memory is released. A sub-search lets it through to its
    // caller's search, which owns the budget.
    try {
        std::optional<DistanceTable> computed;
        if (!given_distances) {
            // Until every distance is known, the bound counts the known ones and the
            // Manhattan distance (a lower bound on a 4-connected grid) for the rest.
            result.lower_bound = manhattan_lower_bound(instance);
            if (owner) budget.raise_lower_bound(result.lower_bound);
            computed.emplace(instance, &budget);
        }
        const DistanceTable& distances = given_distances ? *given_distances : *computed;
        if (const int a = distances.first_unreachable_agent(); a >= 0) {
            result.status = SolveStatus::kInfeasible;
            result.reason =
                "the goal of agent " + std::to_string(a) + " is unreachable from its start";
            result.runtime_s =
                std::chrono::duration<double>(Budget::Clock::now() - started).count();
            return result;
        }
        result.lower_bound = std::max(result.lower_bound, distances.sum_of_distances());
        if (owner) budget.raise_lower_bound(result.lower_bound);
        // The exact feasibility test (core/feasibility.hpp, linear time): an instance
        // without any solution is answered at once, with the reason, instead of after
        // the whole search (which may never end: two agents swapping in a corridor).
        if (owner && root_constraints.empty() && config.feasibility_test) {
            if (const FeasibilityVerdict v = decide_feasibility(instance); !v.feasible) {
                result.status = SolveStatus::kInfeasible;
                result.reason = v.reason;
                result.runtime_s =
                    std::chrono::duration<double>(Budget::Clock::now() - started).count();
                return result;
            }
        }
        auto search =
            std::make_unique<HighLevel>(instance, distances, config, shared, result, owner);
        search->run(root_constraints);
        result.stats.wdg_pair_solves = search->pair_solves();
        if (limits.leave_memory_to_exit) {
            // Kept reachable from a static, so that a leak checker does not report it.
            static auto* graveyard = new std::vector<std::unique_ptr<HighLevel>>();
            graveyard->push_back(std::move(search));
        }
    } catch (const LimitReached& e) {
        if (!owner) throw;
        result.status =
            e.kind() == LimitKind::kTime ? SolveStatus::kTimeout : SolveStatus::kMemoryLimit;
        result.lower_bound = std::max(result.lower_bound, budget.lower_bound());
    } catch (const std::bad_alloc&) {
        if (!owner) throw;
        result.status = SolveStatus::kMemoryLimit;
        result.lower_bound = std::max(result.lower_bound, budget.lower_bound());
        result.reason = "out of memory (an allocation failed)";
    }
    result.runtime_s = std::chrono::duration<double>(Budget::Clock::now() - started).count();
    result.stats.peak_memory_bytes = peak_resident_bytes();
    return result;
}

Result solve(const Instance& instance, const SolverConfig& config, const Limits& limits) {
    return solve_constrained(instance, config, limits, {});
}

}  // namespace hocbs
