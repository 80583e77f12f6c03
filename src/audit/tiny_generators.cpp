// The seeded tiny-instance generators (see tiny_generators.hpp). The order of the
// choices in tiny_grid and corridor_with_pockets is part of their contract: the
// RapidCheck generators of the property tests replay it.
#include "audit/tiny_generators.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/movingai.hpp"

namespace hocbs::audit {

std::vector<Cell> draw_distinct(Choices& choices, std::vector<Cell> cells, int k) {
    std::vector<Cell> out;
    for (int i = 0; i < k; ++i) {
        const std::size_t j = choices.index(cells.size());
        out.push_back(cells[j]);
        cells.erase(cells.begin() + static_cast<std::ptrdiff_t>(j));
    }
    return out;
}

int cap_agents(int free_cells, int wanted, double max_states) {
    int k = 1;
    while (k < wanted && std::pow(free_cells, k + 1) <= max_states && k + 1 <= free_cells) ++k;
    return std::min(k, free_cells);
}

Instance tiny_grid(Choices& choices, const TinyLimits& limits) {
    const int w = choices.in_range(1, limits.max_width + 1);
    // A 1x1 grid is too small: a single column needs at least two rows.
    const int min_h = (w == 1 && limits.max_height >= 2) ? 2 : 1;
    const int h =
        w == 1 && limits.max_height < 2 ? 1 : choices.in_range(min_h, limits.max_height + 1);
    const int obstacle_pct = choices.in_range(0, 41);
    std::vector<bool> blocked(static_cast<std::size_t>(w * h));
    for (auto&& b : blocked) b = choices.in_range(0, 100) < obstacle_pct;
    // Keep at least two free cells (one when the limits allow a 1x1 grid only).
    blocked[0] = false;
    blocked[blocked.size() - 1] = false;
    Instance inst;
    inst.grid = Grid(w, h, blocked);
    const std::vector<Cell> free = inst.grid.free_cells();
    const int wanted = choices.in_range(1, limits.max_agents + 1);
    const int k = cap_agents(static_cast<int>(free.size()), wanted);
    inst.starts = draw_distinct(choices, free, k);
    inst.goals = draw_distinct(choices, free, k);
    return inst;
}

std::optional<Instance> corridor_with_pockets(Choices& choices, const TinyLimits& limits) {
    if (limits.max_corridor_length < 3 || limits.max_height < 3) return std::nullopt;
    const int len = choices.in_range(3, limits.max_corridor_length + 1);
    std::vector<bool> blocked(static_cast<std::size_t>(3 * len), true);
    for (int x = 0; x < len; ++x) blocked[len + x] = false;
    const int pockets = choices.in_range(1, 3);
    for (int p = 0; p < pockets; ++p) {
        const int x = choices.in_range(0, len);
        const int row = choices.either(0, 2);
        blocked[row * len + x] = false;
    }
    Instance inst;
    inst.grid = Grid(len, 3, blocked);
    const Grid& g = inst.grid;
    const int k = std::min(choices.in_range(2, 4), limits.max_agents);
    std::vector<Cell> left, right;
    for (Cell c : g.free_cells()) (g.point(c).x < len / 2 ? left : right).push_back(c);
    if (static_cast<int>(left.size()) < k || static_cast<int>(right.size()) < k) {
        const std::vector<Cell> free = g.free_cells();
        const int kk = cap_agents(static_cast<int>(free.size()), k);
        inst.starts = draw_distinct(choices, free, kk);
        inst.goals = draw_distinct(choices, free, kk);
        return inst;
    }
    // Agent i goes left -> right for even i, right -> left for odd i.
    const std::vector<Cell> ls = draw_distinct(choices, left, k),
                            rs = draw_distinct(choices, right, k);
    const std::vector<Cell> lg = draw_distinct(choices, left, k),
                            rg = draw_distinct(choices, right, k);
    for (int i = 0; i < k; ++i) {
        inst.starts.push_back(i % 2 == 0 ? ls[i] : rs[i]);
        inst.goals.push_back(i % 2 == 0 ? rg[i] : lg[i]);
    }
    return inst;
}

namespace {

// Agents on a one-cell-wide path (a row, or a column) whose goals reverse their order:
// on a path agents can follow each other but never pass, so this has no solution.
Instance reversed_order_on_a_path(Choices& choices, const TinyLimits& limits) {
    const bool horizontal = limits.max_height < 2  ? true
                            : limits.max_width < 2 ? false
                                                   : choices.either(0, 1) == 0;
    const int side = horizontal ? limits.max_width : limits.max_height;
    const int len = choices.in_range(2, side + 1);
    // Optionally embed the path in the middle of a 3-wide band of obstacles.
    const int across_limit = horizontal ? limits.max_height : limits.max_width;
    const int across = across_limit >= 3 && choices.either(0, 1) == 1 ? 3 : 1;
    const int w = horizontal ? len : across, h = horizontal ? across : len;
    std::vector<bool> blocked(static_cast<std::size_t>(w * h), across == 3);
    std::vector<Cell> path;
    for (int i = 0; i < len; ++i) {
        const int x = horizontal ? i : across / 2, y = horizontal ? across / 2 : i;
        blocked[static_cast<std::size_t>(y * w + x)] = false;
        path.push_back(y * w + x);
    }
    Instance inst;
    inst.grid = Grid(w, h, blocked);
    const int k = choices.in_range(2, std::min({3, limits.max_agents, len}) + 1);
    std::vector<Cell> starts = draw_distinct(choices, path, k),
                      goals = draw_distinct(choices, path, k);
    std::sort(starts.begin(), starts.end());
    std::sort(goals.begin(), goals.end());
    inst.starts = starts;
    inst.goals.assign(goals.rbegin(), goals.rend());
    return inst;
}

// A wall (a blocked column) between agent 0's start and its goal; the other agents
// anywhere.
Instance goal_behind_a_wall(Choices& choices, const TinyLimits& limits) {
    const int w = choices.in_range(3, limits.max_width + 1);
    const int h = choices.in_range(1, limits.max_height + 1);
    const int wall = choices.in_range(1, w - 1);
    std::vector<bool> blocked(static_cast<std::size_t>(w * h), false);
    for (int y = 0; y < h; ++y) blocked[static_cast<std::size_t>(y * w + wall)] = true;
    Instance inst;
    inst.grid = Grid(w, h, blocked);
    const Grid& g = inst.grid;
    const std::vector<Cell> free = g.free_cells();
    const int k =
        cap_agents(static_cast<int>(free.size()) - 1, choices.in_range(1, limits.max_agents + 1));
    inst.starts = draw_distinct(choices, free, k);
    std::vector<Cell> other_side;
    const bool start_left = g.point(inst.starts[0]).x < wall;
    for (Cell c : free)
        if ((g.point(c).x < wall) != start_left) other_side.push_back(c);
    const Cell goal0 = other_side[choices.index(other_side.size())];
    std::vector<Cell> rest;
    for (Cell c : free)
        if (c != goal0) rest.push_back(c);
    inst.goals = {goal0};
    for (Cell c : draw_distinct(choices, rest, k - 1)) inst.goals.push_back(c);
    return inst;
}

}  // namespace

std::optional<Instance> infeasible_instance(Choices& choices, const TinyLimits& limits) {
    const bool path_ok =
        limits.max_agents >= 2 && std::max(limits.max_width, limits.max_height) >= 2;
    const bool wall_ok = limits.max_width >= 3;
    if (!path_ok && !wall_ok) return std::nullopt;
    if (path_ok && (!wall_ok || choices.in_range(0, 3) < 2))
        return reversed_order_on_a_path(choices, limits);
    return goal_behind_a_wall(choices, limits);
}

const char* to_string(TinyKind kind) {
    switch (kind) {
        case TinyKind::kGrid:
            return "grid";
        case TinyKind::kCorridor:
            return "corridor";
        case TinyKind::kInfeasible:
            return "infeasible";
    }
    return "?";
}

namespace {
// SplitMix64 (Steele et al. 2014): decorrelates the per-case seeds.
std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}
}  // namespace

