// Symmetry reasoning on hand-made instances where it must fire: a target conflict (an
// agent parked on the goal another must cross) and rectangle conflicts in open rooms,
// asserting that the reasoning fired, what its split contains, and that the SOC equals
// the independent oracle's.
#include <array>

#include <catch2/catch.hpp>

#include "audit/tiny_generators.hpp"
#include "cbs/classify.hpp"
#include "ct/search_context.hpp"
#include "reasoning/corridor.hpp"
#include "reasoning/rectangle.hpp"
#include "reasoning/target.hpp"
#include "support/classified_root.hpp"
#include "support/instances.hpp"
#include "support/solve_checked.hpp"
#include "support/validate.hpp"

using namespace hocbs;

namespace {

using test::classified_root;

// solve_checked with a node limit, so that a regression in the reasoning cannot hang
// the test.
Result solve_bounded(const Instance& inst, const std::string& variant) {
    Limits limits;
    limits.node_limit = 20000;
    return test::solve_checked(inst, variant, limits);
}

// Solves with the variant (solve_bounded: a valid plan), which must reach `opt`.
Result solve_to_optimum(const Instance& inst, const char* variant, long long opt) {
    INFO(variant);
    Result res = solve_bounded(inst, variant);
    REQUIRE(res.status == SolveStatus::kOptimal);
    CHECK(res.soc == opt);
    return res;
}

long long oracle_soc(const Instance& inst) {
    const mapfv::OracleResult oracle = mapfv::solve_optimal(test::to_mapfv(inst));
    REQUIRE(oracle.status == mapfv::OracleStatus::optimal);
    return oracle.soc;
}

// Two agents crossing an empty room in step: a1 (0,3) -> (7,5), a2 (3,0) -> (5,7).
// Both reach every cell of the box (3..5, 3..5) at the same time.
Instance open_room_rectangle() {
    return test::make_instance(std::vector<std::string>(8, "........"),
                               {{{0, 3}, {7, 5}}, {{3, 0}, {5, 7}}});
}

}  // namespace

TEST_CASE("target: an agent parked on the goal another must cross") {
    const Instance inst = test::bundled("goal-pass", 2);
    const auto r = classified_root(inst, "ICBS+t");
    REQUIRE(r->node->conflicts.size() >= 1);
    const Conflict& c = r->node->conflicts.front();
    CHECK(c.kind == ConflictKind::kTarget);
    CHECK(c.a2 == 0);  // agent 0 parks on (2,1) at t = 1, agent 1 comes by at t = 2
    CHECK(c.u == inst.goals[0]);
    const Split split = split_target(*r->ctx, c);
    REQUIRE(split.children.size() == 2);
    CHECK(split.children[0] == std::vector{Constraint::length_min(0, inst.goals[0], c.t)});
    CHECK(split.children[1] == std::vector{Constraint::length_max(0, inst.goals[0], c.t)});

    for (const char* v : {"ICBS+t", "WDG+t", "WDG+rct", "WDG+hrct"}) {
        INFO(v);
        const Result res = solve_to_optimum(inst, v, oracle_soc(inst));
        CHECK(res.stats.reasoning_found[static_cast<int>(ConflictKind::kTarget)] > 0);
        CHECK(res.stats.splits.count("target") == 1);
    }
}

TEST_CASE("target: the length constraints bind the low level and every other agent") {
    // Child 2 of the split (length(a0) <= t) keeps agent 1 off a0's goal from t on;
    // child 1 (length(a0) > t) makes agent 0 leave its goal or arrive later.
    const Instance inst = test::bundled("goal-pass", 2);
    const auto r = classified_root(inst, "ICBS+t");
    const Conflict& c = r->node->conflicts.front();
    const Split split = split_target(*r->ctx, c);
    const std::optional<Path> p0 = r->ctx->plan(*r->node, 0, split.children[0]);
    REQUIRE(p0);
    CHECK(path_cost(*p0, inst.goals[0]) > c.t);
    // Agent 1 reaches a0's goal (2,1) at t = 2 at the earliest and cannot get past it
    // any other way, so the second child has no path for it.
    CHECK_FALSE(r->ctx->plan(*r->node, 1, split.children[1]));
    // On a map with a way around, the second child routes agent 1 around the goal.
    const Instance around =
        test::make_instance({"@@.@@", ".....", "....."}, {{{1, 1}, {2, 1}}, {{0, 1}, {4, 1}}});
    const auto r2 = classified_root(around, "ICBS+t");
    REQUIRE(!r2->node->conflicts.empty());
    const Conflict& c2 = r2->node->conflicts.front();
    REQUIRE(c2.kind == ConflictKind::kTarget);
    const std::optional<Path> p1 =
        r2->ctx->plan(*r2->node, 1, split_target(*r2->ctx, c2).children[1]);
    REQUIRE(p1);
    for (int t = c2.t; t < static_cast<int>(p1->size()) + 2; ++t)
        CHECK(cell_at(*p1, t) != around.goals[0]);
    CHECK(path_cost(*p1, around.goals[1]) == 6);
}

