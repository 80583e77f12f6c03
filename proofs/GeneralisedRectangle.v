(* GeneralisedRectangle.v: the generalised rectangle (GR) split on the 4-neighbour
   grid of Rectangle.v: an area A of cells on which both agents have the same
   distance tau, a barrier B_i (B_j) of cells of A for each agent, two children
   {B_i on a_i} | {B_j on a_j}, each barrier the vertex constraints
   {<a, b, tau b> : b in B}. The split loses no solution when every in-step path
   of a_i from an entry of a_i to B_i shares a cell with every in-step path of a_j
   from an entry of a_j to B_j (the side condition, decided by a checker's search).

   Argument (gr_walk_back): if a_i's path is at b in B_i at time tau b, walk back
   in time. While a_i is at a cell x of A at time t = d_i x, the previous cell
   y = q (t - 1) has d_i y <= t - 1 (a lower bound) and d_i y >= t - 1 (one move
   changes d_i by at most one), so y <> x, y is adjacent to x, and either y is in A
   (then tau y = t - 1: continue) or y is outside A with d_i y + 1 = tau x (x is an
   entry); at t = 0 the agent is at its start with tau = 0 (an entry). The cells
   visited in [t0, tau b] form an in-step path from an entry to B_i, the agent at
   each of its cells w exactly at time tau w. The same for a_j; the side condition
   gives a shared cell w, and both agents are at w at time tau w: a vertex conflict.

   Hypotheses and what the checker checks (Coq name : check):
   * `free`, `area`, `tau`, `Bi`, `Bj`, the starts si, sj: the map, the certificate's
     area A (a list of cells), its times, the two barriers (lists of cells), the
     instance's starts of agents i and j.
   * di, dj : cell -> nat: the checker's distance tables of agents i and j (plain
     BFS on the map from the agent's start, constraints ignored).
   * `tau_agrees area tau d` (for di and dj): d v = tau v for every v in A - compare
     the two BFS tables with the certificate's times on A (this is how tau is
     defined: d_i = d_j on A).
   * `dist_step_on_area free area d` (D2, for di and dj): d v <= d u + 1 for every
     v in A and every free 4-neighbour u of v - true of BFS distances; a local
     check of the table (`dist_step` is the same check on every free cell, which
     together with d s = 0 gives D1, see gr_distance_lower_bound).
   * `lower_bound_along d q` (D1): d (q t) <= t for every time t along every path q
     of the agent that obeys the node - what BFS distances guarantee for every
     valid path from the start (gr_distance_lower_bound: from d s = 0 and
     `dist_step`; any correct lower bound, e.g. an earliest-arrival search under
     the node's constraints, also does, as long as D2 holds for it on A).
   * `incl Bi area`, `incl Bj area`: the barriers are subsets of A - membership test.
   * `entry free area tau s d v` (E_a): v in A, and v = s with tau v = 0, or v has
     a free 4-neighbour u (grid_adj, hence u <> v) outside A with d u + 1 = tau v -
     computed by the checker from the map, A, tau and the agent's BFS table.
   * `in_step_path free area tau P`: P = w_0 .. w_n (n >= 0) is a list of cells of A,
     consecutive cells 4-adjacent (hence distinct), tau w_(k+1) = tau w_k + 1.
   * `gr_side_condition` (THE side condition): for every in-step path vi :: Pi that
     starts at an entry of a_i and ends (last cell) in Bi and every in-step path
     vj :: Pj that starts at an entry of a_j and ends in Bj, the two lists share a
     cell - the checker decides this by search (in-step paths are finite: tau grows
     along them, so each has at most |A| cells).
   * The children are exactly {<a_i, b, tau b> : b in Bi} and {<a_j, b, tau b> :
     b in Bj} (gr_split; vertex constraints of Model.v).
   Only vertex-conflict-freeness of the pair is used. *)

From Coq Require Import List Arith Lia.
From HOCBS Require Import Model Extended Rectangle.
Import ListNotations.
Local Open Scope nat_scope.

Section GR.

Variable free : cell -> bool.
Variable area : list cell.
Variable tau : cell -> nat.

(* ---------------------------------------------------------------------- *)
(* In-step paths, entries, the side condition, the barriers                 *)

(* w_0 .. w_n: all in A, consecutive cells adjacent (grid_adj, so distinct), tau
   rising by one at every step. *)
Inductive in_step_path : list cell -> Prop :=
| isp_one : forall w, In w area -> in_step_path [w]
| isp_cons : forall w w' l, In w area -> grid_adj free w w' = true ->
    tau w' = tau w + 1 -> in_step_path (w' :: l) -> in_step_path (w :: w' :: l).

(* E_a(v) for the agent with start s and distance table d. *)
Definition entry (s : cell) (d : cell -> nat) (v : cell) : Prop :=
  In v area /\
  ((v = s /\ tau v = 0) \/
   (exists u, grid_adj free u v = true /\ ~ In u area /\ d u + 1 = tau v)).

(* The side condition: every in-step path from an entry of a_i to B_i and every
   in-step path from an entry of a_j to B_j share a cell. *)
Definition gr_side_condition (si sj : cell) (di dj : cell -> nat) (Bi Bj : list cell)
  : Prop :=
  forall vi Pi vj Pj,
    in_step_path (vi :: Pi) -> entry si di vi -> In (last (vi :: Pi) vi) Bi ->
    in_step_path (vj :: Pj) -> entry sj dj vj -> In (last (vj :: Pj) vj) Bj ->
    exists w, In w (vi :: Pi) /\ In w (vj :: Pj).

(* The distance table equals tau on A. *)
Definition tau_agrees (d : cell -> nat) : Prop := forall v, In v area -> d v = tau v.

(* (D2) on A: one move into a cell of A raises d by at most one. *)
Definition dist_step_on_area (d : cell -> nat) : Prop :=
  forall u v, In v area -> grid_adj free u v = true -> d v <= d u + 1.

(* (D1) along a path: the agent is never at a cell before its distance. *)
Definition lower_bound_along (d : cell -> nat) (q : @path cell) : Prop :=
  forall t, d (q t) <= t.

(* The barrier B on a path: satisfied / violated. *)
Definition barrier_sat (B : list cell) (q : @path cell) : Prop :=
  forall b, In b B -> q (tau b) <> b.
Definition barrier_hit (B : list cell) (q : @path cell) : Prop :=
  exists b, In b B /\ q (tau b) = b.

Lemma barrier_sat_or_hit : forall B q, barrier_sat B q \/ barrier_hit B q.
Proof.
  intros B q. induction B as [|b B IH].
  - left. intros b [].
  - destruct (cell_eq_dec (q (tau b)) b) as [E|E].
    + right. exists b. split; [left; reflexivity|exact E].
    + destruct IH as [H|[b' [Hin E']]].
      * left. intros b' [<-|Hin]; [exact E|exact (H b' Hin)].
      * right. exists b'. split; [right; exact Hin|exact E'].
