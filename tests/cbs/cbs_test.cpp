// CBS and ICBS on hand-made instances with known optimal SOC; limits, infeasibility,
// determinism. Every solved plan goes through the independent validator.
#include <catch2/catch.hpp>

#include "cbs/search.hpp"
#include "ct/ct_node.hpp"
#include "ct/split.hpp"
#include "support/classified_root.hpp"
#include "support/instances.hpp"
#include "support/solve_checked.hpp"
#include "support/validate.hpp"

using namespace hocbs;

using test::solve_checked;

TEST_CASE("cbs: bundled instances have their known optimal SOC") {
    struct Known {
        const char* name;
        int k;
        long long soc;
    };
    for (const Known& c :
         {Known{"corridor-pocket", 2, 15}, Known{"swap-2x3", 2, 6}, Known{"goal-pass", 2, 7}}) {
        const Instance inst = test::bundled(c.name, c.k);
        for (const char* v : {"CBS", "ICBS"}) {
            INFO(c.name << " with " << v);
            const Result r = solve_checked(inst, v);
            REQUIRE(r.status == SolveStatus::kOptimal);
            CHECK(r.soc == c.soc);
            const mapfv::OracleResult oracle = mapfv::solve_optimal(test::to_mapfv(inst));
            REQUIRE(oracle.status == mapfv::OracleStatus::optimal);
            CHECK(oracle.soc == c.soc);
        }
    }
}

TEST_CASE("cbs: CBS and ICBS agree on every bundled instance") {
    for (auto [name, k] : {std::pair{"corridor-pocket", 2},
                           {"swap-2x3", 2},
                           {"goal-pass", 2},
                           {"warehouse-aisle", 6}}) {
        const Instance inst = test::bundled(name, k);
        const Result cbs = solve_checked(inst, "CBS");
        const Result icbs = solve_checked(inst, "ICBS");
        INFO(name);
        REQUIRE(cbs.status == SolveStatus::kOptimal);
        REQUIRE(icbs.status == SolveStatus::kOptimal);
        CHECK(cbs.soc == icbs.soc);
        CHECK(icbs.stats.ct_expanded <= cbs.stats.ct_expanded);
    }
}

TEST_CASE("cbs: an agent that sits on its goal and is passed later pays for it") {
    // goal-pass: agent 0 is next to its goal; agent 1 must cross it, so agent 0 has to
    // leave its goal for the pocket and come back (cost 3 instead of 1).
    const Instance inst = test::bundled("goal-pass", 2);
    for (const char* v : {"CBS", "ICBS"}) {
        const Result r = solve_checked(inst, v);
        REQUIRE(r.status == SolveStatus::kOptimal);
        CHECK(r.soc == 7);
        CHECK(path_cost(r.plan[0], inst.goals[0]) == 3);
        CHECK(std::count(r.plan[0].begin(), r.plan[0].end(), inst.goals[0]) == 2);
    }
}

TEST_CASE("cbs: limits end the search with a lower bound, never a wrong plan") {
    const Instance inst = test::bundled("warehouse-aisle", 6);
    Limits limits;
    limits.node_limit = 3;
    const Result r = solve_checked(inst, "CBS", limits);
    CHECK(r.status == SolveStatus::kNodeLimit);
    CHECK(r.plan.empty());
    CHECK(r.lower_bound >= 48);  // the sum of distances
    // Never above the optimum. Six agents are beyond the validator's exhaustive oracle;
    // the optimum here is the default variant's, its plan checked by the validator
    // (62; CBS without a node limit agrees).
    const Result best = solve_checked(inst, default_variant(), {});
    REQUIRE(best.status == SolveStatus::kOptimal);
    CHECK(best.soc == 62);
    CHECK(solve_checked(inst, "CBS", {}).soc == best.soc);
    CHECK(r.lower_bound <= best.soc);
    limits = {};
    limits.time_s = 0;
    CHECK(solve_checked(inst, "CBS", limits).status == SolveStatus::kTimeout);
}

