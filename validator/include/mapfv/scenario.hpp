// A MAPF instance (grid, starts, goals) and the MovingAI .scen reader and writer.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mapfv/cell.hpp"
#include "mapfv/grid.hpp"

namespace mapfv {

struct Instance {
    Grid grid;
    std::vector<Cell> starts;  ///< starts[i] is agent i's start (agents are 0-based)
    std::vector<Cell> goals;
    std::size_t num_agents() const noexcept { return starts.size(); }
};

/// Parses .scen text for `grid`: "version 1" or "version 1.0", then rows
/// "bucket map W H sx sy gx gy optimal" (tab- or space-separated). The first k rows
/// are the agents (all rows when k is empty); later rows are not read. Throws
/// InputError with file:line for a bad version line, a row without 9 fields, a
/// non-numeric field, W/H not matching the grid, a start or goal out of bounds or on
/// a blocked cell, a start (goal) equal to an earlier agent's start (goal), and
/// (line 0) fewer than k rows or k == 0.
Instance parse_scen(std::string_view text, const std::string& file_name, const Grid& grid,
                    std::optional<std::size_t> k = std::nullopt);
Instance read_scen(const std::filesystem::path& file, const Grid& grid,
                   std::optional<std::size_t> k = std::nullopt);
/// read_map + read_scen.
Instance read_instance(const std::filesystem::path& map_file,
                       const std::filesystem::path& scen_file,
                       std::optional<std::size_t> k = std::nullopt, const MapOptions& options = {});

/// "version 1" and one row per agent (bucket 0, the given map name, W, H, start,
/// goal, and the 4-connected distance ignoring other agents as the optimal length;
/// 0 when unreachable).
std::string write_scen(const Instance& instance, const std::string& map_name);

/// Throws InputError (file `what`, line 0) unless every start and goal is in bounds
/// and passable, starts are pairwise distinct, goals are pairwise distinct and there
/// are as many goals as starts. For instances built in code.
void require_well_formed(const Instance& instance, const std::string& what = "<instance>");

}  // namespace mapfv