Qed.

Lemma barrier_sat_not_hit : forall B q, barrier_sat B q -> ~ barrier_hit B q.
Proof. intros B q H [b [Hin E]]. exact (H b Hin E). Qed.

(* ---------------------------------------------------------------------- *)
(* The walk back                                                             *)

(* The time form: walking back from a cell x of A reached at time d x, the path
   stays in A and in step (tau (q t) = t) down to an entry. *)
Lemma gr_walk_back_times : forall s d (q : @path cell),
  valid_path (grid_adj free) q -> q 0 = s -> lower_bound_along d q ->
  tau_agrees d -> dist_step_on_area d ->
  forall T, In (q T) area -> d (q T) = T ->
  exists t0, t0 <= T /\ entry s d (q t0) /\
    (forall t, t0 <= t <= T -> In (q t) area /\ tau (q t) = t).
Proof.
  intros s d q Hv H0 Hlb Htau Hd2 T. induction T as [|T IH]; intros HA Hd.
  - exists 0. split; [lia|]. split.
    + split; [exact HA|]. left. split; [exact H0|]. rewrite <- (Htau _ HA). exact Hd.
    + intros t Ht. assert (t = 0) by lia. subst t. split; [exact HA|].
      rewrite <- (Htau _ HA). exact Hd.
  - pose proof (Hlb T) as Hy.
    assert (Hadj : grid_adj free (q T) (q (S T)) = true).
    { destruct (Hv T) as [E|E]; [|exact E]. exfalso. rewrite E in Hy. lia. }
    pose proof (Hd2 _ _ HA Hadj) as Hstep.
    assert (HdT : d (q T) = T) by lia.
    assert (HtauS : tau (q (S T)) = S T) by (rewrite <- (Htau _ HA); exact Hd).
    destruct (in_dec cell_eq_dec (q T) area) as [HinT|HoutT].
    + destruct (IH HinT HdT) as [t0 [Ht0 [He Hin]]].
      exists t0. split; [lia|]. split; [exact He|].
      intros t Ht. destruct (Nat.eq_dec t (S T)) as [->|Hne].
      * split; [exact HA|exact HtauS].
      * apply Hin. lia.
    + exists (S T). split; [lia|]. split.
      * split; [exact HA|]. right. exists (q T). split; [exact Hadj|].
        split; [exact HoutT|]. lia.
      * intros t Ht. assert (t = S T) by lia. subst t. split; [exact HA|exact HtauS].
