// Property 5 (Theorem 1) and the Section 3.3 acceleration, on CT nodes built from
// random tiny instances with random constraints.
//
// Theorem 1 as printed is false (proofs/Counterexamples.v, graph GT): when a_i already
// has constraints, adding <a_i, v, t> can raise its cost by two, and the predicted
// cardinal conflict need not exist. The corrected statement (proofs/Theorem1.v,
// theorem1_vertex_corrected) assumes the child's cost for a_i is l + 1, which always
// holds when a_i has no constraints (theorem1_vertex_no_constraints).
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "ct/classification.hpp"
#include "ct/search_context.hpp"
#include "properties/tiny.hpp"
#include "reasoning/head_on.hpp"
#include "support/classified_root.hpp"

using namespace hocbs;

namespace {

using Node = test::Root;

// A root node of `inst` under `constraints`, classified with the head-on technique.
std::unique_ptr<Node> make_node(const Instance& inst, const std::vector<Constraint>& constraints,
                                HeadOnIdentification id) {
    return test::classified_root(
        inst, id == HeadOnIdentification::kFull ? "ICBS+h!full-id" : "ICBS+h", constraints);
}

std::vector<Constraint> random_constraints(const Instance& inst) {
    std::vector<Constraint> out;
    const int n = *rc::gen::inRange(0, 4);
    const std::vector<Cell> free = inst.grid.free_cells();
    for (int i = 0; i < n; ++i) {
        const int agent = *rc::gen::inRange(0, inst.num_agents());
        const Cell c = *rc::gen::elementOf(free);
        out.push_back(Constraint::vertex(agent, c, *rc::gen::inRange(1, 6)));
    }
    return out;
}

// Checks the corrected Theorem 1 for conflict c (head-on for c.a1) at node n.
// Returns "" or what failed; sets `cost_rose_by_one`.
std::string check_theorem1(Node& n, const Conflict& c, bool& cost_rose_by_one) {
    SearchContext& ctx = *n.ctx;
    CTNode& parent = *n.node;
    const Instance& inst = ctx.instance();
    const Cell v_pre =
        c.type == ConflictType::kVertex ? cell_at(parent.path(c.a1), c.t - 1) : kNoCell;
    const Constraint first = c.type == ConflictType::kVertex
                                 ? Constraint::vertex(c.a1, c.u, c.t)
                                 : Constraint::edge(c.a1, c.u, c.v, c.t);
    CTNode child;
    child.parent = &parent;
    child.constraints = {first};
    child.paths = parent.paths;
    child.mdds = parent.mdds;
    child.mdds[c.a1] = nullptr;
    const int l = path_cost(parent.path(c.a1), inst.goals[c.a1]);
    const std::optional<Path> replanned = ctx.plan(child, c.a1, {}, l);
    cost_rose_by_one = false;
    if (!replanned) return "";  // the theorem presupposes that N_c has a solution
    child.paths[c.a1] = std::make_shared<const Path>(*replanned);
    const int cost = path_cost(*replanned, inst.goals[c.a1]);
    if (cost != l + 1) return "";
    cost_rose_by_one = true;
    const Conflict predicted = theorem1_predicted_conflict(c, v_pre);
    const std::vector<Conflict> found =
        find_conflicts(c.a1, child.path(c.a1), c.a2, child.path(c.a2));
    if (std::find(found.begin(), found.end(), predicted) == found.end())
        return "the predicted conflict is missing in the child";
    if (classify_cardinality(predicted, ctx.mdd(child, c.a1), ctx.mdd(child, c.a2)) !=
        ConflictClass::kCardinal)
        return "the predicted conflict is not cardinal";
    return "";
}

}  // namespace