TEST_CASE("cbs: unreachable goals and shared goals are infeasible at once") {
    const Instance wall = test::make_instance({".@."}, {{{0, 0}, {2, 0}}});
    Result r = solve_checked(wall, "ICBS");
    CHECK(r.status == SolveStatus::kInfeasible);
    CHECK(r.reason == "the goal of agent 0 is unreachable from its start");
    CHECK(r.stats.ct_expanded == 0);
    Instance shared = test::make_instance({"...."}, {{{0, 0}, {2, 0}}, {{3, 0}, {2, 0}}});
    r = solve_checked(shared, "CBS");
    CHECK(r.status == SolveStatus::kInfeasible);
    CHECK(r.reason == "agents 0 and 1 share the goal (2,0)");
}

TEST_CASE("cbs: a swap in a one-cell-wide corridor never yields a plan") {
    const Instance line = test::make_instance({"...."}, {{{0, 0}, {3, 0}}, {{3, 0}, {0, 0}}});
    Limits limits;
    limits.node_limit = 200;
    // The search alone never ends on it (every child has a conflict again)...
    const Result r = solve_checked(line, "ICBS!no-feasibility", limits);
    CHECK(r.status == SolveStatus::kNodeLimit);
    CHECK(r.plan.empty());
    // ... the feasibility test before it answers at once, with the reason.
    const Result decided = solve_checked(line, "ICBS", limits);
    CHECK(decided.status == SolveStatus::kInfeasible);
    CHECK(decided.stats.ct_expanded == 0);
    CHECK(decided.reason ==
          "agents 0 and 1 must pass each other on the corridor (0,0)-(3,0) and can reach no cell "
          "off it");
}

TEST_CASE("cbs: same instance, config and seed give the same plan and counts") {
    const Instance inst = test::bundled("warehouse-aisle", 6);
    for (std::uint64_t seed : {0, 7}) {
        Limits limits;
        limits.seed = seed;
        const Result a = solve_checked(inst, "ICBS", limits);
        const Result b = solve_checked(inst, "ICBS", limits);
        CHECK(a.plan == b.plan);
        CHECK(a.stats.ct_expanded == b.stats.ct_expanded);
        CHECK(a.stats.ct_generated == b.stats.ct_generated);
        CHECK(a.stats.ll_expanded == b.stats.ll_expanded);
    }
}

// Ties among conflicts of the chosen class and kind: "!earliest" takes the earliest;
// the default (a hashed order) does not always, and is the same order on every run.
TEST_CASE("cbs: conflicts of equal class go by a fixed hashed order, or earliest first") {
    const Instance inst = test::bundled("warehouse-aisle", 6);
    for (const bool earliest : {true, false}) {
        long long splits = 0, not_earliest = 0;
        std::vector<int> chosen_times;
        Limits limits;
        limits.on_split = [&](const CTNode& node, const Conflict& c, const Split&) {
            ++splits;
            chosen_times.push_back(c.t);
            for (const Conflict& o : node.conflicts)
                if (o.cls == c.cls && o.kind == c.kind && o.t < c.t) {
                    ++not_earliest;
                    break;
                }
        };
        const std::string name = earliest ? "ICBS!earliest" : "ICBS";
        const Result r = solve_checked(inst, name, limits);
        INFO(name);
        REQUIRE(r.status == SolveStatus::kOptimal);
        REQUIRE(splits > 1);
        if (earliest)
            CHECK(not_earliest == 0);
        else
            CHECK(not_earliest > 0);
        const std::vector<int> first = chosen_times;
        chosen_times.clear();
        splits = 0;
        solve_checked(inst, name, limits);
        CHECK(chosen_times == first);
    }
}

TEST_CASE("cbs: root constraints are honoured (solve_constrained)") {
    const Instance inst = test::bundled("swap-2x3", 2);
    // Forbid agent 0 from the top middle cell at t=1: it must take the long way or wait.
    const auto config = config_from_name("ICBS");
    const Result r =
        solve_constrained(inst, *config, {}, {Constraint::vertex(0, inst.grid.cell(1, 0), 1)});
    REQUIRE(r.status == SolveStatus::kOptimal);
    CHECK(r.plan[0][1] != inst.grid.cell(1, 0));
    CHECK(r.soc == 6);  // agent 0 takes the bottom row, agent 1 the top
    CHECK(path_cost(r.plan[0], inst.goals[0]) == 4);
}

