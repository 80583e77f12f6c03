(* Model.v: a small model of MAPF on an arbitrary graph (paths, conflicts,
   constraints, CT-node solution sets) and the general theorem that a split whose
   children cover every conflict-free pair loses no conflict-free solution.
   Paper: headon-cbs.tex, Sections 1-2 (definitions) and 4 (completeness theorem). *)

From Coq Require Import List Arith Lia Bool.
Import ListNotations.

Section Graph.

(* The graph: vertices of any type with decidable equality; adjacency is a boolean
   function, hence decidable. Nothing else is assumed about the graph. *)
Context {V : Type}.
Context (V_eq_dec : forall x y : V, {x = y} + {x <> y}).
Context (adj : V -> V -> bool).

(* ---------------------------------------------------------------------- *)
(* Paths                                                                     *)

(* A path gives the agent's location at every timestep; after an agent reaches
   its goal it stays there, so total functions nat -> V are natural. *)
Definition path := nat -> V.

(* One timestep: wait, or move to an adjacent vertex. *)
Definition step (x y : V) : Prop := x = y \/ adj x y = true.

Definition valid_path (p : path) : Prop := forall t, step (p t) (p (S t)).

(* ---------------------------------------------------------------------- *)
(* Conflicts between two paths                                              *)

(* <a_i, a_j, v, t>: both at v at timestep t. *)
Definition vertex_conflict (p q : path) (v : V) (t : nat) : Prop :=
  p t = v /\ q t = v.

(* <a_i, a_j, u, v, t>: a_i moves u -> v and a_j moves v -> u between t-1 and t. *)
Definition edge_conflict (p q : path) (u v : V) (t : nat) : Prop :=
  u <> v /\
  match t with
  | 0 => False
  | S t' => p t' = u /\ p t = v /\ q t' = v /\ q t = u
  end.

Definition conflict_free (p q : path) : Prop :=
  (forall v t, ~ vertex_conflict p q v t) /\
  (forall u v t, ~ edge_conflict p q u v t).

Lemma cf_vertex : forall p q t, conflict_free p q -> p t = q t -> False.
Proof.
  intros p q t [Hv _] E. apply (Hv (q t) t). split; auto.
Qed.

(* A swap between t and t+1 is a conflict (an edge conflict, or a vertex
   conflict if the "move" is a wait). *)
Lemma cf_swap : forall p q t, conflict_free p q ->
  p t = q (S t) -> p (S t) = q t -> False.
Proof.
  intros p q t Hcf E1 E2.
  destruct (V_eq_dec (p t) (p (S t))) as [Heq | Hne].
  - apply (cf_vertex p q t Hcf). congruence.
  - destruct Hcf as [_ He]. apply (He (p t) (p (S t)) (S t)).
    split; [exact Hne|]. repeat split; congruence.
Qed.

Lemma conflict_free_sym : forall p q, conflict_free p q -> conflict_free q p.
Proof.
  intros p q [Hv He]. split.
  - intros v t [H1 H2]. apply (Hv v t). split; auto.
  - intros u v t [Hne H]. apply (He v u t). split; [congruence|].
    destruct t; [contradiction|]. intuition.
Qed.

(* ---------------------------------------------------------------------- *)
(* Constraints                                                               *)

(* VC v t: the agent is not at v at t.  EC u v t: the agent does not move from
   u at t-1 to v at t (with u = v this forbids waiting at u). An edge
   constraint at t = 0 constrains nothing (there is no move into timestep 0). *)
Inductive ckind : Type :=
| VC (v : V) (t : nat)
| EC (u v : V) (t : nat).

Definition violates (k : ckind) (p : path) : Prop :=
  match k with
  | VC v t => p t = v
  | EC u v t => match t with 0 => False | S t' => p t' = u /\ p t = v end
  end.

Lemma violates_dec : forall k p, {violates k p} + {~ violates k p}.
Proof.
  intros [v t | u v t] p; simpl.
  - apply V_eq_dec.
  - destruct t as [|t']; [right; auto|].
    destruct (V_eq_dec (p t') u) as [E1|E1]; destruct (V_eq_dec (p (S t')) v) as [E2|E2].
    + left. split; assumption.
    + right. intros [_ H]. exact (E2 H).
    + right. intros [H _]. exact (E1 H).
    + right. intros [H _]. exact (E1 H).
Defined.

(* Constraints on the two agents a_i and a_j of a split. *)
Inductive agent2 : Type := Ai | Aj.

Definition constraint2 : Type := (agent2 * ckind)%type.

