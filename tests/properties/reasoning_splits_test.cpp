// Property 4 for every split the solver actually makes (plain CBS, the head-on splits,
// target, corridor, rectangle and generalised rectangle reasoning): on tiny instances, every split
// observed during a search is checked by enumeration up to a horizon: every pair of conflict-free
// paths of the two agents (each from its start to its goal, staying there) that obey the node's
// constraints satisfies at least one child's constraints, and every child excludes the node's
// current pair of paths. The split rules of the reasoning modules are not constraint patterns
// (barriers, ranges, lengths), so this checks them where split_lemmas_test.cpp cannot; the unsafe
// head-on reproductions show the check has teeth (the unguarded rectangle split has not been caught
// yet: "[.explore]").
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <tuple>

#include "cbs/search.hpp"
#include "core/distance_table.hpp"
#include "ct/ct_node.hpp"
#include "ct/split.hpp"
#include "properties/tiny.hpp"

using namespace hocbs;

namespace {

// Every path of length horizon + 1 from start that is at goal at `horizon` (so every
// path of cost <= horizon, padded with waits), or nothing if there are more than `cap`.
std::optional<std::vector<Path>> all_paths(const Grid& grid, Cell start, Cell goal, int horizon,
                                           std::size_t cap) {
    const std::vector<int> dist = bfs_distances(grid, goal);
    std::vector<Path> out;
    Path cur{start};
    bool overflow = false;
    auto dfs = [&](auto&& self) -> void {
        if (overflow) return;
        const int t = static_cast<int>(cur.size()) - 1;
        const Cell at = cur.back();
        if (dist[at] > horizon - t) return;
        if (t == horizon) {
            out.push_back(cur);
            if (out.size() > cap) overflow = true;
            return;
        }
        cur.push_back(at);
        self(self);
        cur.pop_back();
        for (Cell n : grid.neighbours(at)) {
            cur.push_back(n);
            self(self);
            cur.pop_back();
        }
    };
    if (dist[start] <= horizon) dfs(dfs);
    if (overflow) return std::nullopt;
    return out;
}

bool conflict_free(const Path& p, const Path& q) {
    for (std::size_t t = 0; t < p.size(); ++t) {
        if (p[t] == q[t]) return false;
        if (t > 0 && p[t] == q[t - 1] && q[t] == p[t - 1]) return false;
    }
    return true;
}

// Which children (bit i for child i) `path` of `agent` satisfies.
unsigned satisfied_children(const Grid& grid, const Split& split, int agent, Cell goal,
                            const Path& path) {
    unsigned mask = 0;
    for (std::size_t i = 0; i < split.children.size(); ++i) {
        ConstraintTable table(grid, goal);
        for (const Constraint& c : split.children[i])
            if (const std::optional<Constraint> mine = constraint_for(c, agent)) table.add(*mine);
        if (path_satisfies(path, table)) mask |= 1u << i;
    }
    return mask;
}

struct SplitAudit {
    int checked = 0;  // splits enumerated
    std::map<std::string, int> rules;
    int rectangles_below_cardinal =
        0;                // rectangle splits audited whose class is semi- or non-cardinal
    std::string failure;  // first problem found
    Stats stats;          // of the audited solve
};

// Solves `inst` with `config` for at most `node_limit` nodes, checking each split.
SplitAudit audit_splits(const Instance& inst, const SolverConfig& config, int node_limit,
                        int max_checks) {
    SplitAudit audit;
    Limits limits;
    limits.node_limit = node_limit;
    limits.time_s = 60;
    limits.on_split = [&](const CTNode& node, const Conflict& conflict, const Split& split) {
        if (!audit.failure.empty() || audit.checked >= max_checks) return;
        const int a = conflict.a1, b = conflict.a2;
        const Path& pa = node.path(a);
        const Path& pb = node.path(b);
        const int horizon = static_cast<int>(std::max(pa.size(), pb.size())) + 1;
        if (horizon > 9) return;
        auto all_a = all_paths(inst.grid, inst.starts[a], inst.goals[a], horizon, 20000);
        auto all_b = all_paths(inst.grid, inst.starts[b], inst.goals[b], horizon, 20000);
        if (!all_a || !all_b) return;
        // A split must keep every solution of the node: the paths that obey the node's
        // constraints (corridor ranges are bounded by searches under them).
        auto obeying = [&](std::vector<Path> paths, int agent) {
            ConstraintTable table(inst.grid, inst.goals[agent]);
            for (const CTNode* n = &node; n != nullptr; n = n->parent)
                for (const Constraint& c : n->constraints)
                    if (const std::optional<Constraint> mine = constraint_for(c, agent))
                        table.add(*mine);
            std::erase_if(paths, [&](const Path& p) { return !path_satisfies(p, table); });
            return paths;
        };
        const std::optional<std::vector<Path>> paths_a = obeying(std::move(*all_a), a);
        const std::optional<std::vector<Path>> paths_b = obeying(std::move(*all_b), b);
        ++audit.checked;
        ++audit.rules[split.rule->name];
        if (conflict.kind == ConflictKind::kRectangle && conflict.cls != ConflictClass::kCardinal)
            ++audit.rectangles_below_cardinal;
        const std::string where = split.rule->name + " at " + describe(conflict, inst.grid) + ": ";
        // Progress: each child forbids the current pair of paths.
        auto pad = [&](const Path& p) {
            Path q = p;
            while (static_cast<int>(q.size()) <= horizon) q.push_back(q.back());
            return q;
        };
        const unsigned cur = satisfied_children(inst.grid, split, a, inst.goals[a], pad(pa)) &
                             satisfied_children(inst.grid, split, b, inst.goals[b], pad(pb));
        if (cur != 0) {
            audit.failure = where + "a child keeps the current paths";
            return;
        }
        // Cover: group the paths by the children they satisfy.
        std::map<unsigned, std::vector<const Path*>> by_mask_a, by_mask_b;
        for (const Path& p : *paths_a)
            by_mask_a[satisfied_children(inst.grid, split, a, inst.goals[a], p)].push_back(&p);
        for (const Path& q : *paths_b)
            by_mask_b[satisfied_children(inst.grid, split, b, inst.goals[b], q)].push_back(&q);
        for (const auto& [ma, group_a] : by_mask_a) {
            for (const auto& [mb, group_b] : by_mask_b) {
                if (ma & mb) continue;
                for (const Path* p : group_a) {
                    for (const Path* q : group_b) {
                        if (!conflict_free(*p, *q)) continue;
                        auto show = [&](const Path& x) {
                            std::string s;
                            for (Cell c : x) {
                                const Point pt = inst.grid.point(c);
                                s += "(" + std::to_string(pt.x) + "," + std::to_string(pt.y) + ")";
                            }
                            return s;
                        };
                        audit.failure = where + "no child admits the conflict-free pair a" +
                                        std::to_string(a) + " " + show(*p) + ", a" +
                                        std::to_string(b) + " " + show(*q);
                        return;
                    }
                }
            }
        }
    };
    audit.stats = solve(inst, config, limits).stats;
    return audit;
}

SplitAudit audit_splits(const Instance& inst, const std::string& variant, int node_limit,
                        int max_checks) {
    return audit_splits(inst, *config_from_name(variant), node_limit, max_checks);
}

// Open rooms (4x4 to 5x5, a few walls) with two agents: where rectangles occur.
rc::Gen<test::TinyInstance> open_room() {
    return rc::gen::exec([] {
        const int w = *rc::gen::inRange(4, 6), h = *rc::gen::inRange(4, 6);
        std::vector<bool> blocked(static_cast<std::size_t>(w * h), false);
        const int walls = *rc::gen::inRange(0, 4);
        for (int i = 0; i < walls; ++i)
            blocked[static_cast<std::size_t>(*rc::gen::inRange(0, w * h))] = true;
        Instance inst;
        inst.grid = Grid(w, h, blocked);
        const std::vector<Cell> free = inst.grid.free_cells();  // >= 16 - 3 cells
        if (*rc::gen::arbitrary<bool>()) {
            const std::vector<Cell> starts = test::draw_distinct(free, 2);
            const std::vector<Cell> goals = test::draw_distinct(free, 2);
            inst.starts = starts;
            inst.goals = goals;
        } else {
            // Crossing in step: a0 from (0, k) rightwards and down, a1 from (k, 0)
            // downwards and right (same x + y at time 0), walls cleared under them.
            const int k = *rc::gen::inRange(1, std::min(w, h) - 1);
            const int y1 = *rc::gen::inRange(k, h - 1), x2 = *rc::gen::inRange(k, w - 1);
            inst.starts = {inst.grid.cell(0, k), inst.grid.cell(k, 0)};
            inst.goals = {inst.grid.cell(w - 1, y1), inst.grid.cell(x2, h - 1)};
            for (Cell c : {inst.starts[0], inst.starts[1], inst.goals[0], inst.goals[1]})
                blocked[static_cast<std::size_t>(c)] = false;
            inst.grid = Grid(w, h, blocked);
            if (inst.goals[0] == inst.goals[1])
                inst.goals[1] = inst.grid.cell(w - 1, h - 1) == inst.goals[0]
                                    ? inst.grid.cell(0, h - 1)
                                    : inst.grid.cell(w - 1, h - 1);
        }  // (an unreachable goal is reported infeasible: no splits)
        return test::TinyInstance{inst};
    });
}

// Rooms (6x6 to 8x7) built for rectangles with a late entrance: agent 0 starts in a
// pocket open only downwards and heads up and right, so its Manhattan stretch begins
// at the pocket's mouth at t = 1; agent 1 starts below and right of it, roughly in
// step (x - y one off at most), and heads up; a few random walls elsewhere.
rc::Gen<test::TinyInstance> pocket_room() {
    return rc::gen::exec([] {
        const int w = *rc::gen::inRange(6, 9), h = *rc::gen::inRange(6, 8);
        std::vector<bool> blocked(static_cast<std::size_t>(w * h), false);
        auto at = [w](int x, int y) { return static_cast<std::size_t>(y * w + x); };
        const int walls = *rc::gen::inRange(0, 4);
        for (int i = 0; i < walls; ++i)
            blocked[static_cast<std::size_t>(*rc::gen::inRange(0, w * h))] = true;
        const int px = *rc::gen::inRange(1, 3), py = *rc::gen::inRange(1, 3);
        blocked[at(px - 1, py)] = blocked[at(px + 1, py)] = blocked[at(px, py - 1)] = true;
        blocked[at(px, py)] = blocked[at(px, py + 1)] = false;
        // In step with the mouth (px, py + 1) at t = 1: x - y = px - py - 2 at t = 0.
        const int qy = *rc::gen::inRange(py + 2, h);
        const int qx = std::clamp(px - py - 2 + qy + *rc::gen::inRange(-1, 2), px + 1, w - 1);
        const int gx0 = *rc::gen::inRange(px + 2, w), gy0 = *rc::gen::inRange(0, py + 1);
        const int gx1 = *rc::gen::inRange(px + 1, w), gy1 = *rc::gen::inRange(0, 2);
        for (const auto& [x, y] : {std::pair{qx, qy}, {gx0, gy0}, {gx1, gy1}})
            blocked[at(x, y)] = false;
        Instance inst;
        inst.grid = Grid(w, h, blocked);
        inst.starts = {inst.grid.cell(px, py), inst.grid.cell(qx, qy)};
        inst.goals = {inst.grid.cell(gx0, gy0), inst.grid.cell(gx1, gy1)};
        RC_PRE(inst.goals[0] != inst.goals[1] && inst.starts[1] != inst.goals[0]);
        return test::TinyInstance{inst};
    });
}

}  // namespace

