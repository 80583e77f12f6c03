// The rule checks: the children's sets for each rule (docs/certificates.md, "Split
// rules") and the side conditions of the corridor, pseudo-corridor, target corridor
// and rectangle splits (proofs/README.md, "Side conditions (what a certificate checker
// must check)"), with the checker's own earliest-arrival searches and BFS.
#include "rules.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "text.hpp"

namespace mapfv::cert {

namespace {

using Set = std::vector<Constraint>;

Set normalised(Set s) {
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    return s;
}

std::string text_of(const Set& s) {
    std::string out = "{";
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (i == 4 && s.size() > 5) {
            out += ", ... (" + std::to_string(s.size() - 4) + " more)";
            break;
        }
        out += (i ? ", " : "") + to_string(s[i]);
    }
    return out + "}";
}

const char* ordinal(std::size_t i) {
    constexpr const char* names[] = {"first", "second", "third", "fourth"};
    return i < 4 ? names[i] : "next";
}

class Checker {
  public:
    Checker(const NodeRecord& node, const Certificate& cert, const Instance& inst, NodeQueries& q)
        : node_(node), cert_(cert), inst_(inst), q_(q), split_(*node.split), b_(split_.binding) {}

    void run() {
        switch (split_.rule) {
            case Rule::cbs_vertex:
            case Rule::cbs_edge:
            case Rule::semi_head_on_edge:
            case Rule::head_on_edge:
            case Rule::semi_head_on_vertex:
            case Rule::head_on_vertex:
            case Rule::target:
                expect_children(pattern_sets());
                break;
            case Rule::corridor:
            case Rule::pseudo_corridor:
                corridor();
                break;
            case Rule::target_corridor:
                target_corridor();
                break;
            case Rule::rectangle:
                rectangle();
                break;
            case Rule::generalised_rectangle:
                generalised_rectangle();
                break;
        }
    }

  private:
    [[noreturn]] void fail(const std::string& message) const {
        reject_node(node_, cert_, message, split_.rule);
    }

    const NodeRecord& child(std::size_t i) const {
        return cert_.nodes[static_cast<std::size_t>(split_.children[i])];
    }
    Set child_set(std::size_t i) const { return normalised(child(i).add); }
    std::string child_name(std::size_t i) const {
        return "the " + std::string(ordinal(i)) + " child (node " + std::to_string(child(i).id) +
               ")";
    }

    void expect_children(const std::vector<Set>& expected) const {
        for (std::size_t i = 0; i < expected.size(); ++i) {
            const Set want = normalised(expected[i]);
            const Set got = child_set(i);
            if (got != want)
                fail(child_name(i) + " adds " + text_of(got) +
                     " but the rule's set for this binding is " + text_of(want));
        }
    }

    std::vector<Set> pattern_sets() const {
        const int ai = b_.agent1, aj = b_.agent2;
        const std::int64_t t = b_.t;
        auto V = [](int a, Cell x, std::int64_t tt) { return vertex(a, x, tt); };
        auto E = [](int a, Cell x, Cell y, std::int64_t tt) { return edge(a, x, y, tt); };
        switch (split_.rule) {
            case Rule::cbs_vertex:
                return {{V(ai, b_.v, t)}, {V(aj, b_.v, t)}};
            case Rule::cbs_edge:
                return {{E(ai, b_.u, b_.v, t)}, {E(aj, b_.v, b_.u, t)}};
            case Rule::semi_head_on_edge:
                return {{E(ai, b_.u, b_.v, t), V(ai, b_.u, t)}, {E(aj, b_.v, b_.u, t)}};
            case Rule::head_on_edge:
                return {{E(ai, b_.u, b_.v, t), E(ai, b_.u, b_.v, t + 1)},
                        {E(aj, b_.v, b_.u, t), E(aj, b_.v, b_.u, t + 1)}};
            case Rule::semi_head_on_vertex:
                return {{V(ai, b_.v, t), E(ai, b_.v_pre, b_.v, t + 1)},
                        {V(ai, b_.v, t), E(aj, b_.v, b_.v_pre, t + 1), V(aj, b_.v, t + 1)},
                        {V(aj, b_.v, t)}};
            case Rule::head_on_vertex:
                return {{V(ai, b_.v, t), E(ai, b_.v_pre, b_.v, t + 1)},
                        {V(ai, b_.v, t), E(aj, b_.v, b_.v_pre, t + 1), V(aj, b_.v, t + 1)},
                        {V(aj, b_.v, t), E(aj, b_.v_post, b_.v, t + 1)},
                        {V(aj, b_.v, t), E(ai, b_.v, b_.v_post, t + 1), V(ai, b_.v, t + 1)}};
            case Rule::target:
                return {{length_min(aj, t)}, {length_max(aj, t)}};
            default:
                return {};
        }
    }

