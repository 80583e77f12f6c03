// The per-agent constraint table: sorted vectors searched by binary search for
// vertex/edge/positive constraints, interval lists for ranges, and the finish-time
// window.
#include "low_level/constraint.hpp"

#include <algorithm>
#include <cassert>
#include <cstdlib>

namespace hocbs {

namespace {

// Inserts x into the sorted vector unless it is there already.
template <class T>
void insert_sorted(std::vector<T>& v, const T& x) {
    const auto it = std::lower_bound(v.begin(), v.end(), x);
    if (it == v.end() || *it != x) v.insert(it, x);
}

}  // namespace

std::optional<Constraint> constraint_for(const Constraint& c, int agent) {
    if (c.agent == agent) return c;
    if (c.kind == ConstraintKind::kLengthMax)
        return Constraint::range(agent, c.cell, c.t, kForever);
    return std::nullopt;
}

std::string describe(const Constraint& c, const Grid& grid) {
    auto cell = [&](Cell v) {
        const Point p = grid.point(v);
        return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
    };
    const std::string a = "a" + std::to_string(c.agent);
    const std::string t = std::to_string(c.t);
    switch (c.kind) {
        case ConstraintKind::kVertex:
            return "vertex(" + a + ", " + cell(c.cell) + ", t=" + t + ")";
        case ConstraintKind::kEdge:
            return "edge(" + a + ", " + cell(c.cell) + "->" + cell(c.cell2) + ", t=" + t + ")";
        case ConstraintKind::kPositive:
            return "positive(" + a + ", " + cell(c.cell) + ", t=" + t + ")";
        case ConstraintKind::kRange:
            return "range(" + a + ", " + cell(c.cell) + ", t=" + t + ".." +
                   (c.t2 >= kForever ? std::string("inf") : std::to_string(c.t2)) + ")";
        case ConstraintKind::kBarrier:
            return "barrier(" + a + ", " + cell(c.cell) + ".." + cell(c.cell2) + ", t=" + t + ")";
        case ConstraintKind::kLengthMax:
            return "length(" + a + ") <= " + t;
        case ConstraintKind::kLengthMin:
            return "length(" + a + ") > " + t;
    }
    return "?";
}

ConstraintTable::ConstraintTable(const Grid& grid, Cell goal) : grid_(&grid), goal_(goal) {}

void ConstraintTable::add(const Constraint& c) {
    ++count_;
    switch (c.kind) {
        case ConstraintKind::kVertex:
            insert_sorted(vertex_, key(c.cell, c.t));
            vertex_cells_.set(c.cell);
            last_time_ = std::max(last_time_, c.t);
            if (c.cell == goal_) goal_blocked_until_ = std::max(goal_blocked_until_, c.t);
            break;
        case ConstraintKind::kEdge:
            insert_sorted(edge_, EdgeKey{c.cell, c.cell2, c.t});
            edge_cells_.set(c.cell);
            last_time_ = std::max(last_time_, c.t);
            // Waiting at the goal from t-1 to t is forbidden: the agent cannot be
            // there for good before t.
            if (c.cell == goal_ && c.cell2 == goal_)
                goal_blocked_until_ = std::max(goal_blocked_until_, c.t - 1);
            break;
        case ConstraintKind::kPositive:
            // Two positive constraints at one time on different cells: no path at all.
            {
                const auto it = std::lower_bound(positive_.begin(), positive_.end(),
                                                 std::pair<int, Cell>(c.t, kNoCell));
                if (it == positive_.end() || it->first != c.t)
                    positive_.insert(it, {c.t, c.cell});
                else if (it->second != c.cell)
                    contradictory_ = true;
            }
            last_time_ = std::max(last_time_, c.t);
            if (c.cell != goal_) last_positive_elsewhere_ = std::max(last_positive_elsewhere_, c.t);
            break;
        case ConstraintKind::kRange:
            insert_sorted(ranges_, Range{c.cell, c.t, c.t2});
            range_cells_.set(c.cell);
            if (c.t2 >= kForever) forever_.emplace_back(c.cell, c.t);
            if (c.t2 < kForever)
                last_time_ = std::max(last_time_, c.t2);
            else
                last_time_ = std::max(last_time_, c.t);
            if (c.cell == goal_) goal_blocked_until_ = std::max(goal_blocked_until_, c.t2);
            break;
        case ConstraintKind::kBarrier: {
            assert(grid_ != nullptr);
            const Point from = grid_->point(c.cell);
            const Point to = grid_->point(c.cell2);
            assert(from.x == to.x || from.y == to.y);
            const int dx = (from.x > to.x) - (from.x < to.x);
            const int dy = (from.y > to.y) - (from.y < to.y);
            const int len = std::abs(from.x - to.x) + std::abs(from.y - to.y);
            for (int d = 0; d <= len; ++d) {
                const int t = c.t - d;
                if (t < 0) break;
                const Cell v = grid_->cell(to.x + d * dx, to.y + d * dy);
                insert_sorted(vertex_, key(v, t));
                vertex_cells_.set(v);
                if (v == goal_) goal_blocked_until_ = std::max(goal_blocked_until_, t);
            }
            last_time_ = std::max(last_time_, c.t);
            break;
        }
        case ConstraintKind::kLengthMax:
            length_max_ = std::min(length_max_, c.t);
            last_time_ = std::max(last_time_, c.t);
            break;
        case ConstraintKind::kLengthMin:
            length_min_ = std::max(length_min_, c.t + 1);
            last_time_ = std::max(last_time_, c.t);
            break;
    }
}

bool ConstraintTable::vertex_allowed(Cell v, int t) const {
    if (count_ == 0) return true;
    if (!positive_.empty()) {
        const auto it =
            std::lower_bound(positive_.begin(), positive_.end(), std::pair<int, Cell>(t, kNoCell));
        if (it != positive_.end() && it->first == t && it->second != v) return false;
    }
    if (t >= length_max_ && v != goal_) return false;
    if (vertex_cells_.may_contain(v) &&
        std::binary_search(vertex_.begin(), vertex_.end(), key(v, t)))
        return false;
    if (range_cells_.may_contain(v)) {
        for (auto it = std::lower_bound(ranges_.begin(), ranges_.end(),
                                        Range{v, std::numeric_limits<int>::min(), 0});
             it != ranges_.end() && it->cell == v; ++it) {
            if (it->t1 <= t && t <= it->t2) return false;
        }
    }
    return true;
}

bool ConstraintTable::move_allowed(Cell u, Cell v, int t) const {
    if (count_ == 0) return true;
    if (!vertex_allowed(v, t)) return false;
    return !edge_cells_.may_contain(u) ||
           !std::binary_search(edge_.begin(), edge_.end(), EdgeKey{u, v, t});
}

int ConstraintTable::earliest_finish() const {
    const int earliest =
        std::max({length_min_, goal_blocked_until_ + 1, last_positive_elsewhere_ + 1});
    if (contradictory_ || goal_blocked_until_ >= kForever || earliest > length_max_)
        return kForever;
    return earliest;
}

bool path_satisfies(const Path& path, const ConstraintTable& table) {
    if (table.empty()) return true;
    const int end = static_cast<int>(path.size()) - 1;
    for (int t = 0; t <= end; ++t) {
        if (t == 0 ? !table.vertex_allowed(path[0], 0)
                   : !table.move_allowed(path[t - 1], path[t], t))
            return false;
    }
    int cost = end;
    while (cost > 0 && path[cost - 1] == path[end]) --cost;
    return table.can_finish_at(cost);
}

bool ConstraintTable::can_finish_at(int t) const {
    const int earliest = earliest_finish();
    return earliest < kForever && t >= earliest && t <= length_max_;
}

}  // namespace hocbs