TEST_CASE(
    "properties: rectangle splits with an entrance after time 0 lose no solution (enumerated)") {
    for (const char* variant : {"ICBS+r", "ICBS+r!rect-late"}) {
        INFO(variant);
        rc::prop(std::string("late rectangles of ") + variant, [variant] {
            const test::TinyInstance t = *pocket_room();
            const SplitAudit audit = audit_splits(t.instance, variant, 60, 8);
            RC_CLASSIFY(audit.rules.count("rectangle") > 0, "rectangle split audited");
            RC_CLASSIFY(audit.stats.rectangle_late_on_schedule > 0, "late entrance on schedule");
            RC_CLASSIFY(audit.stats.rectangle_late_guarded > 0, "late entrance guarded");
            RC_ASSERT(audit.failure == "");
        });
    }
}

TEST_CASE("properties: semi- and non-cardinal rectangle splits lose no solution (enumerated)") {
    // Rectangles whose exits do not cross (an agent may pass its barrier beyond the
    // box) are split like cardinal ones; the audit must see some and pass them all.
    int below_cardinal = 0;
    // Two agents alone find a way around each other whenever one exists, so a third,
    // parked in the column right of the box, keeps a2 from passing its barrier there,
    // while a2's MDD (which ignores other agents) still has that way: a1 from (0,1) to
    // (x1,y1) crosses the box's columns, a2 from (1,0) to (w-1,y2) its rows.
    // Five instances per case: about 6 % of them make such a split, so that a run of
    // 60 cases (ctest) misses all with odds of about 1e-8.
    rc::prop("rectangles below cardinal", [&below_cardinal] {
        for (int rep = 0; rep < 5; ++rep) {
            const int w = *rc::gen::inRange(5, 7), h = *rc::gen::inRange(4, 6);
            const int x1 = *rc::gen::inRange(2, w - 1), y1 = *rc::gen::inRange(2, h);
            const int y2 = *rc::gen::inRange(y1, h), park = *rc::gen::inRange(1, y1 + 1);
            std::vector<bool> blocked(static_cast<std::size_t>(w * h), false);
            const int walls = *rc::gen::inRange(0, 2);
            for (int i = 0; i < walls; ++i)
                blocked[static_cast<std::size_t>(*rc::gen::inRange(0, w * h))] = true;
            Instance inst;
            inst.grid = Grid(w, h, blocked);
            const Grid& g = inst.grid;
            inst.starts = {g.cell(0, 1), g.cell(1, 0), g.cell(w - 1, park)};
            inst.goals = {g.cell(x1, y1), g.cell(w - 1, y2), g.cell(w - 1, park)};
            bool usable = inst.goals[1] != inst.goals[2];
            for (Cell c : inst.starts) usable = usable && g.is_free(c);
            for (Cell c : inst.goals) usable = usable && g.is_free(c);
            if (!usable) continue;
            const SplitAudit audit = audit_splits(inst, "ICBS+r", 60, 8);
            below_cardinal += audit.rectangles_below_cardinal;
            RC_CLASSIFY(audit.rectangles_below_cardinal > 0,
                        "semi- or non-cardinal rectangle audited");
            RC_ASSERT(audit.failure == "");
        }
    });
    INFO("semi- or non-cardinal rectangle splits audited: " << below_cardinal);
    CHECK(below_cardinal > 0);
}

