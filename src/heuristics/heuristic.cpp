// CG / DG / WDG h-values.
#include "heuristics/heuristic.hpp"

#include <algorithm>
#include <set>
#include <unordered_set>

#include "heuristics/vertex_cover.hpp"

namespace hocbs {

bool mdds_compatible(const Mdd& m1, const Mdd& m2) {
    if (m1.empty() || m2.empty()) return false;
    const int depth = std::max(m1.cost(), m2.cost());
    auto key = [](Cell a, Cell b) {
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
               static_cast<std::uint32_t>(b);
    };
    std::vector<std::pair<Cell, Cell>> level;
    if (m1.level(0)[0] == m2.level(0)[0]) return false;
    level.emplace_back(m1.level(0)[0], m2.level(0)[0]);
    for (int t = 0; t < depth; ++t) {
        std::vector<std::pair<Cell, Cell>> next;
        std::unordered_set<std::uint64_t> seen;
        for (auto [x, y] : level) {
            for (Cell nx : m1.successors(x, t)) {
                for (Cell ny : m2.successors(y, t)) {
                    if (nx == ny) continue;                // vertex conflict
                    if (nx == y && ny == x) continue;      // swap
                    if (seen.insert(key(nx, ny)).second) next.emplace_back(nx, ny);
                }
            }
        }
        if (next.empty()) return false;
        level = std::move(next);
    }
    return true;
}

namespace {

bool is_cardinal(ConflictClass c) {
    return c == ConflictClass::kCardinal || c == ConflictClass::kSemiHeadOn ||
           c == ConflictClass::kHeadOn;
}

void append_key(std::string& key, const Constraint& c) {
    for (int x : {static_cast<int>(c.kind), c.cell, c.cell2, c.t, c.t2}) {
        key += std::to_string(x);
        key += ',';
    }
    key += ';';
}

}  // namespace

int HeuristicCalculator::pair_weight(SearchContext& ctx, CTNode& node, int a1, int a2) {
    const Instance& inst = ctx.instance();
    const int c1 = path_cost(node.path(a1), inst.goals[a1]);
    const int c2 = path_cost(node.path(a2), inst.goals[a2]);
    // The two agents' constraints, renumbered to agents 0 and 1.
    std::vector<Constraint> constraints;
    for (int which : {0, 1}) {
        const int agent = which == 0 ? a1 : a2;
        for (Constraint c : ctx.constraints_of(node, agent)) {
            c.agent = which;
            constraints.push_back(c);
        }
    }
    std::string key = std::to_string(a1) + "/" + std::to_string(a2) + ":";
    std::vector<std::string> parts;
    for (const Constraint& c : constraints) {
        std::string part = std::to_string(c.agent) + ":";
        append_key(part, c);
        parts.push_back(std::move(part));
    }
    std::sort(parts.begin(), parts.end());
    for (const std::string& p : parts) key += p;
    if (auto it = memo_.find(key); it != memo_.end()) {
        ++memo_hits_;
        return std::max(0, it->second - c1 - c2);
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
    limits.time_s = std::max(0.0, ctx.limits().time_s - ctx.elapsed_s());
    limits.memory_mb = ctx.limits().memory_mb;
    const DistanceTable distances = ctx.distances().select({a1, a2});
    const Result r = solve_constrained(pair, sub, limits, constraints, &distances);
    // An optimal pair cost, or (limit reached) a lower bound on it: admissible either way.
    // The sub-problem's lower bound is at least c1 + c2 + 1 here (the agents are
    // dependent), but a limit may stop it before it proves that.
    long long cost = r.status == SolveStatus::kOptimal ? r.soc : r.lower_bound;
    if (r.status == SolveStatus::kInfeasible) cost = c1 + c2 + 1;
    cost = std::max<long long>(cost, c1 + c2 + 1);
    // A result cut short by the node limit is as deterministic as a complete one and is
    // kept; one cut short by the clock is not.
    if (r.status != SolveStatus::kTimeout && r.status != SolveStatus::kMemoryLimit)
        memo_[key] = static_cast<int>(cost);
    return static_cast<int>(cost - c1 - c2);
}

int HeuristicCalculator::compute(SearchContext& ctx, CTNode& node) {
    const Heuristic kind = ctx.config().heuristic;
    if (kind == Heuristic::kNone) return 0;
    ctx.classify(node);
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
        return minimum_vertex_cover(k, {cardinal_pairs.begin(), cardinal_pairs.end()});
    }
    std::vector<std::pair<int, int>> dependent;
    for (const auto& p : pairs) {
        if (cardinal_pairs.count(p) || !mdds_compatible(ctx.mdd(node, p.first), ctx.mdd(node, p.second)))
            dependent.push_back(p);
    }
    if (kind == Heuristic::kDG) return minimum_vertex_cover(k, dependent);
    std::vector<WeightedEdge> edges;
    for (auto [a1, a2] : dependent) {
        const int w = pair_weight(ctx, node, a1, a2);
        if (w > 0) edges.push_back({a1, a2, w});
        if (ctx.out_of_time()) break;
    }
    return minimum_weighted_vertex_cover(k, edges);
}

}  // namespace hocbs
