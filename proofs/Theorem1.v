(* Theorem1.v: Theorem 1 (the predictable cardinal conflict in the child) as
   printed, its corrected form (proved), and the Section 3.3 acceleration on
   bipartite graphs (proved). The refutations by concrete counterexamples are in
   Counterexamples.v. Paper: headon-cbs.tex, Sections 3.1 and 3.3. *)

From Coq Require Import List Arith Lia Bool.
From HOCBS Require Import Model.
Import ListNotations.

Section Theorem1.

Context {V : Type}.
Context (V_eq_dec : forall x y : V, {x = y} + {x <> y}).
Context (adj : V -> V -> bool).

(* ---------------------------------------------------------------------- *)
(* Statement as printed (vertex case)                                        *)

(* "Suppose that a CT node N chooses to resolve a vertex conflict <a_i,a_j,v,t>
   that is head-on for a_i, and the child CT node of N, N_c (with an additional
   constraint <a_i,v,t>) has a solution, then N_i has a cardinal edge conflict
   <a_i,a_j,v_pre,v,t+1>."
   Formalised: whatever optimal path the low level returns for a_i in N_i, it has
   the edge conflict with a_j's path, and the conflict is cardinal: a_i's new MDD
   has the singletons <v_pre,t> and <v,t+1>, a_j's MDD the singletons <v,t> and
   <v_pre,t+1>. *)