TEST_CASE("properties: every split made by the reasoning variants loses no solution (enumerated)") {
    for (const char* variant : {"ICBS+rct", "ICBS+hrct", "WDG+rct", "ICBS+rct!rect-late"}) {
        INFO(variant);
        rc::prop(std::string("splits of ") + variant, [variant] {
            const test::TinyInstance t =
                *rc::gen::oneOf(test::tiny_instance(3), test::corridor_with_pockets(), open_room());
            const SplitAudit audit = audit_splits(t.instance, variant, 60, 8);
            for (const auto& [rule, n] : audit.rules) RC_CLASSIFY(n > 0, rule);
            RC_ASSERT(audit.failure == "");
        });
    }
}

TEST_CASE("properties: generalised rectangle splits lose no solution (enumerated)") {
    // GR alone (no box rectangles, which would take the conflicts first: a configuration
    // that no variant name gives), and with everything else (the !gr variants, where
    // GR splits are rarer: about 2-6 % of these instances against 8-13 % alone).
    // Twenty instances per case alone: 2,000 in a ctest run (3 s in the Debug/ASan
    // build), which all miss a GR split with odds far below 1e-12 (the CHECK below), and
    // enough for teeth: with the barriers set to the raw MDD exits (the crossing
    // condition skipped, a hand mutation) this property failed after 51-56 cases in each
    // of 5 runs; with 3 instances per case it passed 100 cases.
    SolverConfig alone = *config_from_name("ICBS");
    alone.generalised_rectangle = true;
    const std::vector<std::tuple<std::string, SolverConfig, int>> configs = {
        {"ICBS with GR alone", alone, 20},
        {"ICBS+r!gr", *config_from_name("ICBS+r!gr"), 1},
        {"WDG+hrct!gr", *config_from_name("WDG+hrct!gr"), 1}};
    for (const auto& [name, config, reps] : configs) {
        INFO(name);
        // (rc::prop is a Catch section: on the runs of this test case that enter another
        // section, this property is skipped and its count stays at 0.)
        int gr_splits = 0;
        bool ran = false;
        rc::prop("generalised rectangles of " + name, [&config, &gr_splits, &ran, reps] {
            ran = true;
            int n = 0;
            for (int rep = 0; rep < reps; ++rep) {
                const test::TinyInstance t =
                    *rc::gen::oneOf(open_room(), pocket_room(), test::tiny_instance(3));
                const SplitAudit audit = audit_splits(t.instance, config, 60, 8);
                const auto it = audit.rules.find("generalised_rectangle");
                n += it == audit.rules.end() ? 0 : it->second;
                RC_ASSERT(audit.failure == "");
            }
            gr_splits += n;
            RC_CLASSIFY(n > 0, "generalised rectangle split audited");
        });
        INFO("generalised rectangle splits audited: " << gr_splits);
        if (ran && reps > 1) CHECK(gr_splits > 0);
    }
}