Qed.

(* The cells of q on [t0, t0 + n], in step in A, form an in-step path. *)
Lemma in_step_path_of_times : forall (q : @path cell) n t0,
  valid_path (grid_adj free) q ->
  (forall t, t0 <= t <= t0 + n -> In (q t) area /\ tau (q t) = t) ->
  in_step_path (map q (seq t0 (S n))).
Proof.
  intros q n. induction n as [|n IH]; intros t0 Hv Hin.
  - simpl. apply isp_one. apply (Hin t0). lia.
  - change (map q (seq t0 (S (S n)))) with (q t0 :: map q (seq (S t0) (S n))).
    change (map q (seq (S t0) (S n))) with (q (S t0) :: map q (seq (S (S t0)) n)).
    destruct (Hin t0 ltac:(lia)) as [HA0 Ht0].
    destruct (Hin (S t0) ltac:(lia)) as [HA1 Ht1].
    apply isp_cons; [exact HA0| |lia|].
    + destruct (Hv t0) as [E|E]; [|exact E]. exfalso. rewrite E in Ht0. lia.
    + change (q (S t0) :: map q (seq (S (S t0)) n)) with (map q (seq (S t0) (S n))).
      apply IH; [exact Hv|]. intros t Ht. apply Hin. lia.
Qed.

Lemma last_map_seq : forall (q : @path cell) n t0 dflt,
  last (map q (seq t0 (S n))) dflt = q (t0 + n).
Proof.
  intros q n. induction n as [|n IH]; intros t0 dflt.
  - simpl. f_equal. lia.
  - change (map q (seq t0 (S (S n)))) with (q t0 :: map q (seq (S t0) (S n))).
    change (map q (seq (S t0) (S n))) with (q (S t0) :: map q (seq (S (S t0)) n)).
    transitivity (last (q (S t0) :: map q (seq (S (S t0)) n)) dflt); [reflexivity|].
    change (q (S t0) :: map q (seq (S (S t0)) n)) with (map q (seq (S t0) (S n))).
    rewrite IH. f_equal. lia.
Qed.

Lemma in_map_seq : forall (q : @path cell) n t0 w,
  In w (map q (seq t0 (S n))) -> exists t, t0 <= t <= t0 + n /\ q t = w.
Proof.
  intros q n t0 w Hin. apply in_map_iff in Hin. destruct Hin as [t [E Hin]].
  apply in_seq in Hin. exists t. split; [lia|exact E].
Qed.

(* gr_walk_back: a path of the agent (valid, from its start s, never at a cell
   before its distance d) that is at a cell x of A at time d x (e.g. at a barrier
   cell b at time tau b) has an in-step path from an entry to x on [t0, T]: the
   list of its cells at t0 .. T, each of them w visited at time tau w. *)
Theorem gr_walk_back : forall s d (q : @path cell),
  valid_path (grid_adj free) q -> q 0 = s -> lower_bound_along d q ->
  tau_agrees d -> dist_step_on_area d ->
  forall T, In (q T) area -> d (q T) = T ->
  exists t0, t0 <= T /\ entry s d (q t0) /\
    in_step_path (map q (seq t0 (S (T - t0)))) /\
    last (map q (seq t0 (S (T - t0)))) (q t0) = q T /\
    (forall t, t0 <= t <= T -> In (q t) area /\ tau (q t) = t).
