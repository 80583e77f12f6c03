// Generalised rectangles: the area, the entries, the barriers, the crossing condition
// and the split (see generalised_rectangle.hpp for the argument).
#include "reasoning/generalised_rectangle.hpp"

#include <algorithm>
#include <cassert>

namespace hocbs {

namespace {

// Areas grow at most to this many cells (any subset of cells with d_1 = d_2 is an
// area, so stopping early is sound; it bounds the crossing search).
constexpr std::size_t kMaxArea = 2048;

// The area index of every cell of the map (-1 outside the area), reused between calls
// and cleared by the guard that filled it.
std::vector<int>& area_index(int num_cells) {
    thread_local std::vector<int> index;
    if (index.size() != static_cast<std::size_t>(num_cells))
        index.assign(static_cast<std::size_t>(num_cells), -1);
    return index;
}

struct IndexGuard {
    std::vector<int>& index;
    const std::vector<Cell>& cells;
    ~IndexGuard() {
        for (Cell v : cells) index[static_cast<std::size_t>(v)] = -1;
    }
};

// Position of v in the sorted level `cells`, or -1.
int position(std::span<const Cell> cells, Cell v) {
    const auto it = std::lower_bound(cells.begin(), cells.end(), v);
    return it != cells.end() && *it == v ? static_cast<int>(it - cells.begin()) : -1;
}

}  // namespace

GrFrame::GrFrame(const Grid& grid, std::span<const Cell> area, std::span<const int> tau_,
                 std::span<const int> index)
    : tau(tau_) {
    const std::size_t n = area.size();
    if (n == 0) return;
    tmin = *std::min_element(tau.begin(), tau.end());
    tmax = *std::max_element(tau.begin(), tau.end());
    order.resize(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return tau[x] < tau[y]; });
    succ_begin.resize(n + 1);
    for (std::size_t k = 0; k < n; ++k) {
        succ_begin[k] = succ.size();
        for (Cell w : grid.neighbours(area[k])) {
            const int j = index[static_cast<std::size_t>(w)];
            if (j >= 0 && tau[static_cast<std::size_t>(j)] == tau[k] + 1)
                succ.push_back(static_cast<std::size_t>(j));
        }
    }
    succ_begin[n] = succ.size();
}

std::vector<char> GrFrame::reach(const std::vector<char>& entry) const {
    std::vector<char> from(order.size(), 0);
    for (std::size_t k : order) {
        if (entry[k]) from[k] = 1;
        if (from[k])
            for (std::size_t j : successors(k)) from[j] = 1;
    }
    return from;
}

std::vector<char> gr_ends_apart(const Grid& grid, std::span<const Cell> area,
                                std::span<const int> tau, std::span<const int> index,
                                const std::vector<char>& entry, const std::vector<char>& entry_o,
                                const std::vector<char>& barrier_o) {
    const GrFrame frame(grid, area, tau, index);
    return gr_ends_apart(frame, entry, frame.reach(entry), entry_o, frame.reach(entry_o),
                         barrier_o);
}