(* <a, v, t> and <a, u, v, t> *)
Definition vc (a : agent2) (v : V) (t : nat) : constraint2 := (a, VC v t).
Definition ec (a : agent2) (u v : V) (t : nat) : constraint2 := (a, EC u v t).

Definition pick (a : agent2) (qi qj : path) : path :=
  match a with Ai => qi | Aj => qj end.

Definition violates2 (c : constraint2) (qi qj : path) : Prop :=
  violates (snd c) (pick (fst c) qi qj).

(* A child CT node of a split is a set of constraints on a_i and a_j. *)
Definition cset : Type := list constraint2.

Definition satisfies_set (C : cset) (qi qj : path) : Prop :=
  forall c, In c C -> ~ violates2 c qi qj.

Definition violates_set (C : cset) (qi qj : path) : Prop :=
  exists c, In c C /\ violates2 c qi qj.

Lemma satisfies_set_dec : forall C qi qj,
  {satisfies_set C qi qj} + {violates_set C qi qj}.
Proof.
  induction C as [|c C IH]; intros qi qj.
  - left. intros c [].
  - destruct (violates_dec (snd c) (pick (fst c) qi qj)) as [Hv|Hn].
    + right. exists c. split; [left; reflexivity|exact Hv].
    + destruct (IH qi qj) as [Hs|Hv].
      * left. intros c' [<-|Hin]; [exact Hn|apply Hs; exact Hin].
      * right. destruct Hv as [c' [Hin Hv]]. exists c'. split; [right|]; assumption.
Qed.

Lemma satisfies_not_violates : forall C qi qj,
  satisfies_set C qi qj -> ~ violates_set C qi qj.
Proof.
  intros C qi qj Hs [c [Hin Hv]]. exact (Hs c Hin Hv).
Qed.

(* A split is the list of the children's new constraint sets. *)
Definition split2 : Type := list cset.

(* The form in which the paper states Lemmas 1-4: no conflict-free pair of paths
   violates all the children's sets. *)
Definition no_pair_violates_all (S : split2) : Prop :=
  forall qi qj, conflict_free qi qj -> ~ (forall C, In C S -> violates_set C qi qj).

(* The form the completeness argument needs: every conflict-free pair survives in
   (satisfies the set of) some child. *)
Definition split_complete (S : split2) : Prop :=
  forall qi qj, conflict_free qi qj -> exists C, In C S /\ satisfies_set C qi qj.

(* The two forms are equivalent (constraint satisfaction is decidable). *)
Theorem no_pair_violates_all_complete : forall S,
  no_pair_violates_all S -> split_complete S.
Proof.
  intros S H qi qj Hcf.
  assert (Hgen : forall S', (forall C, In C S' -> In C S) ->
            (exists C, In C S' /\ satisfies_set C qi qj) \/
            (forall C, In C S' -> violates_set C qi qj)).
  { induction S' as [|C S' IH]; intros Hsub.
    - right. intros C [].
    - destruct (satisfies_set_dec C qi qj) as [Hs|Hv].
      + left. exists C. split; [left; reflexivity|exact Hs].
      + destruct IH as [[C' [Hin Hs]]|Hall].
        * intros C' Hin. apply Hsub. right. exact Hin.
        * left. exists C'. split; [right|]; assumption.
        * right. intros C' [<-|Hin]; [exact Hv|apply Hall; exact Hin]. }
  destruct (Hgen S (fun C H => H)) as [Hex|Hall].
  - exact Hex.
  - exfalso. exact (H qi qj Hcf Hall).
Qed.

Theorem split_complete_no_pair_violates_all : forall S,
  split_complete S -> no_pair_violates_all S.
Proof.
  intros S H qi qj Hcf Hall.
  destruct (H qi qj Hcf) as [C [Hin Hs]].
  exact (satisfies_not_violates C qi qj Hs (Hall C Hin)).
Qed.

(* ---------------------------------------------------------------------- *)
(* k-agent plans and CT nodes                                                *)

(* Agents are numbered 0 .. k-1; a plan gives every agent a path. *)
Definition plan : Type := nat -> path.

Record constraint : Type := mkConstraint { c_agent : nat; c_kind : ckind }.

(* A CT node is its set of constraints. *)
Definition node : Type := list constraint.

Definition plan_satisfies (P : plan) (N : node) : Prop :=
  forall c, In c N -> ~ violates (c_kind c) (P (c_agent c)).

Definition plan_conflict_free (k : nat) (P : plan) : Prop :=
  forall a b, a < k -> b < k -> a <> b -> conflict_free (P a) (P b).

(* The split's sets name a_i / a_j; in the k-agent node they name agents i / j. *)
Definition lift (i j : nat) (C : cset) : node :=
  map (fun c => mkConstraint (match fst c with Ai => i | Aj => j end) (snd c)) C.

Definition child (N : node) (i j : nat) (C : cset) : node := lift i j C ++ N.

Lemma plan_satisfies_lift : forall P i j C,
  plan_satisfies P (lift i j C) <-> satisfies_set C (P i) (P j).
Proof.
  intros P i j C. unfold plan_satisfies, satisfies_set, lift, violates2. split.
  - intros H c Hin. specialize (H _ (in_map _ _ _ Hin)). simpl in H.
    destruct c as [[|] k]; exact H.
  - intros H c Hin. apply in_map_iff in Hin. destruct Hin as [c' [<- Hin]].
    specialize (H c' Hin). simpl. destruct c' as [[|] k]; exact H.
Qed.

Lemma plan_satisfies_app : forall P N1 N2,
  plan_satisfies P (N1 ++ N2) <-> plan_satisfies P N1 /\ plan_satisfies P N2.
Proof.
  intros P N1 N2. unfold plan_satisfies. split.
  - intros H. split; intros c Hin; apply H; apply in_or_app; auto.
  - intros [H1 H2] c Hin. apply in_app_or in Hin. destruct Hin; auto.
Qed.

Section Solutions.

(* Which plans count as solutions apart from conflicts and constraints (valid
   paths from the starts to the goals, a horizon, ...): any predicate at all. *)
Variable admissible : plan -> Prop.
Variable k : nat.

(* The conflict-free solutions of a CT node. *)
Definition solutions (N : node) (P : plan) : Prop :=
  admissible P /\ plan_conflict_free k P /\ plan_satisfies P N.

(* The solutions of the children of N under split S on agents i and j. *)
Definition children_solutions (N : node) (i j : nat) (S : split2) (P : plan) : Prop :=
  exists C, In C S /\ solutions (child N i j C) P.

Theorem child_solutions_subset : forall N i j C P,
  solutions (child N i j C) P -> solutions N P.
Proof.
  intros N i j C P [Ha [Hcf Hs]]. unfold child in Hs.
  apply plan_satisfies_app in Hs. split; [|split]; tauto.
Qed.

(* The general theorem: a complete split loses no conflict-free solution. *)
Theorem split_loses_no_solution : forall N i j S,
  split_complete S -> i < k -> j < k -> i <> j ->
  forall P, solutions N P -> children_solutions N i j S P.
Proof.
  intros N i j S Hcomp Hi Hj Hij P [Ha [Hcf Hs]].
  destruct (Hcomp (P i) (P j) (Hcf i j Hi Hj Hij)) as [C [Hin HsC]].
  exists C. split; [exact Hin|]. split; [exact Ha|]. split; [exact Hcf|].
  unfold child. apply plan_satisfies_app. split; [|exact Hs].
  apply plan_satisfies_lift. exact HsC.
Qed.

Theorem split_solutions_equal : forall N i j S,
  split_complete S -> i < k -> j < k -> i <> j ->
  forall P, solutions N P <-> children_solutions N i j S P.
Proof.
  intros N i j S Hcomp Hi Hj Hij P. split.
  - apply split_loses_no_solution; assumption.
  - intros [C [_ Hs]]. exact (child_solutions_subset N i j C P Hs).
Qed.

(* "m is the minimum of f over the set X". *)
Definition is_min (f : plan -> nat) (X : plan -> Prop) (m : nat) : Prop :=
  (exists P, X P /\ f P = m) /\ (forall P, X P -> m <= f P).

Lemma is_min_ext : forall f (X Y : plan -> Prop) m,
  (forall P, X P <-> Y P) -> is_min f X m -> is_min f Y m.
Proof.
  intros f X Y m Hxy [[P [HP Hf]] Hlow]. split.
  - exists P. split; [apply Hxy; exact HP|exact Hf].
  - intros P' HP'. apply Hlow. apply Hxy. exact HP'.
Qed.

(* For ANY cost function on plans: the optimum over the parent's solutions is the
   optimum over the union of the children's solutions. *)
Theorem split_keeps_optimum : forall N i j S (f : plan -> nat) m,
  split_complete S -> i < k -> j < k -> i <> j ->
  (is_min f (solutions N) m <-> is_min f (children_solutions N i j S) m).
Proof.
  intros N i j S f m Hcomp Hi Hj Hij.
  pose proof (split_solutions_equal N i j S Hcomp Hi Hj Hij) as Heq.
  split; apply is_min_ext; intro P; specialize (Heq P); tauto.
Qed.

(* A best-first search keeps a list of open CT nodes. Expanding one of them with a
   complete split keeps the union of the open nodes' solution sets unchanged, so
   the optimum over the open list stays the optimum of the root. *)
Definition open_solutions (OPEN : list node) (P : plan) : Prop :=
  exists N, In N OPEN /\ solutions N P.

Inductive expand : list node -> list node -> Prop :=
| expand_split : forall L1 L2 N i j S,
    split_complete S -> i < k -> j < k -> i <> j ->
    expand (L1 ++ N :: L2) (L1 ++ map (child N i j) S ++ L2).

Inductive expands : list node -> list node -> Prop :=
| expands_refl : forall O, expands O O
| expands_step : forall O1 O2 O3, expand O1 O2 -> expands O2 O3 -> expands O1 O3.

Lemma expand_same_solutions : forall O1 O2, expand O1 O2 ->
  forall P, open_solutions O1 P <-> open_solutions O2 P.
Proof.
  intros O1 O2 [L1 L2 N i j S Hcomp Hi Hj Hij] P. unfold open_solutions. split.
  - intros [N' [Hin Hs]]. apply in_app_or in Hin. destruct Hin as [Hin|[Heq|Hin]].
    + exists N'. split; [apply in_or_app; left; exact Hin|exact Hs].
    + subst N'.
      destruct (split_loses_no_solution N i j S Hcomp Hi Hj Hij P Hs) as [C [HC HsC]].
      exists (child N i j C). split; [|exact HsC].
      apply in_or_app. right. apply in_or_app. left. apply in_map. exact HC.
    + exists N'. split; [|exact Hs].
      apply in_or_app. right. apply in_or_app. right. exact Hin.
  - intros [N' [Hin Hs]]. apply in_app_or in Hin. destruct Hin as [Hin|Hin].
    + exists N'. split; [apply in_or_app; left; exact Hin|exact Hs].
    + apply in_app_or in Hin. destruct Hin as [Hin|Hin].
      * apply in_map_iff in Hin. destruct Hin as [C [<- _]].
        exists N. split; [apply in_or_app; right; left; reflexivity|].
        exact (child_solutions_subset N i j C P Hs).
      * exists N'. split; [apply in_or_app; right; right; exact Hin|exact Hs].
Qed.

Theorem search_keeps_optimum : forall (root : node) OPEN (f : plan -> nat) m,
  expands [root] OPEN ->
  (is_min f (solutions root) m <-> is_min f (open_solutions OPEN) m).
Proof.
  intros root OPEN f m Hexp.
  assert (Hgen : forall O1 O2, expands O1 O2 ->
            forall P, open_solutions O1 P <-> open_solutions O2 P).
  { intros O1 O2 H. induction H as [O|O1 O2 O3 H12 H23 IH]; intro P.
    - tauto.
    - rewrite (expand_same_solutions O1 O2 H12 P). apply IH. }
  assert (Hroot : forall P, solutions root P <-> open_solutions OPEN P).
  { intro P. rewrite <- (Hgen _ _ Hexp P). unfold open_solutions. split.
    - intros Hs. exists root. split; [left; reflexivity|exact Hs].
    - intros [N [[<-|[]] Hs]]. exact Hs. }
  split; apply is_min_ext; intro P; specialize (Hroot P); tauto.
Qed.

End Solutions.

(* ---------------------------------------------------------------------- *)
(* One agent in a CT node: its start, goal, constraints, cost and path; MDDs.  *)

(* The agent is at g from timestep c on (its path costs at most c). *)
Definition at_goal_from (p : path) (g : V) (c : nat) : Prop :=
  forall t, c <= t -> p t = g.

Definition sat_all (ks : list ckind) (p : path) : Prop :=
  forall kd, In kd ks -> ~ violates kd p.

(* p is a path from s to g of cost at most c that satisfies the agent's constraints. *)
Definition feasible (s g : V) (ks : list ckind) (c : nat) (p : path) : Prop :=
  valid_path p /\ p 0 = s /\ at_goal_from p g c /\ sat_all ks p.

(* l is the cost of an optimal path under the constraints ks. *)
Definition optimal_cost (s g : V) (ks : list ckind) (l : nat) : Prop :=
  (exists p, feasible s g ks l p) /\ (forall c p, feasible s g ks c p -> l <= c).

(* Every path under ks costs more than b. *)
Definition cost_exceeds (s g : V) (ks : list ckind) (b : nat) : Prop :=
  forall c p, feasible s g ks c p -> b < c.

(* <x, t> is a singleton of the agent's MDD of cost l: every path of cost l under
   ks is at x at t. (Used with l the optimal cost, as in the paper.) *)
Definition mdd_singleton (s g : V) (ks : list ckind) (l : nat) (x : V) (t : nat) : Prop :=
  forall p, feasible s g ks l p -> p t = x.

Lemma feasible_mono : forall s g ks c c' p,
  feasible s g ks c p -> c <= c' -> feasible s g ks c' p.
Proof.
  intros s g ks c c' p [Hv [H0 [Hg Hs]]] Hc. split; [exact Hv|]. split; [exact H0|].
  split; [|exact Hs]. intros t Ht. apply Hg. lia.
Qed.

Lemma feasible_sub : forall s g ks ks' c p,
  feasible s g ks c p -> (forall kd, In kd ks' -> In kd ks) -> feasible s g ks' c p.
Proof.
  intros s g ks ks' c p [Hv [H0 [Hg Hs]]] Hsub. repeat split; auto.
  intros kd Hin. apply Hs. apply Hsub. exact Hin.
Qed.

(* An optimal cost from a path and a strict lower bound. *)
Lemma optimal_from_exceeds : forall s g ks l p,
  feasible s g ks (S l) p -> cost_exceeds s g ks l -> optimal_cost s g ks (S l).
Proof.
  intros s g ks l p Hf Hex. split; [exists p; exact Hf|].
  intros c q Hq. apply (Hex c q Hq).
Qed.

Record agent_in_node : Type := mkAgent {
  start : V; goal : V; cons : list ckind; cost : nat; route : path }.

(* The node's path of the agent is an optimal path under its constraints. *)
Definition agent_ok (a : agent_in_node) : Prop :=
  optimal_cost (start a) (goal a) (cons a) (cost a) /\
  feasible (start a) (goal a) (cons a) (cost a) (route a).

(* "The paths for the agent" that the lemmas quantify over: valid paths from its
   start that reach its goal and satisfy the node's constraints on it. *)
Definition path_for (a : agent_in_node) (q : path) : Prop :=
  valid_path q /\ q 0 = start a /\ (exists c, at_goal_from q (goal a) c) /\ sat_all (cons a) q.

(* Section 3.1: the vertex conflict <a_i, a_j, v, t> is head-on for a_i.
   v_pre is a_i's location at t-1 in the node's solution. *)
Definition head_on_vertex_for (ai aj : agent_in_node) (v : V) (t : nat) : Prop :=
  let v_pre := route ai (t - 1) in
  agent_ok ai /\ agent_ok aj /\ vertex_conflict (route ai) (route aj) v t /\
  (* (1) the conflict is cardinal: both children cost more *)
  cost_exceeds (start ai) (goal ai) (VC v t :: cons ai) (cost ai) /\
  cost_exceeds (start aj) (goal aj) (VC v t :: cons aj) (cost aj) /\
  (* (2) before both agents reach their goals; singletons <v_pre,t-1> / <v_pre,t+1> *)
  1 <= t /\ t < cost ai /\ t < cost aj /\
  mdd_singleton (start ai) (goal ai) (cons ai) (cost ai) v_pre (t - 1) /\
  mdd_singleton (start aj) (goal aj) (cons aj) (cost aj) v_pre (t + 1) /\
  (* (3) with {<a_i,v,t>, <a_i,v_pre,v,t+1>} a_i's path is longer than l + 1 *)
  cost_exceeds (start ai) (goal ai) (VC v t :: EC v_pre v (t + 1) :: cons ai) (cost ai + 1).

(* Section 3.2: a head-on vertex conflict is head-on for both agents. *)
Definition head_on_vertex (ai aj : agent_in_node) (v : V) (t : nat) : Prop :=
  head_on_vertex_for ai aj v t /\ head_on_vertex_for aj ai v t.

(* Section 3.1 for an edge conflict <a_i, a_j, u, v, t> (a_i moves u -> v). *)
Definition head_on_edge_for (ai aj : agent_in_node) (u v : V) (t : nat) : Prop :=
  agent_ok ai /\ agent_ok aj /\ edge_conflict (route ai) (route aj) u v t /\
  cost_exceeds (start ai) (goal ai) (EC u v t :: cons ai) (cost ai) /\
  cost_exceeds (start aj) (goal aj) (EC v u t :: cons aj) (cost aj) /\
  t < cost ai /\ t < cost aj /\
  cost_exceeds (start ai) (goal ai) (EC u v t :: VC u t :: cons ai) (cost ai + 1).

End Graph.

Arguments VC {V} v t.
Arguments EC {V} u v t.
