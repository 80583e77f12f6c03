// The instance generators (see generators.hpp for the guarantees).
#include "gen/generators.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "gen/rng.hpp"

namespace hocbs::gen {

namespace {

constexpr int kMaxSide = 4096;

void require(bool ok, const std::string& message) {
    if (!ok) throw std::invalid_argument(message);
}

void check_side(const char* gen, const char* name, int value, int min = 1) {
    require(value >= min && value <= kMaxSide,
            std::string(gen) + ": " + name + " must be in [" + std::to_string(min) + ", " +
                std::to_string(kMaxSide) + "], got " + std::to_string(value));
}

void check_agents(const char* gen, int agents) {
    require(agents >= 1,
            std::string(gen) + ": agents must be at least 1, got " + std::to_string(agents));
}

// Draws `count` distinct cells from `pool` (distinct values), each different from
// `avoid[i]` when given. Deterministic; requires pool.size() > count when avoiding
// (so the last draw always has a cell left that is not its own start).
std::vector<Cell> draw_distinct(Rng& rng, std::vector<Cell> pool, std::size_t count,
                                const std::vector<Cell>* avoid = nullptr) {
    std::vector<Cell> out;
    out.reserve(count);
    // Partial Fisher-Yates: pool[0..i) are taken. When the drawn cell is this agent's own
    // start, draw again among the untaken cells (there are at least two).
    for (std::size_t i = 0; i < count; ++i) {
        std::size_t j = i + static_cast<std::size_t>(rng.below(pool.size() - i));
        while (avoid && pool[j] == (*avoid)[i])
            j = i + static_cast<std::size_t>(rng.below(pool.size() - i));
        std::swap(pool[i], pool[j]);
        out.push_back(pool[i]);
    }
    return out;
}

// Starts and goals for all agents from one pool of cells (distinct starts, distinct
// goals, no agent at its own goal).
void place_agents(Instance& inst, Rng& rng, const std::vector<Cell>& pool, int agents,
                  const char* gen, const char* where) {
    require(static_cast<long long>(pool.size()) > agents,
            std::string(gen) + ": " + std::to_string(agents) + " agents need at least " +
                std::to_string(agents + 1) + " free cells in " + where + ", there are " +
                std::to_string(pool.size()));
    const auto k = static_cast<std::size_t>(agents);
    inst.starts = draw_distinct(rng, pool, k);
    inst.goals = draw_distinct(rng, pool, k, &inst.starts);
}

// The free cells of the largest 4-connected component (ties: smallest first cell id),
// in increasing id order.
std::vector<Cell> largest_component(const Grid& grid) {
    std::vector<int> label(static_cast<std::size_t>(grid.num_cells()), -1);
    std::vector<Cell> best;
    std::vector<Cell> stack;
    int next = 0;
    for (Cell c = 0; c < grid.num_cells(); ++c) {
        if (!grid.is_free(c) || label[c] >= 0) continue;
        std::vector<Cell> comp;
        label[c] = next;
        stack.push_back(c);
        while (!stack.empty()) {
            const Cell u = stack.back();
            stack.pop_back();
            comp.push_back(u);
            for (Cell v : grid.neighbours(u)) {
                if (label[v] < 0) {
                    label[v] = next;
                    stack.push_back(v);
                }
            }
        }
        ++next;
        if (comp.size() > best.size()) best = std::move(comp);
    }
    std::sort(best.begin(), best.end());
    return best;
}

std::string percent(double ratio) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::round(ratio * 10000) / 100);
    return buf;
}

}  // namespace

long long obstacle_count(double ratio, long long cells) {
    const long long billionths = std::llround(ratio * 1e9);
    return (billionths * cells + 500'000'000LL) / 1'000'000'000LL;
}

Instance generate_random(const RandomGridParams& p, std::uint64_t seed) {
    check_side("random", "width", p.width);
    check_side("random", "height", p.height);
    require(p.obstacles >= 0 && p.obstacles < 1,
            "random: obstacles must be a ratio in [0, 1), got " + std::to_string(p.obstacles));
    check_agents("random", p.agents);
    Rng rng(seed);
    const int n = p.width * p.height;
    const auto blocked_count = static_cast<std::size_t>(obstacle_count(p.obstacles, n));
    std::vector<Cell> cells(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) cells[static_cast<std::size_t>(c)] = c;
    rng.shuffle(cells);
    std::vector<bool> blocked(static_cast<std::size_t>(n), false);
    for (std::size_t i = 0; i < blocked_count; ++i)
        blocked[static_cast<std::size_t>(cells[i])] = true;
    Instance inst;
    inst.grid = Grid(p.width, p.height, std::move(blocked));
    place_agents(inst, rng, largest_component(inst.grid), p.agents, "random",
                 "the largest connected component");
    return inst;
}

