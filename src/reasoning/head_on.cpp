// The head-on technique: identification (Section 3), classes and the four splits
// (Section 4) of Lun Yang's paper.
#include "reasoning/head_on.hpp"

#include <cassert>

#include "ct/classification.hpp"

namespace hocbs {

namespace {
using K = ConstraintKind;
using A = AgentSymbol;
using C = CellSymbol;

ConstraintPattern vertex(A a, C at, int dt) { return {K::kVertex, a, at, at, dt}; }
ConstraintPattern edge(A a, C from, C to, int dt) { return {K::kEdge, a, from, to, dt}; }

}  // namespace

// ---- Section 3.1: head-on for an agent ---------------------------------------------

std::vector<Constraint> condition3_constraints(const Conflict& c, Cell v_pre) {
    if (c.type == ConflictType::kVertex)
        return {Constraint::vertex(c.a1, c.u, c.t), Constraint::edge(c.a1, v_pre, c.u, c.t + 1)};
    return {Constraint::edge(c.a1, c.u, c.v, c.t), Constraint::vertex(c.a1, c.u, c.t)};
}

bool head_on_for_agent(SearchContext& ctx, CTNode& node, const Conflict& c) {
    const Instance& inst = ctx.instance();
    const Mdd& mdd_i = ctx.mdd(node, c.a1);
    const Mdd& mdd_j = ctx.mdd(node, c.a2);
    // (1) The conflict is cardinal.
    if (!cardinal_for_first(c, mdd_i) || !cardinal_for_second(c, mdd_j)) return false;
    // (2) Before both agents reach their goals (for good); for a vertex conflict,
    // a_i's MDD has the singleton <v_pre, t-1> and a_j's the singleton <v_pre, t+1>.
    const int l = path_cost(node.path(c.a1), inst.goals[c.a1]);
    const int l_j = path_cost(node.path(c.a2), inst.goals[c.a2]);
    if (c.t >= l || c.t >= l_j) return false;
    Cell v_pre = kNoCell;
    if (c.type == ConflictType::kVertex) {
        if (c.t < 1) return false;
        v_pre = cell_at(node.path(c.a1), c.t - 1);
        if (!mdd_i.singleton_at(v_pre, c.t - 1) || !mdd_j.singleton_at(v_pre, c.t + 1))
            return false;
    }
    // (3) With the two constraints, a_i's path is longer than l + 1. Section 3.3: an
    // agent without constraints on a 4-neighbour grid satisfies (3) whenever (1) and
    // (2) hold, so the replanning is skipped.
    if (ctx.config().head_on_identification == HeadOnIdentification::kAccelerated &&
        !ctx.has_constraints(node, c.a1)) {
        ++ctx.stats().head_on_skipped;
        return true;
    }
    ++ctx.stats().head_on_replans;
    // Only whether some path costs at most l + 1 matters: a bounded search answers it.
    return !ctx.has_path_within(node, c.a1, condition3_constraints(c, v_pre), l, l + 1);
}

// ---- Section 3.2: head-on, semi-head-on, non-head-on ------------------------------

void classify_head_on(SearchContext& ctx, CTNode& node, Conflict& c) {
    if (c.cls != ConflictClass::kCardinal) return;
    PhaseTimer timer(ctx.stats().time_head_on_s);
    const bool for_first = head_on_for_agent(ctx, node, c);
    const bool for_second = head_on_for_agent(ctx, node, flipped(c));
    if (for_first && for_second) {
        c.cls = ConflictClass::kHeadOn;
    } else if (for_first || for_second) {
        if (for_second) c = flipped(c);  // a1 is the agent it is head-on for
        c.cls = ConflictClass::kSemiHeadOn;
    }
    c.head_on_for_a1 = for_first || for_second;
    c.head_on_for_a2 = for_first && for_second;
}

Conflict theorem1_predicted_conflict(const Conflict& c, Cell v_pre) {
    Conflict p = c;
    p.cls = ConflictClass::kUnknown;
    if (c.type == ConflictType::kVertex) {
        p.type = ConflictType::kEdge;
        p.u = v_pre;
        p.v = c.u;
        p.t = c.t + 1;
    } else {
        p.type = ConflictType::kVertex;
        p.u = c.u;
        p.v = kNoCell;
    }
    return p;
}

// ---- Section 4: the splits ----------------------------------------------------------

const SplitRule& semi_head_on_edge_rule() {
    static const SplitRule rule{
        "semi_head_on_edge",
        RuleConflict::kEdge,
        "Lemma 1 (Section 4.1)",
        {"lemma1_semi_head_on_edge_as_printed", "semi_head_on_edge_split_complete",
         "semi_head_on_edge_split_excludes"},
        true,
        {{edge(A::kAi, C::kU, C::kV, 0), vertex(A::kAi, C::kU, 0)},
         {edge(A::kAj, C::kV, C::kU, 0)}},
        true};
    return rule;
}

const SplitRule& head_on_edge_rule() {
    static const SplitRule rule{"head_on_edge",
                                RuleConflict::kEdge,
                                "Lemma 2 (Section 4.2)",
                                {"lemma2_head_on_edge_as_printed", "head_on_edge_split_complete",
                                 "head_on_edge_split_excludes"},
                                true,
                                {{edge(A::kAi, C::kU, C::kV, 0), edge(A::kAi, C::kU, C::kV, 1)},
                                 {edge(A::kAj, C::kV, C::kU, 0), edge(A::kAj, C::kV, C::kU, 1)}},
                                true};
    return rule;
}

namespace {
// The children of Section 4.3, named as in the text.
std::vector<ConstraintPattern> n_i1() {
    return {vertex(A::kAi, C::kV, 0), edge(A::kAi, C::kVPre, C::kV, 1)};
}
std::vector<ConstraintPattern> n_i2() {
    return {vertex(A::kAi, C::kV, 0), edge(A::kAj, C::kV, C::kVPre, 1), vertex(A::kAj, C::kV, 1)};
}
std::vector<ConstraintPattern> n_j() { return {vertex(A::kAj, C::kV, 0)}; }
std::vector<ConstraintPattern> n_j1() {
    return {vertex(A::kAj, C::kV, 0), edge(A::kAj, C::kVPost, C::kV, 1)};
}
std::vector<ConstraintPattern> n_j2() {
    return {vertex(A::kAj, C::kV, 0), edge(A::kAi, C::kV, C::kVPost, 1), vertex(A::kAi, C::kV, 1)};
}
}  // namespace

const SplitRule& semi_head_on_vertex_rule() {
    static const SplitRule rule{
        "semi_head_on_vertex",
        RuleConflict::kVertex,
        "Lemma 3 (Section 4.3)",
        {"lemma3_semi_head_on_vertex_as_printed", "semi_head_on_vertex_split_complete",
         "semi_head_on_vertex_split_excludes"},
        true,
        {n_i1(), n_i2(), n_j()},
        true};
    return rule;
}

const SplitRule& head_on_vertex_rule() {
    static const SplitRule rule{"head_on_vertex",
                                RuleConflict::kVertex,
                                "Lemma 4 corrected (C_3 with v_pre, as the Section 4.3 text)",
                                {"lemma4_head_on_vertex_corrected", "head_on_vertex_split_complete",
                                 "head_on_vertex_split_excludes"},
                                true,
                                {n_i1(), n_i2(), n_j1(), n_j2()},
                                true};
    return rule;
}

const SplitRule& head_on_vertex_as_printed_rule() {
    static const SplitRule rule{
        "unsafe_head_on_vertex_as_printed",
        RuleConflict::kVertex,
        "Lemma 4 exactly as printed (C_3 with v_post)",
        {"lemma4_head_on_vertex_as_printed_false", "head_on_vertex_split_as_printed_incomplete"},
        false,
        {n_i1(),
         n_j1(),
         {vertex(A::kAi, C::kV, 0), edge(A::kAj, C::kV, C::kVPost, 1), vertex(A::kAj, C::kV, 1)},
         n_j2()}};
    return rule;
}

const SplitRule& head_on_vertex_without_additional_rule() {
    static const SplitRule rule{"unsafe_head_on_vertex_without_additional_nodes",
                                RuleConflict::kVertex,
                                "the paper's last sentence: no additional nodes N_i2, N_j2",
                                {"head_on_vertex_without_additional_loses_solution",
                                 "head_on_vertex_without_additional_incomplete"},
                                false,
                                {n_i1(), n_j1()}};
    return rule;
}

const SplitRule& semi_head_on_vertex_without_additional_rule() {
    static const SplitRule rule{"unsafe_semi_head_on_vertex_without_additional_node",
                                RuleConflict::kVertex,
                                "the paper's last sentence, semi-head-on case: no N_i2",
                                {"semi_head_on_vertex_without_additional_loses_solution"},
                                false,
                                {n_i1(), n_j()}};
    return rule;
}

Split split_semi_head_on_edge(const Conflict& c) {
    assert(c.type == ConflictType::kEdge);
    const SplitRule& rule = semi_head_on_edge_rule();
    return {&rule, instantiate(rule, bind(c)), witness_of(rule, bind(c))};
}

Split split_head_on_edge(const Conflict& c) {
    assert(c.type == ConflictType::kEdge);
    const SplitRule& rule = head_on_edge_rule();
    return {&rule, instantiate(rule, bind(c)), witness_of(rule, bind(c))};
}

Split split_semi_head_on_vertex(const Conflict& c, Cell v_pre, Cell v_post) {
    assert(c.type == ConflictType::kVertex);
    const SplitRule& rule = semi_head_on_vertex_rule();
    const SplitBinding b = bind(c, v_pre, v_post);
    return {&rule, instantiate(rule, b), witness_of(rule, b)};
}

Split split_head_on_vertex(const Conflict& c, Cell v_pre, Cell v_post) {
    assert(c.type == ConflictType::kVertex);
    const SplitRule& rule = head_on_vertex_rule();
    const SplitBinding b = bind(c, v_pre, v_post);
    return {&rule, instantiate(rule, b), witness_of(rule, b)};
}

std::optional<Split> head_on_split(const SearchContext& ctx, const CTNode& node,
                                   const Conflict& c) {
    if (c.cls != ConflictClass::kHeadOn && c.cls != ConflictClass::kSemiHeadOn) return std::nullopt;
    const bool both = c.cls == ConflictClass::kHeadOn;
    if (c.type == ConflictType::kEdge)
        return both ? split_head_on_edge(c) : split_semi_head_on_edge(c);
    const Cell v_pre = cell_at(node.path(c.a1), c.t - 1);
    const Cell v_post = cell_at(node.path(c.a2), c.t - 1);
    const SplitBinding b = bind(c, v_pre, v_post);
    switch (ctx.config().unsafe) {
        case UnsafeSplit::kHeadOnVertexAsPrinted:
            if (both)
                return Split{&head_on_vertex_as_printed_rule(),
                             instantiate(head_on_vertex_as_printed_rule(), b),
                             witness_of(head_on_vertex_as_printed_rule(), b)};
            break;
        case UnsafeSplit::kVertexWithoutAdditionalNodes: {
            const SplitRule& rule = both ? head_on_vertex_without_additional_rule()
                                         : semi_head_on_vertex_without_additional_rule();
            return Split{&rule, instantiate(rule, b), witness_of(rule, b)};
        }
        default:
            break;
    }
    return both ? split_head_on_vertex(c, v_pre, v_post)
                : split_semi_head_on_vertex(c, v_pre, v_post);
}

}  // namespace hocbs
