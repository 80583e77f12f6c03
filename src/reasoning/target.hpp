// Target reasoning (Li et al., "Pairwise symmetry reasoning for multi-agent path
// finding search", AIJ 2021, Section 6): a vertex conflict at the goal of an agent that
// has already arrived there (its cost is at most the conflict time) is a target
// conflict. Splitting it with length constraints resolves at once every later
// conflict of the other agents with that parked agent, which plain CBS resolves one
// time step at a time.
#pragma once

#include <optional>

#include "ct/ct_node.hpp"
#include "ct/search_context.hpp"
#include "ct/split.hpp"

namespace hocbs {

// If c is a target conflict at `node`, orients it so that c.a2 is the parked agent
// (at its goal since time cost(a2) <= c.t), sets c.kind = kTarget and, when every
// path of a1's MDD visits a2's goal at some time >= c.t, raises c.cls to cardinal
// (a2's side always raises a2's cost). Returns whether c is a target conflict.
bool classify_target(SearchContext& ctx, CTNode& node, Conflict& c);

// The rule of the split below: two children, {length(a_j) > t} and {length(a_j) <= t}
// where a_j = c.a2 is the parked agent; the second keeps every other agent off a_j's
// goal from t on (constraint_for). Every solution satisfies one child: either a_j's
// cost exceeds t, or a_j holds its goal from t on and no other agent may be there.
const SplitRule& target_rule();

// The target split of a conflict classified by classify_target.
Split split_target(const SearchContext& ctx, const Conflict& c);

}  // namespace hocbs