Proof.
  intros s d q Hv H0 Hlb Htau Hd2 T HA Hd.
  destruct (gr_walk_back_times s d q Hv H0 Hlb Htau Hd2 T HA Hd) as [t0 [Ht0 [He Hin]]].
  exists t0. split; [exact Ht0|]. split; [exact He|]. split.
  - apply in_step_path_of_times; [exact Hv|]. intros t Ht. apply Hin. lia.
  - split; [|exact Hin]. rewrite last_map_seq. f_equal. lia.
Qed.

(* ---------------------------------------------------------------------- *)
(* The split: completeness on the pair                                       *)

Section Pair.

Variables (si sj : cell) (di dj : cell -> nat) (Bi Bj : list cell).
Hypothesis Htau_i : tau_agrees di.
Hypothesis Htau_j : tau_agrees dj.
Hypothesis Hd2_i : dist_step_on_area di.
Hypothesis Hd2_j : dist_step_on_area dj.
Hypothesis HBi : incl Bi area.
Hypothesis HBj : incl Bj area.
Hypothesis Hside : gr_side_condition si sj di dj Bi Bj.

(* gr_split_complete: no vertex-conflict-free pair of valid paths from the starts,
   each never at a cell before its distance, violates both barriers. *)
Theorem gr_split_complete : forall qi qj : @path cell,
  valid_path (grid_adj free) qi -> qi 0 = si -> lower_bound_along di qi ->
  valid_path (grid_adj free) qj -> qj 0 = sj -> lower_bound_along dj qj ->
  (forall t, qi t <> qj t) ->
  ~ (barrier_hit Bi qi /\ barrier_hit Bj qj).
Proof.
  intros qi qj Hvi H0i Hli Hvj H0j Hlj Hvc [[bi [Hbi Ei]] [bj [Hbj Ej]]].
  assert (HAi : In (qi (tau bi)) area) by (rewrite Ei; apply HBi; exact Hbi).
  assert (HAj : In (qj (tau bj)) area) by (rewrite Ej; apply HBj; exact Hbj).
  destruct (gr_walk_back si di qi Hvi H0i Hli Htau_i Hd2_i (tau bi) HAi
              ltac:(rewrite Ei; apply Htau_i; apply HBi; exact Hbi))
    as [ti [Hti [Hei [Hpi [Hlasti Hini]]]]].
  destruct (gr_walk_back sj dj qj Hvj H0j Hlj Htau_j Hd2_j (tau bj) HAj
              ltac:(rewrite Ej; apply Htau_j; apply HBj; exact Hbj))
    as [tj [Htj [Hej [Hpj [Hlastj Hinj]]]]].
  change (map qi (seq ti (S (tau bi - ti))))
    with (qi ti :: map qi (seq (S ti) (tau bi - ti))) in Hpi, Hlasti.
  change (map qj (seq tj (S (tau bj - tj))))
    with (qj tj :: map qj (seq (S tj) (tau bj - tj))) in Hpj, Hlastj.
  destruct (Hside _ _ _ _ Hpi Hei ltac:(rewrite Hlasti, Ei; exact Hbi)
                          Hpj Hej ltac:(rewrite Hlastj, Ej; exact Hbj))
    as [w [Hwi Hwj]].
  change (qi ti :: map qi (seq (S ti) (tau bi - ti)))
    with (map qi (seq ti (S (tau bi - ti)))) in Hwi.
  change (qj tj :: map qj (seq (S tj) (tau bj - tj)))
    with (map qj (seq tj (S (tau bj - tj)))) in Hwj.
  destruct (in_map_seq qi _ _ _ Hwi) as [t1 [Ht1 E1]].
  destruct (in_map_seq qj _ _ _ Hwj) as [t2 [Ht2 E2]].
  destruct (Hini t1 ltac:(lia)) as [_ T1]. destruct (Hinj t2 ltac:(lia)) as [_ T2].
  rewrite E1 in T1. rewrite E2 in T2.
  assert (t1 = t2) by congruence. subst t2.
  apply (Hvc t1). congruence.
Qed.

(* The positive form: the pair satisfies B_i (on qi) or B_j (on qj). *)
Corollary gr_split_complete_sat : forall qi qj : @path cell,
  valid_path (grid_adj free) qi -> qi 0 = si -> lower_bound_along di qi ->
  valid_path (grid_adj free) qj -> qj 0 = sj -> lower_bound_along dj qj ->
  (forall t, qi t <> qj t) ->
  barrier_sat Bi qi \/ barrier_sat Bj qj.