TinyCase tiny_case(std::uint64_t seed, std::size_t index, const TinyLimits& limits) {
    SeededChoices choices(splitmix64(splitmix64(seed) + index));
    TinyCase out;
    out.seed = seed;
    out.index = index;
    const int roll = choices.in_range(0, 20);
    std::optional<Instance> inst;
    if (roll >= 17) {
        inst = infeasible_instance(choices, limits);
        out.kind = TinyKind::kInfeasible;
    } else if (roll >= 10) {
        inst = corridor_with_pockets(choices, limits);
        out.kind = TinyKind::kCorridor;
    }
    if (!inst) {
        inst = tiny_grid(choices, limits);
        out.kind = TinyKind::kGrid;
    }
    out.instance = std::move(*inst);
    return out;
}

std::optional<TinyLimits> tiny_limits_for_size(const std::string& text) {
    const auto x = text.find('x');
    if (x == std::string::npos || x == 0 || x + 1 == text.size() || x > 2 ||
        text.size() - x - 1 > 2)
        return std::nullopt;
    for (std::size_t i = 0; i < text.size(); ++i)
        if (i != x && (text[i] < '0' || text[i] > '9')) return std::nullopt;
    const int w = std::stoi(text.substr(0, x)), h = std::stoi(text.substr(x + 1));
    if (w < 1 || h < 1 || w > 6 || h > 6 || w * h < 2) return std::nullopt;
    TinyLimits limits;
    limits.max_width = w;
    limits.max_height = h;
    limits.max_corridor_length = w;
    return limits;
}

std::string map_text(const Instance& instance) {
    std::ostringstream out;
    write_map(out, instance.grid);
    return out.str();
}

std::string scen_text(const Instance& instance, const std::string& map_name) {
    std::ostringstream out;
    write_scen(out, instance, map_name);
    return out.str();
}

}  // namespace hocbs::audit