std::vector<char> gr_ends_apart(const GrFrame& frame, const std::vector<char>& entry,
                                const std::vector<char>& use, const std::vector<char>& entry_o,
                                const std::vector<char>& reach_o,
                                const std::vector<char>& barrier_o) {
    const std::size_t n = frame.order.size();
    std::vector<char> apart(n, 0);
    if (n == 0) return apart;
    const std::span<const int> tau = frame.tau;
    const std::vector<std::size_t>& order = frame.order;
    const int tmin = frame.tmin, tmax = frame.tmax;
    // The cells the paths can use: reachable in step from an entry; for the other
    // agent, also reaching one of its barrier cells.
    std::vector<char> use_o = reach_o;
    {
        std::vector<char> to(n, 0);
        for (auto it = order.rbegin(); it != order.rend(); ++it) {
            const std::size_t k = *it;
            if (barrier_o[k]) to[k] = 1;
            if (!to[k])
                for (std::size_t j : frame.successors(k)) to[k] = to[k] || to[j];
        }
        for (std::size_t k = 0; k < n; ++k) use_o[k] = use_o[k] && to[k];
    }
    // Per level, each agent's usable cells and their positions in that list.
    const auto levels = static_cast<std::size_t>(tmax - tmin + 1);
    std::vector<std::vector<std::size_t>> list(levels), list_o(levels);
    std::vector<int> pos(n, -1), pos_o(n, -1);
    int last_entry_o = tmin - 1;  // the latest time the other agent's path can begin
    for (std::size_t k : order) {
        const auto l = static_cast<std::size_t>(tau[k] - tmin);
        if (use[k]) pos[k] = static_cast<int>(list[l].size()), list[l].push_back(k);
        if (use_o[k]) {
            pos_o[k] = static_cast<int>(list_o[l].size()), list_o[l].push_back(k);
            if (entry_o[k]) last_entry_o = std::max(last_entry_o, tau[k]);
        }
    }
    // A joint search over time. Each agent is before its path (state 0) or at a cell of
    // its level's list (2 + position); the other agent can also be after its path (1,
    // having reached a barrier cell). The two are never at the same cell. The first
    // agent's path can end wherever it is: a cell is "apart" when it is reached while
    // the other agent can still complete its path.
    constexpr int kBefore = 0, kAfter = 1;
    auto level_list = [&](bool other, int t) -> const std::vector<std::size_t>* {
        if (t < tmin || t > tmax) return nullptr;
        const auto l = static_cast<std::size_t>(t - tmin);
        return other ? &list_o[l] : &list[l];
    };
    auto width = [&](bool other, int t) {
        const auto* l = level_list(other, t);
        return 2 + (l ? static_cast<int>(l->size()) : 0);
    };
    auto next_states = [&](bool other, int t, int s, std::vector<int>& out) {
        out.clear();
        const std::vector<char>& e = other ? entry_o : entry;
        const std::vector<char>& u = other ? use_o : use;
        const std::vector<int>& p = other ? pos_o : pos;
        if (s == kBefore) {
            out.push_back(kBefore);
            if (const auto* l = level_list(other, t + 1))
                for (std::size_t k : *l)
                    if (e[k]) out.push_back(2 + p[k]);
        } else if (s == kAfter) {
            out.push_back(kAfter);
        } else {
            const std::size_t k = (*level_list(other, t))[static_cast<std::size_t>(s - 2)];
            if (other && barrier_o[k]) out.push_back(kAfter);
            for (std::size_t j : frame.successors(k))
                if (u[j]) out.push_back(2 + p[j]);
        }
    };
    std::vector<char> cur(4, 0), next;
    cur[kBefore * 2 + kBefore] = 1;
    std::vector<int> n1, n2;
    for (int t = tmin - 1; t <= tmax; ++t) {
        const int w1 = width(false, t), w2 = width(true, t);
        const int v1 = width(false, t + 1), v2 = width(true, t + 1);
        const std::vector<std::size_t>* l1 = level_list(false, t + 1);
        const std::vector<std::size_t>* l2 = level_list(true, t + 1);
        next.assign(static_cast<std::size_t>(v1) * static_cast<std::size_t>(v2), 0);
        bool any = false;
        for (int x = 0; x < w1; ++x) {
            if (x == kAfter) continue;
            bool have = false;
            for (int y = 0; y < w2 && !have; ++y)
                have = cur[static_cast<std::size_t>(x) * static_cast<std::size_t>(w2) +
                           static_cast<std::size_t>(y)];
            if (!have) continue;
            next_states(false, t, x, n1);
            for (int y = 0; y < w2; ++y) {
                if (!cur[static_cast<std::size_t>(x) * static_cast<std::size_t>(w2) +
                         static_cast<std::size_t>(y)])
                    continue;
                next_states(true, t, y, n2);
                for (int x2 : n1)
                    for (int y2 : n2) {
                        if (x2 >= 2 && y2 >= 2 &&
                            (*l1)[static_cast<std::size_t>(x2 - 2)] ==
                                (*l2)[static_cast<std::size_t>(y2 - 2)])
                            continue;  // the same cell at the same time: they meet
                        next[static_cast<std::size_t>(x2) * static_cast<std::size_t>(v2) +
                             static_cast<std::size_t>(y2)] = 1;
                        any = true;
                        // The first path ends here while the other can still complete.
                        if (x2 >= 2 && (y2 != kBefore || t + 1 < last_entry_o))
                            apart[(*l1)[static_cast<std::size_t>(x2 - 2)]] = 1;
                    }
            }
        }
        if (!any) break;
        cur.swap(next);
    }
    for (std::size_t k = 0; k < n; ++k) apart[k] = apart[k] ? 2 : use[k] ? 1 : 0;
    return apart;
}

bool gr_paths_must_meet(const Grid& grid, std::span<const Cell> area, std::span<const int> tau,
                        std::span<const int> index, const std::vector<char>& entry1,
                        const std::vector<char>& barrier1, const std::vector<char>& entry2,
                        const std::vector<char>& barrier2) {
    const std::vector<char> apart = gr_ends_apart(grid, area, tau, index, entry1, entry2, barrier2);
    for (std::size_t k = 0; k < area.size(); ++k)
        if (barrier1[k] && apart[k] == 2) return false;
    return true;
}