TEST_CASE("properties: deferred generalised-rectangle reasoning chooses as eager reasoning does") {
    // The search runs GR reasoning only on conflicts that could beat its choice
    // (classify.hpp); Limits::eager_generalised_rectangle runs it on every conflict at
    // classification. Same plan, same counts, same splits. Ten instances per case
    // (rooms, where GR splits are made), so that the deferral decides often: with the
    // bound on what a pending conflict can become set to its class instead of cardinal
    // (a hand mutation), five per case failed after 55-72 cases in each of 3 runs.
    SolverConfig alone = *config_from_name("ICBS");
    alone.generalised_rectangle = true;
    const std::vector<std::pair<std::string, SolverConfig>> configs = {
        {"ICBS with GR alone", alone},
        {"ICBS+r!gr", *config_from_name("ICBS+r!gr")},
        {"WDG+hrct!gr", *config_from_name("WDG+hrct!gr")},
        {"WDG+r!gr!pair-nodes=1", *config_from_name("WDG+r!gr!pair-nodes=1")}};
    for (const auto& [name, config] : configs) {
        INFO(name);
        long long gr_splits = 0;
        bool ran = false;  // (rc::prop is a Catch section: see above)
        rc::prop("deferred GR of " + name, [&config = config, &gr_splits, &ran] {
            ran = true;
            for (int rep = 0; rep < 10; ++rep) {
                const test::TinyInstance t = *rc::gen::oneOf(open_room(), pocket_room());
                Limits limits;
                limits.node_limit = 200;
                limits.time_s = 1e6;
                const Result deferred = solve(t.instance, config, limits);
                limits.eager_generalised_rectangle = true;
                const Result eager = solve(t.instance, config, limits);
                if (const auto gr = eager.stats.splits.find("generalised_rectangle");
                    gr != eager.stats.splits.end())
                    gr_splits += gr->second;
                RC_ASSERT(deferred.status == eager.status);
                RC_ASSERT(deferred.plan == eager.plan);
                RC_ASSERT(deferred.stats.ct_expanded == eager.stats.ct_expanded);
                RC_ASSERT(deferred.stats.ct_generated == eager.stats.ct_generated);
                RC_ASSERT(deferred.stats.ll_expanded == eager.stats.ll_expanded);
                RC_ASSERT(deferred.stats.splits == eager.stats.splits);
            }
        });
        INFO("generalised rectangle splits: " << gr_splits);
        if (ran) CHECK(gr_splits > 0);
    }
}

