// The classification of a CT node's conflicts: ICBS cardinality from the two agents'
// MDDs, then the kinds the reasoning modules recognise (target, corridor, head-on,
// rectangle), in that order of precedence. Part of the search because it calls every
// reasoning module; the modules themselves see only the layer below (ct/).
#pragma once

#include "ct/ct_node.hpp"
#include "ct/search_context.hpp"

namespace hocbs {

// Classifies every conflict of the node not yet classified (those kept from the parent
// keep their class; with Limits::check_kept_classes they are classified afresh and
// compared). Without conflict prioritisation every class stays unknown. Idempotent.
//
// With `defer_gr`, generalised-rectangle reasoning (the costliest, tried last and on
// non-cardinal conflicts only) is not run but marked (Conflict::gr_pending), for
// resolve_generalised_rectangle when the conflict could be chosen. It only ever
// raises a conflict in the choice order (to a generalised rectangle, of the same or a
// higher class), so a search that resolves every pending conflict that could beat its
// choice chooses as if all were resolved. Not for the CG heuristic, which counts
// cardinal conflicts (the other heuristics do not depend on it: a cardinal
// generalised rectangle is a pair of agents with incompatible MDDs).
void classify_conflicts(SearchContext& ctx, CTNode& node, bool defer_gr = false);

// Classifies one conflict of the node (its class, kind and head-on flags).
void classify_conflict(SearchContext& ctx, CTNode& node, Conflict& c, bool defer_gr = false);

// Runs the generalised-rectangle reasoning deferred on c, if any.
void resolve_generalised_rectangle(SearchContext& ctx, CTNode& node, Conflict& c);

}  // namespace hocbs
