// Chooses how to split a CT node on a chosen conflict: the plain CBS split, or the
// split of a reasoning module that claims the conflict (head-on, rectangle, ...).
#pragma once

#include "ct/ct_node.hpp"
#include "ct/search_context.hpp"
#include "ct/split.hpp"

namespace hocbs {

Split make_split(SearchContext& ctx, CTNode& node, const Conflict& conflict);

// The registry: every rule the solver can split with, safe and unsafe, each with its
// Coq theorems and whether the certificate checker knows it (SplitRule). Tests check
// that every theorem named exists in proofs/ and is closed, and that the checker
// knows exactly the certified rules.
const std::vector<const SplitRule*>& all_split_rules();

// The deliberately broken CBS rule of the `!unsafe:dropped-constraint` reproduction:
// its second child drops its constraint (so it does not exclude the conflict).
const SplitRule& dropped_constraint_rule();

}  // namespace hocbs
