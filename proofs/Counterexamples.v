(* Counterexamples.v: concrete small graphs refuting Lemma 4 as printed, the head-on
   and semi-head-on vertex splits without their additional nodes, Theorem 1 as
   printed, and the Section 3.3 acceleration on a non-bipartite graph.
   Every instance is checked against the formal head-on definition of Model.v.
   Paper: headon-cbs.tex, Sections 3.1, 3.3, 4.3 and the last sentence. *)

From Coq Require Import List Arith Lia.
From HOCBS Require Import Model Splits Theorem1.
Import ListNotations.

(* ---------------------------------------------------------------------- *)
(* Tactics for concrete graphs                                               *)

(* Kill a branch whose hypotheses are contradictory by computation. *)
Ltac kill :=
  match goal with
  | H : step _ ?x ?y |- _ =>
      unfold step in H; simpl in H; destruct H as [H|H]; discriminate H
  | H : ~ (?x = ?x) |- _ => destruct (H eq_refl)
  | H : ~ (?x = ?x /\ ?y = ?y) |- _ => destruct (H (conj eq_refl eq_refl))
  | H : ?x = ?y |- _ => discriminate H
  end.

(* Split "sat_all [k1; ...; kn] p" into one hypothesis per constraint. *)
Ltac unpack Hs :=
  repeat match type of Hs with
  | sat_all (?kd :: ?ks) ?p =>
      let K := fresh "K" in
      assert (K : ~ violates kd p) by (apply Hs; left; reflexivity);
      assert (Hs' : sat_all ks p) by (intros kd' Hin; apply Hs; right; exact Hin);
      clear Hs; rename Hs' into Hs; simpl in K
  end.

Ltac steps Hv n := match n with 0 => idtac | S ?m => pose proof (Hv m); steps Hv m end.
Ltac destr p n :=
  match n with 0 => idtac | 1 => idtac | S ?m => destr p m; destruct (p m); try kill end.

(* Goal: cost_exceeds adj s g ks b, for a concrete graph. *)
Ltac exceeds_tac b :=
  let c := fresh "c" in let p := fresh "p" in
  let Hv := fresh "Hv" in let H0 := fresh "H0" in let Hg := fresh "Hg" in
  let Hs := fresh "Hs" in let Hc := fresh "Hc" in let Hb := fresh "Hb" in
  intros c p [Hv [H0 [Hg Hs]]];
  destruct (Nat.lt_ge_cases b c) as [?|Hc]; [assumption|exfalso];
  pose proof (Hg b Hc) as Hb; unpack Hs; steps Hv b;
  rewrite ?H0, ?Hb in *; destr p b; kill.

(* Goal: mdd_singleton adj s g ks l x t with t <= l. *)
Ltac singleton_tac l :=
  let p := fresh "p" in
  let Hv := fresh "Hv" in let H0 := fresh "H0" in let Hg := fresh "Hg" in
  let Hs := fresh "Hs" in let Hb := fresh "Hb" in
  intros p [Hv [H0 [Hg Hs]]]; pose proof (Hg l (le_n l)) as Hb; unpack Hs; steps Hv l;
  rewrite ?H0, ?Hb in *; destr p l; first [reflexivity | kill | assumption].

(* Facts about concrete paths that hold at every timestep. *)
Ltac valid_tac := let t := fresh "t" in intro t;
  do 8 (destruct t as [|t]; [unfold step; simpl;
  first [left; reflexivity | right; reflexivity]|]);
  unfold step; simpl; first [left; reflexivity | right; reflexivity].

Ltac cf_tac :=
  let t := fresh "t" in let u := fresh "u" in let v := fresh "v" in
  let H := fresh "H" in let H1 := fresh "H1" in let H2 := fresh "H2" in
  split;
  [ intros v t [H1 H2]; do 8 (destruct t as [|t]; [simpl in *; congruence|]);
    simpl in *; congruence
  | intros u v t [? H]; destruct t as [|t]; [exact H|];
    do 8 (destruct t as [|t]; [simpl in *; intuition congruence|]);
    simpl in *; intuition congruence ].