Proof.
  intros qi qj Hvi H0i Hli Hvj H0j Hlj Hvc.
  destruct (barrier_sat_or_hit Bi qi) as [H|Hi]; [left; exact H|].
  destruct (barrier_sat_or_hit Bj qj) as [H|Hj]; [right; exact H|].
  exfalso. exact (gr_split_complete qi qj Hvi H0i Hli Hvj H0j Hlj Hvc (conj Hi Hj)).
Qed.

End Pair.

(* ---------------------------------------------------------------------- *)
(* The barriers as Model.v vertex constraints, the split as a Model.v split2 *)

Definition gr_barrier_cset (a : agent2) (B : list cell) : cset :=
  map (fun b => vc a b (tau b)) B.

(* Child 1: B_i on a_i; child 2: B_j on a_j. *)
Definition gr_split (Bi Bj : list cell) : split2 :=
  [gr_barrier_cset Ai Bi; gr_barrier_cset Aj Bj].

Lemma gr_barrier_cset_sat : forall a B qi qj,
  satisfies_set (gr_barrier_cset a B) qi qj <-> barrier_sat B (pick a qi qj).
Proof.
  intros a B qi qj. unfold satisfies_set, gr_barrier_cset, barrier_sat. split.
  - intros H b Hb E. apply (H (vc a b (tau b))).
    + exact (in_map (fun b' => vc a b' (tau b')) B b Hb).
    + unfold violates2. simpl. exact E.
  - intros H c Hin. apply in_map_iff in Hin. destruct Hin as [b [<- Hb]].
    unfold violates2. simpl. exact (H b Hb).
Qed.

(* The side conditions on the pair (a_i's path qi, a_j's path qj). *)
Definition gr_side (si sj : cell) (di dj : cell -> nat) (qi qj : @path cell) : Prop :=
  valid_path (grid_adj free) qi /\ qi 0 = si /\ lower_bound_along di qi /\
  valid_path (grid_adj free) qj /\ qj 0 = sj /\ lower_bound_along dj qj.

(* gr_split_complete_cset: with its barriers as vertex constraints, the split is
   complete on the pairs obeying gr_side (Extended.v's form). *)
Theorem gr_split_complete_cset : forall si sj di dj Bi Bj,
  tau_agrees di -> tau_agrees dj -> dist_step_on_area di -> dist_step_on_area dj ->
  incl Bi area -> incl Bj area -> gr_side_condition si sj di dj Bi Bj ->
  xsplit_complete_on (gr_side si sj di dj) (embed_split (gr_split Bi Bj)).
Proof.
  intros si sj di dj Bi Bj Hti Htj Hdi Hdj HBi HBj Hside
         qi qj [Hvi [H0i [Hli [Hvj [H0j Hlj]]]]] Hcf.
  destruct (gr_split_complete_sat si sj di dj Bi Bj Hti Htj Hdi Hdj HBi HBj Hside
              qi qj Hvi H0i Hli Hvj H0j Hlj
              (fun t E => cf_vertex qi qj t Hcf E)) as [H|H].
  - exists (embed_cset (gr_barrier_cset Ai Bi)). split; [simpl; auto|].
    apply embed_cset_sat. apply gr_barrier_cset_sat. exact H.
  - exists (embed_cset (gr_barrier_cset Aj Bj)). split; [simpl; auto|].
    apply embed_cset_sat. apply gr_barrier_cset_sat. exact H.
Qed.

End GR.

(* ---------------------------------------------------------------------- *)
(* BFS distances are lower bounds (D1 from d s = 0 and D2 on every cell)     *)

(* D2 on every free cell: what a BFS table from the agent's start satisfies. *)
Definition dist_step (free : cell -> bool) (d : cell -> nat) : Prop :=
  forall u v, grid_adj free u v = true -> d v <= d u + 1.

Lemma gr_distance_lower_bound : forall free s d (q : @path cell),
  d s = 0 -> dist_step free d ->
  valid_path (grid_adj free) q -> q 0 = s -> lower_bound_along d q.
Proof.
  intros free s d q Hs Hd Hv H0 t. induction t as [|t IH].
  - rewrite H0, Hs. lia.
  - destruct (Hv t) as [E|E].
    + rewrite <- E. lia.
    + specialize (Hd _ _ E). lia.
Qed.

Lemma dist_step_on_area_of_dist_step : forall free area d,
  dist_step free d -> dist_step_on_area free area d.
Proof. intros free area d H u v _ E. exact (H u v E). Qed.

(* ---------------------------------------------------------------------- *)
(* At a CT node                                                              *)

(* gr_split_loses_no_solution: on the grid with free cells `free`, with the standard
   admissibility, the GR split on agents i and j loses no solution of node N when
   tau agrees with both tables on A, the tables obey D2 on A, the barriers lie in A,
   the side condition holds, and every path of i (j) that obeys N is never at a cell
   before its distance (D1). *)
Theorem gr_split_loses_no_solution :
  forall free k starts goals N i j area tau di dj Bi Bj,
  (i < k) -> (j < k) -> i <> j ->
  tau_agrees area tau di -> tau_agrees area tau dj ->
  dist_step_on_area free area di -> dist_step_on_area free area dj ->
  incl Bi area -> incl Bj area ->
  gr_side_condition free area tau (starts i) (starts j) di dj Bi Bj ->
  (forall q, agent_path (grid_adj free) N (starts i) (goals i) i q -> lower_bound_along di q) ->
  (forall q, agent_path (grid_adj free) N (starts j) (goals j) j q -> lower_bound_along dj q) ->
  forall P, xsolutions (std_admissible (grid_adj free) k starts goals) k N P ->
    exists C, In C (embed_split (gr_split tau Bi Bj)) /\
      xsolutions (std_admissible (grid_adj free) k starts goals) k (xchild N i j C) P.
Proof.
  intros free k starts goals N i j area tau di dj Bi Bj Hi Hj Hij
         Hti Htj Hdi Hdj HBi HBj Hside H1 H2 P HP.
  apply (xsplit_loses_no_solution _ k N i j _
           (gr_side free (starts i) (starts j) di dj));
    try assumption.
  - apply (gr_split_complete_cset free area tau); assumption.
  - intros P' HP'.
    pose proof (solution_agent_path (grid_adj free) k starts goals N P' i HP' Hi) as Hpi.
    pose proof (solution_agent_path (grid_adj free) k starts goals N P' j HP' Hj) as Hpj.
    split; [exact (proj1 Hpi)|]. split; [exact (proj1 (proj2 Hpi))|].
    split; [exact (H1 _ Hpi)|].
    split; [exact (proj1 Hpj)|]. split; [exact (proj1 (proj2 Hpj))|].
    exact (H2 _ Hpj).
Qed.

(* The same with the checker's BFS tables: d_i (starts i) = 0, d_j (starts j) = 0 and
   D2 on every free cell give D1 for every valid path from the start, whatever N's
   constraints. *)
Theorem gr_split_loses_no_solution_of_distances :
  forall free k starts goals N i j area tau di dj Bi Bj,
  (i < k) -> (j < k) -> i <> j ->
  tau_agrees area tau di -> tau_agrees area tau dj ->
  di (starts i) = 0 -> dj (starts j) = 0 -> dist_step free di -> dist_step free dj ->
  incl Bi area -> incl Bj area ->
  gr_side_condition free area tau (starts i) (starts j) di dj Bi Bj ->
  forall P, xsolutions (std_admissible (grid_adj free) k starts goals) k N P ->
    exists C, In C (embed_split (gr_split tau Bi Bj)) /\
      xsolutions (std_admissible (grid_adj free) k starts goals) k (xchild N i j C) P.
Proof.
  intros free k starts goals N i j area tau di dj Bi Bj Hi Hj Hij
         Hti Htj Hsi Hsj Hdi Hdj HBi HBj Hside.
  apply (gr_split_loses_no_solution free k starts goals N i j area tau di dj Bi Bj);
    try assumption.
  - apply dist_step_on_area_of_dist_step. exact Hdi.
  - apply dist_step_on_area_of_dist_step. exact Hdj.
  - intros q [Hv [H0 _]]. exact (gr_distance_lower_bound free _ di q Hsi Hdi Hv H0).
  - intros q [Hv [H0 _]]. exact (gr_distance_lower_bound free _ dj q Hsj Hdj Hv H0).
Qed.