TEST_CASE("solver config: names round-trip; unknown names are rejected") {
    for (const std::string& n : variant_names()) {
        const auto c = config_from_name(n);
        REQUIRE(c);
        CHECK(c->name() == n);
    }
    CHECK_FALSE(config_from_name("XCBS"));
    CHECK_FALSE(config_from_name("CBS+"));
    CHECK_FALSE(config_from_name("ICBS+hh"));
    CHECK_FALSE(config_from_name("CBS+h"));  // reasoning needs ICBS's classification
    CHECK(config_from_name("CBS!unsafe:dropped-constraint")->is_unsafe());
    // Bypass: on in the ICBS family, a tag switches it.
    CHECK_FALSE(config_from_name("CBS")->bypass);
    CHECK(config_from_name("WDG+hr")->bypass);
    CHECK_FALSE(config_from_name("WDG+hr!no-bp")->bypass);
    CHECK(config_from_name("WDG+hr!no-bp")->name() == "WDG+hr!no-bp");
    CHECK(config_from_name("CBS!bp")->bypass);
    CHECK(config_from_name("CBS!bp")->name() == "CBS!bp");
    CHECK_FALSE(config_from_name("CBS!no-bp"));
    CHECK_FALSE(config_from_name("ICBS!bp"));
    // The interleaved open list: on everywhere, a tag keeps one order.
    CHECK(config_from_name("CBS")->interleaved_open);
    CHECK_FALSE(config_from_name("WDG+hrct!one-order")->interleaved_open);
    CHECK(config_from_name("WDG+hrct!one-order")->name() == "WDG+hrct!one-order");
    CHECK(config_from_name("CBS!one-order")->name() == "CBS!one-order");
    // Ties among conflicts of a class: hashed by default, a tag takes the earliest.
    CHECK_FALSE(config_from_name("WDG+hrct")->earliest_conflict_first);
    CHECK(config_from_name("WDG+hrct!earliest")->earliest_conflict_first);
    CHECK(config_from_name("WDG+hrct!earliest")->name() == "WDG+hrct!earliest");
    CHECK(config_from_name("CBS!earliest")->name() == "CBS!earliest");
    CHECK(config_from_name("WDG+r!rect-late")->rectangle_late_entrances);
    CHECK(config_from_name("WDG+r!rect-late")->name() == "WDG+r!rect-late");
    CHECK_FALSE(config_from_name("WDG+r")->rectangle_late_entrances);
    CHECK_FALSE(config_from_name("WDG!rect-late"));
    CHECK(config_from_name("WDG+r!rect-cardinal")->rectangle_cardinal_only);
    CHECK(config_from_name("WDG+r!rect-cardinal")->name() == "WDG+r!rect-cardinal");
    CHECK_FALSE(config_from_name("WDG+r")->rectangle_cardinal_only);
    CHECK_FALSE(config_from_name("WDG!rect-cardinal"));
    // GR alone: "!no-box" needs "!gr" (in either order), which needs +r.
    CHECK_FALSE(config_from_name("WDG+r!gr!no-box")->box_rectangles);
    CHECK(config_from_name("WDG+r!no-box!gr")->name() == "WDG+r!gr!no-box");
    CHECK(config_from_name("WDG+r!gr")->box_rectangles);
    CHECK_FALSE(config_from_name("WDG+r!no-box"));
    CHECK_FALSE(config_from_name("WDG!no-box"));
    // A rejected name says which part was rejected.
    auto why = [](const char* name) {
        std::string reason;
        CHECK_FALSE(config_from_name(name, &reason));
        return reason;
    };
    CHECK(why("XCBS") == "the base 'XCBS' is none of CBS, ICBS, CG, DG, WDG");
    CHECK(why("WDG+") == "nothing after '+' (the suffix letters are h, r, c, t)");
    CHECK(why("WDG+hx") == "the suffix letter 'x' is none of h, r, c, t");
    CHECK(why("WDG+hh") == "the suffix letter 'h' is given twice");
    CHECK(why("CBS+h") == "CBS has no conflict classification for '+h' (use ICBS+h)");
    CHECK(why("WDG!rect-late") == "the tag '!rect-late' needs +r");
    CHECK(why("WDG+r!no-box") == "the tag '!no-box' needs !gr (rectangle reasoning by GR alone)");
    CHECK(why("WDG+r!pair-nodes=0") ==
          "the tag '!pair-nodes=0' needs a whole number of nodes from 1");
    CHECK_THAT(why("WDG+hrct!one-order!fast"),
               Catch::StartsWith("unknown tag '!fast' (tags: !no-bp"));
    // Ties and bypasses count pairs of agents in conflict; a tag counts conflicts.
    CHECK(config_from_name("CBS")->count_conflict_pairs);
    CHECK_FALSE(config_from_name("WDG+hrct!count-conflicts")->count_conflict_pairs);
    CHECK(config_from_name("WDG+hrct!count-conflicts")->name() == "WDG+hrct!count-conflicts");
    // Pseudo-corridors: on with corridor reasoning, a tag turns them off.
    CHECK(config_from_name("WDG+rct")->pseudo_corridor);
    CHECK_FALSE(config_from_name("WDG+rct!no-pseudo")->pseudo_corridor);
    CHECK(config_from_name("WDG+rct!no-pseudo")->name() == "WDG+rct!no-pseudo");
    CHECK(config_from_name("WDG+rct")->name() == "WDG+rct");
    CHECK_FALSE(config_from_name("WDG+rt!no-pseudo"));
    // Cardinal reasoning conflicts ahead of the head-on classes: with +h and +c or +t
    // only; the paper's +h and +hr keep head-on first.
    CHECK(config_from_name("WDG+hrct")->reasoning_first);
    CHECK(config_from_name("ICBS+ht")->reasoning_first);
    CHECK_FALSE(config_from_name("WDG+hr")->reasoning_first);
    CHECK_FALSE(config_from_name("WDG+rct")->reasoning_first);
    CHECK_FALSE(config_from_name("WDG+hrct!headon-first")->reasoning_first);
    CHECK(config_from_name("WDG+hrct!headon-first")->name() == "WDG+hrct!headon-first");
    CHECK(config_from_name("WDG+hrct")->name() == "WDG+hrct");
    CHECK_FALSE(config_from_name("WDG+hr!headon-first"));
    // WDG's pair node limit.
    CHECK(config_from_name("WDG+hr!pair-nodes=4")->wdg_pair_node_limit == 4);
    CHECK(config_from_name("WDG+hr!pair-nodes=4")->name() == "WDG+hr!pair-nodes=4");
    CHECK(config_from_name("WDG!pair-nodes=32")->name() == "WDG");
    for (const char* bad : {"WDG!pair-nodes=0", "WDG!pair-nodes=", "WDG!pair-nodes=x",
                            "WDG!pair-nodes=3x", "DG!pair-nodes=4", "ICBS!pair-nodes=4"})
        CHECK_FALSE(config_from_name(bad));
}

