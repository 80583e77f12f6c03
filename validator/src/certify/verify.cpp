// The tree verifier. Each tree is walked depth first from its root with one state per
// agent (its cost c_a(N), a witness path, and lazily its constraint table and MDD).
// Entering a child applies its `add`: only the agents it names change, and every other
// agent when it adds a length_max (the range on that agent's goal). A changed agent
// keeps its cost when its witness path obeys the new constraints (costs only grow down
// the tree); otherwise its cost is looked up in a memo of (agent, effective constraint
// set) or searched. Leaving the child undoes all of it.
#include "verify.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <unordered_map>

#include "mapfv/certify/mdd.hpp"
#include "mapfv/certify/vertex_cover.hpp"
#include "rules.hpp"
#include "text.hpp"

namespace mapfv::cert {

namespace {

using Set = std::vector<Constraint>;

struct ConstraintHash {
    std::size_t operator()(const Constraint& c) const noexcept {
        return static_cast<std::size_t>(hash_of(c));
    }
};

// One agent's state at the current node.
struct AgentState {
    std::int64_t cost = kInfinite;
    std::shared_ptr<const std::vector<int>> path;  // witness, null when the cost is infinite
    std::uint64_t version = 0;                     // unique per (agent, constraint set) state
    std::shared_ptr<const ConstraintTable> table;  // built on demand
    std::shared_ptr<const Mdd> mdd;                // built on demand
};

struct MemoEntry {
    int agent;
    Set constraints;
    std::int64_t cost;
    std::shared_ptr<const std::vector<int>> path;
};

// Everything shared by the trees: caches, budget, stats.
struct Shared {
    const Instance& inst;
    const Certificate& cert;
    const CertifyOptions& opt;
    WorkBudget& budget;
    CertifyStats& stats;
    SearchWorkspace ws;
    DistanceCache distances;
    std::unordered_map<std::uint64_t, std::vector<MemoEntry>> memo;
    std::size_t memo_constraints = 0;
    std::map<std::tuple<int, int, std::uint64_t, std::uint64_t>, bool> pairs;
    std::uint64_t next_version = 1;
    std::vector<int> agent_of_goal;  // cell index -> agent, -1
    // BFS distances to each agent's goal, kept for the whole check (every search of
    // the agent needs them; the LRU cache is for the other targets).
    std::vector<std::shared_ptr<const std::vector<int>>> to_goal;
    std::uint64_t goal_bfs = 0;

    const std::vector<int>& goal_distances(int agent) {
        auto& d = to_goal[static_cast<std::size_t>(agent)];
        if (!d) {
            d = std::make_shared<const std::vector<int>>(bfs_distances(
                inst.grid,
                static_cast<int>(inst.grid.index(inst.goals[static_cast<std::size_t>(agent)]))));
            ++goal_bfs;
        }
        return *d;
    }

    Shared(const Instance& i, const Certificate& c, const CertifyOptions& o, WorkBudget& b,
           CertifyStats& s)
        : inst(i),
          cert(c),
          opt(o),
          budget(b),
          stats(s),
          distances(i.grid, std::max<std::size_t>(4, o.distance_cache_cells /
                                                         std::max<std::size_t>(i.grid.size(), 1))),
          agent_of_goal(i.grid.size(), -1),
          to_goal(i.num_agents()) {
        for (std::size_t a = 0; a < i.num_agents(); ++a)
            agent_of_goal[i.grid.index(i.goals[a])] = static_cast<int>(a);
    }
};

// The memo's size, in constraints (40 bytes each; a path counts 1 per 8 cells).
constexpr std::size_t kMaxMemoConstraints = std::size_t{1} << 22;

class TreeVerifier final : public NodeQueries {
  public:
    TreeVerifier(Shared& s, int tree)
        : s_(s),
          tree_(s.cert.trees[static_cast<std::size_t>(tree)]),
          own_(s.inst.num_agents()),
          state_(s.inst.num_agents()),
          start_(s.inst.num_agents(), -1),
          goal_(s.inst.num_agents(), -1) {}