// Not in ctest (hidden): a search for a counterexample to the unguarded rectangle
// split, e.g. RC_PARAMS="max_success=100000" property_tests "[.explore]".
TEST_CASE("explore: the unguarded rectangle split", "[.explore]") {
    rc::prop("unguarded", [] {
        const test::TinyInstance t = *rc::gen::oneOf(open_room(), pocket_room());
        const SplitAudit audit =
            audit_splits(t.instance, "ICBS+r!unsafe:rectangle-unguarded", 60, 8);
        for (const auto& [rule, n] : audit.rules) RC_CLASSIFY(n > 0, rule);
        RC_ASSERT(audit.failure == "");
    });
}

// The audit has teeth: the paper's Lemma 4 as printed and the vertex split without the
// additional nodes lose solutions, and the enumeration finds such a split (fixed seeds
// and budgets; without the reproductions the same runs find nothing).
TEST_CASE("properties have teeth: the split audit catches the unsafe head-on splits") {
    auto audit_property = [](std::string variant) {
        return [variant] {
            const test::TinyInstance t =
                *rc::gen::oneOf(test::tiny_instance(3), test::corridor_with_pockets());
            RC_ASSERT(audit_splits(t.instance, variant, 60, 8).failure == "");
        };
    };
    CHECK(test::property_fails(audit_property("ICBS+h!unsafe:lemma4-as-printed"), 1000, 1));
    CHECK(test::property_fails(audit_property("ICBS+h!unsafe:no-additional-nodes"), 1000, 1));
    CHECK_FALSE(test::property_fails(audit_property("ICBS+h"), 1000, 1));
}
