// Rectangle conflicts: entrances/exits from MDD singletons, the geometric conditions,
// the barriers and the split (see rectangle.hpp for the argument).
#include "reasoning/rectangle.hpp"

#include <algorithm>
#include <cassert>
#include <cstdlib>

namespace hocbs {

namespace {

struct Candidate {
    Cell cell;
    int t;
};

// At most this many entrances and exits per agent are tried (the earliest entrances
// and the latest exits, which give the largest rectangles).
constexpr std::size_t kMaxCandidates = 6;

// Singletons of `mdd` on the Manhattan-optimal stretch of `path` that ends at (v, t):
// entrances (before t, walking back while every step approaches v).
std::vector<Candidate> entrances(const Grid& grid, const Path& path, const Mdd& mdd, Cell v,
                                 int t) {
    std::vector<Candidate> out;
    for (int j = t; j >= 0; --j) {
        if (grid.manhattan(cell_at(path, j), v) != t - j) break;
        if (mdd.singleton_at(cell_at(path, j), j)) out.push_back({cell_at(path, j), j});
    }
    std::reverse(out.begin(), out.end());  // earliest first
    if (out.size() > kMaxCandidates) out.resize(kMaxCandidates);
    return out;
}

// Exits: singletons after t on the Manhattan-optimal stretch that starts at (v, t),
// up to the agent's arrival at its goal.
std::vector<Candidate> exits(const Grid& grid, const Path& path, const Mdd& mdd, Cell v, int t) {
    std::vector<Candidate> out;
    for (int j = t; j <= mdd.cost(); ++j) {
        if (grid.manhattan(v, cell_at(path, j)) != j - t) break;
        if (mdd.singleton_at(cell_at(path, j), j)) out.push_back({cell_at(path, j), j});
    }
    std::reverse(out.begin(), out.end());  // latest first
    if (out.size() > kMaxCandidates) out.resize(kMaxCandidates);
    return out;
}

int sign(int x) { return (x > 0) - (x < 0); }

// The cells a barrier forbids: cell(d) at time t_end - d (constraint.hpp), for d from
// 0 to `last`. Computed on demand: this runs for every box of every vertex conflict
// classified, so it allocates nothing.
struct BarrierCells {
    const Grid& grid;
    int t_end = 0, last = -1, dx = 0, dy = 0;
    Point to;
    BarrierCells(const Grid& g, const Constraint& b) : grid(g), t_end(b.t) {
        const Point from = grid.point(b.cell);
        to = grid.point(b.cell2);
        dx = (from.x > to.x) - (from.x < to.x), dy = (from.y > to.y) - (from.y < to.y);
        const int len = std::abs(from.x - to.x) + std::abs(from.y - to.y);
        last = std::min(len, t_end);
    }
    Cell cell(int d) const { return grid.cell(to.x + d * dx, to.y + d * dy); }
    bool forbids(Cell v, int t) const {
        const int d = t_end - t;
        return d >= 0 && d <= last && cell(d) == v;
    }
};

// Does the barrier forbid a cell of the agent's path (which stays at its last cell)?
bool cuts_path(const Grid& grid, const Path& path, const Constraint& barrier) {
    const BarrierCells b(grid, barrier);
    for (int d = 0; d <= b.last; ++d)
        if (cell_at(path, b.t_end - d) == b.cell(d)) return true;
    return false;
}

// Does the barrier forbid a cell of every path of the MDD (so it raises the cost)?
bool cuts_mdd(const Grid& grid, const Mdd& mdd, const Constraint& barrier) {
    const BarrierCells b(grid, barrier);
    return mdd.every_path_hits([&](Cell v, int t) { return b.forbids(v, t); });
}

// The rectangle of entrance/exit pairs (s1, g1) for a1 and (s2, g2) for a2, if they
// form one.
// An entrance/exit pair of one agent whose segment is Manhattan-optimal, with the
// cells' coordinates.
struct Segment {
    Candidate s, g;
    Point ps, pg;
};

std::vector<Segment> segments(const Grid& grid, const std::vector<Candidate>& S,
                              const std::vector<Candidate>& G) {
    std::vector<Segment> out;
    for (const Candidate& s : S) {
        const Point ps = grid.point(s.cell);
        for (const Candidate& g : G) {
            const Point pg = grid.point(g.cell);
            if (std::abs(ps.x - pg.x) + std::abs(ps.y - pg.y) == g.t - s.t)
                out.push_back({s, g, ps, pg});
        }
    }
    return out;
}

// The frame of a rectangle: the quadrant direction (sx, sy), the in-step offset c (an
// agent in step is at normalised cell w at time c + w.x + w.y), the box R = [Rs, Rg]
// in normalised coordinates, and which agent crosses R's columns.
struct Frame {
    int sx = 1, sy = 1, c = 0;
    Point Rs, Rg;
    bool a1_horizontal = true;
};

std::optional<Rectangle> make_rectangle(const Grid& grid, int a1, int a2, const Segment& seg1,
                                        const Segment& seg2, bool cardinal_only, Frame& frame) {
    const Candidate s1 = seg1.s, g1 = seg1.g, s2 = seg2.s, g2 = seg2.g;
    const Point ps1 = seg1.ps, pg1 = seg1.pg, ps2 = seg2.ps, pg2 = seg2.pg;
    // A quadrant direction (sx, sy) both segments are monotone in.
    const int dx1 = sign(pg1.x - ps1.x), dx2 = sign(pg2.x - ps2.x);
    const int dy1 = sign(pg1.y - ps1.y), dy2 = sign(pg2.y - ps2.y);
    if (dx1 * dx2 < 0 || dy1 * dy2 < 0) return std::nullopt;
    const int sx = dx1 != 0 ? dx1 : (dx2 != 0 ? dx2 : 1);
    const int sy = dy1 != 0 ? dy1 : (dy2 != 0 ? dy2 : 1);
    // Normalised coordinates: both move toward larger x' and y'.
    auto norm = [&](Point p) { return Point{sx * p.x, sy * p.y}; };
    const Point S1 = norm(ps1), G1 = norm(pg1), S2 = norm(ps2), G2 = norm(pg2);
    // In step: each reaches every cell w of the box at time c + w'.x + w'.y.
    const int c = s1.t - S1.x - S1.y;
    if (s2.t - S2.x - S2.y != c) return std::nullopt;
    // Roles: h crosses the box's columns (left border to right), w its rows.
    // h enters R through its left border (at or left of w's entrance column, at or
    // above w's entrance row), w through its bottom border. With `cardinal_only`, the
    // exits must cross too (h's exit right of and below w's), so that R ends at both
    // exits and both barriers cut every path of their segments: the classic cardinal
    // rectangle. Otherwise R ends at the nearer exit in each coordinate, and the
    // barriers cut the current paths (checked by the caller) but maybe not every
    // path: a semi- or non-cardinal rectangle (AAAI 2019), split the same way.
    auto crosses = [cardinal_only](Point Sh, Point Gh, Point Sw, Point Gw) {
        if (!(Sh.x <= Sw.x && Sh.y >= Sw.y)) return false;
        return !cardinal_only || (Gh.x >= Gw.x && Gh.y <= Gw.y);
    };
    bool a1_horizontal;
    if (crosses(S1, G1, S2, G2)) {
        a1_horizontal = true;
    } else if (crosses(S2, G2, S1, G1)) {
        a1_horizontal = false;
    } else {
        return std::nullopt;
    }
    const Point Sh = a1_horizontal ? S1 : S2, Gh = a1_horizontal ? G1 : G2;
    const Point Sw = a1_horizontal ? S2 : S1, Gw = a1_horizontal ? G2 : G1;
    const Point Rs{Sw.x, Sh.y};  // the box R = [Rs, Rg] (normalised)
    const Point Rg{std::min(Gw.x, Gh.x), std::min(Gh.y, Gw.y)};
    if (Rg.x < Rs.x || Rg.y < Rs.y) return std::nullopt;
    auto cell = [&](Point q) { return grid.cell(sx * q.x, sy * q.y); };
    const int t_corner = c + Rg.x + Rg.y;
    // h's barrier: the column x' = Rg.x, rows Rs.y .. Rg.y; w's: the row y' = Rg.y.
    const int h = a1_horizontal ? a1 : a2;
    const int w = a1_horizontal ? a2 : a1;
    const Constraint bh = Constraint::barrier(h, cell({Rg.x, Rs.y}), cell(Rg), t_corner);
    const Constraint bw = Constraint::barrier(w, cell({Rs.x, Rg.y}), cell(Rg), t_corner);
    Rectangle r;
    r.a1 = a1;
    r.a2 = a2;
    r.s1 = s1.cell, r.ts1 = s1.t, r.g1 = g1.cell, r.tg1 = g1.t;
    r.s2 = s2.cell, r.ts2 = s2.t, r.g2 = g2.cell, r.tg2 = g2.t;
    r.barrier1 = a1_horizontal ? bh : bw;
    r.barrier2 = a1_horizontal ? bw : bh;
    r.area = (Rg.x - Rs.x + 1) * (Rg.y - Rs.y + 1);
    frame = Frame{sx, sy, c, Rs, Rg, a1_horizontal};
    r.sx = sx, r.sy = sy, r.c = c, r.x0 = Rs.x, r.x1 = Rg.x, r.y0 = Rs.y, r.y1 = Rg.y;
    r.a1_crosses_columns = a1_horizontal;
    return r;
}

// Is the agent "on schedule" for the box (rectangle.hpp): at no cell of R or of its
// ring (the cells outside R next to it) can it be ahead of the in-step time, and at
// no ring cell on the wrong side (below R for the column crosser, left of R for the
// row crosser) can it be in step? `from_start` are its distances from its start, the
// earliest times it can be anywhere.
bool on_schedule(const Grid& grid, const std::vector<int>& from_start, const Frame& f,
                 bool horizontal) {
    for (int y = f.Rs.y - 1; y <= f.Rg.y + 1; ++y) {
        const bool in_y = f.Rs.y <= y && y <= f.Rg.y;
        for (int x = f.Rs.x - 1; x <= f.Rg.x + 1; ++x) {
            const bool in_x = f.Rs.x <= x && x <= f.Rg.x;
            if (!in_x && !in_y) continue;  // the ring's corners touch R nowhere
            const Point q{f.sx * x, f.sy * y};
            if (!grid.is_free(q)) continue;
            const long long earliest = from_start[grid.cell(q)];
            const long long in_step = static_cast<long long>(f.c) + x + y;
            if (earliest < in_step) return false;
            const bool wrong_side =
                horizontal ? (y == f.Rs.y - 1 && in_x) : (x == f.Rs.x - 1 && in_y);
            if (wrong_side && earliest <= in_step) return false;
        }
    }
    return true;
}

}  // namespace

std::optional<Rectangle> find_rectangle(SearchContext& ctx, CTNode& node, const Conflict& c) {
    if (c.type != ConflictType::kVertex) return std::nullopt;
    PhaseTimer timer(ctx.stats().time_reasoning_s);
    const Grid& grid = ctx.grid();
    const Mdd& m1 = ctx.mdd(node, c.a1);
    const Mdd& m2 = ctx.mdd(node, c.a2);
    const Path& p1 = node.path(c.a1);
    const Path& p2 = node.path(c.a2);
    // A rectangle needs both agents moving at the conflict (not parked at a goal).
    if (c.t > m1.cost() || c.t > m2.cost()) return std::nullopt;
    const auto S1 = entrances(grid, p1, m1, c.u, c.t);
    const auto S2 = entrances(grid, p2, m2, c.u, c.t);
    if (S1.empty() || S2.empty()) return std::nullopt;
    const std::vector<Segment> segs1 = segments(grid, S1, exits(grid, p1, m1, c.u, c.t));
    if (segs1.empty()) return std::nullopt;
    const std::vector<Segment> segs2 = segments(grid, S2, exits(grid, p2, m2, c.u, c.t));
    // Every box the segments form, largest first.
    const bool cardinal_only = ctx.config().rectangle_cardinal_only;
    std::vector<std::pair<Rectangle, Frame>> boxes;
    boxes.reserve(segs1.size() * segs2.size());
    for (const Segment& seg1 : segs1)
        for (const Segment& seg2 : segs2) {
            Frame frame;
            std::optional<Rectangle> r =
                make_rectangle(grid, c.a1, c.a2, seg1, seg2, cardinal_only, frame);
            // A one-cell box is just the vertex conflict itself. Both barriers must cut
            // the current paths (so that each child excludes them).
            if (!r || r->area <= 1) continue;
            if (!cuts_path(grid, p1, r->barrier1) || !cuts_path(grid, p2, r->barrier2)) continue;
            boxes.emplace_back(*r, frame);
        }
    // Largest first; segments of different entrances and exits often give the same box.
    // (The order is sorted, not the boxes: they are big.)
    std::vector<int> order(boxes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
        return boxes[static_cast<std::size_t>(x)].first.area >
               boxes[static_cast<std::size_t>(y)].first.area;
    });
    // The class: does each barrier cut every MDD path of its agent? (Memoised per
    // barrier: the MDD walk is the costly part.)
    std::vector<std::pair<Constraint, bool>> cut_memo;
    auto cuts = [&](const Mdd& mdd, const Constraint& b) {
        for (const auto& [known, cut] : cut_memo)
            if (known == b) return cut;
        const bool cut = cuts_mdd(grid, mdd, b);
        cut_memo.emplace_back(b, cut);
        return cut;
    };
    // An agent whose segment starts at its start is on schedule (its distances are at
    // least the Manhattan ones); a later entrance is checked, and guarded if it fails
    // (with "!rect-late"; without it such a box is not used). The best box: two
    // children before a guarded split, then the highest class, then the largest area.
    const bool late = ctx.config().rectangle_late_entrances;
    const bool unguarded = ctx.config().unsafe == UnsafeSplit::kRectangleUnguarded;
    std::optional<Rectangle> best;
    auto better = [](const Rectangle& x, const Rectangle& y) {
        if (x.num_children() != y.num_children()) return x.num_children() < y.num_children();
        if (x.cls != y.cls) return x.cls > y.cls;
        return x.area > y.area;
    };
    for (const int i : order) {
        auto& [r, frame] = boxes[static_cast<std::size_t>(i)];
        const bool h1 = frame.a1_horizontal;
        r.guard1 = r.ts1 > 0 && !unguarded &&
                   !on_schedule(grid, ctx.distances_from_start(c.a1), frame, h1);
        r.guard2 = r.ts2 > 0 && !unguarded &&
                   !on_schedule(grid, ctx.distances_from_start(c.a2), frame, !h1);
        if ((r.guard1 || r.guard2) && !late) continue;
        const int cut = int{cuts(m1, r.barrier1)} + int{cuts(m2, r.barrier2)};
        r.cls = cut == 2   ? ConflictClass::kCardinal
                : cut == 1 ? ConflictClass::kSemiCardinal
                           : ConflictClass::kNonCardinal;
        // A guarded split is used for cardinal boxes only (then all its children raise
        // a cost: the entrances are MDD singletons).
        if ((r.guard1 || r.guard2) && r.cls != ConflictClass::kCardinal) continue;
        if (!best || better(r, *best)) best = r;
        // In area order, the first cardinal two-child box is the best there is.
        if (best->num_children() == 2 && best->cls == ConflictClass::kCardinal) break;
    }
    return best;
}

