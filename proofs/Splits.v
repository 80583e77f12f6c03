(* Splits.v: the plain CBS split and the head-on splits of Section 4 (Lemmas 1-4),
   each stated as printed and proved in a stronger, hypothesis-free form; the
   corrected Lemma 4; and the fact that every child excludes the resolved conflict.
   Paper: headon-cbs.tex, Section 2.1 (CBS split) and Section 4 (Lemmas 1-4). *)

From Coq Require Import List Arith Lia.
From HOCBS Require Import Model.
Import ListNotations.

Section Splits.

Context {V : Type}.
Context (V_eq_dec : forall x y : V, {x = y} + {x <> y}).
Context (adj : V -> V -> bool).

(* Unfold "violates_set [c1; ...; cn]" into one goal per constraint. *)
Ltac viol H :=
  let c := fresh "c" in let Hin := fresh "Hin" in let Hv := fresh "Hv" in
  destruct H as [c [Hin Hv]]; simpl in Hin;
  repeat (destruct Hin as [Hin|Hin]; [subst c|]);
  try contradiction; unfold violates2 in Hv; simpl in Hv;
  rewrite ?Nat.add_1_r in Hv; simpl in Hv;
  try contradiction;
  try match type of Hv with _ /\ _ => destruct Hv as [? ?] end.

(* Close a goal False from a vertex conflict or a swap between qi and qj. *)
Ltac close_cf :=
  match goal with
  | Hcf : conflict_free ?qi ?qj, H : ?qi ?t = _ |- False =>
      solve [ apply (cf_vertex qi qj t Hcf); congruence
            | apply (cf_swap V_eq_dec qi qj t Hcf); congruence ]
  end.

(* ---------------------------------------------------------------------- *)
(* The splits                                                               *)

(* Plain CBS (Section 2.1). *)
Definition cbs_vertex_split (v : V) (t : nat) : split2 :=
  [[vc Ai v t]; [vc Aj v t]].
Definition cbs_edge_split (u v : V) (t : nat) : split2 :=
  [[ec Ai u v t]; [ec Aj v u t]].

(* Lemma 1 (Section 4.1, semi-head-on edge conflict, head-on for a_i). *)
Definition lemma1_C1 (u v : V) (t : nat) : cset := [ec Ai u v t; vc Ai u t].
Definition lemma1_C2 (u v : V) (t : nat) : cset := [ec Aj v u t].
Definition semi_head_on_edge_split (u v : V) (t : nat) : split2 :=
  [lemma1_C1 u v t; lemma1_C2 u v t].

(* Lemma 2 (Section 4.2, head-on edge conflict). *)
Definition lemma2_C1 (u v : V) (t : nat) : cset := [ec Ai u v t; ec Ai u v (t + 1)].
Definition lemma2_C2 (u v : V) (t : nat) : cset := [ec Aj v u t; ec Aj v u (t + 1)].
Definition head_on_edge_split (u v : V) (t : nat) : split2 :=
  [lemma2_C1 u v t; lemma2_C2 u v t].

(* Lemma 3 (Section 4.3, vertex conflict head-on for a_i): N_i1, N_j, N_i2. *)
Definition lemma3_C1 (v : V) (t : nat) (v_pre : V) : cset :=
  [vc Ai v t; ec Ai v_pre v (t + 1)].
Definition lemma3_C2 (v : V) (t : nat) : cset := [vc Aj v t].
Definition lemma3_C3 (v : V) (t : nat) (v_pre : V) : cset :=
  [vc Ai v t; ec Aj v v_pre (t + 1); vc Aj v (t + 1)].
Definition semi_head_on_vertex_split (v : V) (t : nat) (v_pre : V) : split2 :=
  [lemma3_C1 v t v_pre; lemma3_C2 v t; lemma3_C3 v t v_pre].

(* Lemma 4 (Section 4.3, head-on vertex conflict), the sets exactly as printed. *)
Definition lemma4_C1 (v : V) (t : nat) (v_pre : V) : cset :=
  [vc Ai v t; ec Ai v_pre v (t + 1)].
