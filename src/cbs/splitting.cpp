// Split dispatch.
#include "cbs/splitting.hpp"

#include "reasoning/corridor.hpp"
#include "reasoning/head_on.hpp"
#include "reasoning/rectangle.hpp"
#include "reasoning/target.hpp"

namespace hocbs {

const SplitRule& dropped_constraint_rule() {
    using K = ConstraintKind;
    static const SplitRule rule{"unsafe_dropped_constraint", RuleConflict::kVertex,
                                "a deliberately broken CBS split (tests only)", "", false,
                                {{{K::kVertex, AgentSymbol::kAi, CellSymbol::kV, CellSymbol::kV, 0}}, {}}};
    return rule;
}

Split make_split(SearchContext& ctx, CTNode& node, const Conflict& conflict) {
    switch (conflict.kind) {
        case ConflictKind::kTarget: return split_target(ctx, conflict);
        case ConflictKind::kRectangle: return split_rectangle(ctx, node, conflict);
        case ConflictKind::kCorridor: return split_corridor(ctx, node, conflict);
        default: break;
    }
    if (ctx.config().head_on) {
        if (std::optional<Split> split = head_on_split(ctx, node, conflict)) return *split;
    }
    if (ctx.config().unsafe == UnsafeSplit::kDroppedConstraint && conflict.type == ConflictType::kVertex) {
        const SplitRule& rule = dropped_constraint_rule();
        return {&rule, instantiate(rule, bind(conflict, node.path(conflict.a1), node.path(conflict.a2)))};
    }
    return split_cbs(conflict);
}

}  // namespace hocbs
