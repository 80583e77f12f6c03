// Pairwise conflict detection between two paths.
#include "core/conflict.hpp"

#include <algorithm>

namespace hocbs {

const char* to_string(ConflictClass c) {
    switch (c) {
        case ConflictClass::kUnknown:
            return "unknown";
        case ConflictClass::kNonCardinal:
            return "non-cardinal";
        case ConflictClass::kSemiCardinal:
            return "semi-cardinal";
        case ConflictClass::kCardinal:
            return "cardinal";
        case ConflictClass::kSemiHeadOn:
            return "semi-head-on";
        case ConflictClass::kHeadOn:
            return "head-on";
    }
    return "?";
}

const char* to_string(ConflictKind k) {
    switch (k) {
        case ConflictKind::kStandard:
            return "standard";
        case ConflictKind::kRectangle:
            return "rectangle";
        case ConflictKind::kCorridor:
            return "corridor";
        case ConflictKind::kTarget:
            return "target";
        case ConflictKind::kGeneralisedRectangle:
            return "generalised_rectangle";
    }
    return "?";
}

std::string describe(const Conflict& c, const Grid& grid) {
    auto cell = [&](Cell v) {
        const Point p = grid.point(v);
        return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
    };
    const std::string agents = "a" + std::to_string(c.a1) + ", a" + std::to_string(c.a2);
    if (c.type == ConflictType::kVertex)
        return "vertex<" + agents + ", " + cell(c.u) + ", t=" + std::to_string(c.t) + ">";
    return "edge<" + agents + ", " + cell(c.u) + "->" + cell(c.v) + ", t=" + std::to_string(c.t) +
           ">";
}

std::vector<Conflict> find_conflicts(int a1, const Path& p1, int a2, const Path& p2) {
    std::vector<Conflict> out;
    const int end = static_cast<int>(std::max(p1.size(), p2.size()));
    for (int t = 0; t < end; ++t) {
        const Cell c1 = cell_at(p1, t);
        const Cell c2 = cell_at(p2, t);
        if (c1 == c2) {
            out.push_back({a1, a2, ConflictType::kVertex, c1, kNoCell, t});
        } else if (t > 0) {
            const Cell b1 = cell_at(p1, t - 1);
            const Cell b2 = cell_at(p2, t - 1);
            if (b1 == c2 && b2 == c1) out.push_back({a1, a2, ConflictType::kEdge, b1, c1, t});
        }
    }
    return out;
}

Conflict flipped(const Conflict& c) {
    Conflict f = c;
    std::swap(f.a1, f.a2);
    std::swap(f.head_on_for_a1, f.head_on_for_a2);
    if (c.type == ConflictType::kEdge) std::swap(f.u, f.v);
    return f;
}

}  // namespace hocbs
