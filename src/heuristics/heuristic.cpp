// CG / DG / WDG h-values.
#include "heuristics/heuristic.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>

#include "heuristics/vertex_cover.hpp"

namespace hocbs {

bool mdds_compatible(const Mdd& m1, const Mdd& m2) {
    if (m1.empty() || m2.empty()) return false;
    const int depth = std::max(m1.cost(), m2.cost());
    if (m1.level(0)[0] == m2.level(0)[0]) return false;
    // Pairs of MDD nodes (index in m1's level << 32 | index in m2's level) reachable
    // without a conflict, one depth at a time.
    std::vector<std::uint64_t> level{0}, next;
    // Pairs already in `next`: a stamp per (ci, cj), this level's generation when present.
    thread_local std::vector<std::uint32_t> stamp;
    thread_local std::uint32_t generation = 0;
    for (int t = 0; t < depth; ++t) {
        const std::span<const Cell> l1 = m1.level(t);
        const std::span<const Cell> l2 = m2.level(t);
        const std::span<const Cell> n1 = m1.level(t + 1);
        const std::span<const Cell> n2 = m2.level(t + 1);
        next.clear();
        // Wide levels (a product past 4 M pairs, 16 MB of stamps) are sorted instead.
        const std::size_t width = n2.size();
        const bool stamped = n1.size() * width <= (std::size_t{1} << 22);
        if (stamped && stamp.size() < n1.size() * width) stamp.resize(n1.size() * width, 0);
        if (stamped && ++generation == 0) {  // wrapped: wipe the stamps once
            std::fill(stamp.begin(), stamp.end(), 0);
            generation = 1;
        }
        for (const std::uint64_t s : level) {
            const int i = static_cast<int>(s >> 32);
            const int j = static_cast<int>(s & 0xFFFFFFFFU);
            const Cell x = l1[i];
            const Cell y = l2[j];
            for (const int ci : m1.child_indices(t, i)) {
                const Cell nx = n1[ci];
                for (const int cj : m2.child_indices(t, j)) {
                    const Cell ny = n2[cj];
                    if (nx == ny) continue;            // vertex conflict
                    if (nx == y && ny == x) continue;  // swap
                    if (stamped) {
                        std::uint32_t& seen = stamp[static_cast<std::size_t>(ci) * width +
                                                    static_cast<std::size_t>(cj)];
                        if (seen == generation) continue;
                        seen = generation;
                    }
                    next.push_back((static_cast<std::uint64_t>(ci) << 32) |
                                   static_cast<std::uint32_t>(cj));
                }
            }
        }
        if (next.empty()) return false;
        if (!stamped) {
            std::sort(next.begin(), next.end());
            next.erase(std::unique(next.begin(), next.end()), next.end());
        }
        level.swap(next);
    }
    return true;
}

namespace {

bool is_cardinal(ConflictClass c) {
    return c == ConflictClass::kCardinal || c == ConflictClass::kSemiHeadOn ||
           c == ConflictClass::kHeadOn;
}

}  // namespace

int HeuristicCalculator::pair_weight(SearchContext& ctx, CTNode& node, int a1, int a2,
                                     PairEntry& entry) {
    const Instance& inst = ctx.instance();
    const int c1 = path_cost(node.path(a1), inst.goals[a1]);
    const int c2 = path_cost(node.path(a2), inst.goals[a2]);
    if (entry.pair_cost >= 0) {
        ++memo_hits_;
        // Called for dependent pairs only, so at least 1 (an inherited bound may be
        // below the agents' current costs).
        return std::max(1, entry.pair_cost - c1 - c2);
    }
    // The two agents' constraints, renumbered to agents 0 and 1.
    std::vector<Constraint> constraints;
    for (int which : {0, 1}) {
        const int agent = which == 0 ? a1 : a2;
        for (Constraint c : ctx.constraints_of(node, agent)) {
            c.agent = which;
            constraints.push_back(c);
        }
    }
    ++pair_solves_;
    Instance pair;
    pair.grid = inst.grid;
    pair.starts = {inst.starts[a1], inst.starts[a2]};
    pair.goals = {inst.goals[a1], inst.goals[a2]};
    SolverConfig sub = ctx.config();
    sub.heuristic = Heuristic::kNone;
    sub.unsafe = UnsafeSplit::kNone;
    Limits limits;
    limits.node_limit = ctx.config().wdg_pair_node_limit;
    limits.budget = &ctx.budget();  // a limit reached inside ends the whole search
    limits.within_search = true;
    limits.caches = &ctx.caches();  // the same grid: cells and constraints mean the same
    // The node's two paths are of least cost under these constraints: the pair search
    // starts from them instead of planning them again.
    limits.root_paths = {node.paths[static_cast<std::size_t>(a1)],
                         node.paths[static_cast<std::size_t>(a2)]};
    if (ProofLog* log = ctx.limits().proof) {
        limits.proof = log;
        const std::vector<int>& outer = ctx.limits().proof_agents;
        limits.proof_agents = {outer.empty() ? a1 : outer[static_cast<std::size_t>(a1)],
                               outer.empty() ? a2 : outer[static_cast<std::size_t>(a2)]};
    }
    limits.check_kept_classes = ctx.limits().check_kept_classes;
    limits.eager_generalised_rectangle = ctx.limits().eager_generalised_rectangle;
    const DistanceTable distances = ctx.distances().select({a1, a2});
    const Result r = solve_pair_(pair, sub, limits, constraints, &distances);
    ctx.stats().kept_class_mismatches += r.stats.kept_class_mismatches;
    // An optimal pair cost, or (limit reached) a lower bound on it: admissible either way.
    // The sub-problem's lower bound is at least c1 + c2 + 1 here (the agents are
    // dependent), but a limit may stop it before it proves that.
    long long cost = r.status == SolveStatus::kOptimal ? r.soc : r.lower_bound;
    if (r.status == SolveStatus::kInfeasible) cost = c1 + c2 + 1;
    cost = std::max<long long>(cost, c1 + c2 + 1);
    // A result cut short by the node limit is as deterministic as a complete one and is
    // kept; one cut short by the clock is not.
    if (r.status != SolveStatus::kTimeout && r.status != SolveStatus::kMemoryLimit) {
        entry.pair_cost = static_cast<int>(cost);
        entry.limited = r.status == SolveStatus::kNodeLimit;
        entry.proof_tree = r.proof_tree;
        if (r.status == SolveStatus::kOptimal && r.plan.size() == 2) {
            entry.witness = std::make_shared<const Plan>(r.plan);
            memo_bytes_ += (r.plan[0].size() + r.plan[1].size()) * sizeof(Cell);
        }
    }
    return static_cast<int>(cost - c1 - c2);
}

int HeuristicCalculator::compute(SearchContext& ctx, CTNode& node,
                                 std::vector<HeuristicEdge>* why) {
    const Heuristic kind = ctx.config().heuristic;
    if (kind == Heuristic::kNone) return 0;
    if (!node.classified)
        throw std::logic_error(
            "HeuristicCalculator::compute: the node's conflicts are not classified");
    PhaseTimer timer(ctx.stats().time_heuristic_s);
    const int k = ctx.num_agents();
    // Pairs of agents in conflict; for each, whether some conflict is cardinal.
    std::set<std::pair<int, int>> pairs, cardinal_pairs;
    for (const Conflict& c : node.conflicts) {
        const auto p = std::minmax(c.a1, c.a2);
        pairs.insert(p);
        if (is_cardinal(c.cls)) cardinal_pairs.insert(p);
    }
    if (kind == Heuristic::kCG) {
        if (why)
            for (const auto& [i, j] : cardinal_pairs) why->push_back({i, j, 1, true, -1});
        return minimum_vertex_cover(k, {cardinal_pairs.begin(), cardinal_pairs.end()},
                                    &ctx.budget());
    }
    // Dependency and weight of a pair are functions of the two agents' constraints
    // (which fix their costs and MDDs), so they are memoised under those.
    // The keys of the constraints on every agent in a pair (one walk up the tree), at
    // the node and (rarely needed) at its parent.
    std::vector<char> in_pair(static_cast<std::size_t>(k), 0);
    for (const auto& [i, j] : pairs) in_pair[i] = in_pair[j] = 1;
    const SearchContext::Signatures signatures = ctx.constraint_signatures(node, in_pair);
    std::optional<SearchContext::Signatures> parent_signatures;
    // Bounded by the bytes of its keys and plans (about 64 MB; keys grow with the
    // constraints): emptied between nodes, never while this node holds references
    // into it.
    if (memo_bytes_ > (std::size_t{64} << 20)) {
        memo_.clear();
        shared_ids_.clear();
        memo_bytes_ = 0;
    }
    // The length constraints (the keys' shared part) stand in the memo's keys as a
    // number, the same for every pair (-1: not seen yet, so nothing memoised under it).
    auto shared_id = [&](const SearchContext::Signatures& s) {
        const auto it = shared_ids_.find(s.shared_bytes);
        return it == shared_ids_.end() ? -1 : it->second;
    };
    int node_shared = shared_id(signatures);
    if (node_shared < 0) {
        node_shared = static_cast<int>(shared_ids_.size());
        shared_ids_.emplace(signatures.shared_bytes, node_shared);
        memo_bytes_ += signatures.shared_bytes.size();
    }
    int parent_shared = -1;
    // The memo's key: the pair, the length constraints, the sizes, then the keys of the
    // two agents' own constraints (equal keys: the same constraints on both).
    std::string key;
    auto key_of = [&key](const std::pair<int, int>& p, const SearchContext::Signatures& s,
                         int shared) -> const std::string& {
        const std::string_view s1 = s.own(p.first), s2 = s.own(p.second);
        key.clear();
        const int head[5] = {p.first, p.second, shared, static_cast<int>(s1.size()),
                             static_cast<int>(s2.size())};
        key.append(reinterpret_cast<const char*>(head), sizeof head);
        key.append(s1);
        key.append(s2);
        return key;
    };
    std::vector<std::pair<int, int>> dependent;
    std::vector<PairEntry*> entries;
    for (const auto& p : pairs) {
        // (References into an unordered_map stay valid.)
        key_of(p, signatures, node_shared);
        auto slot = memo_.find(key);
        if (slot == memo_.end()) {
            memo_bytes_ += key.size();
            slot = memo_.emplace(key, PairEntry{}).first;
        }
        PairEntry& entry = slot->second;
        // A pair whose sub-search was cut short at the parent is not searched again:
        // the parent's bound holds here too (the child's constraints on the two agents
        // include the parent's, so its two-agent optimum is no smaller), and searching
        // again mostly meets the same plateau.
        if (entry.pair_cost < 0 && node.parent != nullptr) {
            const CTNode& parent = *node.parent;
            if (!parent_signatures) {
                parent_signatures = ctx.constraint_signatures(parent, in_pair);
                parent_shared = shared_id(*parent_signatures);
            }
            const auto it = parent_shared < 0
                                ? memo_.end()
                                : memo_.find(key_of(p, *parent_signatures, parent_shared));
            if (it != memo_.end() && it->second.limited && it->second.pair_cost >= 0) {
                entry.pair_cost = it->second.pair_cost;
                entry.limited = true;
                entry.proof_tree = it->second.proof_tree;
            } else if (it != memo_.end() && it->second.witness) {
                // The parent's optimum with a plan that meets this node's constraints on
                // the two agents too: a lower bound (more constraints) that is reached.
                const Plan& w = *it->second.witness;
                if (path_satisfies(w[0], ctx.table_for(node, p.first)) &&
                    path_satisfies(w[1], ctx.table_for(node, p.second))) {
                    entry.pair_cost = it->second.pair_cost;
                    entry.proof_tree = it->second.proof_tree;
                    entry.witness = it->second.witness;
                    ++witness_reuses_;
                }
            }
        }
        if (cardinal_pairs.count(p)) {
            entry.dependent = 1;  // a cardinal conflict: the MDDs are incompatible
        } else if (entry.dependent < 0) {
            entry.dependent = !mdds_compatible(ctx.mdd(node, p.first), ctx.mdd(node, p.second));
        } else {
            ++memo_hits_;
        }
        if (entry.dependent == 1) {
            dependent.push_back(p);
            entries.push_back(&entry);
        }
    }
    if (kind == Heuristic::kDG) {
        if (why)
            for (const auto& [i, j] : dependent) why->push_back({i, j, 1, true, -1});
        return minimum_vertex_cover(k, dependent, &ctx.budget());
    }
    std::vector<WeightedEdge> edges;
    for (std::size_t i = 0; i < dependent.size(); ++i) {
        const auto [a1, a2] = dependent[i];
        const int w = pair_weight(ctx, node, a1, a2, *entries[i]);
        if (w > 0) edges.push_back({a1, a2, w});
        if (w > 0 && why) why->push_back({a1, a2, w, true, entries[i]->proof_tree});
    }
    return minimum_weighted_vertex_cover(k, edges, kWeightedCoverSteps, &ctx.budget());
}

}  // namespace hocbs