bool classify_rectangle(SearchContext& ctx, CTNode& node, Conflict& c) {
    if (c.type != ConflictType::kVertex || c.cls >= ConflictClass::kSemiHeadOn) return false;
    const std::optional<Rectangle> r = find_rectangle(ctx, node, c);
    if (!r) return false;
    ++ctx.stats().reasoning_found[static_cast<int>(ConflictKind::kRectangle)];
    // A cardinal vertex conflict already splits into two children that both raise a
    // cost; a rectangle is only better when it splits in two as well. (The unsafe
    // reproduction always splits in two.)
    // Nor is a rectangle of a lower class than the conflict.
    if (c.cls == ConflictClass::kCardinal &&
        (r->num_children() > 2 || r->cls != ConflictClass::kCardinal))
        return false;
    c.kind = ConflictKind::kRectangle;
    c.cls = r->cls;
    return true;
}

const SplitRule& rectangle_rule() {
    static const SplitRule rule{
        "rectangle",
        RuleConflict::kVertex,
        "rectangle reasoning with MDD entrances/exits (Li et al., AAAI 2019 / AIJ 2021), both "
        "agents on "
        "schedule: {B_1} | {B_2}",
        {"rectangle_core", "rectangle_split_complete", "rectangle_split_loses_no_solution",
         "rectangle_barrier_h_excludes", "rectangle_barrier_w_excludes"},
        true,
        {},
        true};
    return rule;
}