    // ---- chains -----------------------------------------------------------------

    int index_of(Cell c) const { return static_cast<int>(inst_.grid.index(c)); }

    // H_chain: distinct cells; every inner cell's free neighbours are among its
    // predecessor and successor in the chain.
    void check_chain(std::size_t min_size) const {
        const auto& ch = b_.chain;
        if (ch.size() < min_size)
            fail("the chain has " + std::to_string(ch.size()) +
                 " cells; this rule needs at least " + std::to_string(min_size));
        std::set<Cell> seen;
        for (Cell c : ch)
            if (!seen.insert(c).second) fail("chain cell " + cell_text(c) + " appears twice");
        const Grid& g = inst_.grid;
        for (std::size_t i = 1; i + 1 < ch.size(); ++i) {
            const Cell c = ch[i];
            for (Cell n :
                 {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}}) {
                if (!g.passable(n) || n == ch[i - 1] || n == ch[i + 1]) continue;
                fail("inner chain cell " + cell_text(c) + " (x_" + std::to_string(i) +
                     ") has the free neighbour " + cell_text(n) + ", which is neither x_" +
                     std::to_string(i - 1) + " nor x_" + std::to_string(i + 1));
            }
        }
    }

    // The index of `c` among the inner cells x_1 .. x_m, or 0.
    std::size_t inner_index(Cell c) const {
        const auto& ch = b_.chain;
        for (std::size_t i = 1; i + 1 < ch.size(); ++i)
            if (ch[i] == c) return i;
        return 0;
    }

    // The single range constraint `child` must add: on `agent`, at `cell`, from 0.
    // Returns its end (kForever for null).
    std::int64_t range_end_of(std::size_t i, int agent, Cell cell) const {
        const Set s = child_set(i);
        if (s.size() != 1 || s[0].kind != ConstraintKind::range || s[0].agent != agent ||
            s[0].first != cell || s[0].t != 0)
            fail(child_name(i) + " adds " + text_of(s) + " but the rule's set is {[\"range\", " +
                 std::to_string(agent) + ", " + cell_text(cell) + ", 0, R]}");
        return s[0].t_end;
    }

    // The range end of child i must be at most `limit` (any end when it is infinite).
    void range_within(std::size_t i, std::int64_t end, std::int64_t limit,
                      const std::string& formula, const std::string& why) const {
        if (limit == kInfinite) return;
        if (end == kForever || end > limit)
            fail(child_name(i) + "'s range ends at " +
                 (end == kForever ? std::string("null (forever)") : std::to_string(end)) +
                 ", after " + formula + " = " + std::to_string(limit) + " (" + why + ")");
    }

    std::int64_t arrival(int agent, Cell target, std::optional<Cell> skip = std::nullopt) {
        return q_.earliest_arrival(agent, target, skip);
    }