namespace {

// Each child of a two-agent split, replanned under its constraints: its agent has a
// path, not its current one, costing raise[agent] more.
void check_rectangle_children(const Instance& inst, const test::Root& r, const Split& split,
                              const std::array<int, 2>& raise) {
    for (const std::vector<Constraint>& child : split.children) {
        const int agent = child.front().agent;
        INFO("the child constraining agent " << agent);
        const std::optional<Path> p = r.ctx->plan(*r.node, agent, child);
        REQUIRE(p);
        CHECK(*p != r.node->path(agent));
        CHECK(path_cost(*p, inst.goals[agent]) ==
              path_cost(r.node->path(agent), inst.goals[agent]) + raise.at(agent));
    }
}

}  // namespace

TEST_CASE("rectangle: two agents crossing an open room in step") {
    const Instance inst = open_room_rectangle();
    const auto r = classified_root(inst, "ICBS+r");
    REQUIRE(!r->node->conflicts.empty());
    bool found = false;
    for (const Conflict& c : r->node->conflicts) {
        if (c.kind != ConflictKind::kRectangle) continue;
        found = true;
        CHECK(c.cls == ConflictClass::kCardinal);
        const std::optional<Rectangle> rect = find_rectangle(*r->ctx, *r->node, c);
        REQUIRE(rect);
        // Both segments start at the agents' starts: the classic two-child split.
        CHECK(rect->ts1 == 0);
        CHECK(rect->ts2 == 0);
        CHECK(rect->num_children() == 2);
        CHECK(rect->area == 9);  // the box (3..5) x (3..5)
        const Split split = split_rectangle(*rect);
        REQUIRE(split.children.size() == 2);
        // Each child forbids its agent's current path and raises its cost by one.
        check_rectangle_children(inst, *r, split, {1, 1});
    }
    CHECK(found);
}

TEST_CASE(
    "rectangle: exits that do not cross give a semi-cardinal rectangle (not with !rect-cardinal)") {
    // a1 (0,3) -> (5,5) crosses the box's columns and ends on its barrier; a2 (3,0) ->
    // (7,7) crosses its rows but may pass right of the box (x = 6, 7), so only a1's
    // barrier raises a cost: a semi-cardinal rectangle, split in two all the same.
    // The low level would plan them apart; the node is given paths that meet at (3,3)
    // at t = 3 (a1 right along y = 3, then up; a2 up along x = 3, then right).
    const Instance inst = test::make_instance(std::vector<std::string>(8, "........"),
                                              {{{0, 3}, {5, 5}}, {{3, 0}, {7, 7}}});
    auto with_paths = [&](const std::string& variant) {
        auto r = classified_root(inst, variant);
        const Grid& g = inst.grid;
        r->node->paths[0] = std::make_shared<const Path>(
            Path{g.cell(0, 3), g.cell(1, 3), g.cell(2, 3), g.cell(3, 3), g.cell(4, 3), g.cell(5, 3),
                 g.cell(5, 4), g.cell(5, 5)});
        r->node->paths[1] = std::make_shared<const Path>(Path{
            g.cell(3, 0), g.cell(3, 1), g.cell(3, 2), g.cell(3, 3), g.cell(3, 4), g.cell(3, 5),
            g.cell(3, 6), g.cell(3, 7), g.cell(4, 7), g.cell(5, 7), g.cell(6, 7), g.cell(7, 7)});
        r->node->conflicts.clear();
        r->node->classified = false;
        r->ctx->update_conflicts(*r->node, {}, {0, 1});
        classify_conflicts(*r->ctx, *r->node);
        return r;
    };
    const auto r = with_paths("ICBS+r");
    REQUIRE(!r->node->conflicts.empty());
    const Conflict* rc = nullptr;
    for (const Conflict& c : r->node->conflicts)
        if (c.kind == ConflictKind::kRectangle) rc = &c;
    REQUIRE(rc);
    CHECK(rc->cls == ConflictClass::kSemiCardinal);
    const std::optional<Rectangle> rect = find_rectangle(*r->ctx, *r->node, *rc);
    REQUIRE(rect);
    CHECK(rect->num_children() == 2);
    CHECK(rect->cls == ConflictClass::kSemiCardinal);
    const Split split = split_rectangle(*rect);
    REQUIRE(split.children.size() == 2);
    // Both children forbid their agent's current path; a1's raises its cost, a2's not.
    check_rectangle_children(inst, *r, split, {1, 0});
    const auto cardinal_only = with_paths("ICBS+r!rect-cardinal");
    REQUIRE(!cardinal_only->node->conflicts.empty());
    for (const Conflict& c : cardinal_only->node->conflicts)
        CHECK(c.kind != ConflictKind::kRectangle);
    for (const char* v : {"ICBS+r", "ICBS+r!rect-cardinal", "WDG+hrct", "WDG+r!rect-late"}) {
        INFO(v);
        solve_to_optimum(inst, v, oracle_soc(inst));
    }
}