const SplitRule& rectangle_guarded_rule() {
    static const SplitRule rule{
        "rectangle_guarded",
        RuleConflict::kVertex,
        "rectangle reasoning, a late entrance off schedule guarded (!rect-late): {B_1, "
        "at(a_1,s_1)} | "
        "{B_2, at(a_2,s_2)} | {not at(a_1,s_1)} | {not at(a_2,s_2)} (not proved in Coq)",
        {},
        true,
        {},
        false};
    return rule;
}

Split split_rectangle(const Rectangle& r) {
    Split split{r.guard1 || r.guard2 ? &rectangle_guarded_rule() : &rectangle_rule(), {}, {}};
    split.witness.agents = {{"h", r.a1_crosses_columns ? r.a1 : r.a2},
                            {"w", r.a1_crosses_columns ? r.a2 : r.a1}};
    split.witness.numbers = {{"sx", r.sx}, {"sy", r.sy}, {"c", r.c},  {"x0", r.x0},
                             {"x1", r.x1}, {"y0", r.y0}, {"y1", r.y1}};
    std::vector<Constraint> first{r.barrier1};
    if (r.guard1) first.push_back(Constraint::positive(r.a1, r.s1, r.ts1));
    std::vector<Constraint> second{r.barrier2};
    if (r.guard2) second.push_back(Constraint::positive(r.a2, r.s2, r.ts2));
    split.children.push_back(std::move(first));
    split.children.push_back(std::move(second));
    if (r.guard1) split.children.push_back({Constraint::vertex(r.a1, r.s1, r.ts1)});
    if (r.guard2) split.children.push_back({Constraint::vertex(r.a2, r.s2, r.ts2)});
    return split;
}

const SplitRule& rectangle_unguarded_rule() {
    static const SplitRule rule{
        "unsafe_rectangle_unguarded",
        RuleConflict::kVertex,
        "rectangle split {B_1} | {B_2} without the entrance guard (unsafe reproduction)",
        {"rectangle_needs_wrong_side_condition"},
        false,
        {}};
    return rule;
}

Split split_rectangle(SearchContext& ctx, CTNode& node, const Conflict& c) {
    const std::optional<Rectangle> r = find_rectangle(ctx, node, c);
    assert(r);
    if (ctx.config().unsafe == UnsafeSplit::kRectangleUnguarded)
        return {&rectangle_unguarded_rule(),
                {{r->barrier1}, {r->barrier2}},
                split_rectangle(*r).witness};
    if (r->guard1 || r->guard2) {
        ++ctx.stats().rectangle_late_guarded;
    } else if (r->ts1 > 0 || r->ts2 > 0) {
        ++ctx.stats().rectangle_late_on_schedule;
    }
    return split_rectangle(*r);
}

}  // namespace hocbs
