// Corridor conflicts: the chain around the conflict, the crossing directions, the
// distances and the range-constraint split (the lemma is in corridor.hpp).
#include "reasoning/corridor.hpp"

#include <algorithm>
#include <cassert>
#include <deque>

namespace hocbs {

namespace {

bool in_chain(const Grid& grid, Cell v) { return grid.is_free(v) && grid.neighbours(v).size() == 2; }

struct Chain {
    std::vector<Cell> cells;  // x_1 .. x_m in order
    Cell end_a = kNoCell;     // next to x_1
    Cell end_b = kNoCell;     // next to x_m
};

// The maximal chain of degree-2 cells through `v` (which must have degree 2), or
// nullopt when it closes into a cycle.
std::optional<Chain> chain_through(const Grid& grid, Cell v) {
    std::deque<Cell> cells{v};
    Cell ends[2] = {kNoCell, kNoCell};
    for (int side = 0; side < 2; ++side) {
        Cell prev = v;
        Cell cur = grid.neighbours(v)[side];
        while (in_chain(grid, cur)) {
            if (cur == v) return std::nullopt;  // a cycle of degree-2 cells
            side == 0 ? cells.push_front(cur) : cells.push_back(cur);
            const auto nb = grid.neighbours(cur);
            const Cell next = nb[0] == prev ? nb[1] : nb[0];
            prev = cur;
            cur = next;
        }
        ends[side] = cur;
    }
    if (ends[0] == ends[1]) return std::nullopt;  // both ends at one cell: a loop
    return Chain{{cells.begin(), cells.end()}, ends[0], ends[1]};
}

// The endpoint (end_a or end_b) `path` was last at before time t and the one it is
// next at after t, or kNoCell when it started (or ends) inside the chain.
std::pair<Cell, Cell> crossing(const Path& path, int t, const Chain& chain, int horizon) {
    auto is_end = [&](Cell x) { return x == chain.end_a || x == chain.end_b; };
    Cell before = kNoCell, after = kNoCell;
    for (int j = t; j >= 0; --j) {
        if (is_end(cell_at(path, j))) {
            before = cell_at(path, j);
            break;
        }
    }
    for (int j = t; j <= horizon; ++j) {
        if (is_end(cell_at(path, j))) {
            after = cell_at(path, j);
            break;
        }
    }
    return {before, after};
}

// First time the path is at `cell` (kForever if never within its length).
int first_visit(const Path& path, Cell cell) {
    for (int j = 0; j < static_cast<int>(path.size()); ++j)
        if (path[j] == cell) return j;
    return kForever;
}

}  // namespace

std::optional<Corridor> find_corridor(SearchContext& ctx, CTNode& node, const Conflict& c) {
    PhaseTimer timer(ctx.stats().time_reasoning_s);
    const Grid& grid = ctx.grid();
    const Instance& inst = ctx.instance();
    Cell inside = kNoCell;
    for (Cell x : {c.u, c.v})
        if (x != kNoCell && in_chain(grid, x)) inside = x;
    if (inside == kNoCell) return std::nullopt;
    const std::optional<Chain> chain = chain_through(grid, inside);
    if (!chain) return std::nullopt;
    auto index_in_chain = [&](Cell x) {  // 1..m, or 0 if not a chain cell
        const auto it = std::find(chain->cells.begin(), chain->cells.end(), x);
        return it == chain->cells.end() ? 0 : static_cast<int>(it - chain->cells.begin()) + 1;
    };
    const Path& p1 = node.path(c.a1);
    const Path& p2 = node.path(c.a2);
    const int horizon = static_cast<int>(std::max(p1.size(), p2.size()));
    auto other_end = [&](Cell e) { return e == chain->end_a ? chain->end_b : chain->end_a; };
    // Where each agent enters and leaves the chain around the conflict; an agent that
    // starts inside and has not left it enters "from" the end opposite its exit.
    auto ends_of = [&](const Path& p, int agent) -> std::pair<Cell, Cell> {
        auto [in, out] = crossing(p, c.t, *chain, horizon);
        if (in == kNoCell && out != kNoCell && index_in_chain(inst.starts[agent]) > 0) in = other_end(out);
        return {in, out};
    };
    const auto [in1, out1] = ends_of(p1, c.a1);
    const auto [in2, out2] = ends_of(p2, c.a2);
    if (in1 == kNoCell || out1 == kNoCell || in1 == out1) return std::nullopt;
    if (in2 != out1 || out2 != in1) return std::nullopt;  // not crossing the other way
    // Both starting inside: a1 must start on the e_0 side of a2 (else they are past
    // each other already and need not meet).
    const int j1 = index_in_chain(inst.starts[c.a1]), j2 = index_in_chain(inst.starts[c.a2]);
    if (j1 > 0 && j2 > 0) {
        const bool e0_is_a = in1 == chain->end_a;
        const int from_e0_1 = e0_is_a ? j1 : static_cast<int>(chain->cells.size()) + 1 - j1;
        const int from_e0_2 = e0_is_a ? j2 : static_cast<int>(chain->cells.size()) + 1 - j2;
        if (from_e0_1 >= from_e0_2) return std::nullopt;
    }
    Corridor r;
    r.a1 = c.a1;
    r.a2 = c.a2;
    r.e0 = in1;
    r.e1 = out1;
    r.length = static_cast<int>(chain->cells.size()) + 1;
    // The chain cell next to each end.
    const Cell x_next_e1 = out1 == chain->end_b ? chain->cells.back() : chain->cells.front();
    const Cell x_next_e0 = in1 == chain->end_b ? chain->cells.back() : chain->cells.front();
    // Lower bounds on the first arrivals (plain distances from the starts) and on an
    // arrival not through the chain.
    // Earliest arrivals under the agents' constraints at this node (lower bounds for
    // every path in the node's subtree).
    const int d1 = ctx.earliest_arrival(node, c.a1, r.e1);
    const int d2 = ctx.earliest_arrival(node, c.a2, r.e0);
    const int b1 = ctx.earliest_arrival(node, c.a1, r.e1, x_next_e1);
    const int b2 = ctx.earliest_arrival(node, c.a2, r.e0, x_next_e0);
    r.range1_end = std::min<long long>(static_cast<long long>(b1) - 1, static_cast<long long>(d2) + r.length);
    r.range2_end = std::min<long long>(static_cast<long long>(b2) - 1, static_cast<long long>(d1) + r.length);
    // Only a split that excludes both current paths makes progress.
    if (first_visit(p1, r.e1) > r.range1_end || first_visit(p2, r.e0) > r.range2_end) return std::nullopt;
    return r;
}

bool classify_corridor(SearchContext& ctx, CTNode& node, Conflict& c) {
    const std::optional<Corridor> r = find_corridor(ctx, node, c);
    if (!r) return false;
    ++ctx.stats().reasoning_found[static_cast<int>(ConflictKind::kCorridor)];
    c.kind = ConflictKind::kCorridor;
    const Cell e0 = r->e0, e1 = r->e1;
    const int end1 = r->range1_end, end2 = r->range2_end;
    const bool cut1 = ctx.mdd(node, c.a1).every_path_hits([&](Cell v, int t) { return v == e1 && t <= end1; });
    const bool cut2 = ctx.mdd(node, c.a2).every_path_hits([&](Cell v, int t) { return v == e0 && t <= end2; });
    const ConflictClass cls = cut1 && cut2   ? ConflictClass::kCardinal
                              : cut1 || cut2 ? ConflictClass::kSemiCardinal
                                             : ConflictClass::kNonCardinal;
    if (cls > c.cls) c.cls = cls;
    return true;
}

const SplitRule& corridor_rule() {
    static const SplitRule rule{
        "corridor", RuleConflict::kVertex,
        "corridor reasoning (Li et al., ICAPS 2020 / AIJ 2021), as proved in reasoning/corridor.hpp: "
        "{range(a_1, e_{m+1}, [0, min(b_1 - 1, t_2 + L)])} | {range(a_2, e_0, [0, min(b_2 - 1, t_1 + L)])}",
        "", true, {}};
    return rule;
}

Split split_corridor(const Corridor& r) {
    return {&corridor_rule(),
            {{Constraint::range(r.a1, r.e1, 0, r.range1_end)}, {Constraint::range(r.a2, r.e0, 0, r.range2_end)}}};
}

Split split_corridor(SearchContext& ctx, CTNode& node, const Conflict& c) {
    const std::optional<Corridor> r = find_corridor(ctx, node, c);
    assert(r);
    return split_corridor(*r);
}

}  // namespace hocbs
