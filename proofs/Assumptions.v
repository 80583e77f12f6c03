(* Assumptions.v: prints the assumptions of the main theorems; the ctest
   proofs_closed checks that each one is closed under the global context. *)

From HOCBS Require Import Model Splits Theorem1 Counterexamples.
From HOCBS Require Import Extended Target Chain Corridor Rectangle GeneralisedRectangle.

(* General theorem (Model.v) *)
Print Assumptions no_pair_violates_all_complete.
Print Assumptions split_loses_no_solution.
Print Assumptions split_keeps_optimum.
Print Assumptions search_keeps_optimum.

(* Plain CBS and Lemmas 1-4 (Splits.v) *)
Print Assumptions cbs_vertex_split_complete.
Print Assumptions cbs_edge_split_complete.
Print Assumptions lemma1_semi_head_on_edge_as_printed.
Print Assumptions lemma1_semi_head_on_edge_general.
Print Assumptions semi_head_on_edge_split_complete.
Print Assumptions lemma2_head_on_edge_as_printed.
Print Assumptions lemma2_head_on_edge_general.
Print Assumptions head_on_edge_split_complete.
Print Assumptions lemma3_semi_head_on_vertex_as_printed.
Print Assumptions lemma3_semi_head_on_vertex_general.
Print Assumptions semi_head_on_vertex_split_complete.
Print Assumptions lemma4_head_on_vertex_corrected.
Print Assumptions lemma4_head_on_vertex_corrected_as_stated.
Print Assumptions head_on_vertex_split_complete.
Print Assumptions cbs_vertex_split_excludes.
Print Assumptions cbs_edge_split_excludes.
Print Assumptions semi_head_on_edge_split_excludes.
Print Assumptions head_on_edge_split_excludes.
Print Assumptions semi_head_on_vertex_split_excludes.
Print Assumptions head_on_vertex_split_excludes.
Print Assumptions head_on_vertex_split_as_printed_excludes.

(* Theorem 1 and Section 3.3 (Theorem1.v) *)
Print Assumptions theorem1_vertex_corrected.
Print Assumptions theorem1_vertex_no_constraints.
Print Assumptions acceleration_vertex_bipartite.
Print Assumptions acceleration_condition3_bipartite.
Print Assumptions acceleration_substitute_for_condition3.
Print Assumptions acceleration_edge_bipartite.

(* Counterexamples (Counterexamples.v) *)
Print Assumptions g1_conflict_is_head_on.
Print Assumptions lemma4_head_on_vertex_as_printed_false.
Print Assumptions head_on_vertex_split_as_printed_incomplete.
Print Assumptions head_on_vertex_without_additional_loses_solution.
Print Assumptions head_on_vertex_without_additional_incomplete.
Print Assumptions semi_head_on_vertex_without_additional_loses_solution.
Print Assumptions theorem1_as_printed_false.
Print Assumptions gT_child_cost_rises_by_two.
Print Assumptions theorem1_child_has_no_predicted_conflict.
Print Assumptions acceleration_needs_bipartite.

(* Extended constraints and conditionally complete splits (Extended.v) *)
Print Assumptions embed_split_complete.
Print Assumptions xsplit_loses_no_solution.
Print Assumptions xsplit_solutions_equal.
Print Assumptions xsplit_keeps_optimum.

(* Target split (Target.v) *)
Print Assumptions target_split_complete.
Print Assumptions target_split_loses_no_solution.
Print Assumptions target_split_excludes.
Print Assumptions target_child_le_excludes.
Print Assumptions target_child_gt_excludes.
Print Assumptions target_child_gt_allows_vertex_conflict.

(* Chains (Chain.v) *)
Print Assumptions no_overtake.
Print Assumptions walks_cannot_cross.
Print Assumptions crossing.

(* Corridor, pseudo-corridor, target corridor (Corridor.v) *)
Print Assumptions corridor_no_double_violation.
Print Assumptions corridor_split_complete.
Print Assumptions corridor_split_excludes.
Print Assumptions corridor_split_loses_no_solution.
Print Assumptions pseudo_corridor_split_complete.
Print Assumptions pseudo_corridor_split_explicit.
Print Assumptions target_corridor_core.
Print Assumptions target_corridor_split_complete.
Print Assumptions target_corridor_split_excludes.
Print Assumptions target_corridor_split_loses_no_solution.
Print Assumptions corridor_split_with_overestimated_b1_incomplete.

(* Rectangle (Rectangle.v) *)
Print Assumptions rectangle_core.
Print Assumptions rectangle_split_complete.
Print Assumptions rectangle_split_complete_cset.
Print Assumptions rectangle_split_swapped_complete_cset.
Print Assumptions rectangle_split_loses_no_solution.
Print Assumptions entrance_at_start_on_schedule_h.
Print Assumptions entrance_at_start_on_schedule_w.
Print Assumptions on_schedule_h_of_distances.
Print Assumptions on_schedule_w_of_distances.
Print Assumptions rectangle_barrier_h_excludes.
Print Assumptions rectangle_barrier_w_excludes.
Print Assumptions rectangle_needs_wrong_side_condition.

(* Generalised rectangle (GeneralisedRectangle.v) *)
Print Assumptions gr_walk_back.
Print Assumptions gr_split_complete.
Print Assumptions gr_split_complete_sat.
Print Assumptions gr_split_complete_cset.
Print Assumptions gr_split_loses_no_solution.
Print Assumptions gr_distance_lower_bound.
Print Assumptions gr_split_loses_no_solution_of_distances.
