// Corridor reasoning (Li et al., "New techniques for pairwise symmetry breaking in
// multi-agent path finding", ICAPS 2020, and the AIJ 2021 paper), in the form hocbs
// proves below.
//
// A corridor is a maximal chain x_1 .. x_m of free cells that each have exactly two
// free neighbours; e_0 and e_{m+1} are the cells just outside its ends, L = m + 1 the
// moves from one end to the other. A corridor conflict is a conflict inside the chain
// (or on an edge into it) between a1 crossing toward e_{m+1} and a2 crossing toward
// e_0. Agents may start inside the chain (start corridors); when both do, a1 starts
// on the e_0 side of a2.
//
// Lemma (hocbs). In a pair of conflict-free paths let A_1 be the first time a1 is at
// e_{m+1}, A_2 the first time a2 is at e_0. If both arrive through the chain, let p_1
// be a1's last visit of e_0 before A_1 (or time 0 when a1 starts inside and never
// visits e_0 first) and p_2 likewise. On [p_1, A_1] a1 is on the chain (with its
// ends), on [p_2, A_2] a2 is; if the two intervals overlap, a1 starts the overlap on
// the e_0 side of a2 and ends it on the far side, so they meet in a cell or swap. So
// A_1 < p_2 (then a2 came from e_{m+1} after A_1: A_2 >= A_1 + L + 1) or A_2 < p_1
// (A_1 >= A_2 + L + 1). An arrival not through the chain (not by the move
// x_m -> e_{m+1}) takes at least b_1, the distance from a1's start to e_{m+1} without
// that move. With t_1, t_2 lower bounds on A_1, A_2 (distances), every pair of
// conflict-free paths satisfies
//     {range(a1, e_{m+1}, [0, min(b_1 - 1, t_2 + L)])}
//   | {range(a2, e_0,     [0, min(b_2 - 1, t_1 + L)])}.
// The split is used only when it excludes both current paths (so the search moves).
// t_1, t_2, b_1, b_2 are earliest arrivals under the agents' constraints at the CT
// node (a space-time search, SearchContext::earliest_arrival; the plain distance when
// it is cut short): lower bounds for every path that obeys the node's constraints,
// hence for every solution in the node's subtree, which is what the split must keep.
//
// Pseudo-corridors (CBSH2-RTC's name: the lemma with no chain cells, m = 0, L = 1).
// Let a1 cross from e_0 to the adjacent e_1 while a2 crosses back: a swap on the edge,
// or a meeting at e_0 at t with a1 at e_1 at t + 1 where a2 was at t - 1. The proof
// above holds as it stands: an arrival at e_1 before b_1 (the earliest arrival without
// the move e_0 -> e_1) is that move, so p_1 = A_1 - 1 and likewise p_2 = A_2 - 1. If
// [A_1 - 1, A_1] and [A_2 - 1, A_2] overlap, then A_1 = A_2 (a swap), A_2 = A_1 + 1
// (both at e_1 at A_1) or A_1 = A_2 + 1 (both at e_0 at A_2). So A_2 >= A_1 + 2 or
// A_1 >= A_2 + 2, and the corridor split with L = 1 keeps every solution. As in
// CBSH2-RTC, hocbs tries it only where no chain corridor is found and both MDDs are
// single cells from t - 1 to the crossing (a conflict that is then cardinal).
//
// Target corridors (the goal of one agent inside the chain; hocbs's form of the
// "start-target" corridors of the AIJ paper). Let a_h's goal g = x_j be in the chain,
// a_p cross toward the end f = e_{m+1} (so k = m + 1 - j moves separate g from f),
// and a_p not start in {x_j, .., x_m}. Let x_{j-1} be g's neighbour on the other side.
//
// Lemma (hocbs). In a pair of conflict-free paths, let A be the first time a_p is at f
// and l the cost of a_h (it stays at g from l on). If A < b (b is the earliest arrival
// at f without the move x_m -> f), a_p arrives by that move, so it was at g at some
// tau < A and on {x_{j+1}, .., x_m} during (tau, A). Then l > tau, else they meet at
// g, and l >= min(c, A + k + 1), where c is defined below.
//  - If a_h enters g from x_{j-1} at some time in (tau, l], it is then on a_p's side
//    of g. When a_h starts in L = {x_1, .., x_{j-1}} (the cells between the other end
//    e = e_0 and g), c = (earliest arrival at x_{j-1}) + 1 bounds that arrival.
//    Otherwise a_h must have entered L from e: an entry from g would swap sides with
//    a_p, which enters g from L and goes on into the segment toward f, so they would
//    meet or swap in the chain. Then c = (earliest arrival at e) + j, since g is j
//    moves from e. In both cases l >= c.
//  - Otherwise a_h makes its last arrival from x_{j+1}. If it was on the segment
//    {x_{j+1}, .., x_m} at tau, or came back in from f before A, then a_p went from
//    its left to its right inside the chain and they meet or swap. So a_h's last
//    visit r of f before l is after A (r = A is a meeting at f), and
//    l >= r + k >= A + 1 + k.
// With t, the earliest arrival at f (so A >= t), every pair of conflict-free paths
// therefore satisfies
//     {range(a_p, f, [0, b - 1])} | {length(a_h) >= min(c, t + k + 1)}.
// As above, b, t and c are earliest arrivals under the node's constraints (b
// unreachable: a_p is kept off f for good). The split is used when it excludes both
// current paths.
#pragma once

#include <optional>

#include "ct/ct_node.hpp"
#include "ct/search_context.hpp"
#include "ct/split.hpp"

namespace hocbs {

struct Corridor {
    int a1 = -1;  // crosses from e0 to e1 (the conflict's a1)
    int a2 = -1;  // crosses from e1 to e0
    Cell e0 = kNoCell;
    Cell e1 = kNoCell;   // e_{m+1}
    int length = 0;      // L = m + 1
    int range1_end = 0;  // a1 kept off e1 during [0, range1_end]
    int range2_end = 0;  // a2 kept off e0 during [0, range2_end]
    // A target corridor (a2's goal inside the chain): children {a1 off e1 during
    // [0, range1_end]} | {a2's cost >= min_cost2}; e0 is then a2's goal.
    bool target = false;
    int min_cost2 = 0;
    bool pseudo = false;  // a pseudo-corridor: no chain cells, e0 and e1 adjacent
    // For certificates (docs/certificates.md): the chain x_0 .. x_{m+1} from e0 to e1
    // (a target corridor: from the other end e to f = e1, with a2's goal at x_j).
    std::vector<Cell> chain;
    int j = 0;
};

// The corridor conflict behind c at `node`, or nullopt.
std::optional<Corridor> find_corridor(SearchContext& ctx, CTNode& node, const Conflict& c);

// If c is a corridor conflict, marks c.kind = kCorridor and sets its class from the
// two children (cardinal when both raise a cost: every MDD path enters the forbidden
// range); returns whether it did.
bool classify_corridor(SearchContext& ctx, CTNode& node, Conflict& c);

const SplitRule& corridor_rule();         // "corridor": the two range children above
const SplitRule& target_corridor_rule();  // "target_corridor": range | length, above
const SplitRule& pseudo_corridor_rule();  // "pseudo_corridor": the corridor split with L = 1

Split split_corridor(SearchContext& ctx, CTNode& node, const Conflict& c);
Split split_corridor(const Corridor& corridor);

}  // namespace hocbs