TEST_CASE("rectangle: +r reaches the optimum with far fewer CT nodes in open rooms") {
    const Instance inst = open_room_rectangle();
    const long long opt = oracle_soc(inst);
    CHECK(opt == 9 + 9 + 1);
    const Result plain = solve_bounded(inst, "ICBS");
    for (const char* v : {"ICBS+r", "CG+r", "WDG+r", "WDG+hr", "WDG+hrct"}) {
        INFO(v);
        const Result res = solve_to_optimum(inst, v, opt);
        CHECK(res.stats.splits.count("rectangle") == 1);
        CHECK(res.stats.ct_expanded < plain.stats.ct_expanded);
    }
    REQUIRE(plain.status == SolveStatus::kOptimal);
    CHECK(plain.soc == opt);
}

namespace {

// The last conflict of the given kind at a classified root (null if there is none).
const Conflict* conflict_of_kind(const test::Root& r, ConflictKind kind) {
    const Conflict* found = nullptr;
    for (const Conflict& c : r.node->conflicts)
        if (c.kind == kind) found = &c;
    return found;
}

// Every child of the split forbids the current plan.
void check_children_exclude_plan(const Instance& inst, const test::Root& r, const Split& split) {
    for (const auto& child : split.children) {
        const int agent = child.front().agent;
        ConstraintTable table(inst.grid, inst.goals[agent]);
        for (const Constraint& c : child) table.add(c);
        CHECK(!path_satisfies(r.node->path(agent), table));
    }
}

// a0 starts in a dead end open only downwards, facing away from its goal (6,0): its
// first step goes to (1,3), from where it crosses the room up and right in step with
// a1 going up to (4,0).
Instance detour_rectangle(Point a1_start) {
    return test::make_instance(
        {"........", ".@......", "@.@.....", "........", "........", "........", "........"},
        {{{1, 2}, {6, 0}}, {a1_start, {4, 0}}});
}

}  // namespace

TEST_CASE("rectangle: a segment after a detour is on schedule and splits in two (+r)") {
    // The entrance (1,3) at t = 1 is a singleton of a0's MDD but not its start. a0
    // cannot be anywhere near the box earlier than in step (its only way out of the dead
    // end is that entrance), so no guard is needed.
    const Instance inst = detour_rectangle({3, 6});
    for (const char* variant : {"ICBS+r", "ICBS+r!rect-late"}) {
        INFO(variant);
        const auto r = classified_root(inst, variant);
        const Conflict* rc = conflict_of_kind(*r, ConflictKind::kRectangle);
        REQUIRE(rc != nullptr);
        CHECK(rc->cls == ConflictClass::kCardinal);
        const std::optional<Rectangle> rect = find_rectangle(*r->ctx, *r->node, *rc);
        REQUIRE(rect);
        const bool a0_first = rect->a1 == 0;
        CHECK((a0_first ? rect->s1 : rect->s2) == inst.grid.cell(1, 3));
        CHECK((a0_first ? rect->ts1 : rect->ts2) == 1);
        CHECK((a0_first ? rect->ts2 : rect->ts1) == 0);
        CHECK(!rect->guard1);
        CHECK(!rect->guard2);
        const Split split = split_rectangle(*rect);
        CHECK(split.children.size() == 2);
        check_children_exclude_plan(inst, *r, split);
    }
}