Definition lemma4_C2 (v : V) (t : nat) (v_post : V) : cset :=
  [vc Aj v t; ec Aj v_post v (t + 1)].
Definition lemma4_C3_as_printed (v : V) (t : nat) (v_post : V) : cset :=
  [vc Ai v t; ec Aj v v_post (t + 1); vc Aj v (t + 1)].
Definition lemma4_C4 (v : V) (t : nat) (v_post : V) : cset :=
  [vc Aj v t; ec Ai v v_post (t + 1); vc Ai v (t + 1)].
Definition head_on_vertex_split_as_printed (v : V) (t : nat) (v_pre v_post : V) : split2 :=
  [lemma4_C1 v t v_pre; lemma4_C2 v t v_post;
   lemma4_C3_as_printed v t v_post; lemma4_C4 v t v_post].

(* Lemma 4 corrected: C_3 with v_pre, i.e. N_i2 as in the Section 4.3 text and in
   Lemma 3 (C_4 = N_j2 is already the mirror image of N_i2). *)
Definition lemma4_C3_corrected (v : V) (t : nat) (v_pre : V) : cset :=
  [vc Ai v t; ec Aj v v_pre (t + 1); vc Aj v (t + 1)].
Definition head_on_vertex_split (v : V) (t : nat) (v_pre v_post : V) : split2 :=
  [lemma4_C1 v t v_pre; lemma4_C2 v t v_post;
   lemma4_C3_corrected v t v_pre; lemma4_C4 v t v_post].

