// Generalised rectangles (GR): rectangle reasoning on an area of any shape (the idea
// of CBSH2-RTC's "GR" rectangles; Li et al., AIJ 2021), with a side condition that is
// checked by search instead of by the shape of the area.
//
// The frame. d_a is the BFS distance on the map from agent a's start (constraints
// ignored): no path of a is at a cell z before d_a(z), and d_a changes by at most one
// between neighbours. An *area* A is a set of cells on which d_1 = d_2 =: tau; an
// agent is *in step* at z in A when it is there at tau(z). An *in-step path* is a
// sequence of cells of A, each a neighbour of the one before, tau rising by one each
// step. Agent a's *entries* E_a are the cells z of A with a neighbour y outside A and
// d_a(y) + 1 = tau(z), or z = a's start (tau(z) = 0).
//
// The walk back. If a path of a is at z in A at tau(z) = d_a(z), one step earlier it
// was at a cell y with d_a(y) <= tau(z) - 1 (it was there then) and d_a(y) >= d_a(z) - 1
// (a neighbour, or z itself): so d_a(y) = tau(z) - 1, y != z; in A, y is in step
// again; outside A, z is an entry. So a path of a that is in step at a cell of A got
// there along an in-step path from one of a's entries.
//
// The split. Given barriers B_1, B_2 (cells of A), child 1 forbids a_1 every b in B_1
// at tau(b), child 2 forbids a_2 every b in B_2 at tau(b). If every in-step path from
// E_1 to B_1 shares a cell with every in-step path from E_2 to B_2 (the *crossing
// condition*, decided by gr_paths_must_meet below), two paths that are at a cell of
// B_1 and a cell of B_2 in step, walked back, share a cell w, both at tau(w): a vertex
// conflict. So no pair of conflict-free paths breaks both children: {B_1} | {B_2}
// loses no solution, whatever the node's constraints. (Coq: proofs/
// GeneralisedRectangle.v; the certificate checker decides the crossing condition
// itself, validator/src/certify/rules.cpp.)
//
// The area used: grown from the conflict cell over the cells that both agents' MDDs
// visit at tau (= d_1 = d_2), at most 2,048 cells (any subset is an area). The
// barriers: the crossing condition decomposes by barrier cell (it holds for B_1, B_2
// iff each cell of B_1 is safe against B_2: no in-step path of a_1 from an entry to it
// avoids every such path of a_2 to B_2), so given B_2 the largest B_1 is the set of
// safe cells (gr_ends_apart). Starting from one agent's MDD exits (the cells where
// some MDD path leaves the area or stops being in step), the other's largest barrier
// is taken, then the first's largest against it; both orders are tried and the better
// kept (class, then the number of barrier cells). Both barriers must cut the current
// paths. The class: cardinal when each barrier cuts every path of its agent's MDD.
//
// The rectangle of rectangle.hpp is the case of a box whose agents enter from its
// left and bottom sides; the GR also finds areas whose entrances are not MDD
// singletons and whose shapes are not boxes. It is the tag "!gr" (with +r): tried on
// a vertex conflict that is non-cardinal after rectangle reasoning.
#pragma once

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "ct/ct_node.hpp"
#include "ct/search_context.hpp"
#include "ct/split.hpp"

namespace hocbs {

struct GeneralisedRectangle {
    int a1 = -1;  // the conflict's agents, in the conflict's order
    int a2 = -1;
    std::vector<Cell> area;                      // A, from the conflict cell outward
    std::vector<std::pair<Cell, int>> barrier1;  // (b, tau(b)), forbidden to a1
    std::vector<std::pair<Cell, int>> barrier2;  // forbidden to a2
    ConflictClass cls = ConflictClass::kNonCardinal;
};

// The crossing condition on an area (cells with tau; entries and barriers as flags
// per area index): true when every in-step path from an entry of agent 1 to a
// barrier cell of agent 1 shares a cell with every in-step path from an entry of
// agent 2 to a barrier cell of agent 2. Decided by a search over pairs of cells of
// equal tau. `index` maps a cell to its area index (or -1), for all cells of the map.
bool gr_paths_must_meet(const Grid& grid, std::span<const Cell> area, std::span<const int> tau,
                        std::span<const int> index, const std::vector<char>& entry1,
                        const std::vector<char>& barrier1, const std::vector<char>& entry2,
                        const std::vector<char>& barrier2);

// For each area cell k: 0 when no in-step path of the first agent from `entry` reaches
// it, 2 when one does that shares no cell with some in-step path of the other agent
// from `entry_o` to `barrier_o` (their ends "apart"), 1 otherwise. The crossing
// condition holds for barriers B_1, B_2 iff no cell of B_1 is 2.
std::vector<char> gr_ends_apart(const Grid& grid, std::span<const Cell> area,
                                std::span<const int> tau, std::span<const int> index,
                                const std::vector<char>& entry, const std::vector<char>& entry_o,
                                const std::vector<char>& barrier_o);

// What gr_ends_apart needs of an area, computed once for the several calls a search
// for barriers makes: the cells in order of tau, each cell's in-step successors in the
// area (tau one more), and the range of tau.
struct GrFrame {
    std::span<const int> tau;
    std::vector<std::size_t> order;             // area indices by tau (ties by index)
    std::vector<std::size_t> succ_begin, succ;  // successors of k: succ[succ_begin[k] ..]
    int tmin = 0, tmax = 0;
    GrFrame(const Grid& grid, std::span<const Cell> area, std::span<const int> tau,
            std::span<const int> index);
    // The in-step successors of area cell k.
    std::span<const std::size_t> successors(std::size_t k) const {
        return {succ.data() + succ_begin[k], succ_begin[k + 1] - succ_begin[k]};
    }
    // The area cells an in-step path from `entry` can reach.
    std::vector<char> reach(const std::vector<char>& entry) const;
};
// gr_ends_apart with the frame and the reaches of both agents' entries given.
std::vector<char> gr_ends_apart(const GrFrame& frame, const std::vector<char>& entry,
                                const std::vector<char>& reach, const std::vector<char>& entry_o,
                                const std::vector<char>& reach_o,
                                const std::vector<char>& barrier_o);

// The GR behind vertex conflict c at `node`, or nullopt (see above).
std::optional<GeneralisedRectangle> find_generalised_rectangle(SearchContext& ctx, CTNode& node,
                                                               const Conflict& c);

// Whether classify_generalised_rectangle tries c: a vertex conflict still non-cardinal.
bool generalised_rectangle_applies(const Conflict& c);
// If c is a non-cardinal vertex conflict and a GR stands behind it (of a higher class
// than a box rectangle already found for c), marks c.kind = kGeneralisedRectangle and
// sets its class. Returns whether it did.
bool classify_generalised_rectangle(SearchContext& ctx, CTNode& node, Conflict& c);

// "generalised_rectangle": {vertex(a1, b, tau b) : b in B_1} | {vertex(a2, b, tau b) : b in B_2}.
const SplitRule& generalised_rectangle_rule();

Split split_generalised_rectangle(SearchContext& ctx, CTNode& node, const Conflict& c);
Split split_generalised_rectangle(const GeneralisedRectangle& r);

}  // namespace hocbs