TEST_CASE("rectangle: a delayed entrance is guarded (!rect-late) and not used by +r") {
    // a0 may not leave its dead end at t = 1 (a root constraint): it waits, enters at
    // (1,3) at t = 2, and crosses in step with a1 from (2,6). It could have been in the
    // box one step earlier, so the crossing argument needs the entrance guard.
    const Instance inst = detour_rectangle({2, 6});
    const std::vector<Constraint> wait{Constraint::vertex(0, inst.grid.cell(1, 3), 1)};
    const auto plain = classified_root(inst, "ICBS+r", wait);
    REQUIRE(plain);
    CHECK(conflict_of_kind(*plain, ConflictKind::kRectangle) == nullptr);
    const auto r = classified_root(inst, "ICBS+r!rect-late", wait);
    REQUIRE(r);
    const Conflict* rc = conflict_of_kind(*r, ConflictKind::kRectangle);
    REQUIRE(rc != nullptr);
    const std::optional<Rectangle> rect = find_rectangle(*r->ctx, *r->node, *rc);
    REQUIRE(rect);
    const bool a0_first = rect->a1 == 0;
    CHECK((a0_first ? rect->s1 : rect->s2) == inst.grid.cell(1, 3));
    CHECK((a0_first ? rect->ts1 : rect->ts2) == 2);
    CHECK((a0_first ? rect->guard1 : rect->guard2));
    CHECK(!(a0_first ? rect->guard2 : rect->guard1));
    CHECK(rect->num_children() == 3);
    const Split split = split_rectangle(*rect);
    REQUIRE(split.children.size() == 3);
    const Constraint at = Constraint::positive(0, inst.grid.cell(1, 3), 2);
    const Constraint not_at = Constraint::vertex(0, inst.grid.cell(1, 3), 2);
    const auto& guarded = split.children[a0_first ? 0 : 1];
    CHECK(std::find(guarded.begin(), guarded.end(), at) != guarded.end());
    CHECK(split.children[2] == std::vector{not_at});
    check_children_exclude_plan(inst, *r, split);
    // Under the constraint the variants agree with plain CBS on the optimum.
    const Result base = solve_constrained(inst, *config_from_name("CBS"), Limits{}, wait);
    REQUIRE(base.status == SolveStatus::kOptimal);
    for (const char* v : {"ICBS+r", "ICBS+r!rect-late", "WDG+hrct!rect-late"}) {
        INFO(v);
        const Result res = solve_constrained(inst, *config_from_name(v), Limits{}, wait);
        REQUIRE(res.status == SolveStatus::kOptimal);
        CHECK(res.soc == base.soc);
        CHECK(test::validate(inst, res).valid());
    }
}

TEST_CASE("rectangle: detour instances reach the optimum under every rectangle variant") {
    const Instance inst = detour_rectangle({3, 6});
    const long long opt = oracle_soc(inst);
    for (const char* v :
         {"ICBS+r", "WDG+r", "WDG+hrct", "ICBS+r!rect-late", "WDG+hrct!rect-late"}) {
        INFO(v);
        solve_to_optimum(inst, v, opt);
    }
}