std::optional<GeneralisedRectangle> find_generalised_rectangle(SearchContext& ctx, CTNode& node,
                                                               const Conflict& c) {
    if (c.type != ConflictType::kVertex) return std::nullopt;
    const Mdd& m1 = ctx.mdd(node, c.a1);
    const Mdd& m2 = ctx.mdd(node, c.a2);
    PhaseTimer timer(ctx.stats().time_reasoning_s);
    const Grid& grid = ctx.grid();
    if (c.t > m1.cost() || c.t > m2.cost()) return std::nullopt;
    const std::vector<int>& d1 = ctx.distances_from_start(c.a1);
    const std::vector<int>& d2 = ctx.distances_from_start(c.a2);
    auto at = [](const std::vector<int>& d, Cell v) { return d[static_cast<std::size_t>(v)]; };
    if (at(d1, c.u) != c.t || at(d2, c.u) != c.t) return std::nullopt;
    // The area: from the conflict cell over cells both MDDs visit at tau = d_1 = d_2.
    std::vector<int>& index = area_index(grid.num_cells());
    std::vector<Cell> area{c.u};
    const IndexGuard guard{index, area};
    index[static_cast<std::size_t>(c.u)] = 0;
    for (std::size_t q = 0; q < area.size() && area.size() < kMaxArea; ++q) {
        for (Cell w : grid.neighbours(area[q])) {
            if (index[static_cast<std::size_t>(w)] >= 0) continue;
            const int tw = at(d1, w);
            if (tw != at(d2, w) || !m1.contains(w, tw) || !m2.contains(w, tw)) continue;
            index[static_cast<std::size_t>(w)] = static_cast<int>(area.size());
            area.push_back(w);
            if (area.size() >= kMaxArea) break;
        }
    }
    const std::size_t n = area.size();
    if (n < 2) return std::nullopt;
    std::vector<int> tau(n);
    for (std::size_t k = 0; k < n; ++k) tau[k] = at(d1, area[k]);
    const Instance& inst = ctx.instance();
    auto entries = [&](const std::vector<int>& d, Cell start) {
        std::vector<char> e(n, 0);
        for (std::size_t k = 0; k < n; ++k) {
            if (area[k] == start) e[k] = 1;
            for (Cell y : grid.neighbours(area[k]))
                if (index[static_cast<std::size_t>(y)] < 0 && at(d, y) + 1 == tau[k]) e[k] = 1;
        }
        return e;
    };
    // Where an MDD path in step in the area stops being so: it is at its goal for good
    // (the last level), or some move leaves the area, waits, or steps back in tau.
    auto exits = [&](const Mdd& m) {
        std::vector<char> b(n, 0);
        for (std::size_t k = 0; k < n; ++k) {
            const int t = tau[k];
            if (t >= m.cost()) {
                b[k] = 1;
                continue;
            }
            const std::span<const Cell> here = m.level(t), there = m.level(t + 1);
            const int i = position(here, area[k]);
            assert(i >= 0);
            for (int j : m.child_indices(t, i)) {
                const Cell w = there[static_cast<std::size_t>(j)];
                const int wi = index[static_cast<std::size_t>(w)];
                if (wi < 0 || w == area[k] || tau[static_cast<std::size_t>(wi)] != t + 1) {
                    b[k] = 1;
                    break;
                }
            }
        }
        return b;
    };
    const std::vector<char> e1 = entries(d1, inst.starts[static_cast<std::size_t>(c.a1)]);
    const std::vector<char> e2 = entries(d2, inst.starts[static_cast<std::size_t>(c.a2)]);
    const std::vector<char> b1 = exits(m1);
    const std::vector<char> b2 = exits(m2);
    // The barriers. Given the other agent's barrier, the largest barrier of an agent
    // that satisfies the crossing condition is the set of cells its in-step paths reach
    // only where they must have met the other's (gr_ends_apart). Starting from one
    // agent's MDD exits, the other's barrier is made largest, then the first's again;
    // both orders are tried.
    const GrFrame frame(grid, area, tau, index);
    const std::vector<char> r1 = frame.reach(e1), r2 = frame.reach(e2);
    auto safe = [&](const std::vector<char>& e, const std::vector<char>& r,
                    const std::vector<char>& e_o, const std::vector<char>& r_o,
                    const std::vector<char>& b_o) {
        std::vector<char> b = gr_ends_apart(frame, e, r, e_o, r_o, b_o);
        for (char& x : b) x = x == 1;
        return b;
    };
    auto hits = [&](const Path& p, const std::vector<char>& b) {
        for (std::size_t k = 0; k < n; ++k)
            if (b[k] && cell_at(p, tau[k]) == area[k]) return true;
        return false;
    };
    auto cuts = [&](const Mdd& m, const std::vector<char>& b) {
        return m.every_path_hits([&](Cell v, int t) {
            const int k = index[static_cast<std::size_t>(v)];
            return k >= 0 && b[static_cast<std::size_t>(k)] &&
                   tau[static_cast<std::size_t>(k)] == t;
        });
    };
    const Path& p1 = node.path(c.a1);
    const Path& p2 = node.path(c.a2);
    std::optional<GeneralisedRectangle> best;
    std::size_t best_size = 0;
    for (int first = 1; first <= 2; ++first) {
        // Each child must exclude the current path of its agent (checked as soon as the
        // barrier is known: the other one is not computed for nothing).
        std::vector<char> B1, B2;
        if (first == 1) {
            B2 = safe(e2, r2, e1, r1, b1);
            if (!hits(p2, B2)) continue;
            B1 = safe(e1, r1, e2, r2, B2);
            if (!hits(p1, B1)) continue;
        } else {
            B1 = safe(e1, r1, e2, r2, b2);
            if (!hits(p1, B1)) continue;
            B2 = safe(e2, r2, e1, r1, B1);
            if (!hits(p2, B2)) continue;
        }
        assert(gr_paths_must_meet(grid, area, tau, index, e1, B1, e2, B2));
        const int cut = int{cuts(m1, B1)} + int{cuts(m2, B2)};
        const ConflictClass cls = cut == 2   ? ConflictClass::kCardinal
                                  : cut == 1 ? ConflictClass::kSemiCardinal
                                             : ConflictClass::kNonCardinal;
        std::size_t size = 0;
        for (std::size_t k = 0; k < n; ++k) size += static_cast<std::size_t>(B1[k] + B2[k]);
        if (best && (cls < best->cls || (cls == best->cls && size <= best_size))) continue;
        GeneralisedRectangle r;
        r.a1 = c.a1;
        r.a2 = c.a2;
        for (std::size_t k = 0; k < n; ++k) {
            if (B1[k]) r.barrier1.emplace_back(area[k], tau[k]);
            if (B2[k]) r.barrier2.emplace_back(area[k], tau[k]);
        }
        r.cls = cls;
        best = std::move(r);
        best_size = size;
    }
    if (!best) return std::nullopt;
    best->area = area;  // a copy: the guard clears the index from `area`
    return best;
}

