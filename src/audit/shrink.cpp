// Greedy shrinking of failing instances (see shrink.hpp).
#include "audit/shrink.hpp"

#include <algorithm>
#include <chrono>

#include "core/distance_table.hpp"

namespace hocbs::audit {

InstanceSize size_of(const Instance& inst) {
    InstanceSize s;
    s.agents = inst.num_agents();
    s.cells = inst.grid.num_cells();
    s.free_cells = inst.grid.num_free();
    for (int i = 0; i < inst.num_agents(); ++i) {
        const int d = bfs_distances(inst.grid, inst.goals[i])[inst.starts[i]];
        s.distance += (d < 0 || d >= DistanceTable::kUnreachable) ? inst.grid.num_cells() : d;
    }
    return s;
}

namespace {

bool uses(const Instance& inst, Cell c) {
    return std::find(inst.starts.begin(), inst.starts.end(), c) != inst.starts.end() ||
           std::find(inst.goals.begin(), inst.goals.end(), c) != inst.goals.end();
}

// The instance on a grid without row `row` (drop_row) or column `column`; requires no
// start or goal on it.
Instance without_line(const Instance& inst, bool drop_row, int line) {
    const Grid& g = inst.grid;
    const int w = drop_row ? g.width() : g.width() - 1;
    const int h = drop_row ? g.height() - 1 : g.height();
    std::vector<bool> blocked;
    blocked.reserve(static_cast<std::size_t>(w * h));
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x)
            if ((drop_row ? y : x) != line) blocked.push_back(!g.is_free(Point{x, y}));
    Instance out;
    out.grid = Grid(w, h, blocked);
    auto moved = [&](Cell c) {
        Point p = g.point(c);
        if (drop_row && p.y > line) --p.y;
        if (!drop_row && p.x > line) --p.x;
        return out.grid.cell(p);
    };
    for (Cell c : inst.starts) out.starts.push_back(moved(c));
    for (Cell c : inst.goals) out.goals.push_back(moved(c));
    return out;
}

Instance with_blocked(const Instance& inst, Cell c) {
    const Grid& g = inst.grid;
    std::vector<bool> blocked(static_cast<std::size_t>(g.num_cells()));
    for (Cell x = 0; x < g.num_cells(); ++x) blocked[x] = !g.is_free(x) || x == c;
    Instance out;
    out.grid = Grid(g.width(), g.height(), blocked);
    out.starts = inst.starts;
    out.goals = inst.goals;
    return out;
}

}  // namespace

std::vector<Instance> shrink_candidates(const Instance& inst) {
    std::vector<Instance> out;
    const Grid& g = inst.grid;
    const int k = inst.num_agents();
    // Fewer agents.
    if (k > 1) {
        for (int i = 0; i < k; ++i) {
            Instance c;
            c.grid = g;
            for (int j = 0; j < k; ++j) {
                if (j == i) continue;
                c.starts.push_back(inst.starts[j]);
                c.goals.push_back(inst.goals[j]);
            }
            out.push_back(std::move(c));
        }
    }
    // Fewer cells: drop a row or a column without starts and goals.
    auto line_is_unused = [&](bool row, int line) {
        const int n = row ? g.width() : g.height();
        for (int i = 0; i < n; ++i)
            if (uses(inst, row ? g.cell(i, line) : g.cell(line, i))) return false;
        return true;
    };
    if ((g.height() - 1) * g.width() >= 2)
        for (int y = 0; y < g.height(); ++y)
            if (line_is_unused(true, y)) out.push_back(without_line(inst, true, y));
    if ((g.width() - 1) * g.height() >= 2)
        for (int x = 0; x < g.width(); ++x)
            if (line_is_unused(false, x)) out.push_back(without_line(inst, false, x));
    // Fewer free cells.
    for (Cell c : g.free_cells())
        if (!uses(inst, c)) out.push_back(with_blocked(inst, c));
    // Shorter distances: a start (goal) one step closer to its goal (start), onto a cell
    // that is no other agent's start (goal).
    for (int i = 0; i < k; ++i) {
        for (const bool move_start : {true, false}) {
            const Cell from = move_start ? inst.starts[i] : inst.goals[i];
            const Cell to = move_start ? inst.goals[i] : inst.starts[i];
            const std::vector<int> dist = bfs_distances(g, to);
            if (from == to || dist[from] < 0 || dist[from] >= DistanceTable::kUnreachable) continue;
            const std::vector<Cell>& same = move_start ? inst.starts : inst.goals;
            for (Cell n : g.neighbours(from)) {
                if (dist[n] != dist[from] - 1) continue;
                if (std::find(same.begin(), same.end(), n) != same.end()) continue;
                Instance c = inst;
                (move_start ? c.starts : c.goals)[i] = n;
                out.push_back(std::move(c));
                break;
            }
        }
    }
    return out;
}

ShrinkResult shrink(const Instance& instance,
                    const std::function<bool(const Instance&)>& still_fails,
                    const ShrinkOptions& options) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    ShrinkResult r;
    r.instance = instance;
    r.instance.map_file.clear();
    r.instance.scen_file.clear();
    bool progress = true;
    while (progress) {
        progress = false;
        for (Instance& candidate : shrink_candidates(r.instance)) {
            const double elapsed = std::chrono::duration<double>(clock::now() - start).count();
            if (r.attempts >= options.max_attempts || elapsed > options.time_budget_s) {
                r.budget_exhausted = true;
                return r;
            }
            ++r.attempts;
            if (still_fails(candidate)) {
                r.instance = std::move(candidate);
                ++r.steps;
                progress = true;
                break;
            }
        }
    }
    return r;
}

}  // namespace hocbs::audit
