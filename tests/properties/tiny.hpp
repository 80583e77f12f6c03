// RapidCheck generators of tiny MAPF instances for the property tests: grids from
// 1x2 to 6x6 with 0-40% obstacles and 1-5 agents (distinct starts, distinct goals),
// and corridors with side pockets, where head-on conflicts occur. Sizes are capped
// so that the exact oracle (joint state space) stays fast. A failing case prints as
// a .map + .scen pair, ready to save under instances/regression/.
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

#include "core/instance.hpp"
#include "io/movingai.hpp"

namespace hocbs::test {

struct TinyInstance {
    Instance instance;
};

inline void showValue(const TinyInstance& t, std::ostream& os) {
    std::ostringstream map, scen;
    write_map(map, t.instance.grid);
    write_scen(scen, t.instance, "counterexample.map");
    os << "\n--- counterexample.map ---\n" << map.str() << "--- counterexample.scen ---\n"
       << scen.str();
}

// k distinct cells drawn from `cells` (which must have at least k).
inline std::vector<Cell> draw_distinct(std::vector<Cell> cells, int k) {
    std::vector<Cell> out;
    for (int i = 0; i < k; ++i) {
        const std::size_t j = *rc::gen::inRange<std::size_t>(0, cells.size());
        out.push_back(cells[j]);
        cells.erase(cells.begin() + static_cast<std::ptrdiff_t>(j));
    }
    return out;
}

// Largest number of agents (<= wanted) whose joint state space free^k stays small.
inline int cap_agents(int free_cells, int wanted, double max_states = 2.0e5) {
    int k = 1;
    while (k < wanted && std::pow(free_cells, k + 1) <= max_states && k + 1 <= free_cells) ++k;
    return std::min(k, free_cells);
}

inline rc::Gen<TinyInstance> tiny_instance(int max_agents = 5) {
    return rc::gen::exec([max_agents] {
        const int w = *rc::gen::inRange(1, 7);
        const int h = *rc::gen::inRange(w == 1 ? 2 : 1, 7);
        const int obstacle_pct = *rc::gen::inRange(0, 41);
        std::vector<bool> blocked(w * h);
        for (auto&& b : blocked) b = *rc::gen::inRange(0, 100) < obstacle_pct;
        // Keep at least two free cells.
        blocked[0] = false;
        blocked[w * h - 1] = false;
        TinyInstance t;
        t.instance.grid = Grid(w, h, blocked);
        const std::vector<Cell> free = t.instance.grid.free_cells();
        const int wanted = *rc::gen::inRange(1, max_agents + 1);
        const int k = cap_agents(static_cast<int>(free.size()), wanted);
        t.instance.starts = draw_distinct(free, k);
        t.instance.goals = draw_distinct(free, k);
        return t;
    });
}

// A one-cell-wide corridor (row 1 of a 3-row map) with side pockets above or below
// some of its cells; two or three agents, mostly heading in opposite directions.
inline rc::Gen<TinyInstance> corridor_with_pockets() {
    return rc::gen::exec([] {
        const int len = *rc::gen::inRange(3, 8);
        std::vector<bool> blocked(3 * len, true);
        for (int x = 0; x < len; ++x) blocked[len + x] = false;
        const int pockets = *rc::gen::inRange(1, 3);
        for (int p = 0; p < pockets; ++p) {
            const int x = *rc::gen::inRange(0, len);
            const int row = *rc::gen::element(0, 2);
            blocked[row * len + x] = false;
        }
        TinyInstance t;
        t.instance.grid = Grid(len, 3, blocked);
        const Grid& g = t.instance.grid;
        const int k = *rc::gen::inRange(2, 4);
        std::vector<Cell> left, right;
        for (Cell c : g.free_cells()) (g.point(c).x < len / 2 ? left : right).push_back(c);
        if (static_cast<int>(left.size()) < k || static_cast<int>(right.size()) < k) {
            const std::vector<Cell> free = g.free_cells();
            const int kk = cap_agents(static_cast<int>(free.size()), k);
            t.instance.starts = draw_distinct(free, kk);
            t.instance.goals = draw_distinct(free, kk);
            return t;
        }
        // Agent i goes left -> right for even i, right -> left for odd i.
        std::vector<Cell> ls = draw_distinct(left, k), rs = draw_distinct(right, k);
        std::vector<Cell> lg = draw_distinct(left, k), rg = draw_distinct(right, k);
        for (int i = 0; i < k; ++i) {
            t.instance.starts.push_back(i % 2 == 0 ? ls[i] : rs[i]);
            t.instance.goals.push_back(i % 2 == 0 ? rg[i] : lg[i]);
        }
        return t;
    });
}

// Either kind, half and half.
inline rc::Gen<TinyInstance> any_tiny_instance() {
    return rc::gen::oneOf(tiny_instance(), corridor_with_pockets());
}

}  // namespace hocbs::test
