// The split rules: choosing the split for a conflict (make_split), and the registry of
// every rule (all_split_rules).
#include "cbs/split_rules.hpp"

#include "reasoning/corridor.hpp"
#include "reasoning/head_on.hpp"
#include "reasoning/rectangle.hpp"
#include "reasoning/target.hpp"

namespace hocbs {

const SplitRule& dropped_constraint_rule() {
    using K = ConstraintKind;
    static const SplitRule rule{
        "unsafe_dropped_constraint",
        RuleConflict::kVertex,
        "a deliberately broken CBS split (tests only)",
        {},
        false,
        {{{K::kVertex, AgentSymbol::kAi, CellSymbol::kV, CellSymbol::kV, 0}}, {}}};
    return rule;
}

const std::vector<const SplitRule*>& all_split_rules() {
    static const std::vector<const SplitRule*> rules = {
        &cbs_vertex_rule(),
        &cbs_edge_rule(),
        &semi_head_on_edge_rule(),
        &head_on_edge_rule(),
        &semi_head_on_vertex_rule(),
        &head_on_vertex_rule(),
        &target_rule(),
        &corridor_rule(),
        &pseudo_corridor_rule(),
        &target_corridor_rule(),
        &rectangle_rule(),
        &rectangle_guarded_rule(),
        &generalised_rectangle_rule(),
        &head_on_vertex_as_printed_rule(),
        &head_on_vertex_without_additional_rule(),
        &semi_head_on_vertex_without_additional_rule(),
        &rectangle_unguarded_rule(),
        &dropped_constraint_rule()};
    return rules;
}

Split make_split(SearchContext& ctx, CTNode& node, const Conflict& conflict) {
    switch (conflict.kind) {
        case ConflictKind::kTarget:
            return split_target(ctx, conflict);
        case ConflictKind::kRectangle:
            return split_rectangle(ctx, node, conflict);
        case ConflictKind::kGeneralisedRectangle:
            return split_generalised_rectangle(ctx, node, conflict);
        case ConflictKind::kCorridor:
            return split_corridor(ctx, node, conflict);
        default:
            break;
    }
    if (ctx.config().head_on) {
        if (std::optional<Split> split = head_on_split(ctx, node, conflict)) return *split;
    }
    if (ctx.config().unsafe == UnsafeSplit::kDroppedConstraint &&
        conflict.type == ConflictType::kVertex) {
        const SplitRule& rule = dropped_constraint_rule();
        const SplitBinding b = bind(conflict, node.path(conflict.a1), node.path(conflict.a2));
        return {&rule, instantiate(rule, b), witness_of(rule, b)};
    }
    return split_cbs(conflict);
}

}  // namespace hocbs
