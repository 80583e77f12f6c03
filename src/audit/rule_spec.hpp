// Split rules written as data in JSON, in the paper's notation: a vertex constraint
// "<a_i, v, t>", an edge constraint "<a_i, v_pre, v, t+1>" (cells u, v, v_pre,
// v_post; times t, t+1). instances/lemmas/paper.json transcribes Lemmas 1-4 symbol
// for symbol as printed, with corrected rules beside them under their own names.
//
//   {"rules": [{"name": "lemma1_as_printed", "conflict": "edge", "source": "...",
//               "children": [["<a_i, u, v, t>", "<a_i, u, t>"], ["<a_j, v, u, t>"]]}]}
#pragma once

#include <string>
#include <vector>

#include "ct/split.hpp"

namespace hocbs {

struct RuleSpec {
    SplitRule rule;
    std::string expect;  // "holds", "fails" or "" (no expectation recorded)
};

// Parses a rule file; throws InputError naming the file, the rule and the constraint.
std::vector<RuleSpec> parse_rule_specs(const std::string& text, const std::string& file);
std::vector<RuleSpec> read_rule_specs(const std::string& path);

// One constraint pattern in the paper's notation, e.g. "<a_j, v, v_pre, t+1>".
std::string to_paper_notation(const ConstraintPattern& p);

// Every split rule the solver can use, safe ones first, then the unsafe reproductions.
std::vector<const SplitRule*> solver_split_rules();

}  // namespace hocbs
