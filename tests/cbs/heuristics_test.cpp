// CBSH heuristics: the vertex-cover solvers against brute force, and admissibility of
// CG, DG and WDG at the root as a property (h(root) <= optimal SOC - root SOC, with
// the optimum from the independent oracle).
#include <algorithm>
#include <functional>
#include <memory>
#include <numeric>
#include <stdexcept>

#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "audit/validation.hpp"
#include "cbs/classify.hpp"
#include "cbs/search.hpp"
#include "ct/search_context.hpp"
#include "heuristics/heuristic.hpp"
#include "heuristics/vertex_cover.hpp"
#include "properties/tiny.hpp"
#include "support/instances.hpp"

using namespace hocbs;

TEST_CASE("vertex cover: exact solvers agree with brute force on random small graphs") {
    rc::prop("minimum and minimum weighted vertex covers", [] {
        const int n = *rc::gen::inRange(1, 8);
        std::vector<std::pair<int, int>> edges;
        std::vector<WeightedEdge> weighted;
        for (int u = 0; u < n; ++u)
            for (int v = u + 1; v < n; ++v)
                if (*rc::gen::inRange(0, 100) < 40) {
                    edges.emplace_back(u, v);
                    weighted.push_back({u, v, *rc::gen::inRange(1, 4)});
                }
        int best = n;
        for (int mask = 0; mask < (1 << n); ++mask) {
            bool ok = true;
            for (auto [u, v] : edges) ok = ok && (((mask >> u) & 1) || ((mask >> v) & 1));
            if (ok) best = std::min(best, __builtin_popcount(mask));
        }
        RC_ASSERT(minimum_vertex_cover(n, edges) == best);
        // Weighted: values 0..3 per vertex.
        int best_w = 1 << 30;
        std::vector<int> x(n, 0);
        for (int code = 0; code < (1 << (2 * n)); ++code) {
            int sum = 0;
            for (int i = 0; i < n; ++i) sum += x[i] = (code >> (2 * i)) & 3;
            bool ok = true;
            for (const WeightedEdge& e : weighted) ok = ok && x[e.u] + x[e.v] >= e.weight;
            if (ok) best_w = std::min(best_w, sum);
        }
        RC_ASSERT(minimum_weighted_vertex_cover(n, weighted) == best_w);
        // The fallback for big components stays a lower bound.
        RC_ASSERT(minimum_weighted_vertex_cover(n, weighted, /*step_budget=*/1) <= best_w);
    });
}

namespace {
// Reference: the plain enumeration (each x_v from what earlier edges still miss up to
// its heaviest later edge), no bounds: slow, obviously exact.
int reference_wmvc(int n, const std::vector<WeightedEdge>& edges) {
    std::vector<std::vector<std::pair<int, int>>> inc(n);
    for (const WeightedEdge& e : edges)
        inc[e.u].emplace_back(e.v, e.weight), inc[e.v].emplace_back(e.u, e.weight);
    std::vector<int> x(n, 0);
    int best = 1 << 30;
    std::function<void(int, int)> go = [&](int v, int sum) {
        if (sum >= best) return;
        if (v == n) {
            best = sum;
            return;
        }
        int need = 0, top = 0;
        for (auto [w, wt] : inc[v]) {
            if (w < v)
                need = std::max(need, wt - x[w]);
            else
                top = std::max(top, wt);
        }
        for (int value = need; value <= std::max(need, top); ++value) {
            x[v] = value;
            go(v + 1, sum + value);
        }
        x[v] = 0;
    };
    go(0, 0);
    return best;
}
}  // namespace

TEST_CASE(
    "vertex cover: the weighted branch and bound agrees with plain enumeration on bigger graphs") {
    rc::prop(
        "exact on graphs of up to 11 vertices, weights up to 6; the budget fallback is a lower "
        "bound",
        [] {
            const int n = *rc::gen::inRange(2, 12);
            const int density = *rc::gen::inRange(10, 70);
            std::vector<WeightedEdge> edges;
            for (int u = 0; u < n; ++u)
                for (int v = u + 1; v < n; ++v)
                    if (*rc::gen::inRange(0, 100) < density)
                        edges.push_back({u, v, *rc::gen::inRange(1, 7)});
            const int exact = reference_wmvc(n, edges);
            RC_ASSERT(minimum_weighted_vertex_cover(n, edges, 1LL << 40) == exact);
            for (long long budget : {1LL, 10LL, 100LL})
                RC_ASSERT(minimum_weighted_vertex_cover(n, edges, budget) <= exact);
        });
}