Ltac goal_tac n := let t := fresh "t" in let Ht := fresh "Ht" in
  intros t Ht; repeat (destruct t as [|t]; [lia|]); reflexivity.

Ltac viol_tac c := refine (ex_intro _ c _); split; [simpl; tauto|unfold violates2; simpl; repeat split].

(* ====================================================================== *)
(* Graph G1: the corridor A - B - C - D with a pocket P beside C.            *)
(*                                                                          *)
(*          P                                                               *)
(*          |                                                               *)
(*  A - B - C - D                                                           *)

Inductive V1 : Type := A1 | B1 | C1 | D1 | P1.

Definition V1_eq_dec : forall x y : V1, {x = y} + {x <> y}.
Proof. decide equality. Defined.

Definition adj1 (x y : V1) : bool :=
  match x, y with
  | A1, B1 | B1, A1 | B1, C1 | C1, B1 | C1, D1 | D1, C1 | C1, P1 | P1, C1 => true
  | _, _ => false
  end.

(* a_i goes A -> D (cost 3), a_j goes C -> A (cost 2): vertex conflict <B, 1>.
   v_pre = A (a_i at t-1 = 0), v_post = C (a_j at 0). *)
Definition g1_ai_route : @path V1 :=
  fun t => match t with 0 => A1 | 1 => B1 | 2 => C1 | _ => D1 end.
Definition g1_aj_route : @path V1 :=
  fun t => match t with 0 => C1 | 1 => B1 | _ => A1 end.
Definition g1_ai : agent_in_node := mkAgent A1 D1 [] 3 g1_ai_route.
Definition g1_aj : agent_in_node := mkAgent C1 A1 [] 2 g1_aj_route.

Lemma g1_ai_ok : agent_ok adj1 g1_ai.
Proof.
  assert (Hf : feasible adj1 A1 D1 [] 3 g1_ai_route).
  { split; [valid_tac|]. split; [reflexivity|]. split; [goal_tac 3|intros kd []]. }
  split; [|exact Hf]. apply (optimal_from_exceeds adj1 _ _ _ 2 g1_ai_route Hf).
  exceeds_tac 2.
Qed.

Lemma g1_aj_ok : agent_ok adj1 g1_aj.
Proof.
  assert (Hf : feasible adj1 C1 A1 [] 2 g1_aj_route).
  { split; [valid_tac|]. split; [reflexivity|]. split; [goal_tac 2|intros kd []]. }
  split; [|exact Hf]. apply (optimal_from_exceeds adj1 _ _ _ 1 g1_aj_route Hf).
  exceeds_tac 1.
Qed.

(* The conflict <a_i, a_j, B, 1> is a head-on vertex conflict (Section 3.2): it
   is head-on for a_i and for a_j, conditions (1)-(3) all checked. *)
Theorem g1_conflict_is_head_on : head_on_vertex adj1 g1_ai g1_aj B1 1.
Proof.
  split.
  - split; [exact g1_ai_ok|]. split; [exact g1_aj_ok|]. split; [split; reflexivity|].
    simpl. split; [exceeds_tac 3|]. split; [exceeds_tac 2|].
    split; [lia|]. split; [lia|]. split; [lia|].
    split; [singleton_tac 3|]. split; [singleton_tac 2|].
    exceeds_tac 4.
  - split; [exact g1_aj_ok|]. split; [exact g1_ai_ok|]. split; [split; reflexivity|].
    simpl. split; [exceeds_tac 2|]. split; [exceeds_tac 3|].
    split; [lia|]. split; [lia|]. split; [lia|].
    split; [singleton_tac 2|]. split; [singleton_tac 3|].
    exceeds_tac 3.
Qed.

(* A conflict-free solution of the instance: a_i waits once at A (v_pre) and
   enters B at 2; a_j enters B at 1, steps back to C (v_post) at 2, dodges into
   the pocket P and then goes home.
     t    : 0 1 2 3 4 5 6
     a_i  : A A B C D D D
     a_j  : C B C P C B A   *)
Definition g1_qi : @path V1 :=
  fun t => match t with 0 => A1 | 1 => A1 | 2 => B1 | 3 => C1 | _ => D1 end.
