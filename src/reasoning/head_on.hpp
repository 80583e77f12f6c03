// The head-on technique (Lun Yang, "Resolving Head-On Conflicts for Multi-Agent Path
// Finding with Conflict-Based Search", arXiv 2007.03575): which cardinal conflicts
// are head-on for an agent (Section 3.1, with the Section 3.3 acceleration), the
// head-on / semi-head-on classes (Section 3.2) and the four splits (Section 4).
//
// Each split names the lemma it relies on, the Coq lemma in proofs/ that checks it and
// the property test in tests/properties/split_lemmas_test.cpp that audits it.
#pragma once

#include <optional>

#include "ct/ct_node.hpp"
#include "ct/search_context.hpp"
#include "ct/split.hpp"

namespace hocbs {

// Section 3.1, conditions (1)-(3): is the cardinal conflict head-on for c.a1 (the
// paper's a_i)? Condition (3) replans a_i with the two extra constraints, unless the
// Section 3.3 acceleration applies (a_i has no constraints at `node`; grids here are
// 4-neighbour) and the configuration does not force the full check.
bool head_on_for_agent(SearchContext& ctx, CTNode& node, const Conflict& c);

// The two constraints of condition (3) for a_i = c.a1:
// vertex {<a_i, v, t>, <a_i, v_pre, v, t+1>}; edge {<a_i, u, v, t>, <a_i, u, t>}.
std::vector<Constraint> condition3_constraints(const Conflict& c, Cell v_pre);

// Section 3.2: refines a cardinal conflict into head-on (for both agents),
// semi-head-on (for one; the conflict is then oriented so that a1 is that agent) or
// cardinal (non-head-on). Other classes are left alone.
void classify_head_on(SearchContext& ctx, CTNode& node, Conflict& c);

// Theorem 1: the cardinal conflict predicted in the child that adds <a_i, v, t> /
// <a_i, u, v, t> when c is head-on for a_i = c.a1: the edge conflict
// <a_i, a_j, v_pre, v, t+1> / the vertex conflict <a_i, a_j, u, t>.
Conflict theorem1_predicted_conflict(const Conflict& c, Cell v_pre);

// The split rules, as data (see ct/split.hpp). a_i is the agent the conflict is
// head-on for (for the semi rules).
const SplitRule& semi_head_on_edge_rule();    // Lemma 1
const SplitRule& head_on_edge_rule();         // Lemma 2
const SplitRule& semi_head_on_vertex_rule();  // Lemma 3
const SplitRule& head_on_vertex_rule();       // Lemma 4, corrected (= the Section 4 text)
// Unsafe reproductions (never the default; see SolverConfig::unsafe):
const SplitRule& head_on_vertex_as_printed_rule();               // Lemma 4's C_3 as printed
const SplitRule& head_on_vertex_without_additional_rule();       // no N_i2, N_j2
const SplitRule& semi_head_on_vertex_without_additional_rule();  // no N_i2

// Semi-head-on edge conflict, head-on for a_i: {<a_i,u,v,t>, <a_i,u,t>} | {<a_j,v,u,t>}.
// Relies on Lemma 1 (Coq: lemma1_semi_head_on_edge_as_printed).
Split split_semi_head_on_edge(const Conflict& c);
// Head-on edge conflict: {<a_i,u,v,t>, <a_i,u,v,t+1>} | {<a_j,v,u,t>, <a_j,v,u,t+1>}.
// Relies on Lemma 2 (Coq: lemma2_head_on_edge_as_printed).
Split split_head_on_edge(const Conflict& c);
// Semi-head-on vertex conflict, head-on for a_i: N_i1 {<a_i,v,t>, <a_i,v_pre,v,t+1>},
// N_i2 {<a_i,v,t>, <a_j,v,v_pre,t+1>, <a_j,v,t+1>}, N_j {<a_j,v,t>}.
// Relies on Lemma 3 (Coq: lemma3_semi_head_on_vertex_as_printed).
Split split_semi_head_on_vertex(const Conflict& c, Cell v_pre, Cell v_post);
// Head-on vertex conflict: N_i1, N_i2 as above and, symmetrically, N_j1
// {<a_j,v,t>, <a_j,v_post,v,t+1>}, N_j2 {<a_j,v,t>, <a_i,v,v_post,t+1>, <a_i,v,t+1>}.
// Relies on Lemma 4 as corrected: the printed C_3 has v_post where the text has v_pre
// and is false as printed (Coq: lemma4_head_on_vertex_as_printed_false,
// lemma4_head_on_vertex_corrected).
Split split_head_on_vertex(const Conflict& c, Cell v_pre, Cell v_post);

// The split the head-on technique makes for a head-on or semi-head-on conflict of
// `node` (honouring the configuration's unsafe reproductions), or nullopt.
std::optional<Split> head_on_split(const SearchContext& ctx, const CTNode& node, const Conflict& c);

}  // namespace hocbs