TEST_CASE("heuristics: CG, DG and WDG are admissible at the root (vs the oracle)") {
    rc::prop("h(root) <= optimal SOC - root SOC", [] {
        const test::TinyInstance t = *test::any_tiny_instance();
        const mapfv::OracleResult oracle = mapfv::solve_optimal(to_mapfv(t.instance));
        RC_PRE(oracle.status == mapfv::OracleStatus::optimal);
        const DistanceTable distances(t.instance);
        for (const char* name : {"CG", "DG", "WDG", "CG+h", "WDG+h"}) {
            const SolverConfig config = *config_from_name(name);
            Limits limits;
            Stats stats;
            SearchContext ctx(t.instance, distances, config, limits, stats);
            std::unique_ptr<CTNode> root = ctx.make_root({});
            RC_ASSERT(root != nullptr);
            HeuristicCalculator h(&solve_constrained);
            classify_conflicts(ctx, *root);
            const int value = h.compute(ctx, *root);
            RC_ASSERT(value >= 0);
            RC_ASSERT(root->g + value <= oracle.soc);
        }
    });
}

TEST_CASE("heuristics: a head-on corridor meeting has h >= 1 under CG and WDG") {
    const Instance inst = test::bundled("corridor-pocket", 2);
    const DistanceTable distances(inst);
    const mapfv::OracleResult oracle = mapfv::solve_optimal(to_mapfv(inst));
    REQUIRE(oracle.status == mapfv::OracleStatus::optimal);
    for (const char* name : {"CG", "DG", "WDG"}) {
        const SolverConfig config = *config_from_name(name);
        Limits limits;
        Stats stats;
        SearchContext ctx(inst, distances, config, limits, stats);
        auto root = ctx.make_root({});
        HeuristicCalculator h(&solve_constrained);
        CHECK_THROWS_AS(h.compute(ctx, *root), std::logic_error);  // not classified yet
        classify_conflicts(ctx, *root);
        const int value = h.compute(ctx, *root);
        INFO(name);
        CHECK(value >= 1);
        CHECK(root->g + value <= oracle.soc);  // admissible (the oracle's optimum)
        if (std::string(name) == "WDG")
            CHECK(root->g + value == oracle.soc);  // two agents: the pair's optimum is exact
    }
}

// The inherited bound: a pair whose sub-search hit WDG's node limit at a CT node is
// not searched again at its children (whose constraints on the pair include the
// parent's, so the parent's bound holds there), while an exact pair result is only
// reused under equal constraints.
TEST_CASE("heuristics: equal memo keys of two agents' constraints mean equal constraints") {
    // SearchContext::constraint_signatures, the WDG memo's keys (an agent's own
    // constraints, and every length constraint once), against constraint_signature
    // (the canonical form of constraints_of): for one agent, equal keys must mean equal
    // signatures (the memo's keys name the agents too: an agent's own length
    // constraint and another's mean different things). Drawn from a small pool, so that
    // equal keys are common.
    const Instance inst = test::make_instance(
        {"....", "....", "....", "...."},
        {{{0, 0}, {3, 3}}, {{3, 0}, {0, 3}}, {{0, 3}, {3, 0}}, {{3, 3}, {0, 0}}});
    const DistanceTable distances(inst);
    const SolverConfig config = *config_from_name("WDG");
    rc::prop("keys are sound", [&] {
        Limits limits;
        Stats stats;
        SearchContext ctx(inst, distances, config, limits, stats);
        const int depth = *rc::gen::inRange(1, 6);
        std::vector<std::unique_ptr<CTNode>> chain;
        for (int d = 0; d < depth; ++d) {
            auto node = std::make_unique<CTNode>();
            node->parent = chain.empty() ? nullptr : chain.back().get();
            node->depth = d;
            const int n = *rc::gen::inRange(0, 3);
            for (int i = 0; i < n; ++i) {
                const int a = *rc::gen::inRange(0, 4);
                const Cell v = *rc::gen::inRange(0, 3);
                const int t = *rc::gen::inRange(1, 4);
                switch (*rc::gen::inRange(0, 4)) {
                    case 0:
                        node->constraints.push_back(Constraint::vertex(a, v, t));
                        break;
                    case 1:
                        node->constraints.push_back(Constraint::edge(a, v, v + 1, t));
                        break;
                    case 2:
                        node->constraints.push_back(Constraint::range(a, v, t, kForever));
                        break;
                    default:
                        node->constraints.push_back(Constraint::length_max(a, v, t));
                        break;
                }
            }
            chain.push_back(std::move(node));
        }
        struct Keyed {
            std::string key, signature;
        };
        std::vector<Keyed> all;
        const std::vector<char> wanted(4, 1);
        for (const auto& node : chain) {
            const SearchContext::Signatures s = ctx.constraint_signatures(*node, wanted);
            for (int a = 0; a < 4; ++a) {
                std::string key = std::to_string(a) + "/" + std::to_string(s.own(a).size()) + ":";
                key.append(s.own(a));
                key.append(s.shared());
                all.push_back({key, ctx.constraint_signature(*node, a)});
            }
        }
        int equal_keys = 0;
        for (const Keyed& x : all)
            for (const Keyed& y : all) {
                if (x.key != y.key) continue;
                ++equal_keys;
                RC_ASSERT(x.signature == y.signature);
            }
        RC_CLASSIFY(equal_keys > static_cast<int>(all.size()), "some keys equal");
    });
}