    void corridor() {
        const bool pseudo = split_.rule == Rule::pseudo_corridor;
        const auto& ch = b_.chain;
        if (pseudo) {
            if (ch.size() != 2)
                fail("a pseudo-corridor's chain is [e0, e1], this one has " +
                     std::to_string(ch.size()) + " cells");
            if (ch[0] == ch[1]) fail("a pseudo-corridor needs e0 != e1");
        } else {
            check_chain(3);
            const std::size_t i1 = inner_index(inst_.starts[static_cast<std::size_t>(b_.agent1)]);
            const std::size_t i2 = inner_index(inst_.starts[static_cast<std::size_t>(b_.agent2)]);
            if (i1 > 0 && i2 > 0 && i1 > i2)
                fail("both agents start inside the corridor and a1 (agent " +
                     std::to_string(b_.agent1) + ", at x_" + std::to_string(i1) +
                     ") is not before a2 (agent " + std::to_string(b_.agent2) + ", at x_" +
                     std::to_string(i2) + ")");
        }
        const std::size_t m = ch.size() - 2;
        const std::int64_t L = static_cast<std::int64_t>(m) + 1;
        const Cell e0 = ch.front(), e1 = ch.back();
        const std::int64_t r1 = range_end_of(0, b_.agent1, e1);
        const std::int64_t r2 = range_end_of(1, b_.agent2, e0);
        const std::int64_t b1 = arrival(b_.agent1, e1, ch[m]);
        const std::int64_t t1 = arrival(b_.agent1, e1);
        const std::int64_t b2 = arrival(b_.agent2, e0, ch[1]);
        const std::int64_t t2 = arrival(b_.agent2, e0);
        auto limit = [&](std::int64_t b, std::int64_t t) {
            return std::min(b == kInfinite ? kInfinite : b - 1, plus(t, L));
        };
        auto formula = [&](const char* bn, std::int64_t b, const char* tn, std::int64_t t) {
            return std::string("min(") + bn + " - 1, " + tn + " + L) = min(" + time_text(b) +
                   " - 1, " + time_text(t) + " + " + std::to_string(L) + ")";
        };
        range_within(0, r1, limit(b1, t2), formula("b1", b1, "t2", t2),
                     "b1: agent " + std::to_string(b_.agent1) + "'s earliest arrival at " +
                         cell_text(e1) + " never moving " + cell_text(ch[m]) + " -> " +
                         cell_text(e1) + "; t2: agent " + std::to_string(b_.agent2) +
                         "'s earliest arrival at " + cell_text(e0));
        range_within(1, r2, limit(b2, t1), formula("b2", b2, "t1", t1),
                     "b2: agent " + std::to_string(b_.agent2) + "'s earliest arrival at " +
                         cell_text(e0) + " never moving " + cell_text(ch[1]) + " -> " +
                         cell_text(e0) + "; t1: agent " + std::to_string(b_.agent1) +
                         "'s earliest arrival at " + cell_text(e1));
    }

    void target_corridor() {
        check_chain(3);
        const auto& ch = b_.chain;
        const std::size_t m = ch.size() - 2;
        const int ap = b_.agent1, ah = b_.agent2;
        if (b_.j < 1 || b_.j > static_cast<std::int64_t>(m))
            fail("\"j\" is " + std::to_string(b_.j) + ", not an inner index 1 .. " +
                 std::to_string(m));
        const auto j = static_cast<std::size_t>(b_.j);
        const Cell goal_h = inst_.goals[static_cast<std::size_t>(ah)];
        if (goal_h != ch[j])
            fail("agent " + std::to_string(ah) + "'s goal " + cell_text(goal_h) +
                 " is not x_j = " + cell_text(ch[j]));
        const Cell start_p = inst_.starts[static_cast<std::size_t>(ap)];
        for (std::size_t i = j; i <= m; ++i)
            if (ch[i] == start_p)
                fail("agent " + std::to_string(ap) + " (ap) starts on x_" + std::to_string(i) +
                     " " + cell_text(start_p) + ", inside x_j .. x_m");
        const Cell f = ch.back(), e = ch.front();
        const std::int64_t k = static_cast<std::int64_t>(m) + 1 - b_.j;
        const std::int64_t r = range_end_of(0, ap, f);
        const Set s2 = child_set(1);
        if (s2.size() != 1 || s2[0].kind != ConstraintKind::length_min || s2[0].agent != ah)
            fail(child_name(1) + " adds " + text_of(s2) +
                 " but the rule's set is {[\"length_min\", " + std::to_string(ah) + ", M - 1]}");
        const std::int64_t big_m = s2[0].t + 1;
        const std::int64_t b = arrival(ap, f, ch[m]);
        range_within(0, r, b == kInfinite ? kInfinite : b - 1, "b - 1 = " + time_text(b) + " - 1",
                     "b: agent " + std::to_string(ap) + "'s earliest arrival at " + cell_text(f) +
                         " never moving " + cell_text(ch[m]) + " -> " + cell_text(f));
        const std::int64_t t = arrival(ap, f);
        const Cell start_h = inst_.starts[static_cast<std::size_t>(ah)];
        bool h_in_l = false;
        for (std::size_t i = 1; i < j; ++i) h_in_l = h_in_l || ch[i] == start_h;
        std::int64_t c;
        std::string c_text;
        if (h_in_l) {
            const std::int64_t s = arrival(ah, ch[j - 1]);
            c = plus(s, 1);
            c_text = "c = (agent " + std::to_string(ah) + "'s earliest arrival at x_{j-1} " +
                     cell_text(ch[j - 1]) + ") + 1 = " + time_text(s) + " + 1";
        } else {
            const std::int64_t s = arrival(ah, e);
            c = plus(s, b_.j);
            c_text = "c = (agent " + std::to_string(ah) + "'s earliest arrival at x_0 " +
                     cell_text(e) + ") + j = " + time_text(s) + " + " + std::to_string(b_.j);
        }
        const std::int64_t limit = std::min(c, plus(t, k + 1));
        if (limit != kInfinite && big_m > limit)
            fail(child_name(1) + " asks cost >= M = " + std::to_string(big_m) +
                 ", above min(c, t + k + 1) = min(" + time_text(c) + ", " + time_text(t) + " + " +
                 std::to_string(k + 1) + ") = " + std::to_string(limit) + " (" + c_text +
                 "; t: agent " + std::to_string(ap) + "'s earliest arrival at " + cell_text(f) +
                 ")");
    }

