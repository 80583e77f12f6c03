// A 4-connected grid map: cells are dense integer ids (y * width + x), blocked
// cells have no neighbours. Coordinates are (x, y) = (column, row), origin top-left.
#pragma once

#include <compare>
#include <cstdint>
#include <span>
#include <vector>

namespace hocbs {

using Cell = int;
inline constexpr Cell kNoCell = -1;

struct Point {
    int x = 0;
    int y = 0;
    auto operator<=>(const Point&) const = default;
};

class Grid {
  public:
    Grid() = default;
    // Requires blocked.size() == width * height, width > 0, height > 0.
    Grid(int width, int height, std::vector<bool> blocked);

    int width() const { return width_; }
    int height() const { return height_; }
    int num_cells() const { return width_ * height_; }
    int num_free() const { return num_free_; }

    bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
    bool in_bounds(Point p) const { return in_bounds(p.x, p.y); }
    bool is_free(Cell c) const { return c >= 0 && c < num_cells() && !blocked_[c]; }
    bool is_free(Point p) const { return in_bounds(p) && !blocked_[cell(p)]; }

    Cell cell(int x, int y) const { return y * width_ + x; }
    Cell cell(Point p) const { return cell(p.x, p.y); }
    Point point(Cell c) const { return {c % width_, c / width_}; }

    // Free 4-neighbours of a free cell, in the fixed order left, right, up, down.
    std::span<const Cell> neighbours(Cell c) const {
        return {neighbours_.data() + 4 * static_cast<std::size_t>(c), neighbour_count_[c]};
    }
    // True when a and b are free and 4-adjacent (a cell is not adjacent to itself).
    bool adjacent(Cell a, Cell b) const;
    // Manhattan distance between two cells (a lower bound on the true distance).
    int manhattan(Cell a, Cell b) const {
        const Point p = point(a);
        const Point q = point(b);
        return (p.x > q.x ? p.x - q.x : q.x - p.x) + (p.y > q.y ? p.y - q.y : q.y - p.y);
    }

    // The free cells, in increasing id order.
    std::vector<Cell> free_cells() const;

    bool operator==(const Grid& other) const {
        return width_ == other.width_ && height_ == other.height_ && blocked_ == other.blocked_;
    }

  private:
    int width_ = 0;
    int height_ = 0;
    int num_free_ = 0;
    std::vector<bool> blocked_;
    std::vector<Cell> neighbours_;  // 4 slots per cell
    std::vector<std::uint8_t> neighbour_count_;
};

}  // namespace hocbs