TEST_CASE("bypass: adopts equal-cost children with fewer conflicts, and stays optimal") {
    // Every placement of two agents on an open 3x3 grid: the root
    // plans agents in order, each avoiding only the ones before it, so a later agent
    // may be boxed in by an earlier one that has equal-cost detours; replanning the
    // earlier one (with everyone's paths to avoid) is such a child. With and without
    // bypass the optimum is the same, and bypass happens.
    Instance inst;
    inst.grid = Grid(3, 3, std::vector<bool>(9, false));
    long long bypasses = 0;
    int instances = 0;
    for (Cell s0 = 0; s0 < 9; ++s0)
        for (Cell g0 = 0; g0 < 9; ++g0)
            for (Cell s1 = 0; s1 < 9; ++s1)
                for (Cell g1 = 0; g1 < 9; ++g1) {
                    if (s0 == s1 || g0 == g1 || s0 == g0 || s1 == g1) continue;
                    inst.starts = {s0, s1};
                    inst.goals = {g0, g1};
                    for (const char* name : {"ICBS", "WDG+rct"}) {
                        const Result with = solve(inst, *config_from_name(name), {});
                        const Result without =
                            solve(inst, *config_from_name(std::string(name) + "!no-bp"), {});
                        REQUIRE(with.status == without.status);
                        REQUIRE(with.soc == without.soc);
                        REQUIRE(without.stats.bypasses == 0);
                        bypasses += with.stats.bypasses;
                    }
                    const Result cbs_bp = solve(inst, *config_from_name("CBS!bp"), {});
                    REQUIRE(cbs_bp.soc == solve(inst, *config_from_name("CBS"), {}).soc);
                    bypasses += cbs_bp.stats.bypasses;
                    ++instances;
                }
    CHECK(instances > 1000);
    CHECK(bypasses > 0);
}