    std::int64_t run() {
        const Grid& g = s_.inst.grid;
        for (int a : tree_.agents) {
            const auto idx = static_cast<std::size_t>(a);
            start_[idx] = static_cast<int>(g.index(s_.inst.starts[idx]));
            goal_[idx] = static_cast<int>(g.index(s_.inst.goals[idx]));
        }
        // The empty node above the root: every agent unconstrained.
        const NodeRecord& root = s_.cert.nodes[static_cast<std::size_t>(tree_.root)];
        for (int a : tree_.agents) {
            guarded(root, [&] { state_[static_cast<std::size_t>(a)] = fresh_state(a); });
        }
        struct Frame {
            int node;
            std::size_t next_child = 0;
            std::int64_t bound = 0;
            std::vector<std::pair<int, AgentState>> undo;
        };
        std::vector<Frame> stack;
        std::int64_t best = kInfinite;
        int best_node = -1;
        auto enter = [&](int node, std::int64_t parent_bound) {
            Frame f{node, 0, 0, {}};
            f.bound = visit(s_.cert.nodes[static_cast<std::size_t>(node)], parent_bound, f.undo);
            const NodeRecord& n = s_.cert.nodes[static_cast<std::size_t>(node)];
            ++s_.stats.nodes;
            if (!n.split) {
                ++s_.stats.frontier;
                if (f.bound < best || best_node < 0) {
                    best = f.bound;
                    best_node = node;
                }
            }
            stack.push_back(std::move(f));
        };
        enter(tree_.root, 0);
        while (!stack.empty()) {
            Frame& top = stack.back();
            const NodeRecord& n = s_.cert.nodes[static_cast<std::size_t>(top.node)];
            if (n.split && top.next_child < n.split->children.size()) {
                const int child = n.split->children[top.next_child++];
                enter(child, top.bound);
                continue;
            }
            leave(n, top.undo);
            stack.pop_back();
        }
        if (tree_.claim > best) {
            const NodeRecord& at = s_.cert.nodes[static_cast<std::size_t>(best_node)];
            Flaw f;
            f.line = tree_.line;
            f.tree = tree_.id;
            f.message = "tree " + std::to_string(tree_.id) + " (line " +
                        std::to_string(tree_.line) + ") claims " + std::to_string(tree_.claim) +
                        " but its verified bound is " + time_text(best) +
                        " (the least over its frontier, at node " + std::to_string(at.id) +
                        ", line " + std::to_string(at.line) + ")";
            throw Rejection(std::move(f));
        }
        return best;
    }

    // ---- NodeQueries (for the rule checks at the current node) --------------------

    std::int64_t earliest_arrival(int agent, Cell target, std::optional<Cell> skip_from) override {
        const Grid& g = s_.inst.grid;
        const int t = static_cast<int>(g.index(target));
        auto dist = s_.distances.from(t);
        const ConstraintTable& table = table_of(agent);
        s_.budget.begin("the earliest-arrival search of agent " + std::to_string(agent) + " to " +
                        to_string(target));
        ++s_.stats.arrival_searches;
        return cert::earliest_arrival(g, table, start_of(agent), goal_of(agent), t,
                                      skip_from ? static_cast<int>(g.index(*skip_from)) : -1, *dist,
                                      s_.budget, s_.ws);
    }
    const std::vector<int>& start_distances(int agent) override {
        held_.push_back(s_.distances.from(start_of(agent)));
        return *held_.back();
    }
    void charge(std::uint64_t n) override {
        s_.budget.begin("the rectangle's cells");
        s_.budget.charge(n);
    }

  private:
    int start_of(int a) const { return start_[static_cast<std::size_t>(a)]; }
    int goal_of(int a) const { return goal_[static_cast<std::size_t>(a)]; }

    template <class F>
    void guarded(const NodeRecord& node, F&& f) {
        try {
            f();
        } catch (const WorkLimit& e) {
            reject_node(node, s_.cert, std::string("refused: ") + e.what(),
                        node.split ? std::optional<Rule>(node.split->rule) : std::nullopt);
        }
    }

    std::vector<Constraint> effective(int a) const {
        std::vector<Constraint> out = own_[static_cast<std::size_t>(a)];
        const Grid& g = s_.inst.grid;
        for (const Constraint& c : length_maxes_)
            if (c.agent != a)
                out.push_back(
                    range(a, g.cell(static_cast<std::size_t>(goal_of(c.agent))), c.t, kForever));
        return out;
    }