Instance generate_empty(const EmptyGridParams& p, std::uint64_t seed) {
    check_side("empty", "width", p.width);
    check_side("empty", "height", p.height);
    check_agents("empty", p.agents);
    Rng rng(seed);
    Instance inst;
    inst.grid = Grid(p.width, p.height,
                     std::vector<bool>(static_cast<std::size_t>(p.width) * p.height, false));
    place_agents(inst, rng, inst.grid.free_cells(), p.agents, "empty", "the grid");
    return inst;
}

Instance generate_warehouse(const WarehouseParams& p, std::uint64_t seed) {
    check_side("warehouse", "side_columns", p.side_columns);
    check_side("warehouse", "shelf_columns", p.shelf_columns);
    check_side("warehouse", "shelf_rows", p.shelf_rows);
    check_side("warehouse", "shelf_length", p.shelf_length);
    check_side("warehouse", "shelf_depth", p.shelf_depth);
    check_side("warehouse", "aisle", p.aisle);
    check_agents("warehouse", p.agents);
    const long long w = 2LL * p.side_columns + 1LL * p.shelf_columns * p.shelf_length +
                        1LL * (p.shelf_columns - 1) * p.aisle;
    const long long h = p.aisle + 1LL * p.shelf_rows * (p.shelf_depth + p.aisle);
    require(w <= kMaxSide && h <= kMaxSide, "warehouse: the layout is " + std::to_string(w) + "x" +
                                                std::to_string(h) + ", larger than " +
                                                std::to_string(kMaxSide) + " on a side");
    const int width = static_cast<int>(w);
    const int height = static_cast<int>(h);
    std::vector<bool> blocked(static_cast<std::size_t>(width) * height, false);
    for (int r = 0; r < p.shelf_rows; ++r) {
        const int y0 = p.aisle + r * (p.shelf_depth + p.aisle);
        for (int c = 0; c < p.shelf_columns; ++c) {
            const int x0 = p.side_columns + c * (p.shelf_length + p.aisle);
            for (int y = y0; y < y0 + p.shelf_depth; ++y)
                for (int x = x0; x < x0 + p.shelf_length; ++x)
                    blocked[static_cast<std::size_t>(y) * width + x] = true;
        }
    }
    Instance inst;
    inst.grid = Grid(width, height, std::move(blocked));
    std::vector<Cell> left;
    std::vector<Cell> right;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < p.side_columns; ++x) left.push_back(inst.grid.cell(x, y));
        for (int x = width - p.side_columns; x < width; ++x) right.push_back(inst.grid.cell(x, y));
    }
    const auto capacity = static_cast<int>(left.size());
    require(p.agents <= 2 * capacity, "warehouse: " + std::to_string(p.agents) +
                                          " agents do not fit: the side columns hold " +
                                          std::to_string(capacity) + " starts on each side");
    Rng rng(seed);
    // Direction per agent (true: left to right); a full side forces the other direction.
    std::vector<bool> rightwards(static_cast<std::size_t>(p.agents));
    int from_left = 0;
    for (int i = 0; i < p.agents; ++i) {
        bool r = rng.coin();
        if (r && from_left == capacity) r = false;
        if (!r && i - from_left == capacity) r = true;
        rightwards[static_cast<std::size_t>(i)] = r;
        from_left += r ? 1 : 0;
    }
    const int from_right = p.agents - from_left;
    // Left cells: starts of rightward agents and goals of leftward ones; and mirrored.
    const std::vector<Cell> left_starts =
        draw_distinct(rng, left, static_cast<std::size_t>(from_left));
    const std::vector<Cell> right_starts =
        draw_distinct(rng, right, static_cast<std::size_t>(from_right));
    const std::vector<Cell> right_goals =
        draw_distinct(rng, right, static_cast<std::size_t>(from_left));
    const std::vector<Cell> left_goals =
        draw_distinct(rng, left, static_cast<std::size_t>(from_right));
    std::size_t li = 0, ri = 0;
    for (int i = 0; i < p.agents; ++i) {
        if (rightwards[static_cast<std::size_t>(i)]) {
            inst.starts.push_back(left_starts[li]);
            inst.goals.push_back(right_goals[li]);
            ++li;
        } else {
            inst.starts.push_back(right_starts[ri]);
            inst.goals.push_back(left_goals[ri]);
            ++ri;
        }
    }
    return inst;
}

