// Conflicts between two agents' paths (vertex and edge/swap conflicts, including an
// agent that has finished and waits at its goal) and their classes.
#pragma once

#include <string>
#include <vector>

#include "core/plan.hpp"

namespace hocbs {

enum class ConflictType : std::uint8_t { kVertex, kEdge };

// Classes in increasing priority. The head-on classes refine cardinal conflicts
// (the paper, Section 3.2): head-on > semi-head-on > other cardinal > semi-cardinal
// > non-cardinal. The reasoning modules add their own kinds.
enum class ConflictClass : std::uint8_t {
    kUnknown,
    kNonCardinal,
    kSemiCardinal,
    kCardinal,  // cardinal, and non-head-on when the head-on technique is on
    kSemiHeadOn,
    kHeadOn,
};
inline constexpr int kNumConflictClasses = 6;
const char* to_string(ConflictClass c);

// What a conflict is beyond its class: a plain vertex/edge conflict, or one the
// symmetry-reasoning modules recognised (Li et al., AIJ 2021), which split it with
// their own constraints. Among conflicts of equal class the reasoning kinds go first.
enum class ConflictKind : std::uint8_t {
    kStandard,
    kRectangle,
    kCorridor,
    kTarget,
    kGeneralisedRectangle
};
inline constexpr int kNumConflictKinds = 5;
const char* to_string(ConflictKind k);

// <a1, a2, v, t>: both at v at t.  <a1, a2, u, v, t>: a1 moves u -> v and a2 moves
// v -> u between t-1 and t.
struct Conflict {
    int a1 = -1;
    int a2 = -1;
    ConflictType type = ConflictType::kVertex;
    Cell u = kNoCell;  // vertex conflicts: the cell; edge conflicts: a1's cell at t-1
    Cell v = kNoCell;  // edge conflicts: a1's cell at t
    int t = 0;
    ConflictClass cls = ConflictClass::kUnknown;
    ConflictKind kind = ConflictKind::kStandard;  // set by the classification
    bool head_on_for_a1 = false;                  // set by the head-on identification (Section 3.1)
    bool head_on_for_a2 = false;
    // Generalised-rectangle reasoning is still to be tried on it (cbs/classify.hpp):
    // it may raise the kind to kGeneralisedRectangle and the class.
    bool gr_pending = false;

    Cell vertex() const { return u; }
    bool operator==(const Conflict& o) const {
        return a1 == o.a1 && a2 == o.a2 && type == o.type && u == o.u && v == o.v && t == o.t;
    }
};

std::string describe(const Conflict& c, const Grid& grid);

// Clears what classification set (class, kind, head-on flags): c is to be classified
// again.
inline void forget_class(Conflict& c) {
    c.cls = ConflictClass::kUnknown;
    c.kind = ConflictKind::kStandard;
    c.head_on_for_a1 = c.head_on_for_a2 = false;
    c.gr_pending = false;
}

// Every vertex and edge conflict between the two paths, in time order, a1 < a2 as
// given. An agent stays at its last cell after its path ends.
std::vector<Conflict> find_conflicts(int a1, const Path& p1, int a2, const Path& p2);

// The same conflict seen from the other agent (a1 and a2 swapped; for edge
// conflicts u and v swapped).
Conflict flipped(const Conflict& c);

}  // namespace hocbs
