// Cardinal / semi-cardinal / non-cardinal by MDD singletons.
#include "ct/classification.hpp"

namespace hocbs {

bool cardinal_for_first(const Conflict& c, const Mdd& mdd1) {
    if (c.type == ConflictType::kVertex) return mdd1.singleton_at(c.u, c.t);
    return mdd1.singleton_at(c.u, c.t - 1) && mdd1.singleton_at(c.v, c.t);
}

bool cardinal_for_second(const Conflict& c, const Mdd& mdd2) {
    if (c.type == ConflictType::kVertex) return mdd2.singleton_at(c.u, c.t);
    return mdd2.singleton_at(c.v, c.t - 1) && mdd2.singleton_at(c.u, c.t);
}

ConflictClass classify_cardinality(const Conflict& c, const Mdd& mdd1, const Mdd& mdd2) {
    const bool first = cardinal_for_first(c, mdd1);
    const bool second = cardinal_for_second(c, mdd2);
    if (first && second) return ConflictClass::kCardinal;
    if (first || second) return ConflictClass::kSemiCardinal;
    return ConflictClass::kNonCardinal;
}

}  // namespace hocbs