TEST_CASE("mdd cache: a node with the same constraints for an agent gets the cached MDD") {
    const Instance inst = test::bundled("swap-2x3", 2);
    auto r = test::classified_root(inst, "ICBS");
    const long long built = r->stats.mdds_built;
    // A second root with the same (no) constraints: its MDDs come from the cache.
    std::unique_ptr<CTNode> again = r->ctx->make_root({});
    for (int a = 0; a < 2; ++a) {
        const Mdd& first = r->ctx->mdd(*r->node, a);
        const Mdd& second = r->ctx->mdd(*again, a);
        CHECK(&first == &second);
    }
    CHECK(r->stats.mdds_built == std::max<long long>(built, 2));
    CHECK(r->stats.mdd_cache_hits >= 2);
    // Another constraint on agent 0: a different key, a fresh MDD.
    std::unique_ptr<CTNode> constrained =
        r->ctx->make_root({Constraint::vertex(0, inst.grid.cell(1, 0), 1)});
    const Mdd& other = r->ctx->mdd(*constrained, 0);
    CHECK(&other != &r->ctx->mdd(*r->node, 0));
}

// The two orders of the open list pop least-f nodes only: the f of the nodes expanded
// never decreases (children have at least their parent's f, and a node whose h is
// computed goes back with a larger f). Both reach the optimum, and the interleaving
// does change which nodes are expanded (on a plateau the newest-first order goes deep).
TEST_CASE(
    "open list: both orders expand nodes in non-decreasing f, and interleaving changes the order") {
    Instance inst;
    inst.grid = Grid(3, 3, std::vector<bool>(9, false));
    int instances = 0, differ = 0;
    for (Cell s0 = 0; s0 < 9; ++s0)
        for (Cell s1 = 0; s1 < 9; ++s1)
            for (Cell g1 = 0; g1 < 9; ++g1) {
                const Cell g0 = 8 - s0;
                const Cell s2 = 4, g2 = (s0 + 3) % 9;
                if (s0 == s1 || s0 == s2 || s1 == s2 || g0 == g1 || g0 == g2 || g1 == g2) continue;
                inst.starts = {s0, s1, s2};
                inst.goals = {g0, g1, g2};
                for (const char* name : {"CBS", "ICBS", "WDG+hrct"}) {
                    std::vector<std::vector<int>> expanded(2);
                    std::vector<long long> socs;
                    for (int one : {0, 1}) {
                        Limits limits;
                        long long last_f = -1;
                        bool monotone = true;
                        limits.on_split = [&](const CTNode& node, const Conflict&, const Split&) {
                            monotone = monotone && node.f >= last_f;
                            last_f = node.f;
                            expanded[one].push_back(node.id);
                        };
                        const Result r = solve(
                            inst, *config_from_name(std::string(name) + (one ? "!one-order" : "")),
                            limits);
                        INFO(name << (one ? "!one-order" : ""));
                        REQUIRE(monotone);
                        REQUIRE(r.status == SolveStatus::kOptimal);
                        REQUIRE(r.lower_bound == r.soc);
                        socs.push_back(r.soc);
                    }
                    REQUIRE(socs[0] == socs[1]);
                    differ += expanded[0] != expanded[1];
                    ++instances;
                }
            }
    INFO(differ << " of " << instances << " searches expanded other nodes");
    CHECK(instances > 500);
    CHECK(differ > 0);
    CHECK(differ < instances);
}
