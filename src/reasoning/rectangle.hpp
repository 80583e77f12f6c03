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
// row): {B_1} | {B_2}. Why no pair of conflict-free paths breaks both: call an agent
// *on schedule* for R when (i) at no cell of R or of its ring (the cells outside R
// next to it) can it be ahead of the in-step time (its distance from its start is at
// least that time), and (ii) at no ring cell on its wrong side (below R for a_1, the
// column crosser; left of R for a_2) can it be in step (its distance from its start
// is larger). Take a path of a_1 that is at B_1 in step. One step earlier it was at a
// cell of R or of the ring, not ahead of schedule by (i), so one step behind in the
// x' or y' direction, in step again; walking back this way it stays in R until it
// leaves through the left or the bottom side, in step, and (ii) rules out the bottom
// (it cannot start inside R: a cell of R in step at time 0 is its entrance s_1 at
// time 0, on R's left border). So a_1 crosses R from its left border to its right
// border moving right or up in step, and a_2 likewise from the bottom to the top;
// two such monotone 4-connected crossings share a cell, at the same time: a vertex
// conflict. An agent whose segment starts at its start cell (t(s_i) = 0) is always
// on schedule, its distances being at least the Manhattan ones: that is the classic
// rectangle of the AAAI 2019 paper. For a later entrance the two conditions are
// checked on R and its ring with the agent's distances from its start (constraints
// only delay an agent, so these are lower bounds at every CT node).
// An agent that enters late and is not on schedule (it was delayed before its
// entrance, or could come in from another side) needs the entrance guard:
//     {B_1, a_1 at s_1 at t(s_1)} | {B_2, a_2 at s_2 at t(s_2)}
//   | {a_1 not at s_1 at t(s_1)}  | {a_2 not at s_2 at t(s_2)}
// (a guard child only for an agent that needs it): if both pass their entrances in
// time, they are in step from there and the crossing argument applies.
// The box ends at the nearer exit in each coordinate (R's far corner is
// (min(g_1.x', g_2.x'), min(g_1.y', g_2.y'))); the argument above never uses the exits,
// only that the current paths hit both barriers (checked, so that each child excludes
// them). When the exits cross (h's exit right of and below w's), every MDD path of
// each segment hits its barrier and both children raise a cost: a cardinal rectangle.
// Otherwise an agent may pass its barrier beyond the box: the rectangle is semi- or
// non-cardinal (AAAI 2019's classes, found here by checking each barrier against the
// agent's MDD) and is split the same way; it still removes the whole box of
// symmetric collisions at once. The tag "!rect-cardinal" keeps cardinal rectangles
// only. A guarded split (below) is used for cardinal boxes only, so that all its
// children raise a cost.
// By default (`+r`) only boxes whose agents are both on schedule are used, so every
// rectangle splits in two; the guarded split is the tag "!rect-late"
// (`WDG+r!rect-late`): on movingai-100 its extra children cost more CT nodes than its
// rectangles save (docs/RESULTS.md). The split audit
// (tests/properties/reasoning_splits_test.cpp) checks both forms for lost solutions,
// and the reproduction "+r!unsafe:rectangle-unguarded" (two children even off
// schedule) gives it something to look for.
#pragma once

#include <optional>

#include "ct/ct_node.hpp"
#include "ct/search_context.hpp"
#include "ct/split.hpp"

namespace hocbs {

struct Rectangle {
    int a1 = -1;  // the conflict's agents, in the conflict's order
    int a2 = -1;
    Cell s1 = kNoCell, g1 = kNoCell, s2 = kNoCell, g2 = kNoCell;  // entrances and exits
    int ts1 = 0, tg1 = 0, ts2 = 0, tg2 = 0;
    Constraint barrier1;  // on a1
    Constraint barrier2;  // on a2
    int area = 0;         // cells of the overlap box R
    // Cardinal when both barriers cut every MDD path of their agents (both children
    // raise a cost), semi-cardinal when one does, non-cardinal when neither does.
    ConflictClass cls = ConflictClass::kCardinal;
    bool guard1 = false;  // a1's entrance is guarded (it enters late and is not on schedule)
    bool guard2 = false;
    // The frame (for certificates, docs/certificates.md): the quadrant signs, the
    // in-step offset c, the box [x0, x1] x [y0, y1] in normalised coordinates, and
    // whether a1 crosses R's columns (h) or its rows (w).
    int sx = 1, sy = 1, c = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    bool a1_crosses_columns = true;
    int num_children() const { return 2 + guard1 + guard2; }
};

// The best rectangle behind vertex conflict c at `node` (fewest children, then the
// largest area), or nullopt. Uses the agents' MDDs and current paths.
std::optional<Rectangle> find_rectangle(SearchContext& ctx, CTNode& node, const Conflict& c);

// If a rectangle stands behind c and is worth splitting on (c is not cardinal
// already, or the rectangle splits in two), marks c.kind = kRectangle and raises its
// class to cardinal. Returns whether it did.
bool classify_rectangle(SearchContext& ctx, CTNode& node, Conflict& c);

const SplitRule& rectangle_rule();  // "rectangle": {B_1} | {B_2}, both agents on schedule
// "rectangle_guarded": a late entrance off schedule, guarded (!rect-late; not proved in Coq).
const SplitRule& rectangle_guarded_rule();
// The classic two-child split applied at any entrance, without the guard: an unsafe
// reproduction (SolverConfig::unsafe = kRectangleUnguarded), for the audit's teeth.
const SplitRule& rectangle_unguarded_rule();

// The rectangle split of a conflict that classify_rectangle marked.
Split split_rectangle(SearchContext& ctx, CTNode& node, const Conflict& c);
// The split of a given rectangle (also used by the tests).
Split split_rectangle(const Rectangle& r);

}  // namespace hocbs
