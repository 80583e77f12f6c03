// The classification of a CT node's conflicts (cbs/classify.hpp).
#include "cbs/classify.hpp"

#include "ct/classification.hpp"
#include "reasoning/corridor.hpp"
#include "reasoning/generalised_rectangle.hpp"
#include "reasoning/head_on.hpp"
#include "reasoning/rectangle.hpp"
#include "reasoning/target.hpp"

namespace hocbs {

void classify_conflict(SearchContext& ctx, CTNode& node, Conflict& c, bool defer_gr) {
    ctx.budget().check();
    {
        PhaseTimer timer(ctx.stats().time_conflicts_s);
        c.cls = classify_cardinality(c, ctx.mdd(node, c.a1), ctx.mdd(node, c.a2));
    }
    // Target conflicts first (their split resolves every later conflict with the
    // parked agent), then corridors (pseudo-corridors included, which did better ahead
    // of the head-on classes than after them: docs/RESULTS.md), then the head-on
    // classes, then rectangles.
    const bool target = ctx.config().target && classify_target(ctx, node, c);
    const bool corridor = !target && ctx.config().corridor && classify_corridor(ctx, node, c);
    if (!target && !corridor && ctx.config().head_on) classify_head_on(ctx, node, c);
    if (!target && !corridor) {
        // (The configuration of a variant name has GR only with +r; the split audit also
        // runs GR alone.)
        if (ctx.config().rectangle && ctx.config().box_rectangles) classify_rectangle(ctx, node, c);
        // (Only on a conflict still non-cardinal: classify_generalised_rectangle checks.)
        if (ctx.config().generalised_rectangle) {
            if (defer_gr && generalised_rectangle_applies(c)) {
                c.gr_pending = true;
            } else {
                classify_generalised_rectangle(ctx, node, c);
            }
        }
    }
    ++ctx.stats().classified[static_cast<int>(c.cls)];
}

void resolve_generalised_rectangle(SearchContext& ctx, CTNode& node, Conflict& c) {
    if (!c.gr_pending) return;
    c.gr_pending = false;
    classify_generalised_rectangle(ctx, node, c);
}

void classify_conflicts(SearchContext& ctx, CTNode& node, bool defer_gr) {
    if (node.classified) return;
    if (ctx.config().prioritize_conflicts) {
        for (Conflict& c : node.conflicts) {
            if (c.cls == ConflictClass::kUnknown) {
                classify_conflict(ctx, node, c, defer_gr);
            } else if (ctx.limits().check_kept_classes) {
                // Kept from the parent: it must be what classifying it afresh gives
                // (with the deferred reasoning run on both if on either).
                Conflict fresh = c;
                forget_class(fresh);
                const Stats saved = ctx.stats();
                classify_conflict(ctx, node, fresh, defer_gr);
                Conflict kept = c;
                if (fresh.gr_pending != kept.gr_pending) {
                    resolve_generalised_rectangle(ctx, node, fresh);
                    resolve_generalised_rectangle(ctx, node, kept);
                }
                ctx.stats() = saved;
                if (!(fresh == kept) || fresh.cls != kept.cls || fresh.kind != kept.kind ||
                    fresh.head_on_for_a1 != kept.head_on_for_a1 ||
                    fresh.head_on_for_a2 != kept.head_on_for_a2)
                    ++ctx.stats().kept_class_mismatches;
            }
        }
    } else {
        for (Conflict& c : node.conflicts) c.cls = ConflictClass::kUnknown;
    }
    node.classified = true;
}

}  // namespace hocbs