    const ConstraintTable& table_of(int a) {
        AgentState& st = state_[static_cast<std::size_t>(a)];
        if (!st.table) {
            const std::vector<Constraint> eff = effective(a);
            st.table = std::make_shared<const ConstraintTable>(s_.inst.grid, goal_of(a), eff);
        }
        return *st.table;
    }

    AgentState fresh_state(int a) {
        AgentState st;
        st.version = s_.next_version++;
        Set key = effective(a);
        std::sort(key.begin(), key.end());
        key.erase(std::unique(key.begin(), key.end()), key.end());
        std::uint64_t h = static_cast<std::uint64_t>(a) * 0x9e3779b97f4a7c15ULL;
        for (const Constraint& c : key) h = (h ^ hash_of(c)) * 0x100000001b3ULL;
        if (const auto it = s_.memo.find(h); it != s_.memo.end())
            for (const MemoEntry& e : it->second)
                if (e.agent == a && e.constraints == key) {
                    ++s_.stats.memo_hits;
                    st.cost = e.cost;
                    st.path = e.path;
                    return st;
                }
        st.table = std::make_shared<const ConstraintTable>(s_.inst.grid, goal_of(a), key);
        const ConstraintTable& table = *st.table;
        const std::vector<int>& dist = s_.goal_distances(a);
        s_.budget.begin("the cost search of agent " + std::to_string(a));
        ++s_.stats.cost_searches;
        CostResult r =
            optimal_cost(s_.inst.grid, table, start_of(a), goal_of(a), dist, s_.budget, s_.ws);
        st.cost = r.cost;
        if (r.cost != kInfinite)
            st.path = std::make_shared<const std::vector<int>>(std::move(r.path));
        const std::size_t size = key.size() + (st.path ? st.path->size() / 8 : 0) + 1;
        if (s_.memo_constraints + size <= kMaxMemoConstraints) {
            s_.memo_constraints += size;
            s_.memo[h].push_back({a, std::move(key), st.cost, st.path});
        }
        return st;
    }

    // Applies the node's `add` and computes its verified bound.
    std::int64_t visit(const NodeRecord& node, std::int64_t parent_bound,
                       std::vector<std::pair<int, AgentState>>& undo) {
        const Grid& g = s_.inst.grid;
        bool adds_length_max = false;
        for (const Constraint& c : node.add) {
            own_[static_cast<std::size_t>(c.agent)].push_back(c);
            ++in_path_[c];
            if (c.kind == ConstraintKind::length_max) {
                length_maxes_.push_back(c);
                adds_length_max = true;
            }
        }
        std::vector<int> affected;
        if (adds_length_max) {
            affected = tree_.agents;
        } else {
            for (const Constraint& c : node.add) affected.push_back(c.agent);
            std::sort(affected.begin(), affected.end());
            affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
        }
        guarded(node, [&] {
            for (int a : affected) {
                std::vector<Constraint> fresh;
                for (const Constraint& c : node.add) {
                    if (c.agent == a) fresh.push_back(c);
                    if (c.kind == ConstraintKind::length_max && c.agent != a)
                        fresh.push_back(range(a, g.cell(static_cast<std::size_t>(goal_of(c.agent))),
                                              c.t, kForever));
                }
                if (fresh.empty()) continue;
                AgentState& st = state_[static_cast<std::size_t>(a)];
                undo.emplace_back(a, st);
                if (st.cost == kInfinite) {
                    st = AgentState{kInfinite, nullptr, s_.next_version++, nullptr, nullptr};
                    continue;
                }
                bool keeps = true;
                for (const Constraint& c : fresh)
                    keeps = keeps && !violates(g, *st.path, goal_of(a), c);
                if (keeps) {
                    ++s_.stats.witness_reuses;
                    st = AgentState{st.cost, st.path, s_.next_version++, nullptr, nullptr};
                } else {
                    st = fresh_state(a);
                }
            }
        });
        std::int64_t sum = 0;
        for (int a : tree_.agents) sum = plus(sum, state_[static_cast<std::size_t>(a)].cost);
        std::int64_t bound = kInfinite;
        if (sum != kInfinite) {
            std::int64_t cover = 0;
            guarded(node, [&] { cover = heuristic(node); });
            bound = std::max(parent_bound, plus(sum, cover));
        }
        if (node.bound && *node.bound > bound)
            reject_node(
                node, s_.cert,
                "its bound " + std::to_string(*node.bound) + " is above its verified bound " +
                    time_text(bound) + " (sum of costs " + time_text(sum) +
                    (sum == kInfinite ? ""
                                      : ", with the vertex cover of its h and its parent's bound") +
                    ")",
                node.split ? std::optional<Rule>(node.split->rule) : std::nullopt);
        if (node.split) {
            held_.clear();
            guarded(node, [&] { check_split(node, s_.cert, s_.inst, *this); });
            held_.clear();
        }
        return bound;
    }

