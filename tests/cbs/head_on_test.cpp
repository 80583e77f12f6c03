// The head-on technique on hand-made corridor instances (the paper's Figure 1/2
// situations): classification, the children each split generates, and end results.
#include <catch2/catch.hpp>

#include "ct/search_context.hpp"
#include "reasoning/head_on.hpp"
#include "support/classified_root.hpp"
#include "support/instances.hpp"
#include "support/validate.hpp"

using namespace hocbs;

namespace {

using test::classified_root;

}  // namespace

TEST_CASE("head-on: two agents meeting in a corridor with a pocket (vertex conflict)") {
    const Instance inst = test::bundled("corridor-pocket", 2);
    const auto r = classified_root(inst, "ICBS+h");
    REQUIRE(r->node->conflicts.size() == 1);
    const Conflict& c = r->node->conflicts[0];
    CHECK(c.type == ConflictType::kVertex);
    CHECK(c.u == inst.grid.cell(3, 1));
    CHECK(c.t == 3);
    CHECK(c.cls == ConflictClass::kHeadOn);
    CHECK(r->stats.head_on_skipped == 2);  // Section 3.3: no constraints, no replanning
    // Full identification replans and agrees.
    const auto full = classified_root(inst, "ICBS+h!full-id");
    CHECK(full->node->conflicts[0].cls == ConflictClass::kHeadOn);
    CHECK(full->stats.head_on_replans == 2);
    // The head-on vertex split (Lemma 4 corrected): four children, as Section 4 says.
    const Split split = *head_on_split(*r->ctx, *r->node, c);
    CHECK(split.rule->name == "head_on_vertex");
    const Cell v = inst.grid.cell(3, 1), v_pre = inst.grid.cell(2, 1),
               v_post = inst.grid.cell(4, 1);
    const int ai = c.a1, aj = c.a2;
    REQUIRE(split.children.size() == 4);
    CHECK(split.children[0] ==
          std::vector<Constraint>{Constraint::vertex(ai, v, 3), Constraint::edge(ai, v_pre, v, 4)});
    CHECK(split.children[1] == std::vector<Constraint>{Constraint::vertex(ai, v, 3),
                                                       Constraint::edge(aj, v, v_pre, 4),
                                                       Constraint::vertex(aj, v, 4)});
    CHECK(split.children[2] == std::vector<Constraint>{Constraint::vertex(aj, v, 3),
                                                       Constraint::edge(aj, v_post, v, 4)});
    CHECK(split.children[3] == std::vector<Constraint>{Constraint::vertex(aj, v, 3),
                                                       Constraint::edge(ai, v, v_post, 4),
                                                       Constraint::vertex(ai, v, 4)});
    // Without +h the same conflict is an ordinary cardinal conflict.
    CHECK(classified_root(inst, "ICBS")->node->conflicts[0].cls == ConflictClass::kCardinal);
}

TEST_CASE("head-on: a swap in a corridor is a head-on edge conflict") {
    // A corridor with a pocket: agents at x=0 and x=3 swap ends; they meet between
    // cells 1 and 2 (odd distance: an edge conflict).
    const Instance inst =
        test::make_instance({".....", "@@.@@"}, {{{0, 0}, {3, 0}}, {{3, 0}, {0, 0}}});
    const auto r = classified_root(inst, "ICBS+h");
    REQUIRE(r->node->conflicts.size() == 1);
    const Conflict& c = r->node->conflicts[0];
    CHECK(c.type == ConflictType::kEdge);
    CHECK(c.cls == ConflictClass::kHeadOn);
    const Split split = *head_on_split(*r->ctx, *r->node, c);
    CHECK(split.rule->name == "head_on_edge");
    REQUIRE(split.children.size() == 2);
    CHECK(split.children[0] == std::vector<Constraint>{Constraint::edge(c.a1, c.u, c.v, c.t),
                                                       Constraint::edge(c.a1, c.u, c.v, c.t + 1)});
    CHECK(split.children[1] == std::vector<Constraint>{Constraint::edge(c.a2, c.v, c.u, c.t),
                                                       Constraint::edge(c.a2, c.v, c.u, c.t + 1)});
    const Result r2 = solve(inst, *config_from_name("WDG+h"), {});
    REQUIRE(r2.status == SolveStatus::kOptimal);
    CHECK(test::validate(inst, r2).valid());
    CHECK(r2.soc == solve(inst, *config_from_name("ICBS"), {}).soc);
}

TEST_CASE("head-on: a crossing in an open room is not head-on") {
    // Two agents crossing in a 3x3 room: any conflict has alternatives (not cardinal
    // or not head-on).
    const Instance inst =
        test::make_instance({"...", "...", "..."}, {{{0, 1}, {2, 1}}, {{1, 0}, {1, 2}}});
    const auto r = classified_root(inst, "ICBS+h");
    for (const Conflict& c : r->node->conflicts) {
        CHECK(c.cls != ConflictClass::kHeadOn);
        CHECK(c.cls != ConflictClass::kSemiHeadOn);
    }
}

TEST_CASE("head-on: a semi-head-on conflict (head-on for one agent only)") {
    // a0 walks a one-cell-wide corridor left to right; a1 comes up out of a side
    // branch into the corridor and leaves along it to the left. At the meeting cell
    // a0 cannot dodge, a1 can wait in its branch.
    const Instance inst =
        test::make_instance({".....", "@@.@@", "@@.@@"}, {{{0, 0}, {4, 0}}, {{2, 2}, {0, 0}}});
    const auto r = classified_root(inst, "ICBS+h!full-id");
    bool semi = false;
    for (const Conflict& c : r->node->conflicts) semi = semi || c.cls == ConflictClass::kSemiHeadOn;
    INFO("classes: " << [&] {
        std::string s;
        for (const Conflict& c : r->node->conflicts) s += std::string(to_string(c.cls)) + " ";
        return s;
    }());
    CHECK(semi);
    for (const Conflict& c : r->node->conflicts) {
        if (c.cls != ConflictClass::kSemiHeadOn) continue;
        const Split split = *head_on_split(*r->ctx, *r->node, c);
        CHECK(split.rule->name ==
              (c.type == ConflictType::kVertex ? "semi_head_on_vertex" : "semi_head_on_edge"));
        CHECK(split.children.size() == (c.type == ConflictType::kVertex ? 3u : 2u));
    }
}

TEST_CASE("head-on: +h variants reach the optimum with fewer CT nodes in corridors") {
    const Instance inst = test::bundled("corridor-pocket", 2);
    const Result plain = solve(inst, *config_from_name("ICBS"), {});
    const Result head_on = solve(inst, *config_from_name("ICBS+h"), {});
    REQUIRE(plain.status == SolveStatus::kOptimal);
    REQUIRE(head_on.status == SolveStatus::kOptimal);
    CHECK(head_on.soc == plain.soc);
    CHECK(test::validate(inst, head_on).valid());
    CHECK(head_on.stats.ct_expanded < plain.stats.ct_expanded);
    CHECK(head_on.stats.splits.at("head_on_vertex") >= 1);
    CHECK(head_on.stats.split_on[static_cast<int>(ConflictClass::kHeadOn)] >= 1);
}

TEST_CASE("head-on: unsafe reproductions are named as such in every output") {
    const Instance inst = test::bundled("corridor-pocket", 2);
    const Result r = solve(inst, *config_from_name("WDG+h!unsafe:lemma4-as-printed"), {});
    CHECK(r.solver == "WDG+h!unsafe:lemma4-as-printed");
    CHECK(config_from_name(r.solver)->is_unsafe());
}
