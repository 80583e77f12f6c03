// Exhaustive audit of split rules (`hocbs audit lemmas` and the split-lemma property
// tests): on small 4-connected grids and short horizons, every pair of conflict-free
// paths of the two agents must satisfy at least one child's constraint set (no
// solution is lost), and no pair satisfying a child's set may still have the conflict
// being split (every child excludes it). Constraint semantics are written out here
// on explicit paths, independently of the solver's constraint table.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "ct/split.hpp"

namespace hocbs {

struct LemmaGraph {
    std::string name;
    Grid grid;
};

// The graphs the audit uses by default, smallest first: a 1x3 corridor, a 2x2 room, a
// corridor with a pocket, the 4-cell corridor with a pocket of the Coq counterexample
// (proofs/Counterexamples.v, G1), and a 2x3 room.
std::vector<LemmaGraph> default_lemma_graphs();

struct LemmaCounterexample {
    std::string graph;
    std::string problem;   // "no child admits this conflict-free pair" or
                           // "child k admits a pair that still has the conflict"
    int child = -1;        // for the second kind
    SplitBinding binding;  // ai = 0, aj = 1
    Path path_i;           // positions at t = 0..horizon (then it stays)
    Path path_j;
    std::string describe(const Grid& grid) const;
};

struct LemmaVerdict {
    std::string rule;
    bool holds = true;
    std::optional<LemmaCounterexample> counterexample;  // the first (smallest) found
    long long pairs_checked = 0;
    long long bindings_checked = 0;
};

// Checks a rule on the graphs with paths of `horizon` steps (conflict times t from 1
// to horizon - 1, so that t + 1 is inside the horizon). Bindings: for vertex rules
// every cell v, every v_pre and v_post in v's closed neighbourhood (where a_i and a_j
// can be one step before a conflict at v); for edge rules every move u -> v.
LemmaVerdict check_split_rule(const SplitRule& rule, const std::vector<LemmaGraph>& graphs,
                              int horizon);

// Does the path (positions at t = 0.., staying at the last one) obey the constraint?
// Only vertex and edge constraints (the kinds split rules use).
bool path_obeys(const Path& path, const Constraint& constraint);

}  // namespace hocbs
