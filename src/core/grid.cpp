// 4-connected grid map: neighbour lists are precomputed once per map.
#include "core/grid.hpp"

#include <cassert>
#include <cstdlib>

namespace hocbs {

Grid::Grid(int width, int height, std::vector<bool> blocked)
    : width_(width), height_(height), blocked_(std::move(blocked)) {
    assert(width > 0 && height > 0);
    assert(blocked_.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    const int n = num_cells();
    neighbours_.assign(4 * static_cast<std::size_t>(n), kNoCell);
    neighbour_count_.assign(n, 0);
    constexpr int dx[4] = {-1, 1, 0, 0};
    constexpr int dy[4] = {0, 0, -1, 1};
    for (Cell c = 0; c < n; ++c) {
        if (blocked_[c]) continue;
        ++num_free_;
        const Point p = point(c);
        for (int d = 0; d < 4; ++d) {
            const int nx = p.x + dx[d];
            const int ny = p.y + dy[d];
            if (in_bounds(nx, ny) && !blocked_[cell(nx, ny)]) {
                neighbours_[4 * static_cast<std::size_t>(c) + neighbour_count_[c]++] = cell(nx, ny);
            }
        }
    }
}

bool Grid::adjacent(Cell a, Cell b) const {
    if (!is_free(a) || !is_free(b)) return false;
    for (Cell n : neighbours(a)) {
        if (n == b) return true;
    }
    return false;
}

std::vector<Cell> Grid::free_cells() const {
    std::vector<Cell> cells;
    cells.reserve(num_free_);
    for (Cell c = 0; c < num_cells(); ++c) {
        if (!blocked_[c]) cells.push_back(c);
    }
    return cells;
}

}  // namespace hocbs