    void leave(const NodeRecord& node, std::vector<std::pair<int, AgentState>>& undo) {
        for (auto it = undo.rbegin(); it != undo.rend(); ++it)
            state_[static_cast<std::size_t>(it->first)] = std::move(it->second);
        undo.clear();
        for (auto it = node.add.rbegin(); it != node.add.rend(); ++it) {
            own_[static_cast<std::size_t>(it->agent)].pop_back();
            if (--in_path_[*it] == 0) in_path_.erase(*it);
            if (it->kind == ConstraintKind::length_max) length_maxes_.pop_back();
        }
    }

    // ---- the heuristic ------------------------------------------------------------

    const Mdd& mdd_of(int a) {
        AgentState& st = state_[static_cast<std::size_t>(a)];
        if (!st.mdd) {
            const ConstraintTable& table = table_of(a);
            const std::vector<int>& dist = s_.goal_distances(a);
            s_.budget.begin("the MDD of agent " + std::to_string(a));
            ++s_.stats.mdds;
            st.mdd = std::make_shared<const Mdd>(
                build_mdd(s_.inst.grid, table, start_of(a), goal_of(a), st.cost, dist, s_.budget));
        }
        return *st.mdd;
    }

    // True if agents i and j have no conflict-free pair of paths of their costs.
    bool dependent(int i, int j) {
        const auto key = std::make_tuple(i, j, state_[static_cast<std::size_t>(i)].version,
                                         state_[static_cast<std::size_t>(j)].version);
        if (const auto it = s_.pairs.find(key); it != s_.pairs.end()) {
            ++s_.stats.pair_memo_hits;
            return it->second;
        }
        const Mdd& mi = mdd_of(i);
        const Mdd& mj = mdd_of(j);
        s_.budget.begin("the pair test of agents " + std::to_string(i) + " and " +
                        std::to_string(j));
        ++s_.stats.pair_tests;
        const bool dep = !conflict_free_pair_exists(mi, mj, s_.budget);
        if (s_.pairs.size() > (std::size_t{1} << 20)) s_.pairs.clear();
        s_.pairs.emplace(key, dep);
        return dep;
    }

    // Is `c` (a root constraint of a pair tree) among the effective constraints of
    // its agent at the current node?
    bool effective_here(const Constraint& c) const {
        if (in_path_.count(c)) return true;
        if (c.kind != ConstraintKind::range || c.t_end != kForever) return false;
        const int owner = s_.agent_of_goal[s_.inst.grid.index(c.first)];
        if (owner < 0 || owner == c.agent) return false;
        return in_path_.count(length_max(owner, c.t)) > 0;
    }