    // ---- rectangle ----------------------------------------------------------------

    void rectangle() {
        const std::int64_t sx = b_.sx, sy = b_.sy, c = b_.c, x0 = b_.x0, x1 = b_.x1, y0 = b_.y0,
                           y1 = b_.y1;
        if (x0 > x1 || y0 > y1) fail("the box needs x0 <= x1 and y0 <= y1");
        if (c + x0 + y0 < 0)
            fail("(iii) fails: c + x0 + y0 = " + std::to_string(c + x0 + y0) + " is negative");
        const Grid& g = inst_.grid;
        auto map_cell = [&](std::int64_t x, std::int64_t y) -> std::optional<Cell> {
            const std::int64_t mx = sx * x, my = sy * y;
            if (mx < 0 || my < 0 || mx >= g.width() || my >= g.height()) return std::nullopt;
            return Cell{static_cast<int>(mx), static_cast<int>(my)};
        };
        const auto c10 = map_cell(x1, y0), c11 = map_cell(x1, y1), c01 = map_cell(x0, y1);
        if (!c10 || !c11 || !c01) fail("the box R has a corner off the map");
        const std::int64_t bt = c + x1 + y1;
        const Set bh{barrier(b_.agent1, *c10, *c11, bt)};
        const Set bw{barrier(b_.agent2, *c01, *c11, bt)};
        const Set s0 = child_set(0), s1 = child_set(1);
        if (!((s0 == bh && s1 == bw) || (s0 == bw && s1 == bh)))
            fail("the children add " + text_of(s0) + " and " + text_of(s1) +
                 " but the rule's sets are " + text_of(bh) + " and " + text_of(bw) +
                 " (in either order)");
        const std::vector<int>& dh = q_.start_distances(b_.agent1);
        const std::vector<int>& dw = q_.start_distances(b_.agent2);
        // (i) on R and its ring (corners excluded), for both agents; (ii) below R for
        // h and left of R for w, strictly.
        auto check = [&](std::int64_t x, std::int64_t y) {
            const auto cell = map_cell(x, y);
            if (!cell || g.blocked(*cell)) return;
            const std::int64_t in_step = c + x + y;
            const bool below = y == y0 - 1, left = x == x0 - 1;
            for (int which = 0; which < 2; ++which) {
                const int agent = which == 0 ? b_.agent1 : b_.agent2;
                const int d = (which == 0 ? dh : dw)[g.index(*cell)];
                const bool strict = which == 0 ? below : left;
                if (d == kUnreachable) continue;
                if (d < in_step || (strict && d == in_step))
                    fail(std::string(strict ? "(ii)" : "(i)") + " fails for agent " +
                         std::to_string(agent) + " (" + (which == 0 ? "h" : "w") + ") at " +
                         cell_text(*cell) + " (normalised [" + std::to_string(x) + ", " +
                         std::to_string(y) + "]): its distance from its start is " +
                         std::to_string(d) + ", " + (strict ? "not above " : "below ") +
                         "c + x' + y' = " + std::to_string(in_step));
            }
        };
        q_.charge(static_cast<std::uint64_t>((x1 - x0 + 3) * (y1 - y0 + 3)));
        for (std::int64_t y = y0; y <= y1; ++y)
            for (std::int64_t x = x0 - 1; x <= x1 + 1; ++x) check(x, y);
        for (std::int64_t x = x0; x <= x1; ++x) {
            check(x, y0 - 1);
            check(x, y1 + 1);
        }
    }