TEST_CASE("corridor: two agents crossing a one-cell-wide corridor in opposite directions") {
    // Row 1, x = 2..6 is a corridor (each cell has two free neighbours) between two
    // open 2x3 areas; a0 goes left to right, a1 right to left.
    const Instance inst = test::make_instance({"..@@@@@..", ".........", "..@@@@@.."},
                                              {{{0, 1}, {8, 1}}, {{8, 1}, {0, 1}}});
    const auto r = classified_root(inst, "ICBS+c");
    const Conflict* cc = conflict_of_kind(*r, ConflictKind::kCorridor);
    REQUIRE(cc != nullptr);
    CHECK(cc->cls == ConflictClass::kCardinal);
    const std::optional<Corridor> corridor = find_corridor(*r->ctx, *r->node, *cc);
    REQUIRE(corridor);
    CHECK(corridor->length == 6);  // five corridor cells, six moves end to end
    const Cell left = inst.grid.cell(1, 1), right = inst.grid.cell(7, 1);
    CHECK(((corridor->e0 == left && corridor->e1 == right) ||
           (corridor->e0 == right && corridor->e1 == left)));
    const Split split = split_corridor(*corridor);
    REQUIRE(split.children.size() == 2);
    for (const auto& child : split.children) {
        REQUIRE(child.size() == 1);
        CHECK(child[0].kind == ConstraintKind::kRange);
        CHECK(child[0].t == 0);
        const int agent = child[0].agent;
        // The child forbids the current path and its agent now waits for the other to
        // pass the whole corridor: its cost rises by at least the corridor length.
        const std::optional<Path> p = r->ctx->plan(*r->node, agent, child);
        REQUIRE(p);
        CHECK(path_cost(*p, inst.goals[agent]) >=
              path_cost(r->node->path(agent), inst.goals[agent]) + 1);
    }
    const long long opt = oracle_soc(inst);
    const Result plain = solve_bounded(inst, "ICBS");
    for (const char* v : {"ICBS+c", "WDG+c", "WDG+rct", "WDG+hrct"}) {
        INFO(v);
        const Result res = solve_to_optimum(inst, v, opt);
        CHECK(res.stats.splits.count("corridor") == 1);
        CHECK(res.stats.ct_expanded < plain.stats.ct_expanded);
    }
}

TEST_CASE("corridor: a goal inside the corridor (target corridor)") {
    // The bundled target-corridor instance: row 1, x = 2..7 is a corridor between two
    // open 2x3 areas. Agent 0 crosses it from (0,1) to (9,0); agent 1 comes from (9,1)
    // into it and stops at its goal (4,1). Agent 0 has no other way, so agent 1 must
    // arrive after agent 0 has left the corridor at (8,1): not before 8 + 4 + 1 = 13,
    // or (coming back from the far side) the earliest arrival at (1,1), 8, plus 3.
    const Instance inst = test::bundled("target-corridor", 2);
    const auto r = classified_root(inst, "ICBS+c");
    const Conflict* cc = conflict_of_kind(*r, ConflictKind::kCorridor);
    REQUIRE(cc != nullptr);
    const std::optional<Corridor> corridor = find_corridor(*r->ctx, *r->node, *cc);
    REQUIRE(corridor);
    CHECK(corridor->target);
    CHECK(corridor->a1 == 0);
    CHECK(corridor->a2 == 1);
    CHECK(corridor->e0 == inst.goals[1]);
    CHECK(corridor->e1 == inst.grid.cell(8, 1));
    CHECK(corridor->range1_end == kForever);  // no way to (8,1) but through the corridor
    CHECK(corridor->min_cost2 == 11);
    CHECK(cc->cls == ConflictClass::kCardinal);
    const Split split = split_corridor(*corridor);
    CHECK(split.rule->name == "target_corridor");
    REQUIRE(split.children.size() == 2);
    CHECK_FALSE(r->ctx->plan(*r->node, 0, split.children[0]));  // agent 0 cannot get past
    const std::optional<Path> late = r->ctx->plan(*r->node, 1, split.children[1]);
    REQUIRE(late);
    CHECK(path_cost(*late, inst.goals[1]) >= 11);
    const long long opt = oracle_soc(inst);
    CHECK(opt == 23);
    for (const char* v : {"ICBS+c", "ICBS+ct", "WDG+rct", "WDG+hrct"}) {
        INFO(v);
        const Result res = solve_to_optimum(inst, v, opt);
        CHECK(res.stats.splits.count("target_corridor") == 1);
    }
    // Without corridor reasoning the same instance takes many more nodes.
    CHECK(solve_bounded(inst, "WDG+rct").stats.ct_expanded * 4 <
          solve_bounded(inst, "WDG+rt").stats.ct_expanded);
}