TEST_CASE("heuristics: a WDG pair cut short at the parent is not searched again at the child") {
    const Instance inst = test::bundled("corridor-pocket", 2);
    const DistanceTable distances(inst);
    for (const bool limited : {true, false}) {
        const SolverConfig config = *config_from_name(limited ? "WDG!pair-nodes=1" : "WDG");
        Limits limits;
        Stats stats;
        SearchContext ctx(inst, distances, config, limits, stats);
        std::unique_ptr<CTNode> root = ctx.make_root({});
        HeuristicCalculator h(&solve_constrained);
        classify_conflicts(ctx, *root);
        const int at_root = h.compute(ctx, *root);
        CHECK(h.pair_solves() == 1);
        // A child whose new constraint leaves both paths as they are (agent 0 is at
        // its goal long before t = 40), but changes the pair's constraints.
        CTNode child;
        child.parent = root.get();
        child.depth = 1;
        child.constraints = {Constraint::vertex(0, root->path(0).front(), 40)};
        child.paths = root->paths;
        child.mdds.assign(2, nullptr);
        child.conflicts = root->conflicts;
        child.g = root->g;
        classify_conflicts(ctx, child);
        const int at_child = h.compute(ctx, child);
        INFO((limited ? "pair-nodes=1" : "pair-nodes=32"));
        CHECK(at_child >= at_root);
        // Exact at the root: the parent's optimal pair plan meets the new constraint,
        // so its optimum is taken without a search (the next test).
        CHECK(h.pair_solves() == 1);
        CHECK(h.pair_witness_reuses() == (limited ? 0 : 1));
        if (!limited) CHECK(at_child == 3);  // exact: the pair's optimum is 15 - 12
    }
}

// A pair's exact optimum at a node is reused below it when the node's optimal pair plan
// meets the child's constraints on the two agents (adding constraints cannot lower the
// optimum, and that plan reaches it); otherwise the pair is searched again. Either way
// the child's h is what a calculator without the parent's memo computes.
TEST_CASE(
    "heuristics: a WDG pair optimum reused from the parent equals a fresh search (property)") {
    const SolverConfig config = *config_from_name("WDG!pair-nodes=100000");
    rc::prop("h(child) with the parent's memo == h(child) fresh", [&] {
        // An open 4x4 grid (crowded enough for conflicts at the root) with 3 or 4 agents.
        std::vector<Cell> cells(16);
        std::iota(cells.begin(), cells.end(), 0);
        const int k = *rc::gen::inRange(3, 5);
        const std::vector<Cell> starts = test::draw_distinct(cells, k);
        const std::vector<Cell> goals = test::draw_distinct(cells, k);
        std::vector<std::pair<Point, Point>> agents;
        for (int i = 0; i < k; ++i)
            agents.push_back({{starts[i] % 4, starts[i] / 4}, {goals[i] % 4, goals[i] / 4}});
        const Instance inst = test::make_instance({"....", "....", "....", "...."}, agents);
        // (Without a solution, pair searches end at the node limit, and a bound found
        // at the parent is kept below it instead of a fresh one: another test.)
        RC_PRE(mapfv::solve_optimal(to_mapfv(inst)).status == mapfv::OracleStatus::optimal);
        const DistanceTable distances(inst);
        Limits limits;
        Stats stats;
        SearchContext ctx(inst, distances, config, limits, stats);
        std::unique_ptr<CTNode> root = ctx.make_root({});
        RC_PRE(root != nullptr);
        HeuristicCalculator h(&solve_constrained);
        classify_conflicts(ctx, *root);
        h.compute(ctx, *root);
        RC_PRE(!root->conflicts.empty());
        // Children as a split makes them: one constraint on an agent in conflict, on
        // its path (mostly) or next to it, that agent replanned if its path breaks it.
        // Several per root, each against a calculator without the root's memo.
        bool reused = false, searched = false;
        for (int child_no = 0; child_no < 10; ++child_no) {
            const Conflict& conflict = *rc::gen::elementOf(root->conflicts);
            const int a = *rc::gen::element(conflict.a1, conflict.a2);
            const Path& path = root->path(a);
            const int when = *rc::gen::inRange(1, static_cast<int>(path.size()) + 2);
            Cell where = cell_at(path, when);
            if (*rc::gen::inRange(0, 3) == 0) {
                const auto next = inst.grid.neighbours(where);
                where = *rc::gen::elementOf(std::vector<Cell>(next.begin(), next.end()));
            }
            auto child = std::make_unique<CTNode>();
            child->parent = root.get();
            child->depth = 1;
            child->constraints = {Constraint::vertex(a, where, when)};
            child->paths = root->paths;
            child->mdds.assign(root->paths.size(), nullptr);
            child->g = root->g;
            std::vector<int> replanned;
            if (!path_satisfies(path, ctx.table_for(*child, a))) {
                const int old_cost = path_cost(path, inst.goals[a]);
                std::optional<Path> fresh = ctx.plan(*child, a, {}, old_cost);
                if (!fresh) continue;
                child->g += path_cost(*fresh, inst.goals[a]) - old_cost;
                child->paths[a] = std::make_shared<const Path>(std::move(*fresh));
                replanned.push_back(a);
            }
            ctx.update_conflicts(*child, root->conflicts, replanned);
            classify_conflicts(ctx, *child);
            const long long solves = h.pair_solves();
            const long long reuses = h.pair_witness_reuses();
            const int with_memo = h.compute(ctx, *child);
            HeuristicCalculator fresh(&solve_constrained);
            const int without = fresh.compute(ctx, *child);
            RC_ASSERT(with_memo == without);
            reused = reused || h.pair_witness_reuses() > reuses;
            searched = searched || h.pair_solves() > solves;
        }
        RC_CLASSIFY(reused, "an optimum reused");
        RC_CLASSIFY(searched, "a pair searched again");
    });
}

