// Rectangle reasoning on 4-neighbour grids (Li, Harabor, Stuckey, Ma, Koenig,
// "Symmetry-breaking constraints for grid-based multi-agent path finding", AAAI 2019,
// and "Pairwise symmetry reasoning for multi-agent path finding search", AIJ 2021),
// with entrances and exits taken from the agents' MDDs so that conflicts between
// path *segments* are caught (the "RM" form), not only between whole paths.
//
// Two agents whose MDDs pass singletons s_i at t(s_i) and g_i at t(g_i) with
// Manhattan-optimal segments s_i -> g_i in a common quadrant direction, entering
// "in step" (t(s_1) - |s_1| = t(s_2) - |s_2| in the direction's coordinates), and
// crossing each other's strips (a_1 from the left border of the overlap box R to its
// right border, a_2 from its bottom to its top, in the normalised orientation) must
// collide somewhere in R: every cell of R is reached by both at the same time.
//
// The split. B_1 forbids a_1 the exit border of R it must cross (the column through
// R's far corner) at the times it would be there in step, B_2 likewise for a_2 (the
// row). The classic split {B_1} | {B_2} is proved when the segments start at the
// agents' start cells (time 0): a path that reaches B_1 in step has moved toward R's
// far corner at every step since time 0, so it crosses R from its left border, and
// likewise for a_2, and two such crossings meet in a cell at the same time. For a
// later entrance the argument needs the agent to be at s_1 at t(s_1) (being in step
// at B_1 only implies it has been in step since some earlier time, and an agent that
// was not at s_1 then may enter R from another side). hocbs therefore guards the
// entrance:
//     {B_1, a_1 at s_1 at t(s_1)} | {B_2, a_2 at s_2 at t(s_2)}
//   | {a_1 not at s_1 at t(s_1)}  | {a_2 not at s_2 at t(s_2)}
// (the last two only when t(s_i) > 0). Every pair of conflict-free paths satisfies a
// child: if both pass their entrances in time, the crossing argument says one of them
// misses its barrier. Every child raises an agent's cost (s_i and g_i are MDD
// singletons, so every MDD path passes s_i and hits B_i), so the rectangle is cardinal.
// By default (`+r`) only segments that start at the agents' start cells are used, so
// every rectangle splits in two; the guarded split for later entrances is the tag
// "!rect-late" (`WDG+r!rect-late`): on movingai-100 its extra children cost more CT
// nodes than its rectangles save (docs/RESULTS.md).
// Whether the unguarded two-child split ever loses a solution is open here: the
// reproduction "+r!unsafe:rectangle-unguarded" lets the split audit
// (tests/properties/reasoning_splits_test.cpp) look for a counterexample; none has
// been found so far.
#pragma once

#include <optional>

#include "cbs/ct_node.hpp"
#include "cbs/search_context.hpp"
#include "cbs/split.hpp"

namespace hocbs {

struct Rectangle {
    int a1 = -1;  // the conflict's agents, in the conflict's order
    int a2 = -1;
    Cell s1 = kNoCell, g1 = kNoCell, s2 = kNoCell, g2 = kNoCell;  // entrances and exits
    int ts1 = 0, tg1 = 0, ts2 = 0, tg2 = 0;
    Constraint barrier1;  // on a1
    Constraint barrier2;  // on a2
    int area = 0;         // cells of the overlap box R
    int num_children() const { return 2 + (ts1 > 0) + (ts2 > 0); }
};

// The best rectangle behind vertex conflict c at `node` (fewest children, then the
// largest area), or nullopt. Uses the agents' MDDs and current paths.
std::optional<Rectangle> find_rectangle(SearchContext& ctx, CTNode& node, const Conflict& c);

// If a rectangle stands behind c and is worth splitting on (c is not cardinal
// already, or the rectangle splits in two), marks c.kind = kRectangle and raises its
// class to cardinal. Returns whether it did.
bool classify_rectangle(SearchContext& ctx, CTNode& node, Conflict& c);

const SplitRule& rectangle_rule();  // "rectangle": the split described above
// The classic two-child split applied at any entrance, without the guard: an unsafe
// reproduction (SolverConfig::unsafe = kRectangleUnguarded), for the audit's teeth.
const SplitRule& rectangle_unguarded_rule();

// The rectangle split of a conflict that classify_rectangle marked.
Split split_rectangle(SearchContext& ctx, CTNode& node, const Conflict& c);
// The split of a given rectangle (also used by the tests).
Split split_rectangle(const Rectangle& r);

}  // namespace hocbs