TEST_CASE("corridor: the ranges come from arrivals under the node's constraints") {
    // The corridor of the test above. Agent 0's range on the right end is the earliest
    // arrival of agent 1 at the left end plus the corridor length: 7 + 6 without
    // constraints. A root constraint that keeps agent 1 off (7,1) at t = 1 makes it wait
    // (the way around its area is longer), so it arrives at t = 8 at the earliest, and
    // agent 0's range grows to 14; agent 1's range stays 7 + 6.
    const Instance inst = test::make_instance({"..@@@@@..", ".........", "..@@@@@.."},
                                              {{{0, 1}, {8, 1}}, {{8, 1}, {0, 1}}});
    for (const bool delayed : {false, true}) {
        INFO("agent 1 delayed: " << delayed);
        std::vector<Constraint> root;
        if (delayed) root.push_back(Constraint::vertex(1, inst.grid.cell(7, 1), 1));
        const auto r = classified_root(inst, "ICBS+c", root);
        REQUIRE(r);
        const Conflict* cc = conflict_of_kind(*r, ConflictKind::kCorridor);
        REQUIRE(cc != nullptr);
        const std::optional<Corridor> corridor = find_corridor(*r->ctx, *r->node, *cc);
        REQUIRE(corridor);
        const int range0 = corridor->a1 == 0 ? corridor->range1_end : corridor->range2_end;
        const int range1 = corridor->a1 == 0 ? corridor->range2_end : corridor->range1_end;
        CHECK(range0 == (delayed ? 14 : 13));
        CHECK(range1 == 13);
        CHECK(r->ctx->earliest_arrival(*r->node, 1, inst.grid.cell(1, 1)) == (delayed ? 8 : 7));
    }
}

TEST_CASE("corridor: a corridor with a way around is split only up to the detour") {
    // The same corridor, but a route over the top (row 0 is open) lets a0 reach the far
    // end in 11 moves without the corridor: the range on it stops before that.
    const Instance inst = test::make_instance({".........", "..@@@@@..", ".........", "..@@@@@.."},
                                              {{{0, 2}, {8, 2}}, {{8, 2}, {0, 2}}});
    const auto r = classified_root(inst, "ICBS+c");
    for (const Conflict& c : r->node->conflicts) {
        if (c.kind != ConflictKind::kCorridor) continue;
        const std::optional<Corridor> corridor = find_corridor(*r->ctx, *r->node, c);
        REQUIRE(corridor);
        // The bypass (0,2) (1,2) (1,1) (1,0) .. (7,0) (7,1) (7,2) takes 11 moves, so the
        // range ends at 10, before t2 + L = 7 + 6 (and symmetrically for a1).
        CHECK(corridor->range1_end == 10);
        CHECK(corridor->range2_end == 10);
    }
    const long long opt = oracle_soc(inst);
    for (const char* v : {"ICBS+c", "WDG+rct"}) {
        INFO(v);
        solve_to_optimum(inst, v, opt);
    }
}

TEST_CASE("corridor: agents that start inside the corridor (start corridors)") {
    // a1 starts inside the corridor of row 1 (x = 2..6) and must leave it to the left;
    // a0 comes from the left and must cross it to the right.
    const Instance inst = test::make_instance({"..@@@@@..", ".........", "..@@@@@.."},
                                              {{{0, 1}, {8, 1}}, {{4, 1}, {0, 0}}});
    const auto r = classified_root(inst, "ICBS+c");
    const Conflict* cc = conflict_of_kind(*r, ConflictKind::kCorridor);
    REQUIRE(cc != nullptr);
    const std::optional<Corridor> corridor = find_corridor(*r->ctx, *r->node, *cc);
    REQUIRE(corridor);
    CHECK(corridor->length == 6);
    const long long opt = oracle_soc(inst);
    for (const char* v : {"ICBS+c", "WDG+rct", "WDG+hrct"}) {
        INFO(v);
        const Result res = solve_to_optimum(inst, v, opt);
        CHECK(res.stats.splits.count("corridor") == 1);
    }
    // Both inside but already past each other (a0 right of a1, a0 heading right, a1
    // left): no corridor conflict to reason about.
    const Instance apart = test::make_instance({"..@@@@@..", ".........", "..@@@@@.."},
                                               {{{5, 1}, {8, 1}}, {{3, 1}, {0, 1}}});
    const auto r2 = classified_root(apart, "ICBS+c");
    for (const Conflict& c : r2->node->conflicts) CHECK(c.kind != ConflictKind::kCorridor);
}