TEST_CASE("properties: Theorem 1 (corrected: when the child's cost for a_i is l+1)") {
    rc::prop("the predicted cardinal conflict appears", [] {
        const test::TinyInstance t = *test::any_tiny_instance();
        const auto n =
            make_node(t.instance, random_constraints(t.instance), HeadOnIdentification::kFull);
        const bool built = n != nullptr;
        RC_PRE(built);
        bool any = false;
        for (const Conflict& c : n->node->conflicts) {
            if (!c.head_on_for_a1) continue;
            any = true;
            bool by_one = false;
            const std::string problem = check_theorem1(*n, c, by_one);
            RC_ASSERT(problem == "");
            // With no constraints on a_i the cost always rises by exactly one.
            if (!n->ctx->has_constraints(*n->node, c.a1)) RC_ASSERT(by_one);
        }
        RC_TAG(any ? "has a head-on conflict" : "no head-on conflict");
    });
}

TEST_CASE("properties: accelerated and full head-on identification agree on 4-neighbour grids") {
    rc::prop("same classes for every conflict", [] {
        const test::TinyInstance t = *test::any_tiny_instance();
        const std::vector<Constraint> constraints = random_constraints(t.instance);
        const auto fast = make_node(t.instance, constraints, HeadOnIdentification::kAccelerated);
        const auto full = make_node(t.instance, constraints, HeadOnIdentification::kFull);
        const bool built = fast != nullptr;
        RC_PRE(built);
        RC_ASSERT(fast->node->conflicts.size() == full->node->conflicts.size());
        for (std::size_t i = 0; i < fast->node->conflicts.size(); ++i) {
            RC_ASSERT(fast->node->conflicts[i].cls == full->node->conflicts[i].cls);
            RC_ASSERT(fast->node->conflicts[i].head_on_for_a1 ==
                      full->node->conflicts[i].head_on_for_a1);
        }
        RC_TAG(fast->stats.head_on_skipped > 0 ? "acceleration used" : "acceleration not used");
    });
}

TEST_CASE("Theorem 1 as printed is false: the Coq counterexample GT") {
    // proofs/Counterexamples.v, graph GT: the corridor X - A - B - C - D (x = 0..4).
    // a_i: A -> D with an existing constraint <a_i, A, 1>, path A B C D (l = 3);
    // a_j: C -> A, path C B A. The vertex conflict <a_i, a_j, B, 1> is head-on.
    // Adding <a_i, B, 1> raises a_i's cost to 5 = l + 2 (path A X A B C D), and the
    // predicted cardinal edge conflict <a_i, a_j, A, B, 2> does not appear.
    Instance inst;
    inst.grid = parse_map("type octile\nheight 1\nwidth 5\nmap\n.....\n", "gt.map");
    const Cell X = 0, A = 1, B = 2, C = 3, D = 4;
    inst.starts = {A, C};
    inst.goals = {D, A};
    const auto n = make_node(inst, {Constraint::vertex(0, A, 1)}, HeadOnIdentification::kFull);
    REQUIRE(n);
    CHECK(n->node->path(0) == Path{A, B, C, D});
    CHECK(n->node->path(1) == Path{C, B, A});
    const auto it = std::find_if(
        n->node->conflicts.begin(), n->node->conflicts.end(),
        [&](const Conflict& c) { return c.type == ConflictType::kVertex && c.u == B && c.t == 1; });
    REQUIRE(it != n->node->conflicts.end());
    CHECK(it->cls == ConflictClass::kHeadOn);
    Conflict c = *it;
    if (c.a1 != 0) c = flipped(c);
    // The child N_i with <a_i, B, 1>.
    CTNode child;
    child.parent = n->node.get();
    child.constraints = {Constraint::vertex(0, B, 1)};
    child.paths = n->node->paths;
    child.mdds.assign(2, nullptr);
    const std::optional<Path> replanned = n->ctx->plan(child, 0, {}, 3);
    REQUIRE(replanned);
    CHECK(*replanned == Path{A, X, A, B, C, D});
    const Conflict predicted = theorem1_predicted_conflict(c, A);
    const std::vector<Conflict> found = find_conflicts(0, *replanned, 1, n->node->path(1));
    CHECK(std::find(found.begin(), found.end(), predicted) == found.end());
    // The corrected theorem's premise (cost l + 1) does not hold, so it claims nothing.
    bool by_one = true;
    CHECK(check_theorem1(*n, c, by_one) == "");
    CHECK_FALSE(by_one);
}