    // ---- generalised_rectangle ----------------------------------------------------

    void generalised_rectangle() {
        const Grid& g = inst_.grid;
        const std::vector<Cell>& area = b_.area;
        const std::size_t n = area.size();
        const int a1 = b_.agent1, a2 = b_.agent2;
        const std::vector<int>& d1 = q_.start_distances(a1);
        const std::vector<int>& d2 = q_.start_distances(a2);
        // The area: distinct cells on which both agents' start distances agree (tau).
        std::unordered_map<std::size_t, std::size_t> at;  // map index -> area index
        std::vector<std::int64_t> tau(n);
        q_.charge(static_cast<std::uint64_t>(n));
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = g.index(area[k]);
            if (!at.emplace(i, k).second)
                fail("area cell " + cell_text(area[k]) + " is listed twice");
            if (d1[i] == kUnreachable || d1[i] != d2[i])
                fail("area cell " + cell_text(area[k]) + ": the start distances of agents " +
                     std::to_string(a1) + " and " + std::to_string(a2) + " differ (" +
                     dist_text(d1[i]) + " and " + dist_text(d2[i]) + ")");
            tau[k] = d1[i];
        }
        auto area_index = [&](Cell c) -> std::optional<std::size_t> {
            if (!g.passable(c)) return std::nullopt;
            const auto it = at.find(g.index(c));
            if (it == at.end()) return std::nullopt;
            return it->second;
        };
        auto neighbours = [&](Cell c) {
            std::vector<Cell> out;
            for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const Cell n2{c.x + dx, c.y + dy};
                if (g.passable(n2)) out.push_back(n2);
            }
            return out;
        };
        // The children: vertex constraints at area cells at tau, on a1 and on a2.
        auto barrier = [&](std::size_t i, int agent) {
            std::vector<char> b(n, 0);
            for (const Constraint& con : child(i).add) {
                const auto k = con.kind == ConstraintKind::vertex && con.agent == agent
                                   ? area_index(con.first)
                                   : std::nullopt;
                if (!k || con.t != tau[*k])
                    fail(child_name(i) + " adds " + to_string(con) + ", which is not vertex(" +
                         std::to_string(agent) + ", b, tau(b)) for a cell b of the area");
                b[*k] = 1;
            }
            return b;
        };
        const std::vector<char> b1 = barrier(0, a1), b2 = barrier(1, a2);
        // The entries: the start (tau 0), or a neighbour outside the area one step nearer.
        auto entries = [&](int agent, const std::vector<int>& d) {
            std::vector<char> e(n, 0);
            const Cell s = inst_.starts[static_cast<std::size_t>(agent)];
            for (std::size_t k = 0; k < n; ++k) {
                if (area[k] == s) e[k] = 1;
                for (Cell y : neighbours(area[k])) {
                    const int dy = d[g.index(y)];
                    if (!area_index(y) && dy != kUnreachable && dy + 1 == tau[k]) e[k] = 1;
                }
            }
            return e;
        };
        const std::vector<char> e1 = entries(a1, d1), e2 = entries(a2, d2);
        // In-step moves: to an area neighbour whose tau is one more.
        std::vector<std::vector<std::size_t>> next(n);
        for (std::size_t k = 0; k < n; ++k)
            for (Cell y : neighbours(area[k]))
                if (const auto j = area_index(y); j && tau[*j] == tau[k] + 1) next[k].push_back(*j);
        // Cells an in-step path from an entry to a barrier cell can use, per agent.
        auto usable = [&](const std::vector<char>& e, const std::vector<char>& b) {
            std::vector<std::size_t> by_tau(n);
            for (std::size_t k = 0; k < n; ++k) by_tau[k] = k;
            std::sort(by_tau.begin(), by_tau.end(),
                      [&](std::size_t x, std::size_t y) { return tau[x] < tau[y]; });
            std::vector<char> fwd(e), bwd(b);
            for (std::size_t k : by_tau)
                if (fwd[k])
                    for (std::size_t j : next[k]) fwd[j] = 1;
            for (auto it = by_tau.rbegin(); it != by_tau.rend(); ++it)
                for (std::size_t j : next[*it])
                    if (bwd[j]) bwd[*it] = 1;
            std::vector<char> u(n);
            for (std::size_t k = 0; k < n; ++k) u[k] = fwd[k] && bwd[k];
            return u;
        };
        const std::vector<char> u1 = usable(e1, b1), u2 = usable(e2, b2);
        // The crossing condition: no in-step path of a1 from an entry to B1 and of a2
        // from an entry to B2 without a shared cell. Search over time: each agent
        // before its path, at a cell with that tau, or after it (past a barrier cell).
        constexpr std::int64_t before = -1, after = -2;
        const std::int64_t N = static_cast<std::int64_t>(n) + 2;
        auto key = [&](std::int64_t x, std::int64_t y) { return (x + 2) * N + (y + 2); };
        std::int64_t tmin = tau.empty() ? 0 : tau[0], tmax = tmin;
        for (std::int64_t t : tau) tmin = std::min(tmin, t), tmax = std::max(tmax, t);
        std::vector<std::vector<std::size_t>> level(static_cast<std::size_t>(tmax - tmin + 1));
        for (std::size_t k = 0; k < n; ++k)
            level[static_cast<std::size_t>(tau[k] - tmin)].push_back(k);
        auto moves = [&](std::int64_t s, std::int64_t t, const std::vector<char>& e,
                         const std::vector<char>& b, const std::vector<char>& u) {
            std::vector<std::int64_t> out;
            if (s == after) return std::vector<std::int64_t>{after};
            if (s == before) {
                out.push_back(before);
                if (t + 1 >= tmin && t + 1 <= tmax)
                    for (std::size_t k : level[static_cast<std::size_t>(t + 1 - tmin)])
                        if (e[k] && u[k]) out.push_back(static_cast<std::int64_t>(k));
                return out;
            }
            const auto k = static_cast<std::size_t>(s);
            if (b[k]) out.push_back(after);
            for (std::size_t j : next[k])
                if (u[j]) out.push_back(static_cast<std::int64_t>(j));
            return out;
        };
        std::unordered_set<std::int64_t> states{key(before, before)};
        for (std::int64_t t = tmin - 1; t <= tmax && !states.empty(); ++t) {
            std::unordered_set<std::int64_t> following;
            for (std::int64_t s : states) {
                const std::int64_t x = s / N - 2, y = s % N - 2;
                const auto mx = moves(x, t, e1, b1, u1), my = moves(y, t, e2, b2, u2);
                q_.charge(mx.size() * my.size());
                for (std::int64_t x2 : mx)
                    for (std::int64_t y2 : my) {
                        if (x2 >= 0 && x2 == y2) continue;  // a shared cell: they meet
                        if (x2 == after && y2 == after)
                            fail("the crossing condition fails: agent " + std::to_string(a1) +
                                 " can go in step from an entry to a cell of its barrier and "
                                 "agent " +
                                 std::to_string(a2) +
                                 " from an entry to a cell of its barrier without sharing a "
                                 "cell (found by time " +
                                 std::to_string(t) + ")");
                        following.insert(key(x2, y2));
                    }
            }
            states.swap(following);
        }
    }

    static std::string dist_text(int d) {
        return d == kUnreachable ? "unreachable" : std::to_string(d);
    }

    const NodeRecord& node_;
    const Certificate& cert_;
    const Instance& inst_;
    NodeQueries& q_;
    const Split& split_;
    const Binding& b_;
};

}  // namespace

void check_split(const NodeRecord& node, const Certificate& cert, const Instance& instance,
                 NodeQueries& queries) {
    Checker(node, cert, instance, queries).run();
}

}  // namespace mapfv::cert