Instance generate_corridor(const CorridorParams& p, std::uint64_t seed) {
    check_side("corridor", "length", p.length, 2);
    check_side("corridor", "pocket_every", p.pocket_every);
    check_side("corridor", "pocket_depth", p.pocket_depth, 0);
    check_side("corridor", "end_zone", p.end_zone, 0);
    check_agents("corridor", p.agents);
    const int zone =
        p.end_zone > 0 ? std::min(p.end_zone, p.length / 2) : std::max(1, p.length / 3);
    const int width = p.length;
    const int height = 2 * p.pocket_depth + 1;
    const int row = p.pocket_depth;
    std::vector<bool> blocked(static_cast<std::size_t>(width) * height, true);
    auto open = [&](int x, int y) { blocked[static_cast<std::size_t>(y) * width + x] = false; };
    for (int x = 0; x < width; ++x) open(x, row);
    int j = 0;
    for (int x = p.pocket_every; x < width; x += p.pocket_every, ++j) {
        for (int d = 1; d <= p.pocket_depth; ++d) open(x, j % 2 == 0 ? row - d : row + d);
    }
    Instance inst;
    inst.grid = Grid(width, height, std::move(blocked));
    std::vector<Cell> left;
    std::vector<Cell> right;
    for (Cell c : inst.grid.free_cells()) {
        const Point pt = inst.grid.point(c);
        if (pt.x < zone) left.push_back(c);
        if (pt.x >= width - zone) right.push_back(c);
    }
    const int eastward = (p.agents + 1) / 2;  // agents 0, 2, 4, ...
    const int westward = p.agents / 2;
    require(eastward <= static_cast<int>(left.size()) && eastward <= static_cast<int>(right.size()),
            "corridor: " + std::to_string(p.agents) + " agents do not fit: each end zone has " +
                std::to_string(std::min(left.size(), right.size())) + " cells for " +
                std::to_string(eastward) + " agents");
    Rng rng(seed);
    const std::vector<Cell> left_starts =
        draw_distinct(rng, left, static_cast<std::size_t>(eastward));
    const std::vector<Cell> right_starts =
        draw_distinct(rng, right, static_cast<std::size_t>(westward));
    const std::vector<Cell> right_goals =
        draw_distinct(rng, right, static_cast<std::size_t>(eastward));
    const std::vector<Cell> left_goals =
        draw_distinct(rng, left, static_cast<std::size_t>(westward));
    for (int i = 0; i < p.agents; ++i) {
        const auto h = static_cast<std::size_t>(i / 2);
        inst.starts.push_back(i % 2 == 0 ? left_starts[h] : right_starts[h]);
        inst.goals.push_back(i % 2 == 0 ? right_goals[h] : left_goals[h]);
    }
    return inst;
}

std::string instance_name(const RandomGridParams& p, std::uint64_t seed) {
    return "random-" + std::to_string(p.width) + "x" + std::to_string(p.height) + "-o" +
           percent(p.obstacles) + "-k" + std::to_string(p.agents) + "-s" + std::to_string(seed);
}

std::string instance_name(const EmptyGridParams& p, std::uint64_t seed) {
    return "empty-" + std::to_string(p.width) + "x" + std::to_string(p.height) + "-k" +
           std::to_string(p.agents) + "-s" + std::to_string(seed);
}

std::string instance_name(const WarehouseParams& p, std::uint64_t seed) {
    const WarehouseParams d;
    std::string out = "warehouse";
    // The layout parameters appear only when they differ from the 31x79-w5 defaults.
    auto part = [&](const char* tag, int v, int dv) {
        if (v != dv) out += std::string("-") + tag + std::to_string(v);
    };
    part("w", p.side_columns, d.side_columns);
    part("c", p.shelf_columns, d.shelf_columns);
    part("r", p.shelf_rows, d.shelf_rows);
    part("l", p.shelf_length, d.shelf_length);
    part("d", p.shelf_depth, d.shelf_depth);
    part("a", p.aisle, d.aisle);
    return out + "-k" + std::to_string(p.agents) + "-s" + std::to_string(seed);
}

std::string instance_name(const CorridorParams& p, std::uint64_t seed) {
    return "corridor-" + std::to_string(p.length) + "-p" + std::to_string(p.pocket_every) + "d" +
           std::to_string(p.pocket_depth) + "-e" + std::to_string(p.end_zone) + "-k" +
           std::to_string(p.agents) + "-s" + std::to_string(seed);
}

}  // namespace hocbs::gen
