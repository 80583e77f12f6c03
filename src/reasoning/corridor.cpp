// Corridor conflicts: the chain around the conflict, the crossing directions, the
// distances and the range-constraint split (the lemma is in corridor.hpp).
#include "reasoning/corridor.hpp"

#include <algorithm>
#include <cassert>
#include <deque>

namespace hocbs {

namespace {

bool in_chain(const Grid& grid, Cell v) {
    return grid.is_free(v) && grid.neighbours(v).size() == 2;
}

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

int index_in(const Chain& chain, Cell x) {  // 1..m, or 0 if not a chain cell
    const auto it = std::find(chain.cells.begin(), chain.cells.end(), x);
    return it == chain.cells.end() ? 0 : static_cast<int>(it - chain.cells.begin()) + 1;
}

// The target corridor of corridor.hpp with `holder`'s goal in `chain` and `passer`
// crossing it toward the end `holder` last arrives from, if its split excludes both
// current paths.
std::optional<Corridor> target_corridor(SearchContext& ctx, CTNode& node, const Chain& chain,
                                        int passer, int holder) {
    const Instance& inst = ctx.instance();
    const Cell g = inst.goals[holder];
    const int j = index_in(chain, g);
    if (j == 0) return std::nullopt;
    const Path& ph = node.path(holder);
    const int l = path_cost(ph, g);
    if (l == 0) return std::nullopt;
    const int m = static_cast<int>(chain.cells.size());
    // The side a_h last arrives from is f's side; x_{j-1} is g's neighbour on the other.
    const Cell from = cell_at(ph, l - 1);
    const Cell toward_a = j == 1 ? chain.end_a : chain.cells[j - 2];
    const Cell toward_b = j == m ? chain.end_b : chain.cells[j];
    if (from != toward_a && from != toward_b) return std::nullopt;
    const bool f_is_a = from == toward_a;
    const Cell f = f_is_a ? chain.end_a : chain.end_b;
    const Cell behind = f_is_a ? toward_b : toward_a;
    const Cell next_to_f = f_is_a ? chain.cells.front() : chain.cells.back();
    const int k = f_is_a ? j : m + 1 - j;
    // a_p must not start between g and f (g included).
    const int s = index_in(chain, inst.starts[passer]);
    if (s > 0 && (f_is_a ? s <= j : s >= j)) return std::nullopt;
    const int b = ctx.earliest_arrival(node, passer, f, next_to_f);
    if (static_cast<long long>(first_visit(node.path(passer), f)) > static_cast<long long>(b) - 1)
        return std::nullopt;
    const long long t = ctx.earliest_arrival(node, passer, f);
    // c: a lower bound on a_h's last arrival at g from x_{j-1} after a_p passed. If a_h
    // does not start in L = the cells between g and the other end e, it must have been
    // at e first (corridor.hpp), j_e moves from g; otherwise it may wait in L.
    const Cell e = f_is_a ? chain.end_b : chain.end_a;
    const int j_e = f_is_a ? m + 1 - j : j;
    const int h_start = index_in(chain, inst.starts[holder]);
    const bool starts_in_l = h_start > 0 && (f_is_a ? h_start > j : h_start < j);
    const long long c = starts_in_l
                            ? static_cast<long long>(ctx.earliest_arrival(node, holder, behind)) + 1
                            : static_cast<long long>(ctx.earliest_arrival(node, holder, e)) + j_e;
    const long long min_cost = std::min(c, t + k + 1);
    if (l >= min_cost) return std::nullopt;
    Corridor r;
    r.a1 = passer;
    r.a2 = holder;
    r.e0 = g;
    r.e1 = f;
    r.length = k;
    // No arrival but through the chain (b unreachable): off f for good, which the low
    // level treats as a block for good rather than a range it would search to its end.
    r.range1_end = b >= DistanceTable::kUnreachable ? kForever : b - 1;
    r.target = true;
    r.min_cost2 = static_cast<int>(min_cost);
    // The chain from e to f, with g at x_j (k = m + 1 - j moves from f).
    r.chain.push_back(e);
    if (f_is_a) {
        r.chain.insert(r.chain.end(), chain.cells.rbegin(), chain.cells.rend());
    } else {
        r.chain.insert(r.chain.end(), chain.cells.begin(), chain.cells.end());
    }
    r.chain.push_back(f);
    r.j = m + 1 - k;
    return r;
}

// The ranges of the corridor split for r (a1 crossing r.e0 -> r.e1, a2 back, r.length
// moves), whose last moves into e1 and e0 come from before_e1 and before_e0: from
// earliest arrivals under the agents' constraints at this node (lower bounds for every
// path in the node's subtree), with and without that last move. False when the split
// would not exclude both current paths (only then does it make progress).
bool set_ranges(SearchContext& ctx, CTNode& node, Corridor& r, Cell before_e1, Cell before_e0) {
    const long long d1 = ctx.earliest_arrival(node, r.a1, r.e1);
    const long long d2 = ctx.earliest_arrival(node, r.a2, r.e0);
    const long long b1 = ctx.earliest_arrival(node, r.a1, r.e1, before_e1);
    const long long b2 = ctx.earliest_arrival(node, r.a2, r.e0, before_e0);
    r.range1_end = static_cast<int>(std::min(b1 - 1, d2 + r.length));
    r.range2_end = static_cast<int>(std::min(b2 - 1, d1 + r.length));
    return first_visit(node.path(r.a1), r.e1) <= r.range1_end &&
           first_visit(node.path(r.a2), r.e0) <= r.range2_end;
}

// The pseudo-corridor of corridor.hpp (the corridor lemma with no chain cells, on
// the edge e_0 - e_1 the two agents cross in opposite directions), if both MDDs are
// single cells around the crossing and the split excludes both current paths.
std::optional<Corridor> pseudo_corridor(SearchContext& ctx, CTNode& node, const Conflict& c) {
    if (c.t == 0) return std::nullopt;
    const Path& p1 = node.path(c.a1);
    const Path& p2 = node.path(c.a2);
    const int t = c.t;
    // a1 crosses e0 -> e1, a2 crosses e1 -> e0; `last` is the last time step whose
    // cells the MDDs must pin down.
    Cell e0 = kNoCell, e1 = kNoCell;
    int last = t;
    if (c.type == ConflictType::kVertex) {
        // a1: x -> v -> y and a2: y -> v -> x around the vertex v at t (neither done).
        if (static_cast<int>(p1.size()) <= t + 1 || static_cast<int>(p2.size()) <= t + 1)
            return std::nullopt;
        const Cell v = c.u, x = p1[t - 1], y = p1[t + 1];
        if (x == v || y == v || x == y || p2[t - 1] != y || p2[t + 1] != x) return std::nullopt;
        e0 = v;
        e1 = y;
        last = t + 1;
    } else {
        e0 = c.u;  // a1 moves u -> v at t, a2 v -> u
        e1 = c.v;
    }
    const Mdd& m1 = ctx.mdd(node, c.a1);
    const Mdd& m2 = ctx.mdd(node, c.a2);
    for (int s = t - 1; s <= last; ++s) {
        if (!m1.singleton_at(cell_at(p1, s), s) || !m2.singleton_at(cell_at(p2, s), s))
            return std::nullopt;
    }
    Corridor r;
    r.a1 = c.a1;
    r.a2 = c.a2;
    r.e0 = e0;
    r.e1 = e1;
    r.length = 1;
    r.pseudo = true;
    r.chain = {e0, e1};
    if (!set_ranges(ctx, node, r, e0, e1)) return std::nullopt;
    return r;
}

// The corridor or target corridor in the chain of degree-2 cells at the conflict.
std::optional<Corridor> chain_corridor(SearchContext& ctx, CTNode& node, const Conflict& c) {
    const Grid& grid = ctx.grid();
    const Instance& inst = ctx.instance();
    Cell inside = kNoCell;
    for (Cell x : {c.u, c.v})
        if (x != kNoCell && in_chain(grid, x)) inside = x;
    if (inside == kNoCell) return std::nullopt;
    const std::optional<Chain> chain = chain_through(grid, inside);
    if (!chain) return std::nullopt;
    const Path& p1 = node.path(c.a1);
    const Path& p2 = node.path(c.a2);
    const int horizon = static_cast<int>(std::max(p1.size(), p2.size()));
    auto other_end = [&](Cell e) { return e == chain->end_a ? chain->end_b : chain->end_a; };
    // Where each agent enters and leaves the chain around the conflict; an agent that
    // starts inside and has not left it enters "from" the end opposite its exit.
    auto ends_of = [&](const Path& p, int agent) -> std::pair<Cell, Cell> {
        auto [in, out] = crossing(p, c.t, *chain, horizon);
        if (in == kNoCell && out != kNoCell && index_in(*chain, inst.starts[agent]) > 0)
            in = other_end(out);
        return {in, out};
    };
    const auto [in1, out1] = ends_of(p1, c.a1);
    const auto [in2, out2] = ends_of(p2, c.a2);
    if (in1 == kNoCell || out1 == kNoCell || in1 == out1 || in2 != out1 || out2 != in1) {
        // Not two crossings the other way: perhaps one agent's goal is in the chain.
        for (const bool second_holds : {true, false}) {
            if (std::optional<Corridor> r = target_corridor(
                    ctx, node, *chain, second_holds ? c.a1 : c.a2, second_holds ? c.a2 : c.a1))
                return r;
        }
        return std::nullopt;
    }
    // Both starting inside: a1 must start on the e_0 side of a2 (else they are past
    // each other already and need not meet).
    const int j1 = index_in(*chain, inst.starts[c.a1]), j2 = index_in(*chain, inst.starts[c.a2]);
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
    if (!set_ranges(ctx, node, r, x_next_e1, x_next_e0)) return std::nullopt;
    r.chain.push_back(in1);
    if (in1 == chain->end_a) {
        r.chain.insert(r.chain.end(), chain->cells.begin(), chain->cells.end());
    } else {
        r.chain.insert(r.chain.end(), chain->cells.rbegin(), chain->cells.rend());
    }
    r.chain.push_back(out1);
    return r;
}

}  // namespace

std::optional<Corridor> find_corridor(SearchContext& ctx, CTNode& node, const Conflict& c) {
    PhaseTimer timer(ctx.stats().time_reasoning_s);
    if (std::optional<Corridor> r = chain_corridor(ctx, node, c)) return r;
    if (ctx.config().pseudo_corridor) return pseudo_corridor(ctx, node, c);
    return std::nullopt;
}

bool classify_corridor(SearchContext& ctx, CTNode& node, Conflict& c) {
    const std::optional<Corridor> r = find_corridor(ctx, node, c);
    if (!r) return false;
    ++ctx.stats().reasoning_found[static_cast<int>(ConflictKind::kCorridor)];
    c.kind = ConflictKind::kCorridor;
    const Cell e0 = r->e0, e1 = r->e1;
    const int end1 = r->range1_end, end2 = r->range2_end;
    const int p = r->a1, h = r->a2;  // the conflict's agents, in the corridor's roles
    const bool cut1 =
        ctx.mdd(node, p).every_path_hits([&](Cell v, int t) { return v == e1 && t <= end1; });
    // A target corridor's length child is below a_h's cost (else it is not used).
    const bool cut2 = r->target || ctx.mdd(node, h).every_path_hits(
                                       [&](Cell v, int t) { return v == e0 && t <= end2; });
    const ConflictClass cls = cut1 && cut2   ? ConflictClass::kCardinal
                              : cut1 || cut2 ? ConflictClass::kSemiCardinal
                                             : ConflictClass::kNonCardinal;
    if (cls > c.cls) c.cls = cls;
    return true;
}

const SplitRule& corridor_rule() {
    static const SplitRule rule{"corridor",
                                RuleConflict::kVertex,
                                "corridor reasoning (Li et al., ICAPS 2020 / AIJ 2021), as proved "
                                "in reasoning/corridor.hpp: "
                                "{range(a_1, e_{m+1}, [0, min(b_1 - 1, t_2 + L)])} | {range(a_2, "
                                "e_0, [0, min(b_2 - 1, t_1 + L)])}",
                                {"corridor_no_double_violation", "corridor_split_complete",
                                 "corridor_split_loses_no_solution", "corridor_split_excludes"},
                                true,
                                {},
                                true};
    return rule;
}

const SplitRule& pseudo_corridor_rule() {
    static const SplitRule rule{
        "pseudo_corridor",
        RuleConflict::kVertex,
        "pseudo-corridor (CBSH2-RTC's name; the corridor lemma of reasoning/corridor.hpp with no "
        "chain "
        "cells, L = 1): {range(a_1, e_1, [0, min(b_1 - 1, t_2 + 1)])} | {range(a_2, e_0, [0, "
        "min(b_2 - 1, t_1 + 1)])}",
        {"pseudo_corridor_split_complete", "pseudo_corridor_split_explicit"},
        true,
        {},
        true};
    return rule;
}

const SplitRule& target_corridor_rule() {
    static const SplitRule rule{
        "target_corridor",
        RuleConflict::kVertex,
        "target corridor (a goal inside the chain), as proved in reasoning/corridor.hpp: "
        "{range(a_p, f, [0, b - 1])} | {length(a_h) >= min(c, t + k + 1)}",
        {"target_corridor_core", "target_corridor_split_complete",
         "target_corridor_split_loses_no_solution", "target_corridor_split_excludes"},
        true,
        {},
        true};
    return rule;
}

Split split_corridor(const Corridor& r) {
    SplitWitness w;
    w.chains = {{"chain", r.chain}};
    if (r.target) {
        w.agents = {{"ap", r.a1}, {"ah", r.a2}};
        w.numbers = {{"j", r.j}};
        return {&target_corridor_rule(),
                {{Constraint::range(r.a1, r.e1, 0, r.range1_end)},
                 {Constraint::length_min(r.a2, r.e0, r.min_cost2 - 1)}},
                std::move(w)};
    }
    w.agents = {{"a1", r.a1}, {"a2", r.a2}};
    return {r.pseudo ? &pseudo_corridor_rule() : &corridor_rule(),
            {{Constraint::range(r.a1, r.e1, 0, r.range1_end)},
             {Constraint::range(r.a2, r.e0, 0, r.range2_end)}},
            std::move(w)};
}

Split split_corridor(SearchContext& ctx, CTNode& node, const Conflict& c) {
    const std::optional<Corridor> r = find_corridor(ctx, node, c);
    assert(r);
    return split_corridor(*r);
}

}  // namespace hocbs