    std::int64_t heuristic(const NodeRecord& node) {
        if (node.h.empty()) return 0;
        std::vector<WeightedEdge> edges;
        std::map<int, int> local;
        for (int a : tree_.agents) local.emplace(a, static_cast<int>(local.size()));
        for (const HeuristicEdge& e : node.h) {
            const std::int64_t ci = state_[static_cast<std::size_t>(e.i)].cost;
            const std::int64_t cj = state_[static_cast<std::size_t>(e.j)].cost;
            std::int64_t supported = 0;
            std::string why;
            if (e.tree >= 0) {
                const TreeRecord& t = s_.cert.trees[static_cast<std::size_t>(e.tree)];
                const NodeRecord& root = s_.cert.nodes[static_cast<std::size_t>(t.root)];
                for (const Constraint& c : root.add)
                    if (!effective_here(c))
                        reject_node(
                            node, s_.cert,
                            "\"h\" edge (" + std::to_string(e.i) + ", " + std::to_string(e.j) +
                                ") refers to tree " + std::to_string(t.id) +
                                ", whose root constraint " + to_string(c) +
                                " is not among the effective constraints of agents " +
                                std::to_string(e.i) + " and " + std::to_string(e.j) + " here");
                supported = t.claim - ci - cj;
                why = "tree " + std::to_string(t.id) + " proves " + std::to_string(t.claim) +
                      ", minus c_" + std::to_string(e.i) + " = " + std::to_string(ci) + " and c_" +
                      std::to_string(e.j) + " = " + std::to_string(cj) + ", supports " +
                      std::to_string(supported);
            }
            if (e.dependent && supported < e.w) {
                if (dependent(e.i, e.j)) {
                    supported = std::max<std::int64_t>(supported, 1);
                    why += std::string(why.empty() ? "" : "; ") + "dependent supports 1";
                } else {
                    why += std::string(why.empty() ? "" : "; ") +
                           "the agents are not dependent: they have conflict-free paths of costs " +
                           std::to_string(ci) + " and " + std::to_string(cj);
                }
            }
            if (e.w > supported)
                reject_node(node, s_.cert,
                            "\"h\" edge (" + std::to_string(e.i) + ", " + std::to_string(e.j) +
                                ") has weight " + std::to_string(e.w) +
                                ", more than its justification supports (" + why + ")",
                            node.split ? std::optional<Rule>(node.split->rule) : std::nullopt);
            edges.push_back({local.at(e.i), local.at(e.j), e.w});
        }
        ++s_.stats.covers;
        const CoverResult cover =
            min_weighted_vertex_cover(static_cast<int>(local.size()), edges, s_.opt.max_cover_work);
        s_.stats.cover_work += cover.work;
        // Cover work runs about 100 times faster than search work: charged so.
        s_.budget.begin("the vertex cover");
        s_.budget.charge(cover.work / 100);
        if (!cover.exact) ++s_.stats.inexact_covers;
        return cover.value;
    }

    Shared& s_;
    const TreeRecord& tree_;
    std::vector<std::vector<Constraint>> own_;
    std::vector<AgentState> state_;
    std::vector<Constraint> length_maxes_;
    std::unordered_map<Constraint, int, ConstraintHash> in_path_;
    std::vector<int> start_, goal_;  // cell indices by agent (agents of the tree only)
    std::vector<std::shared_ptr<const std::vector<int>>> held_;
};

}  // namespace

std::vector<std::int64_t> verify_trees(const Instance& instance, const Certificate& cert,
                                       const CertifyOptions& options, WorkBudget& budget,
                                       CertifyStats& stats) {
    Shared shared(instance, cert, options, budget, stats);
    // Trees whose bounds a heuristic uses first (the reader rejected cycles).
    std::vector<int> order;
    std::vector<char> placed(cert.trees.size(), 0);
    for (std::size_t t = 0; t < cert.trees.size(); ++t) {
        std::vector<std::pair<int, std::size_t>> stack{{static_cast<int>(t), 0}};
        while (!stack.empty()) {
            auto& [cur, next] = stack.back();
            if (placed[static_cast<std::size_t>(cur)]) {
                stack.pop_back();
                continue;
            }
            const auto& uses = cert.trees[static_cast<std::size_t>(cur)].uses;
            if (next < uses.size()) {
                const int u = uses[next++];
                if (!placed[static_cast<std::size_t>(u)]) stack.push_back({u, 0});
                continue;
            }
            placed[static_cast<std::size_t>(cur)] = 1;
            order.push_back(cur);
            stack.pop_back();
        }
    }
    std::vector<std::int64_t> bounds(cert.trees.size(), kInfinite);
    auto tally = [&] {
        stats.bfs = shared.distances.computed() + shared.goal_bfs;
        stats.work = budget.used();
    };
    try {
        for (int t : order) {
            ++stats.trees;
            TreeVerifier v(shared, t);
            bounds[static_cast<std::size_t>(t)] = v.run();
        }
    } catch (...) {
        tally();
        throw;
    }
    tally();
    return bounds;
}

}  // namespace mapfv::cert