Definition theorem1_vertex_statement (ai aj : agent_in_node) (v : V) (t : nat) : Prop :=
  head_on_vertex_for adj ai aj v t ->
  let v_pre := route ai (t - 1) in
  let ks' := VC v t :: cons ai in
  (exists c q, feasible adj (start ai) (goal ai) ks' c q) ->
  forall l', optimal_cost adj (start ai) (goal ai) ks' l' ->
  (forall q, feasible adj (start ai) (goal ai) ks' l' q ->
     edge_conflict q (route aj) v_pre v (t + 1)) /\
  mdd_singleton adj (start ai) (goal ai) ks' l' v_pre t /\
  mdd_singleton adj (start ai) (goal ai) ks' l' v (t + 1) /\
  mdd_singleton adj (start aj) (goal aj) (cons aj) (cost aj) v t /\
  mdd_singleton adj (start aj) (goal aj) (cons aj) (cost aj) v_pre (t + 1).

(* The proof step the paper takes from [Li et al. 2019]: "N_i.cost is N.cost or
   N.cost + 1", i.e. a_i's cost rises by at most one. *)
Definition cost_rises_at_most_one (ai : agent_in_node) (v : V) (t : nat) : Prop :=
  exists q, feasible adj (start ai) (goal ai) (VC v t :: cons ai) (cost ai + 1) q.

(* A cardinal conflict makes <v,t> a singleton of the agent's MDD. *)
Lemma cardinal_singleton : forall s g ks l v t,
  cost_exceeds adj s g (VC v t :: ks) l -> mdd_singleton adj s g ks l v t.
Proof.
  intros s g ks l v t Hex p Hp. destruct (V_eq_dec (p t) v) as [E|E]; [exact E|].
  exfalso. destruct Hp as [Hv [H0 [Hg Hs]]].
  assert (Hf : feasible adj s g (VC v t :: ks) l p).
  { repeat split; auto. intros kd [<-|Hin]; [exact E|apply Hs; exact Hin]. }
  pose proof (Hex l p Hf). lia.
Qed.

(* ---------------------------------------------------------------------- *)
(* Corrected Theorem 1: true whenever the cost rises by at most one.          *)

Theorem theorem1_vertex_corrected : forall ai aj v t,
  cost_rises_at_most_one ai v t -> theorem1_vertex_statement ai aj v t.
Proof.
  intros ai aj v t [q0 Hq0] Hho v_pre ks' _ l' [[q1 Hq1] Hopt].
  destruct Hho as [Hoki [Hokj [[Hci Hcj] [Hcardi [Hcardj [Ht1 [Hti [Htj [Hsi [Hsj H3]]]]]]]]]].
  fold v_pre in Hsi, Hsj, H3.
  (* the new optimal cost is exactly cost ai + 1 *)
  assert (Hl' : l' = cost ai + 1).
  { pose proof (Hopt _ _ Hq0) as Hle.
    assert (Hgt : cost ai < l').
    { apply (Hcardi l' q1). exact Hq1. }
    lia. }
  subst l'.
  assert (Hsing : forall q, feasible adj (start ai) (goal ai) ks' (cost ai + 1) q ->
            q t = v_pre /\ q (S t) = v).
  { intros q Hq.
    destruct (V_eq_dec (q t) v_pre) as [E1|E1];
      [destruct (V_eq_dec (q (S t)) v) as [E2|E2]; [split; assumption|]|];
      exfalso; destruct Hq as [Hv [H0 [Hg Hs]]];
      assert (Hf : feasible adj (start ai) (goal ai)
                     (VC v t :: EC v_pre v (t + 1) :: cons ai) (cost ai + 1) q)
        by (repeat split; auto; intros kd [<-|[<-|Hin]];
            [apply Hs; left; reflexivity
            |rewrite Nat.add_1_r; simpl; tauto
            |apply Hs; right; exact Hin]);
      pose proof (H3 _ _ Hf); lia. }
  assert (Hsj' : route aj (S t) = v_pre).
  { rewrite <- Nat.add_1_r. apply Hsj. exact (proj2 Hokj). }
  split; [|split; [|split; [|split]]].
  - intros q Hq. destruct (Hsing q Hq) as [E1 E2].
    assert (Hne : v_pre <> v).
    { intro E. destruct Hq as [_ [_ [_ Hs]]]. apply (Hs (VC v t)); [left; reflexivity|].
      simpl. congruence. }
    split; [exact Hne|]. rewrite Nat.add_1_r. simpl. repeat split; auto.
  - intros q Hq. exact (proj1 (Hsing q Hq)).
  - intros q Hq. rewrite Nat.add_1_r. exact (proj2 (Hsing q Hq)).
  - apply cardinal_singleton. exact Hcardj.
  - exact Hsj.
Qed.

(* ---------------------------------------------------------------------- *)
(* With no constraints on a_i, the cost does rise by at most one (wait one    *)
(* step at v_pre), so Theorem 1 holds for agents without constraints.        *)

Definition drop_wait (p : @path V) (k : nat) : @path V :=
  fun j => if j <=? k then p j else p (S j).

Definition insert_wait (p : @path V) (t : nat) : @path V :=
  fun j => if j <? t then p j else p (j - 1).

Lemma drop_wait_valid : forall p k, valid_path adj p -> p k = p (S k) ->
  valid_path adj (drop_wait p k).
Proof.
  intros p k Hv Hk j. unfold drop_wait.
  destruct (Nat.leb_spec j k); destruct (Nat.leb_spec (S j) k).
  - apply Hv.
  - assert (j = k) by lia. subst j. rewrite Hk. apply Hv.
  - lia.
  - apply Hv.
Qed.

Lemma insert_wait_valid : forall p t, valid_path adj p -> 1 <= t ->
  valid_path adj (insert_wait p t).
Proof.
  intros p t Hv Ht j. unfold insert_wait.
  destruct (Nat.ltb_spec j t); destruct (Nat.ltb_spec (S j) t).
  - apply Hv.
  - assert (j = t - 1) by lia. subst j. replace (S (t - 1) - 1) with (t - 1) by lia.
    left. reflexivity.
  - lia.
  - replace (S j - 1) with (S (j - 1)) by lia. apply Hv.
Qed.

Theorem no_constraints_cost_rises_at_most_one : forall ai aj v t,
  cons ai = [] -> head_on_vertex_for adj ai aj v t -> cost_rises_at_most_one ai v t.
Proof.
  intros ai aj v t Hnil Hho.
  destruct Hho as [[[_ Hopt] Hfi] [_ [[Hci _] [_ [_ [Ht1 [Hti _]]]]]]].
  set (p := route ai) in *.
  destruct Hfi as [Hv [H0 [Hg Hs]]].
  (* v_pre <> v: otherwise p waits at v between t-1 and t, and dropping that wait
     gives a cheaper path *)
  assert (Hne : p (t - 1) <> v).
  { intro E. rewrite Hnil in Hopt.
    assert (Hw : p (t - 1) = p (S (t - 1))) by (replace (S (t - 1)) with t by lia; congruence).
    assert (Hf : feasible adj (start ai) (goal ai) [] (cost ai - 1) (drop_wait p (t - 1))).
    { split; [apply drop_wait_valid; assumption|]. split.
      - unfold drop_wait. simpl. exact H0.
      - split; [|intros kd []]. intros j Hj. unfold drop_wait.
        destruct (Nat.leb_spec j (t - 1)); [lia|]. apply Hg. lia. }
    pose proof (Hopt _ _ Hf). lia. }
  exists (insert_wait p t). split; [apply insert_wait_valid; assumption|]. split.
  - unfold insert_wait. destruct (Nat.ltb_spec 0 t); [exact H0|lia].
  - split.
    + intros j Hj. unfold insert_wait. destruct (Nat.ltb_spec j t); [lia|]. apply Hg. lia.
    + rewrite Hnil. intros kd [<-|[]]. simpl. unfold insert_wait.
      destruct (Nat.ltb_spec t t); [lia|]. exact Hne.
Qed.

Theorem theorem1_vertex_no_constraints : forall ai aj v t,
  cons ai = [] -> theorem1_vertex_statement ai aj v t.
Proof.
  intros ai aj v t Hnil Hho. apply theorem1_vertex_corrected; [|exact Hho].
  exact (no_constraints_cost_rises_at_most_one ai aj v t Hnil Hho).
Qed.

(* ---------------------------------------------------------------------- *)
(* Section 3.3 acceleration, core claim, on bipartite graphs                  *)

Definition bipartite (col : V -> bool) : Prop :=
  forall x y, adj x y = true -> col x <> col y.

(* Number of move (non-wait) actions among the first n steps. *)
Fixpoint moves (p : @path V) (n : nat) : nat :=
  match n with
  | 0 => 0
  | S m => moves p m + (if V_eq_dec (p m) (p (S m)) then 0 else 1)
  end.

Lemma moves_le : forall p n, moves p n <= n.
Proof.
  intros p n. induction n as [|n IH]; simpl; [lia|].
  destruct (V_eq_dec (p n) (p (S n))); lia.
Qed.

Lemma moves_parity : forall col p, bipartite col -> valid_path adj p ->
  forall n, col (p n) = xorb (col (p 0)) (Nat.odd (moves p n)).
Proof.
  intros col p Hbip Hv n. induction n as [|n IH].
  - simpl. destruct (col (p 0)); reflexivity.
  - simpl. destruct (V_eq_dec (p n) (p (S n))) as [E|E].
    + rewrite Nat.add_0_r. rewrite <- E. exact IH.
    + destruct (Hv n) as [E'|Hadj]; [contradiction|].
      pose proof (Hbip _ _ Hadj) as Hc.
      rewrite Nat.add_1_r, Nat.odd_succ, <- Nat.negb_odd.
      destruct (col (p n)), (col (p (S n))), (col (p 0)), (Nat.odd (moves p n));
        simpl in *; congruence.
Qed.

(* Removing the waits from the first n steps gives a walk that reaches p n after
   moves p n steps (and then stays). *)
Lemma compress : forall p n, valid_path adj p ->
  exists q, valid_path adj q /\ q 0 = p 0 /\ at_goal_from q (p n) (moves p n).
Proof.
  intros p n Hv. induction n as [|n [q [Hq [Hq0 Hqg]]]].
  - exists (fun _ => p 0). split; [intros j; left; reflexivity|].
    split; [reflexivity|]. intros j _. reflexivity.
  - simpl. destruct (V_eq_dec (p n) (p (S n))) as [E|E].
    + exists q. rewrite Nat.add_0_r, <- E. auto.
    + set (M := moves p n) in *.
      exists (fun j => if j <=? M then q j else p (S n)). split; [|split].
      * intros j. destruct (Nat.leb_spec j M); destruct (Nat.leb_spec (S j) M).
        -- apply Hq.
        -- assert (j = M) by lia. subst j. rewrite (Hqg M (le_n M)). apply Hv.
        -- lia.
        -- left. reflexivity.
      * destruct (Nat.leb_spec 0 M); [exact Hq0|lia].
      * intros j Hj. destruct (Nat.leb_spec j M); [lia|reflexivity].
Qed.

Lemma moves_lower : forall s g l p n, optimal_cost adj s g [] l ->
  valid_path adj p -> p 0 = s -> p n = g -> l <= moves p n.
Proof.
  intros s g l p n [_ Hopt] Hv H0 Hn.
  destruct (compress p n Hv) as [q [Hq [Hq0 Hqg]]].
  apply (Hopt _ q). split; [exact Hq|]. split; [congruence|]. split.
  - rewrite <- Hn. exact Hqg.
  - intros kd [].
Qed.

Lemma wait_exists : forall p n, moves p n < n -> exists k, k < n /\ p k = p (S k).
Proof.
  intros p n. induction n as [|n IH]; simpl; intros H; [lia|].
  destruct (V_eq_dec (p n) (p (S n))) as [E|E].
  - exists n. split; [lia|exact E].
  - destruct IH as [k [Hk E']]; [lia|]. exists k. split; [lia|exact E'].
Qed.

(* On a bipartite graph, a path of cost at most l + 1 (l = the optimal cost, no
   constraints) that avoids <v,t>, where every optimal path passes v_pre at t-1
   and v at t, passes v_pre at t and v at t+1. *)
Theorem acceleration_vertex_bipartite : forall col s g l v_pre v t,
  bipartite col -> optimal_cost adj s g [] l ->
  mdd_singleton adj s g [] l v_pre (t - 1) -> mdd_singleton adj s g [] l v t ->
  forall p, feasible adj s g [VC v t] (l + 1) p -> p t = v_pre /\ p (t + 1) = v.
Proof.
  intros col s g l v_pre v t Hbip Hopt Hspre Hsv p [Hv [H0 [Hg Hs]]].
  assert (Hpt : p t <> v) by (apply (Hs (VC v t)); left; reflexivity).
  (* the number of moves in the first l+1 steps is l: it is at least l, at most
     l+1, and has the parity of l *)
  assert (Hlow : l <= moves p (l + 1)) by (apply (moves_lower s g l p); auto).
  destruct Hopt as [[p0 [Hv0 [H00 [Hg0 _]]]] Hopt'].
  assert (Hm0 : moves p0 l = l).
  { pose proof (moves_le p0 l).
    assert (l <= moves p0 l).
    { apply (moves_lower s g l p0); auto. split; [exists p0; repeat split; auto|exact Hopt'].
      intros kd []. }
    lia. }
  pose proof (moves_parity col p Hbip Hv (l + 1)) as Par.
  pose proof (moves_parity col p0 Hbip Hv0 l) as Par0.
  rewrite Hg in Par by lia. rewrite Hg0 in Par0 by lia.
  rewrite H0 in Par. rewrite H00, Hm0 in Par0.
  assert (Hm : moves p (l + 1) < l + 1).
  { pose proof (moves_le p (l + 1)).
    destruct (Nat.eq_dec (moves p (l + 1)) (l + 1)) as [E|E]; [|lia].
    rewrite E, Nat.add_1_r, Nat.odd_succ, <- Nat.negb_odd in Par.
    exfalso. destruct (col g), (col s), (Nat.odd l); simpl in *; congruence. }
  destruct (wait_exists p (l + 1) Hm) as [k [Hk Ek]].
  (* dropping that wait gives an optimal path *)
  assert (Hq : feasible adj s g [] l (drop_wait p k)).
  { split; [apply drop_wait_valid; assumption|]. split.
    - unfold drop_wait. simpl. exact H0.
    - split; [|intros kd []]. intros j Hj. unfold drop_wait.
      destruct (Nat.leb_spec j k).
      + assert (j = k) by lia. subst j. rewrite Ek. apply Hg. lia.
      + apply Hg. lia. }
  pose proof (Hspre _ Hq) as Q1. pose proof (Hsv _ Hq) as Q2.
  unfold drop_wait in Q1, Q2.
  destruct (Nat.leb_spec t k) as [Htk|Htk]; [contradiction|].
  rewrite Nat.add_1_r. split; [|exact Q2].
  destruct (Nat.leb_spec (t - 1) k).
  - assert (k = t - 1) by lia. subst k. replace (S (t - 1)) with t in Ek by lia. congruence.
  - replace (S (t - 1)) with t in Q1 by lia. exact Q1.
Qed.

(* Hence condition (3) holds: with {<a_i,v,t>, <a_i,v_pre,v,t+1>} no path of
   cost at most l + 1 remains. *)
Theorem acceleration_condition3_bipartite : forall col s g l v_pre v t,
  bipartite col -> optimal_cost adj s g [] l ->
  mdd_singleton adj s g [] l v_pre (t - 1) -> mdd_singleton adj s g [] l v t ->
  cost_exceeds adj s g [VC v t; EC v_pre v (t + 1)] (l + 1).
Proof.
  intros col s g l v_pre v t Hbip Hopt Hspre Hsv c p Hp.
  destruct (Nat.lt_ge_cases (l + 1) c) as [H|H]; [exact H|exfalso].
  assert (Hf : feasible adj s g [VC v t] (l + 1) p).
  { apply (feasible_sub adj s g [VC v t; EC v_pre v (t + 1)]);
      [apply (feasible_mono adj s g _ c); assumption|].
    intros kd [<-|[]]. left. reflexivity. }
  destruct (acceleration_vertex_bipartite col s g l v_pre v t Hbip Hopt Hspre Hsv p Hf)
    as [E1 E2].
  destruct Hp as [_ [_ [_ Hs]]]. apply (Hs (EC v_pre v (t + 1))); [right; left; reflexivity|].
  rewrite Nat.add_1_r in *. simpl. split; assumption.
Qed.

(* The paper's use: for an agent WITHOUT constraints on a bipartite graph (a
   4-neighbour grid is bipartite), conditions (1) and (2) imply condition (3). *)
Theorem acceleration_substitute_for_condition3 : forall col (ai : agent_in_node) v t,
  bipartite col -> cons ai = [] -> agent_ok adj ai ->
  cost_exceeds adj (start ai) (goal ai) (VC v t :: cons ai) (cost ai) ->
  mdd_singleton adj (start ai) (goal ai) (cons ai) (cost ai) (route ai (t - 1)) (t - 1) ->
  cost_exceeds adj (start ai) (goal ai)
    (VC v t :: EC (route ai (t - 1)) v (t + 1) :: cons ai) (cost ai + 1).
Proof.
  intros col ai v t Hbip Hnil [Hopt _] Hcard Hspre. rewrite Hnil in *.
  apply (acceleration_condition3_bipartite col); auto.
  apply cardinal_singleton. exact Hcard.
Qed.

(* Edge version: if every optimal path moves u -> v at t, a cost-(l+1) path that
   avoids that move is at u at t (condition (3) for edges). *)
Theorem acceleration_edge_bipartite : forall col s g l u v t,
  bipartite col -> optimal_cost adj s g [] l ->
  mdd_singleton adj s g [] l u (t - 1) -> mdd_singleton adj s g [] l v t -> 1 <= t ->
  forall p, feasible adj s g [EC u v t] (l + 1) p -> p t = u.
Proof.
  intros col s g l u v t Hbip Hopt Hsu Hsv Ht1 p [Hv [H0 [Hg Hs]]].
  assert (Hpt : ~ violates (EC u v t) p) by (apply Hs; left; reflexivity).
  assert (Hlow : l <= moves p (l + 1)) by (apply (moves_lower s g l p); auto).
  destruct Hopt as [[p0 [Hv0 [H00 [Hg0 _]]]] Hopt'].
  assert (Hm0 : moves p0 l = l).
  { pose proof (moves_le p0 l).
    assert (l <= moves p0 l).
    { apply (moves_lower s g l p0); auto. split; [exists p0; repeat split; auto|exact Hopt'].
      intros kd []. }
    lia. }
  pose proof (moves_parity col p Hbip Hv (l + 1)) as Par.
  pose proof (moves_parity col p0 Hbip Hv0 l) as Par0.
  rewrite Hg in Par by lia. rewrite Hg0 in Par0 by lia.
  rewrite H0 in Par. rewrite H00, Hm0 in Par0.
  assert (Hm : moves p (l + 1) < l + 1).
  { pose proof (moves_le p (l + 1)).
    destruct (Nat.eq_dec (moves p (l + 1)) (l + 1)) as [E|E]; [|lia].
    rewrite E, Nat.add_1_r, Nat.odd_succ, <- Nat.negb_odd in Par.
    exfalso. destruct (col g), (col s), (Nat.odd l); simpl in *; congruence. }
  destruct (wait_exists p (l + 1) Hm) as [k [Hk Ek]].
  assert (Hq : feasible adj s g [] l (drop_wait p k)).
  { split; [apply drop_wait_valid; assumption|]. split.
    - unfold drop_wait. simpl. exact H0.
    - split; [|intros kd []]. intros j Hj. unfold drop_wait.
      destruct (Nat.leb_spec j k).
      + assert (j = k) by lia. subst j. rewrite Ek. apply Hg. lia.
      + apply Hg. lia. }
  pose proof (Hsu _ Hq) as Q1. pose proof (Hsv _ Hq) as Q2.
  unfold drop_wait in Q1, Q2.
  destruct t as [|t']; [lia|]. replace (S t' - 1) with t' in Q1 by lia.
  destruct (Nat.leb_spec (S t') k) as [Htk|Htk].
  - destruct (Nat.leb_spec t' k); [|lia]. exfalso. apply Hpt. simpl. split; assumption.
  - destruct (Nat.leb_spec t' k).
    + assert (k = t') by lia. subst k. congruence.
    + exact Q1.
Qed.

End Theorem1.
