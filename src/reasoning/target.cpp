// Target conflicts: detection, classification and the length-constraint split.
#include "reasoning/target.hpp"

#include <cassert>

namespace hocbs {

namespace {

// Is `parked` at its goal for good at the conflict's time (the cell is its goal and
// its cost is at most t)?
bool parked_at(const SearchContext& ctx, const CTNode& node, int parked, const Conflict& c) {
    const Cell goal = ctx.instance().goals[parked];
    return c.type == ConflictType::kVertex && c.u == goal &&
           path_cost(node.path(parked), goal) <= c.t;
}

}  // namespace

bool classify_target(SearchContext& ctx, CTNode& node, Conflict& c) {
    if (c.type != ConflictType::kVertex) return false;
    if (!parked_at(ctx, node, c.a2, c)) {
        if (!parked_at(ctx, node, c.a1, c)) return false;
        const ConflictClass cls = c.cls;
        c = flipped(c);
        c.cls = cls;
    }
    c.kind = ConflictKind::kTarget;
    ++ctx.stats().reasoning_found[static_cast<int>(ConflictKind::kTarget)];
    // a2's side: length(a2) > t raises a2's cost (it is at most t now). a1's side:
    // a1 kept off a2's goal at every time >= t.
    const Cell goal = c.u;
    const int t = c.t;
    const bool a1_cut = ctx.mdd(node, c.a1).every_path_hits([goal, t](Cell v, int time) {
        return v == goal && time >= t;
    });
    if (a1_cut && c.cls < ConflictClass::kCardinal) c.cls = ConflictClass::kCardinal;
    if (!a1_cut && c.cls < ConflictClass::kSemiCardinal) c.cls = ConflictClass::kSemiCardinal;
    return true;
}

const SplitRule& target_rule() {
    static const SplitRule rule{
        "target",
        RuleConflict::kVertex,
        "target reasoning (Li et al., AIJ 2021): {length(a_j) > t} | {length(a_j) <= t}",
        {"target_split_complete", "target_split_loses_no_solution", "target_split_excludes"},
        true,
        {},
        true};
    return rule;
}

Split split_target(const SearchContext& ctx, const Conflict& c) {
    assert(c.kind == ConflictKind::kTarget);
    const Cell goal = ctx.instance().goals[c.a2];
    SplitWitness w;
    w.agents = {{"ai", c.a1}, {"aj", c.a2}};
    w.numbers = {{"t", c.t}};
    return {&target_rule(),
            {{Constraint::length_min(c.a2, goal, c.t)}, {Constraint::length_max(c.a2, goal, c.t)}},
            std::move(w)};
}

}  // namespace hocbs
