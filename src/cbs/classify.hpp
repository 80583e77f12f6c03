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
void classify_conflicts(SearchContext& ctx, CTNode& node);

// Classifies one conflict of the node (its class, kind and head-on flags).
void classify_conflict(SearchContext& ctx, CTNode& node, Conflict& c);

}  // namespace hocbs