TEST_CASE("corridor: two agents meeting head-on in the open (pseudo-corridor)") {
    // A 7x3 open room; a0 goes along row 1 from (0,1) to (6,1), a1 back. Each has one
    // shortest path, so both MDDs are single cells everywhere and they meet at (3,1)
    // at t = 3, a0 going on to (4,1) where a1 came from: a corridor of no cells on the
    // edge (3,1) - (4,1). Arrivals: a0 at (4,1) 4, a1 at (3,1) 3; without the edge
    // a0 needs 6 (around by row 0 or 2) and a1 5. So a0 is kept off (4,1) during
    // [0, min(6 - 1, 3 + 1)] and a1 off (3,1) during [0, min(5 - 1, 4 + 1)].
    const Instance inst = test::make_instance({".......", ".......", "......."},
                                              {{{0, 1}, {6, 1}}, {{6, 1}, {0, 1}}});
    const auto r = classified_root(inst, "ICBS+c");
    const Conflict* cc = conflict_of_kind(*r, ConflictKind::kCorridor);
    REQUIRE(cc != nullptr);
    CHECK(cc->cls == ConflictClass::kCardinal);
    const std::optional<Corridor> corridor = find_corridor(*r->ctx, *r->node, *cc);
    REQUIRE(corridor);
    CHECK(corridor->pseudo);
    CHECK(corridor->length == 1);
    CHECK(corridor->a1 == 0);
    CHECK(corridor->e0 == inst.grid.cell(3, 1));
    CHECK(corridor->e1 == inst.grid.cell(4, 1));
    CHECK(corridor->range1_end == 4);
    CHECK(corridor->range2_end == 4);
    const Split split = split_corridor(*corridor);
    CHECK(split.rule->name == "pseudo_corridor");
    for (const auto& child : split.children) {
        REQUIRE(child.size() == 1);
        const int agent = child[0].agent;
        const std::optional<Path> p = r->ctx->plan(*r->node, agent, child);
        REQUIRE(p);
        CHECK(path_cost(*p, inst.goals[agent]) >= 7);
    }
    // Without the switch the conflict stays a plain cardinal conflict.
    const auto off = classified_root(inst, "ICBS+c!no-pseudo");
    CHECK(conflict_of_kind(*off, ConflictKind::kCorridor) == nullptr);
    const long long opt = oracle_soc(inst);
    CHECK(opt == 14);
    for (const char* v : {"ICBS+c", "WDG+c", "WDG+rct", "WDG+hrct"}) {
        INFO(v);
        const Result res = solve_to_optimum(inst, v, opt);
        CHECK(res.stats.splits.count("pseudo_corridor") >= 1);
    }
    const Result plain = solve_bounded(inst, "ICBS+c!no-pseudo");
    CHECK(plain.soc == opt);
    CHECK(plain.stats.splits.count("pseudo_corridor") == 0);
}

// With +h and +c or +t, a cardinal conflict that symmetry reasoning recognised is split
// before the head-on classes; "!headon-first" keeps the paper's order (head-on first).
// Scans seeded tiny instances for roots that have both kinds and checks the first split.
TEST_CASE(
    "conflict order: cardinal reasoning conflicts before head-on ones (+hct), or not "
    "(!headon-first)") {
    auto first_split = [](const Instance& inst, const std::string& variant) {
        Conflict chosen;
        Limits limits;
        limits.node_limit = 1;
        limits.on_split = [&](const CTNode&, const Conflict& c, const Split&) { chosen = c; };
        // Without the feasibility test: an instance without solution has splits too.
        solve(inst, *config_from_name(variant + "!no-feasibility"), limits);
        return chosen;
    };
    auto head_on_class = [](ConflictClass c) {
        return c == ConflictClass::kHeadOn || c == ConflictClass::kSemiHeadOn;
    };
    int found = 0;
    for (std::uint64_t seed = 1; seed <= 3000 && found < 5; ++seed) {
        audit::SeededChoices choices(seed);
        const std::optional<Instance> inst =
            seed % 2 ? std::optional<Instance>(audit::tiny_grid(choices))
                     : audit::corridor_with_pockets(choices);
        if (!inst || !inst->structural_problem().empty()) continue;
        const auto root = classified_root(*inst, "WDG+hrct!headon-first");
        if (!root) continue;
        bool reasoning = false, head_on = false;
        for (const Conflict& c : root->node->conflicts) {
            reasoning = reasoning ||
                        (c.kind != ConflictKind::kStandard && c.cls == ConflictClass::kCardinal);
            head_on = head_on || head_on_class(c.cls);
        }
        if (!reasoning || !head_on) continue;
        ++found;
        INFO("seed " << seed);
        const Conflict paper = first_split(*inst, "WDG+hrct!headon-first");
        CHECK(head_on_class(paper.cls));
        const Conflict ours = first_split(*inst, "WDG+hrct");
        CHECK(ours.kind != ConflictKind::kStandard);
        CHECK(ours.cls == ConflictClass::kCardinal);
    }
    CHECK(found > 0);
}
