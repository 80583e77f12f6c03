// ICBS conflict classification (Boyarski et al. 2015): a conflict is cardinal for an
// agent when its MDD is a singleton at the conflicting cells, cardinal when it is so
// for both agents, semi-cardinal for one, non-cardinal for none.
#pragma once

#include "core/conflict.hpp"
#include "low_level/mdd.hpp"

namespace hocbs {

// Is the conflict cardinal for a1 (mdd1 is a1's MDD)? For an edge conflict
// <a1, a2, u, v, t>: singletons (u, t-1) and (v, t).
bool cardinal_for_first(const Conflict& c, const Mdd& mdd1);
// The same question for a2 (mdd2 is a2's MDD).
bool cardinal_for_second(const Conflict& c, const Mdd& mdd2);

ConflictClass classify_cardinality(const Conflict& c, const Mdd& mdd1, const Mdd& mdd2);

}  // namespace hocbs
