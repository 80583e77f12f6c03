// A grid cell as (x, y): x = column, y = row, 0-based, origin top-left (docs/formats.md).
#pragma once

#include <compare>
#include <string>

namespace mapfv {

struct Cell {
    int x = 0;
    int y = 0;
    friend constexpr bool operator==(const Cell&, const Cell&) = default;
    friend constexpr auto operator<=>(const Cell&, const Cell&) = default;
};

/// "(x,y)", the form every message of mapfv uses.
std::string to_string(Cell c);

}  // namespace mapfv