bool generalised_rectangle_applies(const Conflict& c) {
    // Non-cardinal conflicts only (after rectangle reasoning): on movingai-100 samples a
    // GR in place of a semi-cardinal or cardinal conflict cost CT nodes, even when the GR
    // was cardinal (docs/RESULTS.md); CBSH2-RTC likewise leaves cardinal conflicts alone.
    return c.type == ConflictType::kVertex && c.cls == ConflictClass::kNonCardinal;
}

bool classify_generalised_rectangle(SearchContext& ctx, CTNode& node, Conflict& c) {
    if (!generalised_rectangle_applies(c)) return false;
    const std::optional<GeneralisedRectangle> r = find_generalised_rectangle(ctx, node, c);
    // A box rectangle gives way only to a GR of a higher class.
    if (!r || (c.kind != ConflictKind::kStandard && r->cls == c.cls)) return false;
    ++ctx.stats().reasoning_found[static_cast<int>(ConflictKind::kGeneralisedRectangle)];
    c.kind = ConflictKind::kGeneralisedRectangle;
    c.cls = r->cls;
    return true;
}

const SplitRule& generalised_rectangle_rule() {
    static const SplitRule rule{
        "generalised_rectangle",
        RuleConflict::kVertex,
        "generalised rectangle (the idea of CBSH2-RTC's GR, Li et al. AIJ 2021) on an area "
        "where both agents' start distances agree, with the crossing condition checked by "
        "search: {vertex(a_1, b, tau b) : b in B_1} | {vertex(a_2, b, tau b) : b in B_2}",
        {"gr_walk_back", "gr_split_complete", "gr_split_loses_no_solution"},
        true,
        {},
        true};
    return rule;
}

Split split_generalised_rectangle(const GeneralisedRectangle& r) {
    Split split{&generalised_rectangle_rule(), {}, {}};
    split.witness.agents = {{"a1", r.a1}, {"a2", r.a2}};
    split.witness.chains = {{"area", r.area}};
    std::vector<Constraint> first, second;
    for (const auto& [b, t] : r.barrier1) first.push_back(Constraint::vertex(r.a1, b, t));
    for (const auto& [b, t] : r.barrier2) second.push_back(Constraint::vertex(r.a2, b, t));
    split.children.push_back(std::move(first));
    split.children.push_back(std::move(second));
    return split;
}

Split split_generalised_rectangle(SearchContext& ctx, CTNode& node, const Conflict& c) {
    const std::optional<GeneralisedRectangle> r = find_generalised_rectangle(ctx, node, c);
    assert(r);
    return split_generalised_rectangle(*r);
}

}  // namespace hocbs