Definition g1_qj : @path V1 :=
  fun t => match t with
           | 0 => C1 | 1 => B1 | 2 => C1 | 3 => P1 | 4 => C1 | 5 => B1 | _ => A1 end.

Lemma g1_q_conflict_free : conflict_free g1_qi g1_qj.
Proof. cf_tac. Qed.

Lemma g1_qi_path : path_for adj1 g1_ai g1_qi.
Proof.
  split; [valid_tac|]. split; [reflexivity|]. split; [exists 4; goal_tac 4|intros kd []].
Qed.

Lemma g1_qj_path : path_for adj1 g1_aj g1_qj.
Proof.
  split; [valid_tac|]. split; [reflexivity|]. split; [exists 6; goal_tac 6|intros kd []].
Qed.

(* Lemma 4 as printed is FALSE: the head-on vertex conflict above, and a
   conflict-free solution violating all four printed sets
   C_1 (by a_i's move A->B at 2), C_2 (a_j at B at 1),
   C_3 as printed (a_j's move B->C = v -> v_post at 2), C_4 (a_j at B at 1). *)
Theorem lemma4_head_on_vertex_as_printed_false :
  ~ lemma4_statement adj1 g1_ai g1_aj B1 1.
Proof.
  intro H. apply (H g1_conflict_is_head_on). simpl.
  exists g1_qi, g1_qj. split; [exact g1_qi_path|]. split; [exact g1_qj_path|].
  split; [exact g1_q_conflict_free|].
  split; [viol_tac (ec Ai A1 B1 2)|]. split; [viol_tac (vc Aj B1 1)|].
  split; [viol_tac (ec Aj B1 C1 2)|]. viol_tac (vc Aj B1 1).
Qed.

(* The same fact as a statement about the split: the printed 4-way split is not
   complete, the corrected one is (Splits.head_on_vertex_split_complete). *)
Theorem head_on_vertex_split_as_printed_incomplete :
  ~ split_complete (head_on_vertex_split_as_printed B1 1 A1 C1).
Proof.
  intro H. refine (split_complete_no_pair_violates_all _ H g1_qi g1_qj g1_q_conflict_free _).
  intros C HC. simpl in HC. destruct HC as [<-|[<-|[<-|[<-|[]]]]].
  - viol_tac (ec Ai A1 B1 2).
  - viol_tac (vc Aj B1 1).
  - viol_tac (ec Aj B1 C1 2).
  - viol_tac (vc Aj B1 1).
Qed.

(* The paper's last sentence: splitting head-on vertex conflicts WITHOUT the
   additional nodes (only N_i1 and N_j1) loses this conflict-free solution. *)
Theorem head_on_vertex_without_additional_loses_solution :
  head_on_vertex adj1 g1_ai g1_aj B1 1 /\
  path_for adj1 g1_ai g1_qi /\ path_for adj1 g1_aj g1_qj /\ conflict_free g1_qi g1_qj /\
  forall C, In C (head_on_vertex_split_without_additional B1 1 A1 C1) ->
    violates_set C g1_qi g1_qj.
Proof.
  split; [exact g1_conflict_is_head_on|]. split; [exact g1_qi_path|].
  split; [exact g1_qj_path|]. split; [exact g1_q_conflict_free|].
  intros C HC. simpl in HC. destruct HC as [<-|[<-|[]]].
  - viol_tac (ec Ai A1 B1 2).
  - viol_tac (vc Aj B1 1).
Qed.

Theorem head_on_vertex_without_additional_incomplete :
  ~ split_complete (head_on_vertex_split_without_additional B1 1 A1 C1).
Proof.
  intro H. refine (split_complete_no_pair_violates_all _ H g1_qi g1_qj g1_q_conflict_free _).
  apply head_on_vertex_without_additional_loses_solution.
Qed.

(* ====================================================================== *)
(* Graph G3: A - B - C with a triangle B - C - D.                            *)
(*                                                                          *)
(*  A - B - C                                                               *)
(*       \ /                                                                *)
(*        D                                                                 *)

Inductive V3 : Type := A3 | B3 | C3 | D3.

Definition adj3 (x y : V3) : bool :=
  match x, y with
  | A3, B3 | B3, A3 | B3, C3 | C3, B3 | B3, D3 | D3, B3 | C3, D3 | D3, C3 => true
  | _, _ => false
  end.

(* a_i: A -> C, a_j: C -> A, both cost 2; conflict <B, 1>. *)
Definition g3_ai_route : @path V3 := fun t => match t with 0 => A3 | 1 => B3 | _ => C3 end.
Definition g3_aj_route : @path V3 := fun t => match t with 0 => C3 | 1 => B3 | _ => A3 end.
Definition g3_ai : agent_in_node := mkAgent A3 C3 [] 2 g3_ai_route.
Definition g3_aj : agent_in_node := mkAgent C3 A3 [] 2 g3_aj_route.

Lemma g3_ai_ok : agent_ok adj3 g3_ai.
Proof.
  assert (Hf : feasible adj3 A3 C3 [] 2 g3_ai_route).
  { split; [valid_tac|]. split; [reflexivity|]. split; [goal_tac 2|intros kd []]. }
  split; [|exact Hf]. apply (optimal_from_exceeds adj3 _ _ _ 1 g3_ai_route Hf).
  exceeds_tac 1.
Qed.

Lemma g3_aj_ok : agent_ok adj3 g3_aj.
Proof.
  assert (Hf : feasible adj3 C3 A3 [] 2 g3_aj_route).
  { split; [valid_tac|]. split; [reflexivity|]. split; [goal_tac 2|intros kd []]. }
  split; [|exact Hf]. apply (optimal_from_exceeds adj3 _ _ _ 1 g3_aj_route Hf).
  exceeds_tac 1.
Qed.

(* <a_i, a_j, B, 1> is semi-head-on: head-on for a_i, ... *)
Theorem g3_head_on_for_ai : head_on_vertex_for adj3 g3_ai g3_aj B3 1.
Proof.
  split; [exact g3_ai_ok|]. split; [exact g3_aj_ok|]. split; [split; reflexivity|].
  simpl. split; [exceeds_tac 2|]. split; [exceeds_tac 2|].
  split; [lia|]. split; [lia|]. split; [lia|].
  split; [singleton_tac 2|]. split; [singleton_tac 2|].
  exceeds_tac 3.
Qed.

(* ... and not head-on for a_j: condition (3) fails (C D B A costs l + 1 = 3). *)
Theorem g3_not_head_on_for_aj : ~ head_on_vertex_for adj3 g3_aj g3_ai B3 1.
Proof.
  intros [_ [_ [_ [_ [_ [_ [_ [_ [_ [_ H3]]]]]]]]]]. simpl in H3.
  set (r := fun t => match t with 0 => C3 | 1 => D3 | 2 => B3 | _ => A3 end).
  assert (Hf : feasible adj3 C3 A3 [VC B3 1; EC C3 B3 2] 3 r).
  { split; [unfold r; valid_tac|]. split; [reflexivity|]. split; [unfold r; goal_tac 3|].
    intros kd [<-|[<-|[]]]; simpl; unfold r; [discriminate|intros [E _]; discriminate]. }
  pose proof (H3 3 r Hf). lia.
Qed.

(* A conflict-free solution violating both children of the semi-head-on split
   without its additional node N_i2:
     t   : 0 1 2 3 4
     a_i : A A B C C
     a_j : C B D B A   *)
Definition g3_qi : @path V3 := fun t => match t with 0 => A3 | 1 => A3 | 2 => B3 | _ => C3 end.
Definition g3_qj : @path V3 :=
  fun t => match t with 0 => C3 | 1 => B3 | 2 => D3 | 3 => B3 | _ => A3 end.

Theorem semi_head_on_vertex_without_additional_loses_solution :
  head_on_vertex_for adj3 g3_ai g3_aj B3 1 /\ ~ head_on_vertex_for adj3 g3_aj g3_ai B3 1 /\
  path_for adj3 g3_ai g3_qi /\ path_for adj3 g3_aj g3_qj /\ conflict_free g3_qi g3_qj /\
  forall C, In C (semi_head_on_vertex_split_without_additional B3 1 A3) ->
    violates_set C g3_qi g3_qj.
Proof.
  split; [exact g3_head_on_for_ai|]. split; [exact g3_not_head_on_for_aj|].
  split; [split; [valid_tac|]; split; [reflexivity|]; split; [exists 3; goal_tac 3|intros kd []]|].
  split; [split; [valid_tac|]; split; [reflexivity|]; split; [exists 4; goal_tac 4|intros kd []]|].
  split; [cf_tac|].
  intros C HC. simpl in HC. destruct HC as [<-|[<-|[]]].
  - viol_tac (ec Ai A3 B3 2).
  - viol_tac (vc Aj B3 1).
Qed.

(* ====================================================================== *)
(* Graph GT: the corridor X - A - B - C - D. Refutes Theorem 1 as printed.   *)

Inductive VT : Type := XT | AT | BT | CT | DT.

Definition VT_eq_dec : forall x y : VT, {x = y} + {x <> y}.
Proof. decide equality. Defined.

Definition adjT (x y : VT) : bool :=
  match x, y with
  | XT, AT | AT, XT | AT, BT | BT, AT | BT, CT | CT, BT | CT, DT | DT, CT => true
  | _, _ => false
  end.

(* a_i: A -> D with an EXISTING constraint <a_i, A, 1> (from an earlier split),
   route A B C D (cost 3); a_j: C -> A, route C B A (cost 2). Conflict <B, 1>. *)
Definition gT_ai_route : @path VT :=
  fun t => match t with 0 => AT | 1 => BT | 2 => CT | _ => DT end.
Definition gT_aj_route : @path VT := fun t => match t with 0 => CT | 1 => BT | _ => AT end.
Definition gT_ai : agent_in_node := mkAgent AT DT [VC AT 1] 3 gT_ai_route.
Definition gT_aj : agent_in_node := mkAgent CT AT [] 2 gT_aj_route.

Theorem gT_head_on_for_ai : head_on_vertex_for adjT gT_ai gT_aj BT 1.
Proof.
  assert (Hfi : feasible adjT AT DT [VC AT 1] 3 gT_ai_route).
  { split; [valid_tac|]. split; [reflexivity|]. split; [goal_tac 3|].
    intros kd [<-|[]]. simpl. discriminate. }
  assert (Hfj : feasible adjT CT AT [] 2 gT_aj_route).
  { split; [valid_tac|]. split; [reflexivity|]. split; [goal_tac 2|intros kd []]. }
  split; [split; [apply (optimal_from_exceeds adjT _ _ _ 2 _ Hfi); exceeds_tac 2|exact Hfi]|].
  split; [split; [apply (optimal_from_exceeds adjT _ _ _ 1 _ Hfj); exceeds_tac 1|exact Hfj]|].
  split; [split; reflexivity|].
  simpl. split; [exceeds_tac 3|]. split; [exceeds_tac 2|].
  split; [lia|]. split; [lia|]. split; [lia|].
  split; [singleton_tac 3|]. split; [singleton_tac 2|].
  exceeds_tac 4.
Qed.

(* In N_i (add <a_i, B, 1>) a_i's optimal cost is 5 = N's 3 + 2: the proof step
   "N_i.cost in {N.cost, N.cost + 1}" fails. *)
Definition gT_replanned : @path VT :=
  fun t => match t with 0 => AT | 1 => XT | 2 => AT | 3 => BT | 4 => CT | _ => DT end.

Theorem gT_child_cost_rises_by_two :
  optimal_cost adjT AT DT [VC BT 1; VC AT 1] 5 /\
  ~ cost_rises_at_most_one adjT gT_ai BT 1.
Proof.
  assert (Hf : feasible adjT AT DT [VC BT 1; VC AT 1] 5 gT_replanned).
  { split; [valid_tac|]. split; [reflexivity|]. split; [goal_tac 5|].
    intros kd [<-|[<-|[]]]; simpl; discriminate. }
  split.
  - apply (optimal_from_exceeds adjT _ _ _ 4 _ Hf). exceeds_tac 4.
  - intros [q Hq]. simpl in Hq.
    assert (Hex : cost_exceeds adjT AT DT [VC BT 1; VC AT 1] 4) by exceeds_tac 4.
    pose proof (Hex _ q Hq). lia.
Qed.

(* Theorem 1 as printed is FALSE: the conflict is head-on for a_i, N_i has a
   solution, but every optimal path of a_i in N_i is at X at 1 and at A at 2, so
   it never moves A -> B (v_pre -> v) at 2: there is no edge conflict
   <a_i, a_j, A, B, 2> at all, let alone a cardinal one. *)
Theorem theorem1_as_printed_false : ~ theorem1_vertex_statement adjT gT_ai gT_aj BT 1.
Proof.
  intro H. destruct gT_child_cost_rises_by_two as [Hopt _].
  assert (Hf : feasible adjT AT DT [VC BT 1; VC AT 1] 5 gT_replanned).
  { split; [valid_tac|]. split; [reflexivity|]. split; [goal_tac 5|].
    intros kd [<-|[<-|[]]]; simpl; discriminate. }
  destruct (H gT_head_on_for_ai (ex_intro _ 5 (ex_intro _ gT_replanned Hf)) 5 Hopt)
    as [Hconf _].
  destruct (Hconf gT_replanned Hf) as [_ [E _]]. discriminate E.
Qed.

Theorem theorem1_child_has_no_predicted_conflict : forall q qj,
  feasible adjT AT DT [VC BT 1; VC AT 1] 5 q -> ~ edge_conflict q qj AT BT 2.
Proof.
  intros q qj Hq [_ [E _]].
  assert (Hs : mdd_singleton adjT AT DT [VC BT 1; VC AT 1] 5 XT 1) by singleton_tac 5.
  rewrite (Hs q Hq) in E. discriminate.
Qed.

(* ====================================================================== *)
(* Graph GN (not bipartite): the acceleration of Section 3.3 needs bipartiteness. *)
(*  A - B - C, with a triangle A - B - D.                                   *)

Inductive VN : Type := AN | BN | CN | DN.

Definition adjN (x y : VN) : bool :=
  match x, y with
  | AN, BN | BN, AN | BN, CN | CN, BN | AN, DN | DN, AN | BN, DN | DN, BN => true
  | _, _ => false
  end.

(* a_i: A -> C without constraints; the only optimal path is A B C, so <A,0> and
   <B,1> are singletons, but A D B C (cost l + 1 = 3, no wait) avoids both
   <a_i, B, 1> and <a_i, A, B, 2>: conditions (1)-(2) do not imply (3). *)
Theorem acceleration_needs_bipartite :
  optimal_cost adjN AN CN [] 2 /\
  mdd_singleton adjN AN CN [] 2 AN 0 /\ mdd_singleton adjN AN CN [] 2 BN 1 /\
  ~ cost_exceeds adjN AN CN [VC BN 1; EC AN BN 2] 3.
Proof.
  set (p0 := fun t => match t with 0 => AN | 1 => BN | _ => CN end).
  assert (Hf : feasible adjN AN CN [] 2 p0).
  { split; [unfold p0; valid_tac|]. split; [reflexivity|].
    split; [unfold p0; goal_tac 2|intros kd []]. }
  split; [apply (optimal_from_exceeds adjN _ _ _ 1 _ Hf); exceeds_tac 1|].
  split; [singleton_tac 2|]. split; [singleton_tac 2|].
  intro H.
  set (r := fun t => match t with 0 => AN | 1 => DN | 2 => BN | _ => CN end).
  assert (Hr : feasible adjN AN CN [VC BN 1; EC AN BN 2] 3 r).
  { split; [unfold r; valid_tac|]. split; [reflexivity|]. split; [unfold r; goal_tac 3|].
    intros kd [<-|[<-|[]]]; simpl; unfold r; [discriminate|intros [E _]; discriminate]. }
  pose proof (H 3 r Hr). lia.
Qed.