(* The variants without the additional nodes (the paper's last sentence). *)
Definition head_on_vertex_split_without_additional (v : V) (t : nat) (v_pre v_post : V)
  : split2 := [lemma4_C1 v t v_pre; lemma4_C2 v t v_post].
Definition semi_head_on_vertex_split_without_additional (v : V) (t : nat) (v_pre : V)
  : split2 := [lemma3_C1 v t v_pre; lemma3_C2 v t].

(* ---------------------------------------------------------------------- *)
(* Plain CBS                                                                  *)

Theorem cbs_vertex_split_complete : forall v t, split_complete (cbs_vertex_split v t).
Proof.
  intros v t. apply (no_pair_violates_all_complete V_eq_dec). intros qi qj Hcf Hall.
  assert (H1 : violates_set [vc Ai v t] qi qj) by (apply Hall; simpl; auto).
  assert (H2 : violates_set [vc Aj v t] qi qj) by (apply Hall; simpl; auto).
  viol H1. viol H2. close_cf.
Qed.

Theorem cbs_edge_split_complete : forall u v t, split_complete (cbs_edge_split u v t).
Proof.
  intros u v t. apply (no_pair_violates_all_complete V_eq_dec). intros qi qj Hcf Hall.
  assert (H1 : violates_set [ec Ai u v t] qi qj) by (apply Hall; simpl; auto).
  assert (H2 : violates_set [ec Aj v u t] qi qj) by (apply Hall; simpl; auto).
  destruct t as [|t]; viol H1; viol H2; close_cf.
Qed.

(* ---------------------------------------------------------------------- *)
(* Lemma 1                                                                    *)

(* Stronger than printed: for ANY u, v, t (no conflict, no head-on needed). *)
Theorem lemma1_semi_head_on_edge_general : forall (u v : V) t qi qj,
  conflict_free qi qj ->
  violates_set (lemma1_C1 u v t) qi qj -> violates_set (lemma1_C2 u v t) qi qj -> False.
Proof.
  intros u v t qi qj Hcf H1 H2. destruct t as [|t]; viol H2; viol H1; close_cf.
Qed.

Theorem semi_head_on_edge_split_complete : forall u v t,
  split_complete (semi_head_on_edge_split u v t).
Proof.
  intros u v t. apply (no_pair_violates_all_complete V_eq_dec). intros qi qj Hcf Hall.
  apply (lemma1_semi_head_on_edge_general u v t qi qj Hcf);
    apply Hall; simpl; auto.
Qed.

(* As printed: "If two agents have an edge conflict <a_i,a_j,u,v,t>, then there are
   no pairs of conflict-free paths for the two agents that violate both sets of
   constraints C_1 = {<a_i,u,v,t>, <a_i,u,t>} and C_2 = {<a_j,v,u,t>}." *)
Definition lemma1_statement (ai aj : agent_in_node) (u v : V) (t : nat) : Prop :=
  edge_conflict (route ai) (route aj) u v t ->
  ~ exists qi qj, path_for adj ai qi /\ path_for adj aj qj /\ conflict_free qi qj /\
      violates_set [ec Ai u v t; vc Ai u t] qi qj /\ violates_set [ec Aj v u t] qi qj.

Theorem lemma1_semi_head_on_edge_as_printed : forall ai aj u v t,
  lemma1_statement ai aj u v t.
Proof.
  intros ai aj u v t _ [qi [qj [_ [_ [Hcf [H1 H2]]]]]].
  exact (lemma1_semi_head_on_edge_general u v t qi qj Hcf H1 H2).
Qed.

(* ---------------------------------------------------------------------- *)
(* Lemma 2                                                                    *)

Theorem lemma2_head_on_edge_general : forall (u v : V) t qi qj,
  conflict_free qi qj ->
  violates_set (lemma2_C1 u v t) qi qj -> violates_set (lemma2_C2 u v t) qi qj -> False.
Proof.
  intros u v t qi qj Hcf H1 H2. destruct t as [|t]; viol H1; viol H2; close_cf.
Qed.

Theorem head_on_edge_split_complete : forall u v t,
  split_complete (head_on_edge_split u v t).
Proof.
  intros u v t. apply (no_pair_violates_all_complete V_eq_dec). intros qi qj Hcf Hall.
  apply (lemma2_head_on_edge_general u v t qi qj Hcf); apply Hall; simpl; auto.
Qed.

(* As printed: "If two agents have an edge conflict <a_i,a_j,u,v,t>, then there are
   no pairs of conflict-free paths for the two agents that violate both sets of
   constraints C_1 = {<a_i,u,v,t>, <a_i,u,v,t+1>} and
   C_2 = {<a_j,v,u,t>, <a_j,v,u,t+1>}." *)
Definition lemma2_statement (ai aj : agent_in_node) (u v : V) (t : nat) : Prop :=
  edge_conflict (route ai) (route aj) u v t ->
  ~ exists qi qj, path_for adj ai qi /\ path_for adj aj qj /\ conflict_free qi qj /\
      violates_set [ec Ai u v t; ec Ai u v (t + 1)] qi qj /\
      violates_set [ec Aj v u t; ec Aj v u (t + 1)] qi qj.

Theorem lemma2_head_on_edge_as_printed : forall ai aj u v t,
  lemma2_statement ai aj u v t.
Proof.
  intros ai aj u v t _ [qi [qj [_ [_ [Hcf [H1 H2]]]]]].
  exact (lemma2_head_on_edge_general u v t qi qj Hcf H1 H2).
Qed.

(* ---------------------------------------------------------------------- *)
(* Lemma 3                                                                    *)

(* Stronger than printed: for ANY v, t and ANY vertex v_pre. *)
Theorem lemma3_semi_head_on_vertex_general : forall (v : V) t (v_pre : V) qi qj,
  conflict_free qi qj ->
  violates_set (lemma3_C1 v t v_pre) qi qj -> violates_set (lemma3_C2 v t) qi qj ->
  violates_set (lemma3_C3 v t v_pre) qi qj -> False.
Proof.
  intros v t v_pre qi qj Hcf H1 H2 H3. viol H2; viol H1; try close_cf; viol H3; close_cf.
Qed.

Theorem semi_head_on_vertex_split_complete : forall v t v_pre,
  split_complete (semi_head_on_vertex_split v t v_pre).
Proof.
  intros v t v_pre. apply (no_pair_violates_all_complete V_eq_dec). intros qi qj Hcf Hall.
  apply (lemma3_semi_head_on_vertex_general v t v_pre qi qj Hcf); apply Hall; simpl; auto.
Qed.

(* As printed: "If two agents have a vertex conflict <a_i,a_j,v,t> that is head-on
   for a_i, then there are no pairs of conflict-free paths for the two agents that
   violate all three sets of constraints C_1 = {<a_i,v,t>, <a_i,v_pre,v,t+1>},
   C_2 = {<a_j,v,t>} and C_3 = {<a_i,v,t>, <a_j,v,v_pre,t+1>, <a_j,v,t+1>}." *)
Definition lemma3_statement (ai aj : agent_in_node) (v : V) (t : nat) : Prop :=
  head_on_vertex_for adj ai aj v t ->
  let v_pre := route ai (t - 1) in
  ~ exists qi qj, path_for adj ai qi /\ path_for adj aj qj /\ conflict_free qi qj /\
      violates_set [vc Ai v t; ec Ai v_pre v (t + 1)] qi qj /\
      violates_set [vc Aj v t] qi qj /\
      violates_set [vc Ai v t; ec Aj v v_pre (t + 1); vc Aj v (t + 1)] qi qj.

Theorem lemma3_semi_head_on_vertex_as_printed : forall ai aj v t,
  lemma3_statement ai aj v t.
Proof.
  intros ai aj v t _ v_pre [qi [qj [_ [_ [Hcf [H1 [H2 H3]]]]]]].
  exact (lemma3_semi_head_on_vertex_general v t v_pre qi qj Hcf H1 H2 H3).
Qed.

(* ---------------------------------------------------------------------- *)
(* Lemma 4                                                                    *)

(* As printed: "If two agents have a head-on vertex conflict <a_i,a_j,v,t>, then
   there are no pairs of conflict-free paths for the two agents that violate all
   four sets of constraints C_1 = {<a_i,v,t>, <a_i,v_pre,v,t+1>},
   C_2 = {<a_j,v,t>, <a_j,v_post,v,t+1>},
   C_3 = {<a_i,v,t>, <a_j,v,v_post,t+1>, <a_j,v,t+1>} and
   C_4 = {<a_j,v,t>, <a_i,v,v_post,t+1>, <a_i,v,t+1>}."
   v_pre / v_post: a_i's / a_j's location at t-1 before the split.
   This is FALSE: see Counterexamples.lemma4_head_on_vertex_as_printed_false. *)
Definition lemma4_statement (ai aj : agent_in_node) (v : V) (t : nat) : Prop :=
  head_on_vertex adj ai aj v t ->
  let v_pre := route ai (t - 1) in
  let v_post := route aj (t - 1) in
  ~ exists qi qj, path_for adj ai qi /\ path_for adj aj qj /\ conflict_free qi qj /\
      violates_set [vc Ai v t; ec Ai v_pre v (t + 1)] qi qj /\
      violates_set [vc Aj v t; ec Aj v_post v (t + 1)] qi qj /\
      violates_set [vc Ai v t; ec Aj v v_post (t + 1); vc Aj v (t + 1)] qi qj /\
      violates_set [vc Aj v t; ec Ai v v_post (t + 1); vc Ai v (t + 1)] qi qj.

(* Corrected (C_3 with v_pre), and stronger: for ANY v, t, v_pre, v_post. *)
Theorem lemma4_head_on_vertex_corrected : forall (v : V) t (v_pre v_post : V) qi qj,
  conflict_free qi qj ->
  violates_set (lemma4_C1 v t v_pre) qi qj -> violates_set (lemma4_C2 v t v_post) qi qj ->
  violates_set (lemma4_C3_corrected v t v_pre) qi qj ->
  violates_set (lemma4_C4 v t v_post) qi qj -> False.
Proof.
  intros v t v_pre v_post qi qj Hcf H1 H2 H3 H4.
  viol H1; viol H2; try close_cf.
  - (* a_i at v at t, a_j moves v_post -> v at t+1 *) viol H4; close_cf.
  - (* a_i moves v_pre -> v at t+1, a_j at v at t *) viol H3; close_cf.
Qed.

Theorem head_on_vertex_split_complete : forall v t v_pre v_post,
  split_complete (head_on_vertex_split v t v_pre v_post).
Proof.
  intros v t v_pre v_post. apply (no_pair_violates_all_complete V_eq_dec). intros qi qj Hcf Hall.
  apply (lemma4_head_on_vertex_corrected v t v_pre v_post qi qj Hcf);
    apply Hall; simpl; auto.
Qed.

(* The corrected Lemma 4 in the printed form (with the head-on hypothesis). *)
Definition lemma4_corrected_statement (ai aj : agent_in_node) (v : V) (t : nat) : Prop :=
  head_on_vertex adj ai aj v t ->
  let v_pre := route ai (t - 1) in
  let v_post := route aj (t - 1) in
  ~ exists qi qj, path_for adj ai qi /\ path_for adj aj qj /\ conflict_free qi qj /\
      violates_set [vc Ai v t; ec Ai v_pre v (t + 1)] qi qj /\
      violates_set [vc Aj v t; ec Aj v_post v (t + 1)] qi qj /\
      violates_set [vc Ai v t; ec Aj v v_pre (t + 1); vc Aj v (t + 1)] qi qj /\
      violates_set [vc Aj v t; ec Ai v v_post (t + 1); vc Ai v (t + 1)] qi qj.

Theorem lemma4_head_on_vertex_corrected_as_stated : forall ai aj v t,
  lemma4_corrected_statement ai aj v t.
Proof.
  intros ai aj v t _ v_pre v_post [qi [qj [_ [_ [Hcf [H1 [H2 [H3 H4]]]]]]]].
  exact (lemma4_head_on_vertex_corrected v t v_pre v_post qi qj Hcf H1 H2 H3 H4).
Qed.

(* ---------------------------------------------------------------------- *)
(* Every child excludes the conflict being resolved                          *)

Definition excludes_vertex_conflict (C : cset) (v : V) (t : nat) : Prop :=
  forall qi qj, satisfies_set C qi qj -> ~ vertex_conflict qi qj v t.

(* The edge conflict <a_i,a_j,u,v,t>: a_i moves u -> v, a_j moves v -> u. *)
Definition excludes_edge_conflict (C : cset) (u v : V) (t : nat) : Prop :=
  forall qi qj, satisfies_set C qi qj -> ~ edge_conflict qi qj u v t.

Definition children_exclude_vertex_conflict (S : split2) (v : V) (t : nat) : Prop :=
  forall C, In C S -> excludes_vertex_conflict C v t.

Definition children_exclude_edge_conflict (S : split2) (u v : V) (t : nat) : Prop :=
  forall C, In C S -> excludes_edge_conflict C u v t.

Lemma excl_vc_i : forall C v t, In (vc Ai v t) C -> excludes_vertex_conflict C v t.
Proof. intros C v t Hin qi qj Hs [H1 H2]. exact (Hs _ Hin H1). Qed.

Lemma excl_vc_j : forall C v t, In (vc Aj v t) C -> excludes_vertex_conflict C v t.
Proof. intros C v t Hin qi qj Hs [H1 H2]. exact (Hs _ Hin H2). Qed.

Lemma excl_ec_i : forall C u v t, In (ec Ai u v t) C -> excludes_edge_conflict C u v t.
Proof.
  intros C u v t Hin qi qj Hs [Hne H]. apply (Hs _ Hin). unfold violates2. simpl.
  destruct t; [contradiction|]. tauto.
Qed.

Lemma excl_ec_j : forall C u v t, In (ec Aj v u t) C -> excludes_edge_conflict C u v t.
Proof.
  intros C u v t Hin qi qj Hs [Hne H]. apply (Hs _ Hin). unfold violates2. simpl.
  destruct t; [contradiction|]. tauto.
Qed.

Ltac excl_by lem := intros C HC; simpl in HC;
  repeat (destruct HC as [HC|HC]; [subst C; apply lem; simpl; tauto|]); contradiction.

Theorem cbs_vertex_split_excludes : forall v t,
  children_exclude_vertex_conflict (cbs_vertex_split v t) v t.
Proof.
  intros v t C HC. simpl in HC. destruct HC as [<-|[<-|[]]];
    [apply excl_vc_i|apply excl_vc_j]; simpl; auto.
Qed.

Theorem cbs_edge_split_excludes : forall u v t,
  children_exclude_edge_conflict (cbs_edge_split u v t) u v t.
Proof.
  intros u v t C HC. simpl in HC. destruct HC as [<-|[<-|[]]];
    [apply excl_ec_i|apply excl_ec_j]; simpl; auto.
Qed.

Theorem semi_head_on_edge_split_excludes : forall u v t,
  children_exclude_edge_conflict (semi_head_on_edge_split u v t) u v t.
Proof.
  intros u v t C HC. simpl in HC. destruct HC as [<-|[<-|[]]];
    [apply excl_ec_i|apply excl_ec_j]; simpl; auto.
Qed.

Theorem head_on_edge_split_excludes : forall u v t,
  children_exclude_edge_conflict (head_on_edge_split u v t) u v t.
Proof.
  intros u v t C HC. simpl in HC. destruct HC as [<-|[<-|[]]];
    [apply excl_ec_i|apply excl_ec_j]; simpl; auto.
Qed.

Theorem semi_head_on_vertex_split_excludes : forall v t v_pre,
  children_exclude_vertex_conflict (semi_head_on_vertex_split v t v_pre) v t.
Proof.
  intros v t v_pre C HC. simpl in HC. destruct HC as [<-|[<-|[<-|[]]]];
    [apply excl_vc_i|apply excl_vc_j|apply excl_vc_i]; simpl; auto.
Qed.

Theorem head_on_vertex_split_excludes : forall v t v_pre v_post,
  children_exclude_vertex_conflict (head_on_vertex_split v t v_pre v_post) v t.
Proof.
  intros v t v_pre v_post C HC. simpl in HC. destruct HC as [<-|[<-|[<-|[<-|[]]]]];
    [apply excl_vc_i|apply excl_vc_j|apply excl_vc_i|apply excl_vc_j]; simpl; auto.
Qed.

Theorem head_on_vertex_split_as_printed_excludes : forall v t v_pre v_post,
  children_exclude_vertex_conflict (head_on_vertex_split_as_printed v t v_pre v_post) v t.
Proof.
  intros v t v_pre v_post C HC. simpl in HC. destruct HC as [<-|[<-|[<-|[<-|[]]]]];
    [apply excl_vc_i|apply excl_vc_j|apply excl_vc_i|apply excl_vc_j]; simpl; auto.
Qed.

(* The predictable follow-up conflicts that the head-on children also exclude. *)

(* Lemma 1: N_i excludes the vertex conflict <a_i,a_j,u,t> (a_i waiting at u). *)
Theorem semi_head_on_edge_Ni_excludes_wait_conflict : forall u v t,
  excludes_vertex_conflict (lemma1_C1 u v t) u t.
Proof. intros u v t. apply excl_vc_i. simpl. auto. Qed.

(* Lemma 2: each child also excludes the delayed edge conflict at t+1. *)
Theorem head_on_edge_children_exclude_delayed : forall u v t,
  children_exclude_edge_conflict (head_on_edge_split u v t) u v (t + 1).
Proof.
  intros u v t C HC. simpl in HC. destruct HC as [<-|[<-|[]]];
    [apply excl_ec_i|apply excl_ec_j]; simpl; auto.
Qed.

(* Lemmas 3 and 4: N_i1 excludes the edge conflict <a_i,a_j,v_pre,v,t+1>,
   N_j1 excludes <a_j,a_i,v_post,v,t+1>, i.e. a_i moving v -> v_post ... *)
Theorem head_on_vertex_Ni1_excludes_follow_up : forall v t v_pre,
  excludes_edge_conflict (lemma4_C1 v t v_pre) v_pre v (t + 1).
Proof. intros v t v_pre. apply excl_ec_i. simpl. auto. Qed.

Theorem head_on_vertex_Nj1_excludes_follow_up : forall v t v_post,
  excludes_edge_conflict (lemma4_C2 v t v_post) v v_post (t + 1).
Proof. intros v t v_post. apply excl_ec_j. simpl. auto. Qed.

End Splits.