// Limits::root_paths (WDG's pair searches start from the CT node's two paths): the
// search takes the given paths as its root plan, and any least-cost paths give the
// same optimum. Here the given paths come from planning the agents in the reverse
// order (another conflict-avoidance table, so often other paths of the same costs).
TEST_CASE("search: root paths given to a search are its root plan, and the optimum is the same") {
    rc::prop("solve with Limits::root_paths == solve without == the oracle", [] {
        const test::TinyInstance t = *test::any_tiny_instance();
        const mapfv::OracleResult oracle = mapfv::solve_optimal(to_mapfv(t.instance));
        RC_PRE(oracle.status == mapfv::OracleStatus::optimal);
        const int k = t.instance.num_agents();
        Instance reversed = t.instance;
        std::reverse(reversed.starts.begin(), reversed.starts.end());
        std::reverse(reversed.goals.begin(), reversed.goals.end());
        const DistanceTable reversed_distances(reversed);
        const SolverConfig config = *config_from_name("WDG");
        Limits plain;
        Stats stats;
        SearchContext ctx(reversed, reversed_distances, config, plain, stats);
        const std::unique_ptr<CTNode> root = ctx.make_root({});
        RC_ASSERT(root != nullptr);
        // A node limit keeps the odd long search short (under the sanitizers); a search
        // stopped there must still report a sound lower bound.
        Limits given;
        given.node_limit = plain.node_limit = 5000;
        for (int a = k - 1; a >= 0; --a) given.root_paths.push_back(root->paths[a]);
        const Result with = solve(t.instance, config, given);
        const Result without = solve(t.instance, config, plain);
        for (const Result* r : {&with, &without}) {
            RC_ASSERT((r->status == SolveStatus::kOptimal || r->status == SolveStatus::kNodeLimit));
            if (r->status == SolveStatus::kOptimal)
                RC_ASSERT(r->soc == oracle.soc);
            else
                RC_ASSERT(r->lower_bound <= oracle.soc);
        }
        // Conflict-free given paths are the answer as they are (nothing replanned).
        if (root->conflicts.empty()) {
            RC_ASSERT(with.status == SolveStatus::kOptimal);
            RC_ASSERT(with.stats.ct_expanded == 0);
            for (int a = 0; a < k; ++a) RC_ASSERT(with.plan[a] == *given.root_paths[a]);
        }
    });
}

TEST_CASE("search: root paths for another number of agents are refused") {
    const Instance inst = test::bundled("corridor-pocket", 2);
    const DistanceTable distances(inst);
    const SolverConfig config = *config_from_name("WDG");
    Limits limits;
    limits.root_paths = {std::make_shared<const Path>(Path{inst.starts[0]})};
    Stats stats;
    SearchContext ctx(inst, distances, config, limits, stats);
    CHECK_THROWS_AS(ctx.make_root({}), std::invalid_argument);
    CHECK_THROWS_WITH(ctx.make_root({}), "Limits::root_paths: 1 paths for 2 agents");
}
